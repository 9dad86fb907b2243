# stereo-vp report: the page in headless Chromium (console, images, no external URL, screenshot; the
# checks proved on mutated pages), and its refusals of bad folders
add_test(NAME report_browser COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser.sh $<TARGET_FILE:stereo-vp> ${CMAKE_CURRENT_BINARY_DIR}/screenshots)
# 77: chromium is not installed (scripts/install-deps.sh installs it, so CI runs it)
set_tests_properties(report_browser PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77 COST 33)
add_test(NAME report_inputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/inputs.sh $<TARGET_FILE:stereo-vp>)
set_tests_properties(report_inputs PROPERTIES TIMEOUT 300)
