# stereo-vp sweep: grid validation, parallel points, infeasible designs, shard + merge, resume
add_test(NAME cli_sweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep.sh $<TARGET_FILE:stereo-vp>)
set_tests_properties(cli_sweep PROPERTIES TIMEOUT 600)
