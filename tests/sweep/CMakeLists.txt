# stereo-vp sweep: grid validation, parallel points, infeasible designs, shard + merge, resume
add_test(NAME cli_sweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep.sh $<TARGET_FILE:stereo-vp>)
set_tests_properties(cli_sweep PROPERTIES TIMEOUT 600 COST 20)
# hostile record files, merge validation, signals, crashed points retried, --frames range, write failures
add_test(NAME cli_sweep_hardening COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hardening.sh $<TARGET_FILE:stereo-vp>)
set_tests_properties(cli_sweep_hardening PROPERTIES TIMEOUT 600 COST 350)
add_test(NAME cli_sweep_parallel COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/parallel.sh $<TARGET_FILE:stereo-vp>)
set_tests_properties(cli_sweep_parallel PROPERTIES TIMEOUT 300 COST 17)
# sweep --slurm against a one-node Slurm started by the test (munge, slurmctld, slurmd; stopped by PID)
add_test(NAME cli_sweep_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm.sh $<TARGET_FILE:stereo-vp>)
# ~50 s, ~6 min under ASan (stop 17 dry run): room for a slower CI machine. Its cluster has
# ports, sockets and state of its own (slurm-cluster.sh), so other tests run beside it; the
# lock keeps the two Slurm tests apart (each cluster offers every core to its jobs).
set_tests_properties(cli_sweep_slurm PROPERTIES TIMEOUT 1200 RESOURCE_LOCK slurm COST 400)
# --quality: columns equal to eval of the same disparity, scored once per arithmetic, cached; refusals
add_test(NAME cli_sweep_quality COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/quality.sh $<TARGET_FILE:stereo-vp>)
set_tests_properties(cli_sweep_quality PROPERTIES ENVIRONMENT "SVP_SHARED_DIR=${SVP_SHARED_DIR}" TIMEOUT 300 COST 150)
# the plots for a slide (issue 24 item 3): the rules read off sweep's and explore's gnuplot scripts
# (check_plots.py; each check proved on a mutated script), an SVG beside every PNG, the report's
# Pareto charts in the plots' style. 77: gnuplot is not installed
add_test(NAME cli_sweep_plots COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plots.sh $<TARGET_FILE:stereo-vp> /usr/bin/python3)
set_tests_properties(cli_sweep_plots PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 COST 10)
