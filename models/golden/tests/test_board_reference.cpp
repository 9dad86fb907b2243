// The board-faithful options (README "The board profile") against a plain
// reference written from that text alone: whole-block volumes, one function
// per rule, nothing from the code under test except the inputs. Plus: the
// board implementation with every option at its SPEC value equals the SPEC
// kernel (which test_sgm_reference.cpp checks against the SPEC text), and
// hand-worked geometry of the authors' driver.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "svp/golden/board_sgm.h"
#include "svp/golden/config.h"
#include "svp/golden/disparity.h"
#include "svp/golden/error.h"
#include "svp/golden/sgm.h"

namespace bref {

struct Options {
    int width = 0, height = 0;
    int disparities = 92, window = 7, p1 = 8, p2 = 96, blocks = 5;
    bool le = false;          // census bit I(q) <= I(p) instead of <
    bool stream = false;      // sgm.edges = stream
    bool total = false;       // sgm.shift_scope = total
    int d_first = 0, d_skip_top = 0;
    bool driver = false;      // sgm.sections = driver
    int filter_size = 9;
    bool drop_last_rows = false;
    bool argmin_visible = false;  // the output's argmin over d <= x (centre column) only
    bool top_wrap = false;        // sgm.top_pad = wrap: pad + P1 and T wrap modulo 2^cost_bits at the last d
    bool near_lag = false;        // sgm.near_lag: d_first .. d_first + r use the match of d - 1
    int sum_bits = 0;             // sgm.sum_bits: S(d) modulo 2^sum_bits (0: exact)
    int out_col_shift = 0;
    int cost_bits = 8;          // sgm.cost_bits: L <= 2^cost_bits - 1 where the README says 255
    unsigned paths = 0xF;       // sgm.paths: bit n = the n-th neighbour (left, top-left, top, top-right) is summed
};

using Image = std::vector<int>;  // row-major, width*height

// The rows of one block, as the README defines them.
struct Rows {
    int in_begin, in_end;          // input rows
    int centre_begin, centre_end;  // aggregated centre rows (fresh start at the first)
    int write_begin, write_end;    // written rows
};

Rows rows_of(const Options& o, int k) {
    const int h = o.height, r = o.window / 2;
    Rows b{};
    if (!o.driver) {  // SPEC 6
        const int first = int((long long)k * h / o.blocks), last = int((long long)(k + 1) * h / o.blocks);
        b.in_begin = std::max(0, first - r);
        b.in_end = std::min(h, last + r);
        b.centre_begin = first;
        b.centre_end = last;
        b.write_begin = first;
        b.write_end = last;
    } else {  // SECTION = (H - 2*(F/2)) / N; block k reads SECTION + F - 1 rows from k*SECTION
        const int section = (h - 2 * (o.filter_size / 2)) / o.blocks;
        b.in_begin = k * section;
        b.in_end = std::min(h, k * section + section + o.filter_size - 1);
        b.centre_begin = b.in_begin - r;
        b.centre_end = b.in_end - r;
        b.write_begin = std::max(0, b.centre_begin);
        b.write_end = b.centre_end;
    }
    if (o.drop_last_rows) b.write_end = std::min(b.write_end, h - 2 * r);
    return b;
}

// Window pixels outside the image or outside the block's input rows are 0.
int pixel(const Options& o, const Image& img, const Rows& b, int x, int y) {
    if (x < 0 || x >= o.width || y < b.in_begin || y >= b.in_end) return 0;
    return img[size_t(y) * o.width + x];
}

// Census bits of the window centred at (x, y), raster order, centre skipped.
std::vector<int> census_bits(const Options& o, const Image& img, const Rows& b, int x, int y) {
    const int r = o.window / 2;
    std::vector<int> bits;
    const int p = pixel(o, img, b, x, y);
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
            if (dx == 0 && dy == 0) continue;
            const int q = pixel(o, img, b, x + dx, y + dy);
            bits.push_back(o.le ? (q <= p ? 1 : 0) : (q < p ? 1 : 0));
        }
    return bits;
}

