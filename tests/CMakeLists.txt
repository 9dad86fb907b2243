# end-to-end tests of the stereo-vp command line
add_test(NAME cli_smoke COMMAND $<TARGET_FILE:stereo-vp> --help)
# bad input: non-zero exit, one line on stderr naming the problem, nothing written
add_test(NAME cli_bad_input
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input.sh $<TARGET_FILE:stereo-vp>)
add_subdirectory(vp)
add_subdirectory(bench)
add_subdirectory(regress)
add_subdirectory(traces)
add_subdirectory(platform)
add_subdirectory(sweep)
add_subdirectory(hwh)
# output folders: missing parents created, stale files never kept
add_test(NAME cli_out_folders COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/out_folders.sh $<TARGET_FILE:stereo-vp>)
# issue 11 reproducers: every input refused in one line, exit 2, nothing left, bounded time/memory
add_test(NAME hardening_refusals COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hardening/refusals.sh $<TARGET_FILE:stereo-vp>)
set_tests_properties(hardening_refusals PROPERTIES ENVIRONMENT "SVP_SHARED_DIR=${SVP_SHARED_DIR}" TIMEOUT 600)
add_test(NAME hardening_outputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hardening/outputs.sh $<TARGET_FILE:stereo-vp> ${CMAKE_SOURCE_DIR}/traces)
set_tests_properties(hardening_outputs PROPERTIES TIMEOUT 600)
