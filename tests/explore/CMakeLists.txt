# stereo-vp explore: its front against a full grid's (computed by front.py), budget, no design
# twice, SIGINT + resume, deterministic replay, the folder read by sweep, infeasible designs, refusals
add_test(NAME cli_explore COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/explore.sh $<TARGET_FILE:stereo-vp> /usr/bin/python3)
set_tests_properties(cli_explore PROPERTIES TIMEOUT 600 COST 120)
# explore --slurm against a one-node Slurm started by the test (munge, slurmctld, slurmd; stopped by PID)
add_test(NAME cli_explore_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm.sh $<TARGET_FILE:stereo-vp>)
# under ASan it runs ~4 min, its sweep twin ~6 min (stop 17 dry run): room for a slower CI machine
set_tests_properties(cli_explore_slurm PROPERTIES TIMEOUT 1200 RESOURCE_LOCK slurm COST 250)