int hamming(const std::vector<int>& a, const std::vector<int>& b) {
    int n = 0;
    for (size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
    return n;
}

// Matching cost of column c of centre row y at disparity d.
int cost(const Options& o, const Image& left, const Image& right, const Rows& b, int c, int y, int d) {
    const int r = o.window / 2, cmax = o.window * o.window - 1;
    if (o.near_lag && d >= o.d_first && d <= o.d_first + r) d -= 1;  // the r + 1 lowest: the window of d - 1
    if (o.stream) {
        // column c works on centre x = c - r; the right window of centre x - d
        // was streamed at column c - d, or not in this row: a window of zeros
        const int x = c - r;
        const std::vector<int> cl = census_bits(o, left, b, x, y);
        std::vector<int> cr(cl.size(), o.le ? 1 : 0);  // every q = p = 0: q <= p holds, q < p not
        if (c - d >= 0) cr = census_bits(o, right, b, x - d, y);
        return hamming(cl, cr);
    }
    const int x = c;
    const bool valid = x >= r && x < o.width - r && y >= r && y < o.height - r;
    if (!valid || x - d < r) return cmax;
    return hamming(census_bits(o, left, b, x, y), census_bits(o, right, b, x - d, y));
}

// One block: its written rows, row-major.
std::vector<int> block(const Options& o, const Image& left, const Image& right, int k) {
    const Rows b = rows_of(o, k);
    const int w = o.width, nd = o.disparities, r = o.window / 2;
    const int lo = o.d_first, hi = nd - 1 - o.d_skip_top;
    const int rows = b.centre_end - b.centre_begin;
    const int cap = (1 << o.cost_bits) - 1;  // 255 at the SPEC's 8 bits
    // L for every pixel of the block; disparities outside [lo, hi] are 255 (the cap)
    std::vector<int> L(size_t(rows) * w * nd, cap);
    auto at = [&](int c, int y, int d) -> int& { return L[(size_t(y - b.centre_begin) * w + c) * nd + d]; };
    std::vector<int> out(size_t(std::max(0, b.write_end - b.write_begin)) * w, 0);
    for (int y = b.centre_begin; y < b.centre_end; ++y)
        for (int c = 0; c < w; ++c) {
            std::vector<int> S(nd, 0);
            const int qc[4] = {c - 1, c - 1, c, c + 1}, qy[4] = {y, y - 1, y - 1, y - 1};
            for (int n = 0; n < 4; ++n) {
                if (!((o.paths >> n) & 1)) continue;  // not a selected path
                if (qc[n] < 0 || qc[n] >= w || qy[n] < b.centre_begin) continue;  // T = 0
                int M = cap;
                for (int d = lo; d <= hi; ++d) M = std::min(M, at(qc[n], qy[n], d));
                for (int d = lo; d <= hi; ++d) {
                    int t = at(qc[n], qy[n], d);
                    if (d > lo) t = std::min(t, at(qc[n], qy[n], d - 1) + o.p1);
                    if (d < hi) t = std::min(t, at(qc[n], qy[n], d + 1) + o.p1);
                    t = std::min(t, M + o.p2);
                    if (d == hi && o.top_wrap) {
                        // the entry above the range holds the cap; the sum and the
                        // difference are taken modulo 2^cost_bits, i.e. cap + 1
                        const int modulus = cap + 1;
                        t = std::min(t, (cap + o.p1) % modulus);
                        S[d] += ((t - M) % modulus + modulus) % modulus;
                        continue;
                    }
                    S[d] += t - M;
                }
            }
            if (o.sum_bits > 0)  // a sum_bits-bit adder: S(d) is its value modulo 2^sum_bits
                for (int d = lo; d <= hi; ++d) S[d] %= 1 << o.sum_bits;
            int best = lo, bestL = 1 << 30;
            const int centre = o.stream ? c - r : c;
            for (int d = lo; d <= hi; ++d) {
                const int C = cost(o, left, right, b, c, y, d);
                const int v = std::min(o.total ? (C + S[d]) / 4 : C + S[d] / 4, cap);  // all terms >= 0
                at(c, y, d) = v;
                if (o.argmin_visible && d > centre) continue;  // stored, not a candidate
                if (v < bestL) {
                    bestL = v;
                    best = d;
                }
            }
            if (y < b.write_begin || y >= b.write_end) continue;
            bool valid;
            if (o.stream) valid = c > 0 && c < w - 1;
            else valid = c >= r && c < w - r && y >= r && y < o.height - r;
            const int xo = c + o.out_col_shift;  // written out_col_shift columns later
            if (xo >= 0 && xo < w) out[size_t(y - b.write_begin) * w + xo] = valid ? best : 0;
        }
    return out;
}

// Every block; where blocks overlap, the lower-numbered block's rows win.
std::vector<int> frame(const Options& o, const Image& left, const Image& right) {
    std::vector<int> f(size_t(o.width) * o.height, 0);
    for (int k = o.blocks - 1; k >= 0; --k) {
        const Rows b = rows_of(o, k);
        const std::vector<int> rows = block(o, left, right, k);
        for (int y = b.write_begin; y < b.write_end; ++y)
            for (int x = 0; x < o.width; ++x) f[size_t(y) * o.width + x] = rows[size_t(y - b.write_begin) * o.width + x];
    }
    return f;
}

}  // namespace bref

