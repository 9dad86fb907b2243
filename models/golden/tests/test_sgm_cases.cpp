// Hand-checked cases of SPEC 3-6: known shifts, borders, a hand-worked
// aggregation, and what sections (N) may and may not change.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "svp/golden/census.h"
#include "svp/golden/config.h"
#include "svp/golden/error.h"
#include "svp/golden/sgm.h"
#include "kernel_targets.h"

// Every case runs once per kernel target (kernel_targets.h).
class SgmCases : public svp::test::KernelTarget {};
SVP_FOR_EACH_KERNEL_TARGET(SgmCases);

namespace {

int uniform(std::mt19937& rng, int lo, int hi) { return lo + int(rng() % uint32_t(hi - lo + 1)); }

cv::Mat noise(std::mt19937& rng, int w, int h) {
    cv::Mat m(h, w, CV_8UC1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) m.at<uint8_t>(y, x) = uint8_t(uniform(rng, 0, 255));
    return m;
}

// right(x) = left(x + s): the left pixel x is seen at x - s in the right image,
// i.e. disparity s. Columns without a source get fresh noise.
cv::Mat shift_copy(std::mt19937& rng, const cv::Mat& left, int s) {
    cv::Mat right(left.size(), CV_8UC1);
    for (int y = 0; y < left.rows; ++y)
        for (int x = 0; x < left.cols; ++x)
            right.at<uint8_t>(y, x) = x + s < left.cols ? left.at<uint8_t>(y, x + s) : uint8_t(uniform(rng, 0, 255));
    return right;
}

svp::SgmConfig config(int w, int h, int d, int window, int blocks, int p1 = 8, int p2 = 96) {
    svp::SgmConfig c;
    c.width = w;
    c.height = h;
    c.disparities = d;
    c.window = window;
    c.blocks = blocks;
    c.p1 = p1;
    c.p2 = p2;
    return c;
}

}  // namespace

// A textured image and its copy shifted by 1 px: disparity 1 wherever the
// census is valid and x - 1 >= r (so d = 1 has a real cost, which is 0), and
// 0 on the census border x < r, x >= W-r, y < r, y >= H-r.
TEST_P(SgmCases, ShiftByOneAndBorders) {
    std::mt19937 rng(99);
    const int W = 60, H = 40;
    const cv::Mat left = noise(rng, W, H);
    const cv::Mat right = shift_copy(rng, left, 1);
    for (int window : {3, 5, 7, 9}) {
        for (int blocks : {1, 5}) {
            SCOPED_TRACE("window " + std::to_string(window) + " N " + std::to_string(blocks));
            const int r = window / 2;
            // w = 3 codes have only 8 bits: at x = r + 1 (whose left neighbour
            // has only d = 0) a cost [1, 0] can lose to that neighbour's pull
            // (seen at (2, 15) here: C = [1, 0, CMAX...]). From x = r + 2 on, and
            // for w >= 5 from x = r + 1, disparity 1 must hold everywhere.
            const int first_full_x = window == 3 ? r + 1 : r;
            const cv::Mat d = svp::sgm_disparity(left, right, config(W, H, 16, window, blocks));
            long inside_bad = 0, border_bad = 0;
            for (int y = 0; y < H; ++y)
                for (int x = 0; x < W; ++x) {
                    const int v = d.at<uint8_t>(y, x);
                    const bool valid = x >= r && x < W - r && y >= r && y < H - r;
                    if (!valid) border_bad += v != 0;
                    else if (x - 1 >= first_full_x && v != 1 && ++inside_bad <= 3)
                        ADD_FAILURE() << "(" << x << ", " << y << ") = " << v;
                }
            EXPECT_EQ(inside_bad, 0);
            EXPECT_EQ(border_bad, 0);
        }
    }
}

// A larger shift (default window and penalties, D = 32, N = 3).
TEST_P(SgmCases, ShiftBySeven) {
    std::mt19937 rng(5);
    const int W = 80, H = 30, s = 7;
    const cv::Mat left = noise(rng, W, H);
    const cv::Mat right = shift_copy(rng, left, s);
    const int r = 3;
    const cv::Mat d = svp::sgm_disparity(left, right, config(W, H, 32, 7, 3));
    long bad = 0;
    for (int y = r; y < H - r; ++y)
        for (int x = r + s; x < W - r; ++x) bad += d.at<uint8_t>(y, x) != s;
    EXPECT_EQ(bad, 0);
}

