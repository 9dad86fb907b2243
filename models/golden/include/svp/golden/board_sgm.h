#pragma once
// The board's arithmetic: a deliberately plain implementation of SPEC 2-6
// with the board-faithful options of SgmConfig (edge streaming, where the
// >> 2 applies, the searched disparity range, the driver's section geometry,
// the dropped last rows) and the older hardware options (census_compare,
// out_col_shift). One cost vector per pixel of the row above and the current
// row, as on the board; no SIMD, no packing. Reached through disparity.h.
#include <cstdint>
#include <opencv2/core.hpp>
#include "svp/golden/config.h"

namespace svp {

// Rows block_rows(cfg, k).written of block k into out_rows.
void board_block(const cv::Mat& left, const cv::Mat& right, const SgmConfig& cfg, int k, uint8_t* out_rows);

// Whole frame: every block, the lower-numbered block's rows last (it writes
// them later on the board: see block_rows), rows no block writes 0.
cv::Mat board_disparity(const cv::Mat& left, const cv::Mat& right, const SgmConfig& cfg, unsigned threads = 0);

}  // namespace svp
