# Benchmarks are built with the project but not run by ctest (speed is
# measured, not asserted): `make bench`.
if(benchmark_FOUND)
  add_executable(svp_bench bench_vp.cpp)
  target_link_libraries(svp_bench PRIVATE svp_platform benchmark::benchmark)
endif()
