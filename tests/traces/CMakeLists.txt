# --vcd / --timeline outputs of stereo-vp run. Each TEST runs one simulation
# in its own process (SystemC elaborates once per process).
add_executable(trace_tests test_traces.cpp)
target_link_libraries(trace_tests PRIVATE svp_apps GTest::gtest_main nlohmann_json::nlohmann_json)
gtest_discover_tests(trace_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
