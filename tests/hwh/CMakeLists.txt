# --platform design.hwh (issue 4 item 6): the Vivado hardware handoff importer.
# The import tests need no simulation; the CLI test runs `stereo-vp run` in a
# child process (SystemC elaborates once per process).
add_executable(svp_hwh_tests test_hwh.cpp)
target_link_libraries(svp_hwh_tests PRIVATE svp_apps GTest::gtest_main)
target_compile_definitions(svp_hwh_tests PRIVATE SVP_SHARED_DIR="${SVP_SHARED_DIR}"
                           SVP_STEREO_VP="$<TARGET_FILE:stereo-vp>" SVP_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(svp_hwh_tests stereo-vp)
include(GoogleTest)
gtest_discover_tests(svp_hwh_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