namespace {

int uniform(std::mt19937& rng, int lo, int hi) { return lo + int(rng() % uint32_t(hi - lo + 1)); }

// Smooth texture; right(x) = left(x + s) with a noise fill.
void make_pair(std::mt19937& rng, int w, int h, int s, bref::Image& l, bref::Image& r) {
    bref::Image n(size_t(w) * h);
    for (int& v : n) v = uniform(rng, 0, 255);
    l.assign(size_t(w) * h, 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            int sum = 0;
            for (int dx = -1; dx <= 1; ++dx) sum += n[size_t(y) * w + std::clamp(x + dx, 0, w - 1)];
            l[size_t(y) * w + x] = sum / 3;
        }
    r.assign(size_t(w) * h, 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) r[size_t(y) * w + x] = x + s < w ? l[size_t(y) * w + x + s] : uniform(rng, 0, 255);
}

cv::Mat to_mat(const bref::Image& img, int w, int h) {
    cv::Mat m(h, w, CV_8UC1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) m.at<uint8_t>(y, x) = uint8_t(img[size_t(y) * w + x]);
    return m;
}

svp::SgmConfig to_config(const bref::Options& o) {
    svp::SgmConfig c;
    c.width = o.width;
    c.height = o.height;
    c.disparities = o.disparities;
    c.window = o.window;
    c.p1 = o.p1;
    c.p2 = o.p2;
    c.blocks = o.blocks;
    c.census_compare = o.le ? svp::SgmConfig::CensusCompare::Le : svp::SgmConfig::CensusCompare::Lt;
    c.edges = o.stream ? svp::SgmConfig::Edges::Stream : svp::SgmConfig::Edges::Spec;
    c.shift_scope = o.total ? svp::SgmConfig::ShiftScope::Total : svp::SgmConfig::ShiftScope::Smooth;
    c.d_first = o.d_first;
    c.d_skip_top = o.d_skip_top;
    c.sections = o.driver ? svp::SgmConfig::Sections::Driver : svp::SgmConfig::Sections::Spec;
    c.filter_size = o.filter_size;
    c.drop_last_rows = o.drop_last_rows;
    c.argmin_visible = o.argmin_visible;
    c.top_pad = o.top_wrap ? svp::SgmConfig::TopPad::Wrap : svp::SgmConfig::TopPad::Spec;
    c.near_lag = o.near_lag;
    c.sum_bits = o.sum_bits;
    c.out_col_shift = o.out_col_shift;
    c.cost_bits = o.cost_bits;
    c.paths = o.paths;
    return c;
}

std::string describe(const bref::Options& o) {
    std::ostringstream s;
    s << o.width << "x" << o.height << " D=" << o.disparities << " w=" << o.window << " P1=" << o.p1 << " P2=" << o.p2
      << " N=" << o.blocks << (o.le ? " le" : "") << (o.stream ? " stream" : "") << (o.total ? " total" : "")
      << " d=[" << o.d_first << ", D-1-" << o.d_skip_top << "]" << (o.driver ? " driver F=" + std::to_string(o.filter_size) : "")
      << (o.drop_last_rows ? " drop" : "") << (o.argmin_visible ? " argmin_visible" : "") << (o.top_wrap ? " top_wrap" : "") << (o.near_lag ? " near_lag" : "") << (o.sum_bits ? " sum_bits=" + std::to_string(o.sum_bits) : "") << " shift=" << o.out_col_shift << " bits=" << o.cost_bits
      << " paths=" << svp::paths_text(o.paths);
    return s.str();
}

long differing(const cv::Mat& got, const std::vector<int>& want, int w, int h) {
    long bad = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (got.at<uint8_t>(y, x) != want[size_t(y) * w + x] && ++bad <= 3)
                ADD_FAILURE() << "pixel (" << x << ", " << y << "): got " << int(got.at<uint8_t>(y, x)) << ", reference "
                              << want[size_t(y) * w + x];
    return bad;
}

}  // namespace

