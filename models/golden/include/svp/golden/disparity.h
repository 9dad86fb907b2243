#pragma once
// The one entry point for a disparity map or one SGM block's rows: the SPEC
// kernel (sgm.h) for the SPEC behaviour, the plain board implementation
// (board_sgm.h) when any board-faithful option of SgmConfig is set
// (SgmConfig::board_path()). Callers (stereo-vp match, the SGM block model,
// the accuracy and agreement commands) use these, never the two directly.
#include <cstdint>
#include <opencv2/core.hpp>
#include "svp/golden/config.h"
#include "svp/golden/sgm.h"

namespace svp {

// What one SGM block reads and writes (SPEC 6, or the authors' driver with
// sgm.sections = driver). Rows are image rows.
struct BlockRows {
    int first_row = 0;  // the row its inL, inR and outD registers point at
    RowRange input;     // input rows it reads over AXI, in order (input.begin may be < first_row)
    RowRange centres;   // centre rows it aggregates, restarting at centres.begin
    RowRange written;   // output rows it writes, in order (written.begin may be < first_row)
};
BlockRows block_rows(const SgmConfig& cfg, int k);

// Rows per section of the driver geometry: (H - 2*(filter_size/2)) / N.
int driver_section_rows(const SgmConfig& cfg);

// Whole frame, 8-bit grey inputs of cfg.width x cfg.height; sections on up to
// `threads` threads (0 = all cores). Rows no block writes are 0.
cv::Mat disparity(const cv::Mat& left, const cv::Mat& right, const SgmConfig& cfg, unsigned threads = 0);

// Block k alone (what one SGM block computes from the two images): the rows
// block_rows(cfg, k).written, row-major, into out_rows.
void disparity_block(const cv::Mat& left, const cv::Mat& right, const SgmConfig& cfg, int k, uint8_t* out_rows);

}  // namespace svp
