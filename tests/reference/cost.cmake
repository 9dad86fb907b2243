# COST of the tests gtest_discover_tests finds here (seconds under ASan+UBSan, as in
# tests/CMakeLists.txt), so that `ctest -j` starts the long ones first. Without it the
# accuracy test (the suite's longest under ASan: two `accuracy` calls, five board-profile
# matches each, the second with --set also the defaults') started last and ran alone on
# one core for the suite's last ~100 s (issue 23 item 3). Included by ctest after the
# discovered tests' own file (TEST_INCLUDE_FILES, tests/reference/CMakeLists.txt). ctest
# ignores a name that is no test (checked): a renamed test only loses its place in the queue.
set_tests_properties(ReferenceCommands.AccuracySearchJsonAndSetKeepsTheProtocol PROPERTIES COST 110)
set_tests_properties(ReferenceCommands.AgreementBoardRowIsMatchWithItsKeys PROPERTIES COST 23)
set_tests_properties(ReferenceCommands.AgreementTeddyJsonAndDifferenceImage PROPERTIES COST 9)
# four `agreement` runs over all nine dumps (the board profile, then each stop-31/32 rule
# at its SPEC value): three took 224 s under ASan in the stop-31 dry run, where it started
# last; CI's machine has been up to ~1.3x slower than this one, so its timeout is above the
# other 300 s
set_tests_properties(ReferenceCommands.BoardRulesAgreeBetterOnEveryDump PROPERTIES COST 300 TIMEOUT 1200)
# three `agreement` runs over all nine dumps (argmin_visible true, false, each build's own)
set_tests_properties(ReferenceCommands.ArgminVisibleIsEachBuildsOwn PROPERTIES COST 225 TIMEOUT 1200)