// Random cases over every board option and their combinations.
TEST(BoardReference, RandomCasesBitExact) {
    std::mt19937 rng(1010);
    for (int i = 0; i < 40; ++i) {
        bref::Options o;
        o.width = uniform(rng, 16, 56);
        o.height = uniform(rng, 10, 40);
        o.window = 3 + 2 * uniform(rng, 0, 3);
        o.disparities = uniform(rng, 5, std::min(o.width, 40));  // >= d_first + d_skip_top + 1
        o.p1 = uniform(rng, 0, 24);
        o.p2 = uniform(rng, o.p1, 120);
        o.le = rng() & 1;
        o.stream = i % 4 != 3;
        o.total = i % 3 != 2;
        o.d_first = uniform(rng, 0, 2);
        o.d_skip_top = uniform(rng, 0, 2);
        o.driver = i % 2 == 0;
        o.filter_size = 3 + 2 * uniform(rng, 0, 6);
        o.blocks = uniform(rng, 1, 5);
        if (o.driver && o.height - 2 * (o.filter_size / 2) < o.blocks) o.filter_size = 3;
        o.drop_last_rows = i % 5 != 4;
        o.argmin_visible = i % 3 == 1;  // (no draw: the other options' cases stay as they were)
        o.top_wrap = i % 4 != 1;        // (no draw either)
        o.near_lag = o.d_first >= 1 && i % 5 != 2;
        o.sum_bits = i % 3 == 0 ? 8 : i % 9 == 4 ? 7 + i % 4 : 0;  // (no draw); P2 up to 120: S passes 2^8
        o.out_col_shift = i % 7 == 0 ? uniform(rng, -3, 3) : 0;
        SCOPED_TRACE("case " + std::to_string(i) + ": " + describe(o));
        bref::Image l, r;
        make_pair(rng, o.width, o.height, uniform(rng, 0, o.disparities - 1), l, r);
        const svp::SgmConfig cfg = to_config(o);
        ASSERT_NO_THROW(cfg.validate());
        ASSERT_TRUE(cfg.board_path() || (!o.stream && !o.total && !o.d_first && !o.d_skip_top && !o.driver && !o.drop_last_rows &&
                                         !o.argmin_visible && !o.top_wrap && !o.near_lag && !o.sum_bits));
        const cv::Mat got = svp::disparity(to_mat(l, o.width, o.height), to_mat(r, o.width, o.height), cfg, unsigned(i % 3));
        EXPECT_EQ(differing(got, bref::frame(o, l, r), o.width, o.height), 0);
    }
}

// The arithmetic knobs (sgm.cost_bits, sgm.paths) in the board implementation,
// with and without the board options, against the plain reference.
TEST(BoardReference, ArithmeticKnobsBitExact) {
    std::mt19937 rng(2626);
    for (int i = 0; i < 30; ++i) {
        bref::Options o;
        o.width = uniform(rng, 16, 56);
        o.height = uniform(rng, 10, 40);
        o.window = 3 + 2 * uniform(rng, 0, 3);
        o.disparities = uniform(rng, 5, std::min(o.width, 40));
        o.p1 = uniform(rng, 0, 24);
        o.p2 = uniform(rng, o.p1, 200);
        o.cost_bits = 5 + i % 4;
        o.paths = 1 + unsigned(i % 15);
        const bool board = i % 3 != 0;  // a third with the SPEC arithmetic otherwise (then the SPEC kernel runs)
        o.le = board && (rng() & 1);
        o.stream = board && i % 2 == 0;
        o.total = board && i % 5 < 3;
        o.d_first = board ? uniform(rng, 0, 2) : 0;
        o.d_skip_top = board ? uniform(rng, 0, 2) : 0;
        o.driver = board && i % 4 == 1;
        o.filter_size = 3 + 2 * uniform(rng, 0, 3);
        o.blocks = uniform(rng, 1, 4);
        if (o.driver && o.height - 2 * (o.filter_size / 2) < o.blocks) o.filter_size = 3;
        o.drop_last_rows = board && i % 7 == 2;
        o.argmin_visible = board && i % 4 == 3;
        o.top_wrap = board && i % 2 == 1;  // with every cost_bits: the modulus is 2^cost_bits
        o.near_lag = board && o.d_first >= 1 && i % 3 == 1;
        o.sum_bits = board && i % 5 == 1 ? 8 : 0;  // with cost_bits < 8 too
        SCOPED_TRACE("case " + std::to_string(i) + ": " + describe(o));
        bref::Image l, r;
        make_pair(rng, o.width, o.height, uniform(rng, 0, o.disparities - 1), l, r);
        const svp::SgmConfig cfg = to_config(o);
        ASSERT_NO_THROW(cfg.validate());
        const cv::Mat lm = to_mat(l, o.width, o.height), rm = to_mat(r, o.width, o.height);
        const std::vector<int> want = bref::frame(o, l, r);
        EXPECT_EQ(differing(svp::disparity(lm, rm, cfg, unsigned(i % 3)), want, o.width, o.height), 0);
        // the board implementation itself, also where disparity() runs the SPEC kernel
        EXPECT_EQ(differing(svp::board_disparity(lm, rm, cfg, 1), want, o.width, o.height), 0);
    }
}

