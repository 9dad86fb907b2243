add_executable(golden_tests
  test_census.cpp
  test_scene.cpp
  test_sgm_reference.cpp
  test_sgm_cases.cpp
  test_remap.cpp)
target_link_libraries(golden_tests PRIVATE svp_golden GTest::gtest_main)
target_compile_definitions(golden_tests PRIVATE SVP_SHARED_DIR="${SVP_SHARED_DIR}")
gtest_discover_tests(golden_tests DISCOVERY_TIMEOUT 60)

# ARM64 NEON: the kernel translation unit cross-compiled (skipped without the compiler).
find_program(SVP_AARCH64_CXX aarch64-linux-gnu-g++)
if(NOT SVP_AARCH64_CXX)
  set(SVP_AARCH64_CXX "")
endif()
add_test(NAME KernelCrossCompile.Aarch64Neon
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cross_compile_aarch64.sh "${SVP_AARCH64_CXX}"
          ${PROJECT_SOURCE_DIR}/models/golden ${CMAKE_CURRENT_BINARY_DIR}/aarch64)
set_tests_properties(KernelCrossCompile.Aarch64Neon PROPERTIES SKIP_RETURN_CODE 77)
