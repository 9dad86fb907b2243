#include "svp/golden/disparity.h"

#include <algorithm>
#include "svp/golden/board_sgm.h"

namespace svp {

int driver_section_rows(const SgmConfig& cfg) {
    // mgm_overlay_test_image.py: SECTION_HEIGHT = (IMG_HEIGHT - 2*FILTER_OFFS) / SECTIONS,
    // FILTER_OFFS = FILTER_SIZE / 2; block k's inL/inR/outD at k * SECTION_HEIGHT rows.
    return (cfg.height - 2 * (cfg.filter_size / 2)) / cfg.blocks;
}

BlockRows block_rows(const SgmConfig& cfg, int k) {
    const int h = cfg.height, r = cfg.radius();
    const int end_cap = cfg.drop_last_rows ? std::max(0, h - 2 * r) : h;
    BlockRows b;
    if (cfg.sections == SgmConfig::Sections::Spec) {
        const RowRange out = section_rows(h, cfg.blocks, k);
        b.first_row = out.begin;
        b.input = block_input_rows(cfg, k);  // SPEC 6 (+ any section_overlap warm-up rows)
        b.centres = {std::max(0, out.begin - cfg.section_overlap), out.end};
        b.written = {out.begin, std::min(out.end, end_cap)};
    } else {
        const int step = driver_section_rows(cfg), s = k * step;
        b.first_row = s;
        b.input = {s, std::min(h, s + step + cfg.filter_size - 1)};
        // the census window trails the input stream by r rows: the first centre
        // row is r above the first input row (its window rows above read 0)
        b.centres = {s - r, b.input.end - r};
        b.written = {std::max(0, b.centres.begin), std::min(b.centres.end, end_cap)};
    }
    b.written.end = std::max(b.written.end, b.written.begin);
    return b;
}

cv::Mat disparity(const cv::Mat& left, const cv::Mat& right, const SgmConfig& cfg, unsigned threads) {
    if (!cfg.board_path()) return sgm_disparity(left, right, cfg, threads);
    return board_disparity(left, right, cfg, threads);
}

void disparity_block(const cv::Mat& left, const cv::Mat& right, const SgmConfig& cfg, int k, uint8_t* out_rows) {
    if (!cfg.board_path()) {
        sgm_block(left, right, cfg, k, out_rows);
        return;
    }
    board_block(left, right, cfg, k, out_rows);
}

}  // namespace svp
