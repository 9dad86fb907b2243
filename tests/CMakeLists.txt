# end-to-end tests of the stereo-vp command line.
# COST (here and in the sub-folders): seconds a test took under ASan+UBSan (2-core AMD EPYC,
# stop 22). CTest starts tests in descending cost when it has no record of earlier runs (a
# fresh clone: CI), so the long end-to-end tests start first instead of running alone at the
# end of the suite; only the order changes.
add_test(NAME cli_smoke COMMAND $<TARGET_FILE:stereo-vp> --help)
# bad input: non-zero exit, one line on stderr naming the problem, nothing written
add_test(NAME cli_bad_input
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input.sh $<TARGET_FILE:stereo-vp>)
# sgm.cost_bits / sgm.paths: match = run, canonical spelling, sweep axes, refusals
add_test(NAME cli_arith_knobs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/arith_knobs.sh $<TARGET_FILE:stereo-vp>)
set_tests_properties(cli_arith_knobs PROPERTIES TIMEOUT 300 COST 25)
add_subdirectory(vp)
add_subdirectory(bench)
add_subdirectory(regress)
add_subdirectory(traces)
add_subdirectory(platform)
add_subdirectory(sweep)
add_subdirectory(explore)
add_subdirectory(hwh)
add_subdirectory(reference)
add_subdirectory(report)
# output folders: missing parents created, stale files never kept
add_test(NAME cli_out_folders COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/out_folders.sh $<TARGET_FILE:stereo-vp>)
# issue 11 reproducers: every input refused in one line, exit 2, nothing left, bounded time/memory
add_test(NAME hardening_refusals COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hardening/refusals.sh $<TARGET_FILE:stereo-vp>)
# (ASan reserves terabytes of shadow address space: no ulimit -v under a sanitizer; time limits stay)
if(SVP_SANITIZE STREQUAL "")
  set_tests_properties(hardening_refusals PROPERTIES ENVIRONMENT "SVP_SHARED_DIR=${SVP_SHARED_DIR}" TIMEOUT 600)
else()
  set_tests_properties(hardening_refusals PROPERTIES ENVIRONMENT "SVP_SHARED_DIR=${SVP_SHARED_DIR};SVP_TEST_NO_MEMLIMIT=1" TIMEOUT 900)
endif()
add_test(NAME hardening_outputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hardening/outputs.sh $<TARGET_FILE:stereo-vp> ${CMAKE_SOURCE_DIR}/traces)
set_tests_properties(hardening_outputs PROPERTIES TIMEOUT 600 COST 8)
# --json: one document on stdout for every subcommand; progress bars on a terminal (issue 12)
add_test(NAME cli_json_progress COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/json_progress.sh $<TARGET_FILE:stereo-vp> ${CMAKE_SOURCE_DIR}/traces)
set_tests_properties(cli_json_progress PROPERTIES ENVIRONMENT "SVP_SHARED_DIR=${SVP_SHARED_DIR}" TIMEOUT 300 COST 150)
# the remap IP against the board's own captures (issue 19): remap --map .bin, both arithmetics, run --left-map
add_test(NAME cli_remap_board
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/remap_board.sh $<TARGET_FILE:stereo-vp> ${SVP_SHARED_DIR})
set_tests_properties(cli_remap_board PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
# read-after-write hazards between blocks (issue 20): none by default; firmware.buffering=shared reports them per block
add_test(NAME cli_hazards COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/hazards.sh $<TARGET_FILE:stereo-vp>)
set_tests_properties(cli_hazards PROPERTIES TIMEOUT 300)
# the README's task table: every command in it runs as written (issue 22 item 4)
add_test(NAME docs_readme_tasks COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/readme_tasks.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${SVP_SHARED_DIR})
set_tests_properties(docs_readme_tasks PROPERTIES TIMEOUT 600 COST 40)