// Hand-worked aggregation on census codes set directly: W = 5, H = 4, w = 3
// (r = 1, CMAX = 8), D = 2, N = 1, P1 = P2 = p. Every code is A = 0 except
// cR(2,2) = A^1. Census-valid pixels: x = 1..3, y = 1..2. Costs [d=0, d=1]
// (d = 1 needs x - 1 >= r = 1):
//   (1,1) [0,8]  (2,1) [0,0]  (3,1) [0,0]
//   (1,2) [0,8]  (2,2) [1,0]  (3,2) [0,1]     all others [8,8]
// A flat vector gives T = 0; a vector [0,v] gives T = [0, min(v,p)].
// Let m = min(8,p), e = m >> 2.
//   row 0 and (0,1), (4,1): flat.   (1,1): S = 0, L = [0,8].
//   (2,1): T from (1,1) = [0,m]  -> L = [0, e].
//   (3,1): T from (2,1) = [0,e], e <= 2 -> S>>2 = 0, L = [0,0] (flat).
//   (0,2): T from top-right (1,1) = [0,m] -> L = [8, 8+e]: T of it = [0, e].
//   (1,2): S = [0, e + m + e] -> L = [0, v], v = 8 + ((2e+m) >> 2).
//   (2,2): left (1,2) [0,min(v,p)], top-left (1,1) [0,m], top (2,1) [0,e],
//          top-right (3,1) 0:  S = [0, min(v,p) + m + e],  C = [1,0].
//     p = 0:   S1 = 0          L = [1,0] -> disparity 1 (the raw cost argmin)
//     p = 1:   S1 = 1+1+0 = 2  L = [1,0] -> 1
//     p = 2:   S1 = 2+2+0 = 4  L = [1,1] -> tie, smallest d: 0. (Shifting each
//              term before summing would give 0 and disparity 1: SPEC sums first.)
//     p = 3:   S1 = 6          L = [1,1] -> 0
//     p = 8:   e = 2, v = 11,  S1 = 8+8+2 = 18  L = [1,4] -> 0
//     p = 255: e = 2, v = 11,  S1 = 11+8+2 = 21 L = [1,5] -> 0
//   Every other pixel ends with L(.,0) minimal -> 0 ((3,2): S0 <= 1, so
//   L = [0, >= 1]).
// P1 = 0, P2 = 255: every T is 0 -> (2,2) is 1.
TEST_P(SgmCases, HandWorkedAggregation) {
    const int W = 5, H = 4;
    auto make = [&](bool right) {
        svp::CensusImage c;
        c.width = W;
        c.height = H;
        c.window = 3;
        c.code.assign(size_t(W) * H, svp::CensusCode{});  // A = 0 everywhere
        if (right) c.code[size_t(2) * W + 2].lo = 1;      // cR(2,2) = A^1
        return c;
    };
    const svp::CensusImage cl = make(false), cr = make(true);
    struct Case { int p; int expected; };
    for (Case k : {Case{0, 1}, Case{1, 1}, Case{2, 0}, Case{3, 0}, Case{8, 0}, Case{255, 0}}) {
        SCOPED_TRACE("P1 = P2 = " + std::to_string(k.p));
        const svp::SgmConfig cfg = config(W, H, 2, 3, 1, k.p, k.p);
        std::vector<uint8_t> out(size_t(W) * H, 0xEE);
        svp::sgm_section(cl, cr, cfg, svp::RowRange{0, H}, out.data());
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                const int want = (x == 2 && y == 2) ? k.expected : 0;
                EXPECT_EQ(out[size_t(y) * W + x], want) << "(" << x << ", " << y << ")";
            }
    }
    // P1 = 0 with a large P2: T from (1,1) = [0, min(8, 0, P2)] = 0 -> still 1.
    {
        std::vector<uint8_t> out(size_t(W) * H, 0xEE);
        svp::sgm_section(cl, cr, config(W, H, 2, 3, 1, 0, 255), svp::RowRange{0, H}, out.data());
        EXPECT_EQ(out[size_t(2) * W + 2], 1);
    }
}

// Sections: block k of N must equal the same rows computed as a whole image
// (N = 1) from the input rows it reads alone, [a - r, b + r) clamped. In that
// sub-image the r rows above a are not census-valid, so their vectors are
// flat (all CMAX) and a flat neighbour contributes T = 0, exactly what SPEC 4
// says an out-of-section neighbour does.
TEST_P(SgmCases, SectionEqualsItsRowsAlone) {
    std::mt19937 rng(31);
    const int W = 48, H = 50;
    const cv::Mat left = noise(rng, W, H), right = noise(rng, W, H);
    for (int window : {3, 7, 9}) {
        const int r = window / 2;
        for (int blocks : {2, 3, 5, 8}) {
            SCOPED_TRACE("window " + std::to_string(window) + " N " + std::to_string(blocks));
            const cv::Mat full = svp::sgm_disparity(left, right, config(W, H, 20, window, blocks));
            for (int k = 0; k < blocks; ++k) {
                const int a = int(int64_t(k) * H / blocks), b = int(int64_t(k + 1) * H / blocks);
                const int top = std::max(0, a - r), bottom = std::min(H, b + r);
                const cv::Mat sl = left.rowRange(top, bottom).clone(), sr = right.rowRange(top, bottom).clone();
                const cv::Mat alone = svp::sgm_disparity(sl, sr, config(W, bottom - top, 20, window, 1));
                long bad = 0;
                for (int y = a; y < b; ++y)
                    for (int x = 0; x < W; ++x)
                        bad += full.at<uint8_t>(y, x) != alone.at<uint8_t>(y - top, x);
                EXPECT_EQ(bad, 0) << "section " << k << " rows [" << a << ", " << b << ")";
            }
        }
    }
}

