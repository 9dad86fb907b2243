#include "svp/golden/sgm.h"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <thread>
#include <vector>
#include <opencv2/core.hpp>
#include "svp/golden/error.h"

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

// One cost vector per pixel with a 255 pad on both ends, so the d-1 and d+1
// terms at d = 0 and d = D-1 can never win the min (SPEC 4 leaves them out).
constexpr uint8_t kPad = 255;

#define SVP_INLINE inline __attribute__((always_inline))

// S(d) += T_q(d) for one causal neighbour q (SPEC 4). q[0] and q[D+1] are pads.
SVP_INLINE void add_transition(uint16_t* __restrict s, const uint8_t* __restrict q, int d_count, uint16_t mq,
                    uint16_t p1, uint16_t cap) {
    for (int d = 0; d < d_count; ++d) {
        uint16_t here = q[d + 1];
        uint16_t side = uint16_t(std::min<uint16_t>(q[d], q[d + 2]) + p1);
        uint16_t t = std::min(std::min(here, side), cap);
        s[d] = uint16_t(s[d] + t - mq);
    }
}

// L(p,d) = min(C + (S >> 2), 255); returns min_d L and writes the first argmin.
SVP_INLINE uint8_t finish_vector(const uint16_t* __restrict cost, const uint16_t* __restrict s,
                                 uint8_t* __restrict l, int d_count, int* argmin) {
    for (int d = 0; d < d_count; ++d) l[d] = uint8_t(std::min<uint16_t>(uint16_t(cost[d] + (s[d] >> 2)), 255));
    uint8_t m = 255;
    for (int d = 0; d < d_count; ++d) m = std::min(m, l[d]);  // separate loop: a vector min reduction
    *argmin = int(static_cast<const uint8_t*>(std::memchr(l, m, size_t(d_count))) - l);
    return m;
}

template <bool Wide>
SVP_INLINE void cost_vector(const CensusImage& left, const CensusImage& right, int x, int y, int d_count,
                 uint16_t cmax, uint16_t* cost) {
    const int r = left.window / 2;
    if (!left.valid(x, y)) {
        std::fill(cost, cost + d_count, cmax);
        return;
    }
    const CensusCode cl = left.at(x, y);
    const CensusCode* rrow = right.row(y);
    const int d_ok = std::min(d_count, x - r + 1);  // x - d >= r
    for (int d = 0; d < d_ok; ++d) {
        const CensusCode& cr = rrow[x - d];
        int h = __builtin_popcountll(cl.lo ^ cr.lo);
        if (Wide) h += __builtin_popcountll(cl.hi ^ cr.hi);
        cost[d] = uint16_t(h);
    }
    std::fill(cost + std::max(d_ok, 0), cost + d_count, cmax);
}

// One row of a section: costs, the four transitions, L and the disparity.
template <bool Wide>
SVP_INLINE void sgm_row(const CensusImage& left, const CensusImage& right, int y, bool has_above, int dn,
                        size_t stride, uint16_t p1, uint16_t p2, uint16_t cmax, const uint8_t* prev,
                        const uint8_t* prev_min, uint8_t* cur, uint8_t* cur_min, uint16_t* cost, uint16_t* s,
                        uint8_t* drow) {
    const int w = left.width;
    for (int x = 0; x < w; ++x) {
        cost_vector<Wide>(left, right, x, y, dn, cmax, cost);
        std::fill(s, s + dn, uint16_t(0));
        auto add = [&](const uint8_t* buf, const uint8_t* mins, int qx) {
            const uint16_t mq = mins[qx];
            add_transition(s, buf + size_t(qx) * stride, dn, mq, p1, uint16_t(mq + p2));
        };
        if (x > 0) add(cur, cur_min, x - 1);                // left
        if (has_above) {
            if (x > 0) add(prev, prev_min, x - 1);          // top-left
            add(prev, prev_min, x);                         // top
            if (x + 1 < w) add(prev, prev_min, x + 1);      // top-right
        }
        int arg = 0;
        cur_min[x] = finish_vector(cost, s, cur + size_t(x) * stride + 1, dn, &arg);
        drow[x] = left.valid(x, y) ? uint8_t(arg) : 0;
    }
}

// The row loop compiled twice (AVX2 and baseline), chosen once at load time.
#define SVP_ROW_ARGS                                                                                       \
    const CensusImage &left, const CensusImage &right, int y, bool has_above, int dn, size_t stride,       \
        uint16_t p1, uint16_t p2, uint16_t cmax, const uint8_t *prev, const uint8_t *prev_min, uint8_t *cur, \
        uint8_t *cur_min, uint16_t *cost, uint16_t *s, uint8_t *drow
