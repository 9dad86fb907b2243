# `stereo-vp accuracy | agreement | match --profile` (issue 10): the commands on
# the shared reference data, run as child processes; skipped without shared/.
add_executable(svp_reference_tests test_reference_commands.cpp)
target_link_libraries(svp_reference_tests PRIVATE svp_golden nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(svp_reference_tests PRIVATE SVP_SHARED_DIR="${SVP_SHARED_DIR}"
                           SVP_STEREO_VP="$<TARGET_FILE:stereo-vp>" SVP_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(svp_reference_tests stereo-vp)
include(GoogleTest)
gtest_discover_tests(svp_reference_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
# their COST (tests/CMakeLists.txt), read by ctest after the discovered list
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/cost.cmake)