// The board implementation with every option at its SPEC value is the SPEC
// kernel, bit for bit (so it inherits test_sgm_reference's checks).
TEST(BoardReference, SpecValuesEqualTheSpecKernel) {
    std::mt19937 rng(77);
    for (int i = 0; i < 12; ++i) {
        svp::SgmConfig cfg;
        cfg.width = uniform(rng, 20, 90);
        cfg.height = uniform(rng, 8, 50);
        cfg.window = 3 + 2 * uniform(rng, 0, 3);
        cfg.disparities = uniform(rng, 1, std::min(cfg.width, 64));
        cfg.p1 = uniform(rng, 0, 30);
        cfg.p2 = uniform(rng, cfg.p1, 255);
        cfg.blocks = uniform(rng, 1, std::min(6, cfg.height));
        if (i % 2) cfg.census_compare = svp::SgmConfig::CensusCompare::Le;
        if (i % 3 == 1) cfg.out_col_shift = uniform(rng, -4, 4);
        bref::Image l, r;
        make_pair(rng, cfg.width, cfg.height, uniform(rng, 0, cfg.disparities - 1), l, r);
        const cv::Mat lm = to_mat(l, cfg.width, cfg.height), rm = to_mat(r, cfg.width, cfg.height);
        ASSERT_FALSE(cfg.board_path());
        EXPECT_EQ(cv::countNonZero(svp::board_disparity(lm, rm, cfg, 1) != svp::sgm_disparity(lm, rm, cfg, 1)), 0)
            << "case " << i;
    }
}

// The authors' driver at 640x480, N = 5, FILTER_SIZE = 9, 7x7 census: sections
// of (480 - 8) / 5 = 94 rows; block k at row 94k reads 94 + 8 = 102 rows; the
// last block stops at 480 - 2r = 474 (worked by hand from the driver's constants).
TEST(BoardReference, DriverGeometryByHand) {
    svp::SgmConfig c;
    c.sections = svp::SgmConfig::Sections::Driver;
    c.drop_last_rows = true;
    EXPECT_EQ(svp::driver_section_rows(c), 94);
    const svp::BlockRows b0 = svp::block_rows(c, 0), b1 = svp::block_rows(c, 1), b4 = svp::block_rows(c, 4);
    EXPECT_EQ(b0.first_row, 0);
    EXPECT_EQ(b0.input.begin, 0);
    EXPECT_EQ(b0.input.end, 102);
    EXPECT_EQ(b0.centres.begin, -3);
    EXPECT_EQ(b0.written.begin, 0);
    EXPECT_EQ(b0.written.end, 99);
    EXPECT_EQ(b1.first_row, 94);
    EXPECT_EQ(b1.written.begin, 91);  // three rows above its first row, overwritten by block 0
    EXPECT_EQ(b4.first_row, 376);
    EXPECT_EQ(b4.input.end, 478);
    EXPECT_EQ(b4.written.end, 474);
    c.blocks = 1;  // one block: (480 - 8) rows of section, all 480 input rows, rows 0..473 written
    EXPECT_EQ(svp::block_rows(c, 0).input.end, 480);
    EXPECT_EQ(svp::block_rows(c, 0).written.end, 474);
}

