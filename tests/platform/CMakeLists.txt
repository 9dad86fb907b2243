# Resource and power models (issue 4). One simulation per TEST at most:
# gtest_discover_tests runs each TEST in its own process (one SystemC elaboration each).
add_executable(svp_platform_tests test_resources_power.cpp)
target_link_libraries(svp_platform_tests PRIVATE svp_apps GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(svp_platform_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
