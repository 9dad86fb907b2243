# The disparity median filter: its function (median.cpp), its HLS model
# (median_hls.cpp) and its IP-kind entry (median_kind.cpp, registered in
# platform/src/elab/ip_kind.cpp); tests against cv::medianBlur.
target_sources(svp_models PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/median.cpp ${CMAKE_CURRENT_SOURCE_DIR}/median_hls.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/median_kind.cpp)
add_executable(median_tests test_median.cpp)
target_include_directories(median_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(median_tests PRIVATE svp_models GTest::gtest_main)
gtest_discover_tests(median_tests DISCOVERY_TIMEOUT 60)
