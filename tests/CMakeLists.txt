# end-to-end tests of the stereo-vp command line
add_test(NAME cli_smoke COMMAND $<TARGET_FILE:stereo-vp> --help)