__attribute__((target_clones("avx2", "default"))) void sgm_row_narrow(SVP_ROW_ARGS) {
    sgm_row<false>(left, right, y, has_above, dn, stride, p1, p2, cmax, prev, prev_min, cur, cur_min, cost, s, drow);
}
__attribute__((target_clones("avx2", "default"))) void sgm_row_wide(SVP_ROW_ARGS) {
    sgm_row<true>(left, right, y, has_above, dn, stride, p1, p2, cmax, prev, prev_min, cur, cur_min, cost, s, drow);
}

void sgm_section_impl(const CensusImage& left, const CensusImage& right, const SgmConfig& cfg, RowRange rows,
                      uint8_t* out) {
    const int w = left.width, dn = cfg.disparities;
    const size_t stride = size_t((dn + 2 + 15) & ~15);
    std::vector<uint8_t> prev(size_t(w) * stride, kPad), cur(size_t(w) * stride, kPad);
    std::vector<uint8_t> prev_min(w, 255), cur_min(w, 255);
    std::vector<uint16_t> cost(dn), s(dn);
    const uint16_t p1 = uint16_t(cfg.p1), p2 = uint16_t(cfg.p2), cmax = uint16_t(cfg.cmax());
    auto row = cfg.window > 8 ? sgm_row_wide : sgm_row_narrow;
    for (int y = rows.begin; y < rows.end; ++y) {
        row(left, right, y, y > rows.begin, dn, stride, p1, p2, cmax, prev.data(), prev_min.data(), cur.data(),
            cur_min.data(), cost.data(), s.data(), out + size_t(y - rows.begin) * w);
        std::swap(prev, cur);
        std::swap(prev_min, cur_min);
    }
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
    sgm_section_impl(left, right, cfg, rows, out);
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

// The hardware-matching options (config.h), all outside the per-pixel loops:
// census_compare = Le is run as the SPEC census of the inverted images
// (255 - I(q) < 255 - I(p) <=> I(q) > I(p), the complement of I(q) <= I(p); a
// complement leaves every Hamming distance, so every cost, unchanged);
// section_overlap aggregates extra rows above the section and drops them;
// out_col_shift moves each output row afterwards.
static void sgm_block_hw(const cv::Mat& left, const cv::Mat& right, const SgmConfig& cfg, int k,
                         uint8_t* out_rows) {
    const int w = cfg.width, r = cfg.radius();
    const RowRange out = section_rows(cfg.height, cfg.blocks, k);
    const RowRange agg{std::max(0, out.begin - cfg.section_overlap), out.end};
    const RowRange in{std::max(0, agg.begin - r), std::min(cfg.height, agg.end + r)};
    cv::Mat l = left, rt = right;  // shared headers: never write through them
    if (cfg.census_compare == SgmConfig::CensusCompare::Le) {
        cv::Mat li, ri;
        cv::bitwise_not(left, li);
        cv::bitwise_not(right, ri);
        l = li;
        rt = ri;
    }
    const CensusImage cl = census_transform(l, cfg.window, in.begin, in.end);
    const CensusImage cr = census_transform(rt, cfg.window, in.begin, in.end);
    std::vector<uint8_t> buf(size_t(agg.size()) * w);
    sgm_section(cl, cr, cfg, agg, buf.data());
    const int s = cfg.out_col_shift;
    for (int y = out.begin; y < out.end; ++y) {
        const uint8_t* src = &buf[size_t(y - agg.begin) * w];
        uint8_t* dst = out_rows + size_t(y - out.begin) * w;
        for (int x = 0; x < w; ++x) {
            const int xs = x - s;
            dst[x] = (xs >= 0 && xs < w) ? src[xs] : 0;
        }
    }
}

void sgm_block(const cv::Mat& left, const cv::Mat& right, const SgmConfig& cfg, int k,
               uint8_t* out_rows) {
    if (cfg.census_compare != SgmConfig::CensusCompare::Lt || cfg.out_col_shift != 0 ||
        cfg.section_overlap != 0) {
        sgm_block_hw(left, right, cfg, k, out_rows);
        return;
    }
    const RowRange in = section_input_rows(cfg.height, cfg.blocks, k, cfg.radius());
    const CensusImage cl = census_transform(left, cfg.window, in.begin, in.end);
    const CensusImage cr = census_transform(right, cfg.window, in.begin, in.end);
    sgm_section(cl, cr, cfg, section_rows(cfg.height, cfg.blocks, k), out_rows);
}

}  // namespace svp
