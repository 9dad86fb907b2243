# Benchmarks are built with the project but not run by ctest (speed is
# measured, not asserted): `make bench` runs every svp_bench* here.
# Not in the sanitizer trees: nothing runs them there (make sanitize runs CTest).
if(benchmark_FOUND AND SVP_SANITIZE STREQUAL "")
  add_executable(svp_bench bench_vp.cpp)
  target_link_libraries(svp_bench PRIVATE svp_apps benchmark::benchmark)
  # the golden kernel against OpenCV's StereoSGBM (bench_golden.cpp)
  add_executable(svp_bench_golden bench_golden.cpp)
  target_link_libraries(svp_bench_golden PRIVATE svp_golden benchmark::benchmark)
  target_compile_definitions(svp_bench_golden PRIVATE SVP_SHARED_DIR="${SVP_SHARED_DIR}")
  # the remote CPU port's round trip (its C++ client against a stereo-vp child)
  add_executable(svp_bench_remote_port bench_remote_port.cpp)
  target_link_libraries(svp_bench_remote_port PRIVATE benchmark::benchmark)
  target_include_directories(svp_bench_remote_port PRIVATE ${CMAKE_SOURCE_DIR}/models)
  target_compile_definitions(svp_bench_remote_port PRIVATE SVP_EXE="$<TARGET_FILE:stereo-vp>")
  add_dependencies(svp_bench_remote_port stereo-vp)
  # the commands as the user calls them: the built binary as a child, every output written
  add_executable(svp_bench_cli bench_cli.cpp)
  target_link_libraries(svp_bench_cli PRIVATE benchmark::benchmark)
  target_compile_definitions(svp_bench_cli PRIVATE SVP_EXE="$<TARGET_FILE:stereo-vp>")
  add_dependencies(svp_bench_cli stereo-vp)
endif()
