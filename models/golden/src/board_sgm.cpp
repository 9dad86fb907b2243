// The board's arithmetic, written plainly (see board_sgm.h). Every option is
// a field of SgmConfig; the comments name the README section ("The board
// profile") that defines it and the SPEC section it departs from.
#include "svp/golden/board_sgm.h"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>
#include "svp/golden/disparity.h"
#include "svp/golden/error.h"

namespace svp {

namespace {

// Census code, up to 80 bits (w = 9): bit k in lo for k < 64, else in hi.
struct Code {
    uint64_t lo = 0, hi = 0;
};

int popcount_xor(const Code& a, const Code& b) {
    return __builtin_popcountll(a.lo ^ b.lo) + __builtin_popcountll(a.hi ^ b.hi);
}

// Census of the window centred at (x, y) (SPEC 2's raster order, centre
// skipped). Pixels outside the image columns or outside the block's input
// rows `in` read 0: the board's line buffers and window registers start at 0.
Code census_at(const cv::Mat& img, RowRange in, int x, int y, int r, bool le) {
    auto px = [&](int yy, int xx) -> int {
        if (yy < in.begin || yy >= in.end || xx < 0 || xx >= img.cols) return 0;
        return img.at<uint8_t>(yy, xx);
    };
    const int p = px(y, x);
    Code c;
    int k = 0;
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
            if (dy == 0 && dx == 0) continue;
            const int q = px(y + dy, x + dx);
            const bool bit = le ? q <= p : q < p;  // sgm.census_compare
            if (bit) {
                if (k < 64) c.lo |= uint64_t(1) << k;
                else c.hi |= uint64_t(1) << (k - 64);
            }
            ++k;
        }
    return c;
}

void check_inputs(const cv::Mat& left, const cv::Mat& right, const SgmConfig& cfg) {
    cfg.validate();
    if (left.type() != CV_8UC1 || right.type() != CV_8UC1) throw Error("stereo inputs must be 8-bit grey");
    if (left.size() != right.size() || left.cols != cfg.width || left.rows != cfg.height)
        throw Error("images are " + std::to_string(left.cols) + "x" + std::to_string(left.rows) + " and " +
                    std::to_string(right.cols) + "x" + std::to_string(right.rows) +
                    " but the configuration expects " + std::to_string(cfg.width) + "x" +
                    std::to_string(cfg.height));
}

// SplitMix64's finaliser (Steele et al. 2014): a well-mixed 64-bit value of
// (seed, y, x), so a pixel's draw depends on nothing else (not the blocks, the
// threads or the order the pixels are computed in).
uint64_t mix(uint64_t z) {
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

}  // namespace

// The measured curves (docs/fidelity.md 7.8, re-measured at stop 31 with
// sgm.top_pad = wrap and sgm.near_lag, which make part of the salt themselves): % of the
// interior pixels (x 100..619, y 12..439) the board outputs as top salt
// (d_last-2..d_last, more than 8 from the model) against the margin M(p) -
// (C(d_last) >> 2), and as bottom salt (d_first, d_first+1) among the others
// against M(p) - (C(d_first) >> 2); the mean of the five D = 92 dumps with their
// build keys. Index 0 is margin <= -8, index 15 >= 7; from margin 4 on (about
// 1 % of the pixels, a few hundred per dump) the curves hold the pooled value
// of margins >= 4.
namespace {
constexpr double kTopRate[16] = {0.01, 0.01, 0.01,  0.01,  0.01,  0.04,  0.09,  0.22,
                                 1.28, 5.90, 10.07, 11.35, 12.21, 12.21, 12.21, 12.21};
constexpr double kBottomRate[16] = {0.01, 0.02,  0.02,  0.04,  0.07,  0.15,  0.37,  1.12,
                                    4.23, 12.43, 23.26, 33.49, 49.40, 49.40, 49.40, 49.40};
// Shares of the salt values from the range end inwards (d_last, d_last-1, d_last-2; d_first, d_first+1).
constexpr double kTopValue[3] = {62.3, 25.4, 12.3};
constexpr double kBottomValue[2] = {66.1, 33.9};
}  // namespace

double board_salt_rate(int margin, bool top) {
    const int i = std::clamp(margin, -8, 7) + 8;
    return (top ? kTopRate : kBottomRate)[i] / 100.0;
}

double board_salt_draw(int seed, int x, int y, int which) {
    const uint64_t h = mix(mix(mix(uint64_t(uint32_t(seed))) ^ uint64_t(uint32_t(y))) ^
                           (uint64_t(uint32_t(x)) << 2 | uint64_t(which)));
    return double(h >> 11) * 0x1.0p-53;  // [0, 1)
}

int board_salt(const SgmConfig& cfg, int x, int y, int m, int c_first, int c_last) {
    // The margin by which the unsmoothed cost of the range end undercuts M(p):
    // the board's salt rises with it (it loses the smoothing there, in part).
    const bool total = cfg.shift_scope == SgmConfig::ShiftScope::Total;
    const int top_margin = m - (total ? c_last >> 2 : c_last);
    const int bottom_margin = m - (total ? c_first >> 2 : c_first);
    const double pt = board_salt_rate(top_margin, true), pb = board_salt_rate(bottom_margin, false);
    const double u = board_salt_draw(cfg.salt_seed, x, y, 0), v = board_salt_draw(cfg.salt_seed, x, y, 1);
    // Top first, then bottom from what is left: P(top) = pt, P(bottom) = (1 - pt) pb.
    const double* shares = nullptr;
    int n = 0, end = 0, step = 0;
    if (u < pt) shares = kTopValue, n = 3, end = cfg.d_last(), step = -1;
    else if (u < pt + (1 - pt) * pb) shares = kBottomValue, n = 2, end = cfg.d_first, step = 1;
    else return -1;
    double acc = 0, total_share = 0;
    for (int i = 0; i < n; ++i) total_share += shares[i];
    for (int i = 0; i < n; ++i) {
        acc += shares[i] / total_share;
        if (v < acc || i == n - 1) return std::clamp(end + step * i, cfg.d_first, cfg.d_last());
    }
    return -1;
}

void board_block(const cv::Mat& left, const cv::Mat& right, const SgmConfig& cfg, int k, uint8_t* out_rows) {
    const int w = cfg.width, h = cfg.height, r = cfg.radius(), nd = cfg.disparities;
    const int d0 = cfg.d_first, d1 = cfg.d_last();  // searched disparities, inclusive
    const int cmax = cfg.cmax();
    const bool stream = cfg.edges == SgmConfig::Edges::Stream;
    const bool le = cfg.census_compare == SgmConfig::CensusCompare::Le;
    const bool total = cfg.shift_scope == SgmConfig::ShiftScope::Total;
    const BlockRows rows = block_rows(cfg, k);
    // sgm.cost_bits: L saturates at lmax (SPEC: 255); sgm.paths: the neighbours summed.
    const int lmax = cfg.cost_max();
    const bool path_l = cfg.paths & SgmConfig::PathL, path_tl = cfg.paths & SgmConfig::PathTL;
    const bool path_t = cfg.paths & SgmConfig::PathT, path_tr = cfg.paths & SgmConfig::PathTR;
    const bool top_wrap = cfg.top_pad == SgmConfig::TopPad::Wrap;
    const int sum_mask = cfg.sum_bits ? (1 << cfg.sum_bits) - 1 : 0;

    // L(q, .) of the row above and of the current row, one vector per column;
    // entries outside [d0, d1] stay lmax (never computed, like SPEC 4's pads).
    std::vector<int> prev(size_t(w) * nd, lmax), cur(size_t(w) * nd, lmax);
    std::vector<int> prev_min(w, lmax), cur_min(w, lmax);
    std::vector<Code> lcode(w), rcode(w);
    // A window entirely outside the image (a right centre never streamed in this row) reads
    // all 0: its census code is all ones with <=, all zeros with <.
    Code zero_window;
    for (int k = 0; k < cmax && le; ++k) {
        if (k < 64) zero_window.lo |= uint64_t(1) << k;
        else zero_window.hi |= uint64_t(1) << (k - 64);
    }
    std::vector<int> cost(nd), sum(nd);
    std::vector<uint8_t> line(w);

    for (int y = rows.centres.begin; y < rows.centres.end; ++y) {
        const bool has_above = y > rows.centres.begin;
        // Census codes of this row. Column c works on centre x = c (SPEC) or
        // x = c - r (stream: the window trails the pixel stream by r).
        for (int c = 0; c < w; ++c) {
            const int x = stream ? c - r : c;
            lcode[c] = census_at(left, rows.input, x, y, r, le);
            rcode[c] = census_at(right, rows.input, x, y, r, le);
        }
        for (int c = 0; c < w; ++c) {
            const int x = stream ? c - r : c;
            const bool census_valid = x >= r && x < w - r && y >= r && y < h - r;
            // SPEC 3, or (stream) the popcount for every d: the right codes of
            // the d window are those streamed so far in this row, and before
            // the row's first column the code of an all-zero window.
            for (int d = d0; d <= d1; ++d) {
                // sgm.near_lag: d_first .. d_first + r match the right window of dm = d - 1
                const int dm = cfg.near_lag && d <= d0 + r ? d - 1 : d;
                if (stream) {
                    cost[d] = popcount_xor(lcode[c], c - dm >= 0 ? rcode[c - dm] : zero_window);
                } else {
                    cost[d] = census_valid && x - dm >= r ? popcount_xor(lcode[c], rcode[x - dm]) : cmax;
                }
            }
            // SPEC 4: S(d) = sum over the causal neighbours q of T_q(d).
            std::fill(sum.begin(), sum.end(), 0);
            auto add = [&](const int* lq, int mq) {
                for (int d = d0; d <= d1; ++d) {
                    int t = lq[d];
                    if (d > d0) t = std::min(t, lq[d - 1] + cfg.p1);
                    if (d < d1) t = std::min(t, lq[d + 1] + cfg.p1);
                    t = std::min(t, mq + cfg.p2);
                    if (d == d1 && top_wrap) {
                        // sgm.top_pad = wrap: the unsearched entry above d_last is
                        // still lmax, and pad + P1 and T are B-bit (lmax = 2^B - 1)
                        t = std::min(t, (lmax + cfg.p1) & lmax);
                        sum[d] += (t - mq) & lmax;
                    } else {
                        sum[d] += t - mq;
                    }
                }
            };
            if (path_l && c > 0) add(&cur[size_t(c - 1) * nd], cur_min[c - 1]);  // left
            if (has_above) {
                if (path_tl && c > 0) add(&prev[size_t(c - 1) * nd], prev_min[c - 1]);  // top-left
                if (path_t) add(&prev[size_t(c) * nd], prev_min[c]);                      // top
                if (path_tr && c + 1 < w) add(&prev[size_t(c + 1) * nd], prev_min[c + 1]);  // top-right
            }
            // sgm.sum_bits: S(d) from a B-bit adder (the modulus is applied once, the same as per add)
            if (sum_mask != 0)
                for (int d = d0; d <= d1; ++d) sum[d] &= sum_mask;
            int* lp = &cur[size_t(c) * nd];
            int best = d0, m = 256, mv = 256;
            // sgm.argmin_visible: the output's argmin over d <= x only (M over all d)
            const int d_out = cfg.argmin_visible ? x : d1;
            for (int d = d0; d <= d1; ++d) {
                // sgm.shift_scope: smooth = SPEC 4, total = (C + S) >> 2
                const int v = total ? (cost[d] + sum[d]) >> 2 : cost[d] + (sum[d] >> 2);
                lp[d] = std::min(v, lmax);
                m = std::min(m, lp[d]);
                if (d <= d_out && lp[d] < mv) {  // SPEC 5: the smallest d wins a tie
                    mv = lp[d];
                    best = d;
                }
            }
            cur_min[c] = m;
            // SPEC 5, or (stream) every column but the first and the last
            const bool out_valid = stream ? c > 0 && c < w - 1 : census_valid;
            // sgm.salt = stat: at the output only; the stored L and M(p) are untouched.
            if (cfg.salt == SgmConfig::Salt::Stat && out_valid) {
                const int s = board_salt(cfg, x, y, m, cost[d0], cost[d1]);
                if (s >= 0) best = s;
            }
            line[c] = out_valid ? uint8_t(best) : 0;
        }
        if (y >= rows.written.begin && y < rows.written.end) {
            uint8_t* dst = out_rows + size_t(y - rows.written.begin) * w;
            const int s = cfg.out_col_shift;
            for (int x = 0; x < w; ++x) dst[x] = x - s >= 0 && x - s < w ? line[x - s] : 0;
        }
        std::swap(prev, cur);
        std::swap(prev_min, cur_min);
    }
}

cv::Mat board_disparity(const cv::Mat& left, const cv::Mat& right, const SgmConfig& cfg, unsigned threads) {
    check_inputs(left, right, cfg);
    const int n = cfg.blocks, w = cfg.width;
    std::vector<std::vector<uint8_t>> out(n);
    std::atomic<int> next{0};
    auto worker = [&] {
        for (int k; (k = next++) < n;) {
            out[k].assign(size_t(block_rows(cfg, k).written.size()) * w, 0);
            board_block(left, right, cfg, k, out[k].data());
        }
    };
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < std::min<unsigned>(threads, unsigned(n)); ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    // Where sections overlap (sgm.sections = driver) block k writes the shared
    // rows at the end of its run, block k+1 at the start of its: k's win.
    cv::Mat disp(cfg.height, w, CV_8UC1, cv::Scalar(0));
    for (int k = n - 1; k >= 0; --k) {
        const RowRange wr = block_rows(cfg, k).written;
        for (int y = wr.begin; y < wr.end; ++y)
            std::copy_n(&out[k][size_t(y - wr.begin) * w], w, disp.ptr<uint8_t>(y));
    }
    return disp;
}

}  // namespace svp