// Changing N changes the output where it should: never in the first section
// (identical to N = 1), and in the first row of every later section (its
// aggregation restarts there). Random, unrelated images make the aggregation
// matter everywhere.
TEST_P(SgmCases, BlocksChangeOnlyLaterSections) {
    std::mt19937 rng(77);
    const int W = 64, H = 60;
    const cv::Mat left = noise(rng, W, H), right = noise(rng, W, H);
    const cv::Mat one = svp::sgm_disparity(left, right, config(W, H, 24, 5, 1));
    for (int blocks : {2, 3, 4, 5, 8}) {
        SCOPED_TRACE("N " + std::to_string(blocks));
        const cv::Mat many = svp::sgm_disparity(left, right, config(W, H, 24, 5, blocks));
        const int first_end = H / blocks;
        long diff_first = 0;
        for (int y = 0; y < first_end; ++y)
            for (int x = 0; x < W; ++x) diff_first += one.at<uint8_t>(y, x) != many.at<uint8_t>(y, x);
        EXPECT_EQ(diff_first, 0);
        for (int k = 1; k < blocks; ++k) {
            const int a = int(int64_t(k) * H / blocks);
            long diff_row = 0;
            for (int x = 0; x < W; ++x) diff_row += one.at<uint8_t>(a, x) != many.at<uint8_t>(a, x);
            EXPECT_GT(diff_row, 0) << "first row " << a << " of section " << k;
        }
    }
}

// D = 1: only d = 0 exists, every disparity is 0.
TEST_P(SgmCases, SingleDisparity) {
    std::mt19937 rng(3);
    const cv::Mat left = noise(rng, 30, 20), right = noise(rng, 30, 20);
    const cv::Mat d = svp::sgm_disparity(left, right, config(30, 20, 1, 5, 4));
    EXPECT_EQ(cv::countNonZero(d), 0);
}

// Section boundaries: floor(k*H/N).
TEST(SgmSections, Rows) {
    EXPECT_EQ(svp::section_rows(480, 5, 0).begin, 0);
    EXPECT_EQ(svp::section_rows(480, 5, 0).end, 96);
    EXPECT_EQ(svp::section_rows(480, 5, 4).begin, 384);
    EXPECT_EQ(svp::section_rows(480, 5, 4).end, 480);
    // 10 rows in 3 blocks: [0,3) [3,6) [6,10)
    EXPECT_EQ(svp::section_rows(10, 3, 1).begin, 3);
    EXPECT_EQ(svp::section_rows(10, 3, 1).end, 6);
    EXPECT_EQ(svp::section_rows(10, 3, 2).begin, 6);
    EXPECT_EQ(svp::section_rows(10, 3, 2).end, 10);
    // input rows: r above and below, clamped
    EXPECT_EQ(svp::section_input_rows(10, 3, 0, 3).begin, 0);
    EXPECT_EQ(svp::section_input_rows(10, 3, 0, 3).end, 6);
    EXPECT_EQ(svp::section_input_rows(10, 3, 2, 3).begin, 3);
    EXPECT_EQ(svp::section_input_rows(10, 3, 2, 3).end, 10);
}

