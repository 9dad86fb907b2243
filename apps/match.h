#pragma once
// What `stereo-vp match` computes, in one place for the command line
// (cmd_golden.cpp) and the Python module (python/, stereo_vp.match), so the
// two stay bit-exact: the sgm.* keys -> a validated SgmConfig -> the golden
// disparity. No CLI11, no SystemC here (the Python module compiles this file).
#include <string>
#include <vector>
#include <opencv2/core.hpp>
#include "svp/golden/config.h"

namespace svp::cli {
// `--set KEY=VALUE` list -> validated SgmConfig for an image of width x height.
SgmConfig sgm_config_from_sets(const std::vector<std::string>& sets, int width, int height);
// The disparity `stereo-vp match` writes for a rectified pair (8-bit grey, one
// size), with the sgm.* KEY=VALUE list and `threads` section workers (0 = all
// cores). Throws svp::Error with the one-line message the command line prints.
cv::Mat match_disparity(const cv::Mat& left, const cv::Mat& right, const std::vector<std::string>& sets,
                        unsigned threads);
}  // namespace svp::cli
