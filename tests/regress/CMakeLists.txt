# The reference scenarios of traces/: disparity SHA-256, register traces, timing (SPEC 12 `regress`).
add_test(NAME regress_traces
         COMMAND $<TARGET_FILE:stereo-vp> regress ${CMAKE_SOURCE_DIR}/traces --shared ${SVP_SHARED_DIR})
set_tests_properties(regress_traces PROPERTIES TIMEOUT 900)
# regress must catch a changed frame, a reordered register write and a timing drift
add_test(NAME regress_catches
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/catches.sh $<TARGET_FILE:stereo-vp> ${CMAKE_SOURCE_DIR}/traces/one-block)
set_tests_properties(regress_catches PROPERTIES TIMEOUT 900)
