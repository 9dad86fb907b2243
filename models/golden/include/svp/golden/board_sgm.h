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

// sgm.salt = stat (SgmConfig::Salt): the output value of pixel (x, y) given its
// M(p) and its raw costs at d_first and d_last, or -1 when it stays as it is.
// board_salt_rate: the probability of top (or bottom) salt at a margin
// M(p) - unsmoothed C(range end); board_salt_draw: the pixel's uniform [0, 1)
// draw `which` (0: whether, 1: which value) for a seed.
int board_salt(const SgmConfig& cfg, int x, int y, int m, int c_first, int c_last);
double board_salt_rate(int margin, bool top);
double board_salt_draw(int seed, int x, int y, int which);

}  // namespace svp
