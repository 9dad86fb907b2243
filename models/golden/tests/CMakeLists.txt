add_executable(golden_tests
  test_census.cpp
  test_scene.cpp
  test_sgm_reference.cpp
  test_sgm_cases.cpp
  test_remap.cpp
  test_board_reference.cpp)
target_link_libraries(golden_tests PRIVATE svp_golden GTest::gtest_main)
target_compile_definitions(golden_tests PRIVATE SVP_SHARED_DIR="${SVP_SHARED_DIR}")
gtest_discover_tests(golden_tests DISCOVERY_TIMEOUT 60)
