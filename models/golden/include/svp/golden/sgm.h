#pragma once
// Matching cost, single-storage four-path MGM aggregation, disparity and
// sections: SPEC sections 3-6.
#include <cstdint>
#include <opencv2/core.hpp>
#include "svp/golden/census.h"
#include "svp/golden/config.h"

namespace svp {

struct RowRange {
    int begin = 0, end = 0;  // [begin, end)
    int size() const { return end - begin; }
};

// Output rows of block k of N: [floor(k*H/N), floor((k+1)*H/N)).
RowRange section_rows(int height, int blocks, int k);
// Input rows block k reads: its output rows plus r above and below, clamped.
RowRange section_input_rows(int height, int blocks, int k, int radius);

// Input rows block k of cfg reads: section_input_rows, plus the
// cfg.section_overlap warm-up rows above its section.
RowRange block_input_rows(const SgmConfig& cfg, int k);

// Disparities of output rows `rows`, aggregation restarted at rows.begin.
// `out` points at the first output row (row stride = width bytes).
void sgm_section(const CensusImage& left, const CensusImage& right, const SgmConfig& cfg,
                 RowRange rows, uint8_t* out);

// Whole frame: census, then every section (in parallel on up to `threads`
// threads; 0 = all cores). Inputs 8-bit grey of cfg.width x cfg.height.
cv::Mat sgm_disparity(const cv::Mat& left, const cv::Mat& right, const SgmConfig& cfg,
                      unsigned threads = 0);

// The rows of one section, from the two rectified images alone (what one
// SGM block computes): census of its input rows, then its aggregation.
void sgm_block(const cv::Mat& left, const cv::Mat& right, const SgmConfig& cfg, int k,
               uint8_t* out_rows);

}  // namespace svp