// sgm.cost_bits by hand, one path (sgm.paths = l). Census codes set directly:
// W = 10, H = 9, w = 9 (r = 4, CMAX = 80), D = 2, N = 1, P1 = P2 = 255 (so
// T_q = L(q) - M(q)). The only census-valid pixels are (4,4) and (5,4);
// every code is 0 except cR(5,4), which has its c0 low bits set. So
// C(4,4) = [0, 80] (d = 1 needs x - 1 >= r) and C(5,4) = [c0, 0]; the other
// pixels are flat (all CMAX, T = 0) and the rows do not interact.
// With Lmax = 2^B - 1:
//   L(4,4) = [0, min(80, Lmax)]: B = 8, 7: [0, 80]; B = 6: [0, 63]; B = 5: [0, 31].
//   T of (4,4) for (5,4) = that vector (M = 0), S(1) >> 2 = 20, 20, 15, 7.
//   L(5,4) = [c0, S(1) >> 2]: disparity 1 when S(1) >> 2 < c0, else 0 (tie: d = 0).
// Forgetting the clamp (L(4,4) = [0, 80] at B = 5 or 6) gives 20 instead of 7 or
// 15, so the B = 5/6 rows below fail.
TEST_P(SgmCases, HandWorkedCostBitsOnePath) {
    const int W = 10, H = 9;
    struct Case { int bits, c0, expected; };
    for (Case k : {Case{8, 10, 0}, Case{8, 20, 0}, Case{8, 21, 1}, Case{7, 20, 0}, Case{7, 21, 1},
                   Case{6, 15, 0}, Case{6, 16, 1}, Case{5, 7, 0}, Case{5, 8, 1}, Case{5, 10, 1}}) {
        SCOPED_TRACE("cost_bits " + std::to_string(k.bits) + ", c0 = " + std::to_string(k.c0));
        auto make = [&](bool right) {
            svp::CensusImage c;
            c.width = W;
            c.height = H;
            c.window = 9;
            c.code.assign(size_t(W) * H, svp::CensusCode{});
            if (right) c.code[size_t(4) * W + 5].lo = (uint64_t(1) << k.c0) - 1;
            return c;
        };
        svp::SgmConfig cfg = config(W, H, 2, 9, 1, 255, 255);
        cfg.cost_bits = k.bits;
        cfg.paths = svp::SgmConfig::PathL;
        ASSERT_NO_THROW(cfg.validate());
        std::vector<uint8_t> out(size_t(W) * H, 0xEE);
        svp::sgm_section(make(false), make(true), cfg, svp::RowRange{0, H}, out.data());
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x)
                EXPECT_EQ(out[size_t(y) * W + x], (x == 5 && y == 4) ? k.expected : 0) << "(" << x << ", " << y << ")";
        // Without the left path (only top paths, whose neighbours are flat) S = 0:
        // L(5,4) = [c0, 0] -> 1 at every width.
        cfg.paths = svp::SgmConfig::PathTL | svp::SgmConfig::PathT | svp::SgmConfig::PathTR;
        svp::sgm_section(make(false), make(true), cfg, svp::RowRange{0, H}, out.data());
        EXPECT_EQ(out[size_t(4) * W + 5], 1);
    }
}

// The knobs' keys: syntax, canonical spelling, refusals (one line, naming the key).
TEST(SgmKnobKeys, ParseAndRefuse) {
    EXPECT_EQ(svp::parse_paths("l+tl+t+tr"), svp::SgmConfig::kAllPaths);
    EXPECT_EQ(svp::parse_paths("tr+t+l+tl"), svp::SgmConfig::kAllPaths);
    EXPECT_EQ(svp::paths_text(svp::parse_paths("t+l")), "l+t");
    EXPECT_EQ(svp::paths_text(svp::parse_paths("tr")), "tr");
    EXPECT_EQ(svp::paths_text(svp::SgmConfig{}.paths), "l+tl+t+tr");
    for (const char* bad : {"", "+", "l+", "+l", "l++t", "x", "L", "l+l", "t,l", "all", "l t"}) {
        try {
            svp::parse_paths(bad);
            ADD_FAILURE() << "'" << bad << "' accepted";
        } catch (const svp::Error& e) {
            EXPECT_EQ(std::string(e.what()).rfind("sgm.paths = '", 0), 0u) << e.what();
        }
    }
    svp::SgmConfig c;
    EXPECT_TRUE(c.set("sgm.cost_bits", "6"));
    EXPECT_TRUE(c.set("sgm.paths", "t+l"));
    EXPECT_EQ(c.cost_bits, 6);
    EXPECT_EQ(c.cost_max(), 63);
    EXPECT_EQ(c.paths, unsigned(svp::SgmConfig::PathL | svp::SgmConfig::PathT));
    EXPECT_NO_THROW(c.validate());
    EXPECT_FALSE(c.board_path());  // the knobs run in the SPEC kernel
    for (int bits : {4, 9, 0, -1}) {
        svp::SgmConfig b;
        b.cost_bits = bits;
        try {
            b.validate();
            ADD_FAILURE() << bits << " accepted";
        } catch (const svp::Error& e) {
            EXPECT_EQ(std::string(e.what()), "sgm.cost_bits = " + std::to_string(bits) + " is out of range [5, 8]");
        }
    }
    svp::SgmConfig none;
    none.paths = 0;
    EXPECT_THROW(none.validate(), svp::Error);
}