// What the options do to the output's structure, on a textured pair.
TEST(BoardReference, OutputStructure) {
    std::mt19937 rng(5);
    bref::Image l, r;
    const int w = 120, h = 60;
    make_pair(rng, w, h, 9, l, r);
    svp::SgmConfig c;
    c.width = w;
    c.height = h;
    c.disparities = 32;
    c.edges = svp::SgmConfig::Edges::Stream;
    c.d_first = 1;
    c.d_skip_top = 2;
    c.drop_last_rows = true;
    const cv::Mat d = svp::disparity(to_mat(l, w, h), to_mat(r, w, h), c);
    const int rr = c.radius();
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const int v = d.at<uint8_t>(y, x);
            if (y >= h - 2 * rr || x == 0 || x == w - 1) {
                EXPECT_EQ(v, 0) << x << "," << y;
            }
            else EXPECT_TRUE(v >= 1 && v <= 29) << x << "," << y << ": " << v;  // [d_first, D-3]
        }
    // edge streaming: column c holds centre c - r, so the shift-9 region reads 9
    long nine = 0;
    for (int y = 5; y < h - 2 * rr; ++y)
        for (int x = 20; x < w - 20; ++x) nine += d.at<uint8_t>(y, x) == 9;
    EXPECT_GT(nine, long(0.9 * (h - 2 * rr - 5) * (w - 40)));
}

TEST(BoardReference, BadCombinationsAreRefused) {
    svp::SgmConfig c;
    c.d_first = 50;
    c.d_skip_top = 50;
    EXPECT_THROW(c.validate(), svp::Error);
    svp::SgmConfig d;
    d.sections = svp::SgmConfig::Sections::Driver;
    d.section_overlap = 8;
    EXPECT_THROW(d.validate(), svp::Error);
    svp::SgmConfig e;
    e.filter_size = 8;
    EXPECT_THROW(e.validate(), svp::Error);
    svp::SgmConfig g;
    g.near_lag = true;  // d_first = 0: no d - 1 below the range
    EXPECT_THROW(g.validate(), svp::Error);
    g.d_first = 1;
    EXPECT_NO_THROW(g.validate());
    for (const int bad : {1, 3, 17}) {  // 0 (exact) or 4..16
        svp::SgmConfig s;
        s.sum_bits = bad;
        EXPECT_THROW(s.validate(), svp::Error) << bad;
    }
    svp::SgmConfig s8;
    EXPECT_TRUE(s8.set("sgm.sum_bits", "8"));
    EXPECT_TRUE(s8.board_path());
    EXPECT_NO_THROW(s8.validate());
    svp::SgmConfig f;
    EXPECT_THROW(f.set("sgm.edges", "zero"), svp::Error);
    EXPECT_TRUE(f.set("sgm.shift_scope", "total"));
    EXPECT_TRUE(f.board_path());
}

// sgm.salt = stat (docs/fidelity.md 7.8): a statistical option, so its tests
// check the claims it makes: off by default, the same seed gives the same
// output, its rate is the curve it names, and it changes the output only.
namespace {
svp::SgmConfig salt_config(int w, int h) {
    svp::SgmConfig c;  // the board profile's arithmetic on a small frame
    c.width = w;
    c.height = h;
    c.disparities = 16;
    c.window = 5;
    c.p1 = 4;
    c.p2 = 20;
    c.blocks = 1;
    c.census_compare = svp::SgmConfig::CensusCompare::Le;
    c.edges = svp::SgmConfig::Edges::Stream;
    c.shift_scope = svp::SgmConfig::ShiftScope::Total;
    c.d_first = 1;
    c.d_skip_top = 2;
    c.argmin_visible = true;
    return c;
}
}  // namespace

