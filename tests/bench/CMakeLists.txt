# Benchmarks are built with the project but not run by ctest (speed is
# measured, not asserted): `make bench` runs every svp_bench* here.
if(benchmark_FOUND)
  add_executable(svp_bench bench_vp.cpp)
  target_link_libraries(svp_bench PRIVATE svp_platform benchmark::benchmark)
  # the golden kernel against OpenCV's StereoSGBM (bench_golden.cpp)
  add_executable(svp_bench_golden bench_golden.cpp)
  target_link_libraries(svp_bench_golden PRIVATE svp_golden benchmark::benchmark)
  target_compile_definitions(svp_bench_golden PRIVATE SVP_SHARED_DIR="${SVP_SHARED_DIR}")
endif()
