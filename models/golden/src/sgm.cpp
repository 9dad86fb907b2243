#include "svp/golden/sgm.h"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <thread>
#include <vector>
#include <opencv2/core.hpp>
#include "svp/golden/error.h"
#include "svp/golden/sgm_kernel.h"

namespace svp {

RowRange section_rows(int height, int blocks, int k) {
    return {int((int64_t(k) * height) / blocks), int((int64_t(k + 1) * height) / blocks)};
}

RowRange block_input_rows(const SgmConfig& cfg, int k) {
    const RowRange out = section_rows(cfg.height, cfg.blocks, k);
    return {std::max(0, out.begin - cfg.section_overlap - cfg.radius()), std::min(cfg.height, out.end + cfg.radius())};
}

RowRange section_input_rows(int height, int blocks, int k, int radius) {
    RowRange out = section_rows(height, blocks, k);
    return {std::max(0, out.begin - radius), std::min(height, out.end + radius)};
}

namespace {

// CensusImage codes (one CensusCode per pixel) in the kernel's byte planes.
void to_planes(const CensusImage& c, bool mirrored, kernel::CensusPlanes& out) {
    const int rows = c.width > 0 ? int(c.code.size() / size_t(c.width)) : 0;
    out.reset(c.width, c.height, c.window, c.row0, c.row0 + rows, mirrored);
    for (int y = c.row0; y < c.row0 + rows; ++y)
        for (int j = 0; j < out.planes; ++j) {
            uint8_t* dst = out.plane(y, j);
            std::memset(dst, 0, out.pitch);
            const CensusCode* src = c.row(y);
            for (int x = 0; x < c.width; ++x) {
                const uint64_t word = j < 8 ? src[x].lo : src[x].hi;
                dst[mirrored ? c.width - 1 - x : x] = uint8_t(word >> (8 * (j & 7)));
            }
        }
}

kernel::AggregationParams params_of(const SgmConfig& cfg) {
    kernel::AggregationParams p;
    p.disparities = cfg.disparities;
    p.p1 = cfg.p1;
    p.p2 = cfg.p2;
    p.cost_bits = cfg.cost_bits;
    p.paths = cfg.paths;
    return p;
}

void check_pair(const cv::Mat& left, const cv::Mat& right, const SgmConfig& cfg) {
    cfg.validate();
    if (left.type() != CV_8UC1 || right.type() != CV_8UC1)
        throw Error("stereo inputs must be 8-bit grey");
    if (left.size() != right.size())
        throw Error("left is " + std::to_string(left.cols) + "x" + std::to_string(left.rows) +
                    " but right is " + std::to_string(right.cols) + "x" + std::to_string(right.rows));
    if (left.cols != cfg.width || left.rows != cfg.height)
        throw Error("images are " + std::to_string(left.cols) + "x" + std::to_string(left.rows) +
                    " but the configuration expects " + std::to_string(cfg.width) + "x" +
                    std::to_string(cfg.height));
}

template <typename F>
void parallel_for(int n, unsigned threads, F&& f) {
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    threads = std::min<unsigned>(threads, unsigned(n));
    std::atomic<int> next{0};
    auto worker = [&] {
        for (int i; (i = next++) < n;) f(i);
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
}

}  // namespace

void sgm_section(const CensusImage& left, const CensusImage& right, const SgmConfig& cfg,
                 RowRange rows, uint8_t* out) {
    kernel::CensusPlanes pl, pr;
    to_planes(left, false, pl);
    to_planes(right, true, pr);
    kernel::aggregate_rows(pl, pr, params_of(cfg), rows.begin, rows.end, out);
}

cv::Mat sgm_disparity(const cv::Mat& left, const cv::Mat& right, const SgmConfig& cfg,
                      unsigned threads) {
    check_pair(left, right, cfg);
    cv::Mat disp(cfg.height, cfg.width, CV_8UC1, cv::Scalar(0));
    parallel_for(cfg.blocks, threads, [&](int k) {
        sgm_block(left, right, cfg, k, disp.ptr<uint8_t>(section_rows(cfg.height, cfg.blocks, k).begin));
    });
    return disp;
}

namespace {
// One block's work buffers, kept for the next frame (kernel::Pool).
struct BlockWork {
    kernel::CensusPlanes left, right;
    std::vector<uint8_t> rows;  // aggregated rows when they are not the output rows
    cv::Mat inv_left, inv_right;
};
kernel::Pool<BlockWork> g_block_work;
}  // namespace

// The hardware-matching options (config.h) stay outside the kernel's loops:
// census_compare = Le is run as the SPEC census of the inverted images
// (255 - I(q) < 255 - I(p) <=> I(q) > I(p), the complement of I(q) <= I(p); a
// complement leaves every Hamming distance, so every cost, unchanged);
// section_overlap aggregates extra rows above the section and drops them;
// out_col_shift moves each output row afterwards.
void sgm_block(const cv::Mat& left, const cv::Mat& right, const SgmConfig& cfg, int k,
               uint8_t* out_rows) {
    const int w = cfg.width;
    const RowRange out = section_rows(cfg.height, cfg.blocks, k);
    const RowRange agg{std::max(0, out.begin - cfg.section_overlap), out.end};
    auto work = g_block_work.take();
    const cv::Mat* l = &left;
    const cv::Mat* rt = &right;
    if (cfg.census_compare == SgmConfig::CensusCompare::Le) {
        cv::bitwise_not(left, work->inv_left);
        cv::bitwise_not(right, work->inv_right);
        l = &work->inv_left;
        rt = &work->inv_right;
    }
    // Census of the aggregated rows only: row y's codes read image rows
    // y - r .. y + r (SPEC 6's input rows), straight from the frame.
    kernel::census_planes(l->ptr<uint8_t>(), l->step, w, cfg.height, cfg.window, agg.begin, agg.end, false,
                          work->left);
    kernel::census_planes(rt->ptr<uint8_t>(), rt->step, w, cfg.height, cfg.window, agg.begin, agg.end, true,
                          work->right);
    const int s = cfg.out_col_shift;
    if (s == 0 && agg.begin == out.begin) {
        kernel::aggregate_rows(work->left, work->right, params_of(cfg), out.begin, out.end, out_rows);
        return;
    }
    work->rows.resize(size_t(agg.size()) * w);
    kernel::aggregate_rows(work->left, work->right, params_of(cfg), agg.begin, agg.end, work->rows.data());
    for (int y = out.begin; y < out.end; ++y) {
        const uint8_t* src = &work->rows[size_t(y - agg.begin) * w];
        uint8_t* dst = out_rows + size_t(y - out.begin) * w;
        for (int x = 0; x < w; ++x) {
            const int xs = x - s;
            dst[x] = (xs >= 0 && xs < w) ? src[xs] : 0;
        }
    }
}

}  // namespace svp