TEST(BoardSalt, OffByDefaultAndSeeded) {
    EXPECT_EQ(svp::SgmConfig{}.salt, svp::SgmConfig::Salt::Off);
    std::mt19937 rng(19);
    svp::SgmConfig c = salt_config(96, 40);
    bref::Image l, r;
    make_pair(rng, c.width, c.height, 6, l, r);
    const cv::Mat lm = to_mat(l, c.width, c.height), rm = to_mat(r, c.width, c.height);
    const cv::Mat off = svp::board_disparity(lm, rm, c, 1);
    c.salt = svp::SgmConfig::Salt::Stat;
    c.salt_seed = 7;
    const cv::Mat a = svp::board_disparity(lm, rm, c, 1), b = svp::board_disparity(lm, rm, c, 2);
    EXPECT_EQ(cv::countNonZero(a != b), 0) << "same seed, same output";
    c.salt_seed = 8;
    const cv::Mat other = svp::board_disparity(lm, rm, c, 1);
    EXPECT_GT(cv::countNonZero(a != other), 0) << "another seed, other positions";
    // Only the output: every changed pixel holds a range-end value, the rest
    // is the salt-free output (the stored L and M(p) are not touched).
    long changed = 0;
    for (int y = 0; y < c.height; ++y)
        for (int x = 0; x < c.width; ++x) {
            const int v = a.at<uint8_t>(y, x);
            if (v == off.at<uint8_t>(y, x)) continue;
            ++changed;
            EXPECT_TRUE(v <= c.d_first + 1 || v >= c.d_last() - 2) << x << "," << y << ": " << v;
        }
    EXPECT_GT(changed, 0);
}

// A constant pair, worked by hand: where both windows of every searched d lie
// inside the image all costs are 0 and so are L and M(p), both margins are 0,
// and the salt-free output is d_first. Each pixel there must be exactly what
// board_salt draws for (x, y, M = 0, C = 0, C = 0).
TEST(BoardSalt, ConstantPairByHand) {
    svp::SgmConfig c = salt_config(160, 64);
    c.salt = svp::SgmConfig::Salt::Stat;
    c.salt_seed = 3;
    const cv::Mat flat(c.height, c.width, CV_8UC1, cv::Scalar(90));
    const cv::Mat got = svp::board_disparity(flat, flat, c, 1);
    const int r = c.radius();
    long n = 0, salted = 0;
    for (int y = r; y < c.height - r; ++y)
        for (int col = c.d_last() + 2 * r + 1; col < c.width - 1; ++col) {  // centre x = col - r
            const int x = col - r;
            const int want = svp::board_salt(c, x, y, 0, 0, 0);
            EXPECT_EQ(got.at<uint8_t>(y, col), want < 0 ? c.d_first : want) << x << "," << y;
            ++n;
            salted += want >= 0;
        }
    ASSERT_GT(n, 1000);
    EXPECT_GT(salted, 0);
}

// The draws against the curve the option claims: at each margin the share of
// top and of bottom salt over 40,000 pixels within 5 standard deviations of
// board_salt_rate (top) and (1 - top) * bottom; the values in the range's ends.
TEST(BoardSalt, RateFollowsItsCurve) {
    svp::SgmConfig c = salt_config(640, 480);
    c.disparities = 92;
    c.salt = svp::SgmConfig::Salt::Stat;
    for (int margin = -9; margin <= 8; ++margin) {
        EXPECT_GE(svp::board_salt_rate(margin + 1, true), svp::board_salt_rate(margin, true)) << margin;
        EXPECT_GE(svp::board_salt_rate(margin + 1, false), svp::board_salt_rate(margin, false)) << margin;
        // M = margin + 40 and the unsmoothed cost 40 at one end (margin `margin`), 100 above M at the other
        const int m = margin + 40;
        for (int bottom_case = 0; bottom_case < 2; ++bottom_case) {
            const int at = 4 * (m - margin), far = 4 * (m + 60);
            const int c_first = bottom_case ? at : far, c_last = bottom_case ? far : at;
            const double pt = svp::board_salt_rate(bottom_case ? -60 : margin, true);
            const double pb = (1 - pt) * svp::board_salt_rate(bottom_case ? margin : -60, false);
            long top = 0, bottom = 0, n = 0;
            for (int y = 0; y < 200; ++y)
                for (int x = 0; x < 200; ++x, ++n) {
                    const int v = svp::board_salt(c, x, y, m, c_first, c_last);
                    if (v < 0) continue;
                    ASSERT_TRUE(v == 1 || v == 2 || v >= 87) << v;
                    (v >= 87 ? top : bottom)++;
                }
            const double p = bottom_case ? pb : pt, got = double(bottom_case ? bottom : top) / n;
            EXPECT_NEAR(got, p, 5 * std::sqrt(p * (1 - p) / n) + 1e-9) << "margin " << margin << (bottom_case ? " bottom" : " top");
        }
    }
    svp::SgmConfig bad;
    EXPECT_THROW(bad.set("sgm.salt", "random"), svp::Error);
    bad.salt_seed = -1;
    EXPECT_THROW(bad.validate(), svp::Error);
}
