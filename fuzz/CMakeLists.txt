# Fuzzing (issue 11 item 3; README "Fuzzing and sanitizers").
#
# Every build: svp-fuzz-replay (all targets, no libFuzzer), svp-fuzz-seeds
# (the seed corpora, from the project's own files), and CTest tests that
#   fuzz_seeds.<target>          replay the generated seeds (the project's own
#                                files, ok-*, must be accepted)
#   fuzz_regression.<target>.<f> replay each file of fuzz/regressions/<target>/
#                                (inputs the fuzzers found: fixed for good)
# Files in fuzz/regressions/<target>/open/ are reproducers of defects not fixed
# yet: registered as DISABLED tests (ctest lists them); the fix moves them up.
#
# SVP_FUZZ=ON (clang): one libFuzzer executable per target, svp-fuzz-<target>;
# scripts/fuzz.sh (`make fuzz`) runs each for a bounded time.
set(SVP_FUZZ_TARGETS platform_yaml hwh set map calibration map_words image sequence sweep_merge sweep_resume scenario
    CACHE INTERNAL "")

add_library(svp_fuzz_common STATIC fuzz_common.cpp)
target_include_directories(svp_fuzz_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(svp_fuzz_common PUBLIC svp_apps svp_golden svp_models)

# `stereo-vp run` stand-in of the scenario target: plain C++, no sanitizers
# (it is exec'd for every input; an ASan start-up would dominate)
add_executable(svp-fuzz-fake-run fake_run.cpp)
if(NOT SVP_SANITIZE STREQUAL "")
  target_compile_options(svp-fuzz-fake-run PRIVATE -fno-sanitize=all)
  target_link_options(svp-fuzz-fake-run PRIVATE -fno-sanitize=all)
endif()
set(_svp_fake_run_def SVP_FUZZ_FAKE_RUN="$<TARGET_FILE:svp-fuzz-fake-run>")

list(TRANSFORM SVP_FUZZ_TARGETS PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/targets/ OUTPUT_VARIABLE _svp_fuzz_srcs)
list(TRANSFORM _svp_fuzz_srcs APPEND .cpp)
add_executable(svp-fuzz-replay replay_main.cpp ${_svp_fuzz_srcs})
target_compile_definitions(svp-fuzz-replay PRIVATE SVP_FUZZ_REPLAY ${_svp_fake_run_def})
target_link_libraries(svp-fuzz-replay PRIVATE svp_fuzz_common)
add_dependencies(svp-fuzz-replay svp-fuzz-fake-run)

add_executable(svp-fuzz-seeds seedgen.cpp)
target_compile_definitions(svp-fuzz-seeds PRIVATE ${_svp_fake_run_def})
target_link_libraries(svp-fuzz-seeds PRIVATE svp_fuzz_common)
add_dependencies(svp-fuzz-seeds svp-fuzz-fake-run)

if(SVP_FUZZ)
  set(_svp_fuzzers)
  foreach(t IN LISTS SVP_FUZZ_TARGETS)
    add_executable(svp-fuzz-${t} targets/${t}.cpp)
    target_compile_definitions(svp-fuzz-${t} PRIVATE ${_svp_fake_run_def})
    target_link_libraries(svp-fuzz-${t} PRIVATE svp_fuzz_common)
    target_link_options(svp-fuzz-${t} PRIVATE -fsanitize=fuzzer)
    add_dependencies(svp-fuzz-${t} svp-fuzz-fake-run)
    list(APPEND _svp_fuzzers svp-fuzz-${t})
  endforeach()
  # what scripts/fuzz.sh builds
  add_custom_target(svp-fuzz-all DEPENDS ${_svp_fuzzers} svp-fuzz-seeds svp-fuzz-replay svp-fuzz-fake-run)
endif()

# ------------------------------------------------------------------ CTest
set(_svp_seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds)
add_test(NAME fuzz_seeds_generate COMMAND svp-fuzz-seeds ${_svp_seeds} ${SVP_SHARED_DIR})
set_tests_properties(fuzz_seeds_generate PROPERTIES FIXTURES_SETUP svp_fuzz_seeds TIMEOUT 600)
foreach(t IN LISTS SVP_FUZZ_TARGETS)
  add_test(NAME fuzz_seeds.${t} COMMAND svp-fuzz-replay ${t} --seeds ${_svp_seeds}/${t})
  set_tests_properties(fuzz_seeds.${t} PROPERTIES FIXTURES_REQUIRED svp_fuzz_seeds TIMEOUT 600)

  file(GLOB _fixed LIST_DIRECTORIES false CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t}/*)
  file(GLOB _open LIST_DIRECTORIES false CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t}/open/*)
  foreach(f IN LISTS _fixed _open)
    get_filename_component(n ${f} NAME)
    if(n MATCHES "\\.md$")
      continue()
    endif()
    if(f IN_LIST _open)
      set(tn fuzz_open.${t}.${n})
    else()
      set(tn fuzz_regression.${t}.${n})
    endif()
    add_test(NAME ${tn} COMMAND svp-fuzz-replay ${t} ${f})
    set_tests_properties(${tn} PROPERTIES TIMEOUT 120)
    if(f IN_LIST _open)
      set_tests_properties(${tn} PROPERTIES DISABLED TRUE)
    endif()
  endforeach()
endforeach()
