// A deliberately plain reference of SPEC sections 2-6, written from the SPEC
// text alone: no packing, no SIMD, no shortcuts, and nothing from the code
// under test (svp::*) except that the tests feed both the same pixels.
// Images are std::vector<int>, row-major; everything is computed the long way.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "svp/golden/census.h"
#include "svp/golden/config.h"
#include "svp/golden/scene.h"
#include "svp/golden/sgm.h"
#include "kernel_targets.h"

namespace ref {

struct Image {
    int width = 0, height = 0;
    std::vector<int> pixel;  // row-major, 0..255
    Image() = default;
    Image(int w, int h, int fill = 0) : width(w), height(h), pixel(size_t(w) * h, fill) {}
    int at(int x, int y) const { return pixel[size_t(y) * width + x]; }
    int& at(int x, int y) { return pixel[size_t(y) * width + x]; }
};

// SPEC 2. Bits are kept one per byte (a plain int per bit would need
// hundreds of MB at 640x480 with w = 9; a char holds 0/1 just as plainly).
struct Census {
    int width = 0, height = 0, window = 0, radius = 0, nbits = 0;
    std::vector<char> bits;  // width*height*nbits, bit k of pixel (x,y) at [(y*W+x)*nbits + k]
    bool valid(int x, int y) const {
        return x >= radius && x < width - radius && y >= radius && y < height - radius;
    }
    int bit(int x, int y, int k) const { return bits[(size_t(y) * width + x) * nbits + k]; }
};

// `le`: the board's comparison (a board-arithmetic option, config.h), bit = I(q) <= I(p).
inline Census census(const Image& img, int window, bool le = false) {
    Census c;
    c.width = img.width;
    c.height = img.height;
    c.window = window;
    c.radius = window / 2;
    c.nbits = window * window - 1;
    c.bits.assign(size_t(c.width) * c.height * c.nbits, 0);
    const int r = c.radius;
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            if (!c.valid(x, y)) continue;  // no census code: bits stay 0, never read
            int k = 0;
            for (int dy = -r; dy <= r; ++dy) {
                for (int dx = -r; dx <= r; ++dx) {
                    if (dx == 0 && dy == 0) continue;
                    const int q = img.at(x + dx, y + dy), centre = img.at(x, y);
                    int b = (le ? q <= centre : q < centre) ? 1 : 0;
                    c.bits[(size_t(y) * c.width + x) * c.nbits + k] = char(b);
                    k = k + 1;
                }
            }
        }
    }
    return c;
}

// SPEC 3.
inline int cost(const Census& left, const Census& right, int x, int y, int d) {
    const int cmax = left.window * left.window - 1;
    if (!left.valid(x, y)) return cmax;
    if (x - d < left.radius) return cmax;
    int count = 0;
    for (int k = 0; k < left.nbits; ++k)
        if (left.bit(x, y, k) != right.bit(x - d, y, k)) count = count + 1;
    return count;
}

struct Params {
    int disparities = 92, window = 7, p1 = 8, p2 = 96, blocks = 5;
    // The board-arithmetic options (config.h), read as their descriptions say:
    bool census_le = false;   // census bit I(q) <= I(p)
    int out_col_shift = 0;    // disparity of column x written at column x + shift, 0 where no source
    int section_overlap = 0;  // each block aggregates this many rows above its section first
    // The arithmetic knobs (config.h, README "Arithmetic knobs"), read as written there:
    int cost_bits = 8;        // L <= 2^cost_bits - 1 everywhere SPEC 4 says 255
    bool path[4] = {true, true, true, true};  // the neighbours of SPEC 4, in its order, that S sums
};

// SPEC 6: output rows of block k.
inline int section_first_row(int height, int blocks, int k) {
    return int((long long)k * height / blocks);
}

// SPEC 4-6. Returns the disparity image, row-major.
// `saturated`, when given, counts the entries that hit the cap (255, or
// 2^cost_bits - 1 with that knob).
inline std::vector<int> sgm(const Image& left_img, const Image& right_img, const Params& p,
                            long* saturated = nullptr) {
    const int W = left_img.width, H = left_img.height, D = p.disparities;
    const int cap = (1 << p.cost_bits) - 1;  // 255 in SPEC 4
    const Census left = census(left_img, p.window, p.census_le);
    const Census right = census(right_img, p.window, p.census_le);
    std::vector<int> disparity(size_t(W) * H, 0);

    for (int k = 0; k < p.blocks; ++k) {
        const int out_first = section_first_row(H, p.blocks, k);
        // the aggregation starts section_overlap rows earlier (not above row 0)
        const int first = std::max(0, out_first - p.section_overlap);
        const int last = section_first_row(H, p.blocks, k + 1);  // exclusive
        // One cost vector L(p, .) per pixel of the section.
        std::vector<int> L(size_t(last - first) * W * D, 0);
        auto L_at = [&](int x, int y, int d) -> int& {
            return L[(size_t(y - first) * W + x) * D + d];
        };

        for (int y = first; y < last; ++y) {
            for (int x = 0; x < W; ++x) {
                std::vector<int> S(D, 0);
                const int qx_list[4] = {x - 1, x - 1, x, x + 1};
                const int qy_list[4] = {y, y - 1, y - 1, y - 1};
                for (int n = 0; n < 4; ++n) {
                    if (!p.path[n]) continue;  // not a selected path: no term in S
                    const int qx = qx_list[n], qy = qy_list[n];
                    const bool inside = qx >= 0 && qx < W && qy >= first && qy < last;
                    std::vector<int> Lq(D, cap);  // outside: as if all 255 (the cap)
                    if (inside)
                        for (int d = 0; d < D; ++d) Lq[d] = L_at(qx, qy, d);
                    int M = Lq[0];
                    for (int d = 1; d < D; ++d) M = std::min(M, Lq[d]);
                    for (int d = 0; d < D; ++d) {
                        int t = Lq[d];
                        if (d > 0) t = std::min(t, Lq[d - 1] + p.p1);
                        if (d < D - 1) t = std::min(t, Lq[d + 1] + p.p1);
                        t = std::min(t, M + p.p2);
                        S[d] = S[d] + (t - M);
                    }
                }
                int best_d = 0, best_L = 1 << 30;
                for (int d = 0; d < D; ++d) {
                    int value = cost(left, right, x, y, d) + (S[d] >> 2);
                    if (value > cap) {
                        value = cap;
                        if (saturated) *saturated += 1;
                    }
                    L_at(x, y, d) = value;
                    if (value < best_L) {  // strict: the smallest d wins a tie
                        best_L = value;
                        best_d = d;
                    }
                }
                if (y >= out_first) disparity[size_t(y) * W + x] = left.valid(x, y) ? best_d : 0;
            }
        }
    }
    if (p.out_col_shift != 0) {
        std::vector<int> shifted(size_t(W) * H, 0);
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                const int from = x - p.out_col_shift;
                if (from >= 0 && from < W) shifted[size_t(y) * W + x] = disparity[size_t(y) * W + from];
            }
        disparity = shifted;
    }
    return disparity;
}

// ---- deterministic test inputs (own mapping from mt19937 to ranges) ----

inline int uniform(std::mt19937& rng, int lo, int hi) {  // inclusive
    return lo + int(rng() % uint32_t(hi - lo + 1));
}

inline Image noise(std::mt19937& rng, int w, int h, int levels = 256) {
    Image img(w, h);
    for (int& v : img.pixel) v = uniform(rng, 0, levels - 1);
    return img;
}

// Box blur with a (2*rad+1)^2 window, edges clamped: textured but correlated.
inline Image smooth(const Image& in, int rad) {
    Image out(in.width, in.height);
    for (int y = 0; y < in.height; ++y)
        for (int x = 0; x < in.width; ++x) {
            int sum = 0, n = 0;
            for (int dy = -rad; dy <= rad; ++dy)
                for (int dx = -rad; dx <= rad; ++dx) {
                    int xx = std::clamp(x + dx, 0, in.width - 1);
                    int yy = std::clamp(y + dy, 0, in.height - 1);
                    sum += in.at(xx, yy);
                    n += 1;
                }
            out.at(x, y) = (sum + n / 2) / n;
        }
    return out;
}

// right(x, y) = left(x + shift(x, y), y); columns without a source get noise.
// shift_left / shift_right apply left / right of column `split`.
inline Image shifted(std::mt19937& rng, const Image& left, int shift_left, int shift_right, int split,
                     int jitter = 0) {
    Image right(left.width, left.height);
    for (int y = 0; y < left.height; ++y)
        for (int x = 0; x < left.width; ++x) {
            int s = x < split ? shift_left : shift_right;
            int sx = x + s;
            int v = sx >= 0 && sx < left.width ? left.at(sx, y) : uniform(rng, 0, 255);
            if (jitter > 0) v = std::clamp(v + uniform(rng, -jitter, jitter), 0, 255);
            right.at(x, y) = v;
        }
    return right;
}

}  // namespace ref

namespace {

cv::Mat to_mat(const ref::Image& img) {
    cv::Mat m(img.height, img.width, CV_8UC1);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) m.at<uint8_t>(y, x) = uint8_t(img.at(x, y));
    return m;
}

svp::SgmConfig to_config(const ref::Params& p, int w, int h) {
    svp::SgmConfig c;
    c.census_compare = p.census_le ? svp::SgmConfig::CensusCompare::Le : svp::SgmConfig::CensusCompare::Lt;
    c.out_col_shift = p.out_col_shift;
    c.section_overlap = p.section_overlap;
    c.width = w;
    c.height = h;
    c.disparities = p.disparities;
    c.window = p.window;
    c.p1 = p.p1;
    c.p2 = p.p2;
    c.blocks = p.blocks;
    c.cost_bits = p.cost_bits;
    c.paths = 0;
    for (int n = 0; n < 4; ++n)
        if (p.path[n]) c.paths |= 1u << n;
    return c;
}

std::string path_names(const ref::Params& p) {
    const char* names[4] = {"l", "tl", "t", "tr"};
    std::string s;
    for (int n = 0; n < 4; ++n)
        if (p.path[n]) s += (s.empty() ? "" : "+") + std::string(names[n]);
    return s;
}

std::string describe(const ref::Params& p, int w, int h, const std::string& kind) {
    std::ostringstream s;
    s << w << "x" << h << " " << kind << " D=" << p.disparities << " w=" << p.window << " P1=" << p.p1
      << " P2=" << p.p2 << " N=" << p.blocks;
    if (p.cost_bits != 8) s << " bits=" << p.cost_bits;
    if (path_names(p) != "l+tl+t+tr") s << " paths=" << path_names(p);
    return s.str();
}

// Number of differing pixels; the first few are reported.
long compare(const cv::Mat& fast, const std::vector<int>& expected, int w, int h) {
    long bad = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            int got = fast.at<uint8_t>(y, x), want = expected[size_t(y) * w + x];
            if (got != want && ++bad <= 5)
                ADD_FAILURE() << "pixel (" << x << ", " << y << "): sgm_disparity " << got
                              << ", reference " << want;
        }
    return bad;
}

}  // namespace

// Every test runs once per kernel target this CPU executes (kernel_targets.h).
class SgmReference : public svp::test::KernelTarget {};
SVP_FOR_EACH_KERNEL_TARGET(SgmReference);

// SPEC 2: the census codes of svp::census_transform against the plain bits.
TEST_P(SgmReference, CensusMatchesPlainBits) {
    std::mt19937 rng(12345);
    for (int window : {3, 5, 7, 9}) {
        for (int levels : {256, 3}) {  // 3 levels: many equal neighbours (strict <)
            const int w = ref::uniform(rng, 12, 40), h = ref::uniform(rng, 10, 30);
            const ref::Image img = ref::noise(rng, w, h, levels);
            const ref::Census want = ref::census(img, window);
            const svp::CensusImage got = svp::census_transform(to_mat(img), window);
            SCOPED_TRACE("window " + std::to_string(window) + " levels " + std::to_string(levels));
            ASSERT_EQ(got.width, w);
            ASSERT_EQ(got.height, h);
            long bad = 0;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    EXPECT_EQ(got.valid(x, y), want.valid(x, y)) << x << "," << y;
                    if (!want.valid(x, y)) continue;
                    for (int k = 0; k < want.nbits; ++k) {
                        const svp::CensusCode& c = got.at(x, y);
                        int b = k < 64 ? int((c.lo >> k) & 1) : int((c.hi >> (k - 64)) & 1);
                        if (b != want.bit(x, y, k)) ++bad;
                    }
                    // nothing beyond bit w*w-2
                    const svp::CensusCode& c = got.at(x, y);
                    if (want.nbits < 64) {
                        EXPECT_EQ(c.lo >> want.nbits, 0u);
                    }
                    EXPECT_EQ(want.nbits <= 64 ? c.hi : c.hi >> (want.nbits - 64), 0u);
                }
            EXPECT_EQ(bad, 0);
        }
    }
}

// SPEC 3-6 against sgm_disparity on ~50 random cases.
TEST_P(SgmReference, RandomCasesBitExact) {
    std::mt19937 rng(20240613);
    const int windows[4] = {3, 5, 7, 9};
    const char* kinds[4] = {"noise", "smooth+shift", "two-shifts+jitter", "3-level noise"};
    const int cases = 50;
    long total_pixels = 0;
    for (int i = 0; i < cases; ++i) {
        const int w = ref::uniform(rng, 20, 80);
        const int h = ref::uniform(rng, 4, 60);
        ref::Params p;
        p.window = windows[ref::uniform(rng, 0, 3)];
        switch (i % 4) {
            case 0: p.disparities = 1 + (i % 8 == 0 ? 0 : ref::uniform(rng, 0, 3)); break;
            case 1: p.disparities = std::min(w, 256); break;
            case 2: p.disparities = ref::uniform(rng, 1, std::min(w, 256)); break;
            default: p.disparities = ref::uniform(rng, 1, std::min(w, 24)); break;
        }
        switch (i % 6) {
            case 0: p.p1 = 0; p.p2 = 0; break;
            case 1: p.p1 = 255; p.p2 = 255; break;
            case 2: p.p1 = 0; p.p2 = 255; break;
            case 3: p.p1 = p.p2 = ref::uniform(rng, 0, 255); break;
            case 4: p.p1 = ref::uniform(rng, 0, 20); p.p2 = ref::uniform(rng, p.p1, 120); break;
            default: p.p1 = ref::uniform(rng, 0, 255); p.p2 = ref::uniform(rng, p.p1, 255); break;
        }
        p.blocks = ref::uniform(rng, 1, std::min(8, h));

        const int kind = (i / 2) % 4;
        ref::Image left, right;
        if (kind == 0) {
            left = ref::noise(rng, w, h);
            right = ref::noise(rng, w, h);
        } else if (kind == 1) {
            left = ref::smooth(ref::noise(rng, w, h), 1);
            const int s = ref::uniform(rng, 0, std::max(0, std::min(p.disparities - 1, 20)));
            right = ref::shifted(rng, left, s, s, w);
        } else if (kind == 2) {
            left = ref::smooth(ref::noise(rng, w, h), 2);
            const int s0 = ref::uniform(rng, 0, 12), s1 = ref::uniform(rng, 0, 12);
            right = ref::shifted(rng, left, s0, s1, ref::uniform(rng, 0, w), 2);
        } else {
            left = ref::noise(rng, w, h, 3);
            right = ref::shifted(rng, left, 2, 2, w);
            for (int j = 0; j < w; ++j) right.pixel[ref::uniform(rng, 0, w * h - 1)] = ref::uniform(rng, 0, 2);
        }

        const std::string what = describe(p, w, h, kinds[kind]);
        SCOPED_TRACE("case " + std::to_string(i) + ": " + what);
        const cv::Mat lm = to_mat(left), rm = to_mat(right);
        const svp::SgmConfig cfg = to_config(p, w, h);
        ASSERT_NO_THROW(cfg.validate());
        const std::vector<int> want = ref::sgm(left, right, p);
        const unsigned threads = unsigned(i % 3);  // 0 = all cores, 1, 2
        const cv::Mat got = svp::sgm_disparity(lm, rm, cfg, threads);
        ASSERT_EQ(got.type(), CV_8UC1);
        ASSERT_EQ(got.cols, w);
        ASSERT_EQ(got.rows, h);
        EXPECT_EQ(compare(got, want, w, h), 0);

        // Each block alone (what one SGM block computes) gives its rows.
        if (i % 5 == 0) {
            for (int k = 0; k < p.blocks; ++k) {
                const svp::RowRange rows = svp::section_rows(h, p.blocks, k);
                ASSERT_EQ(rows.begin, ref::section_first_row(h, p.blocks, k));
                ASSERT_EQ(rows.end, ref::section_first_row(h, p.blocks, k + 1));
                std::vector<uint8_t> buf(size_t(rows.size()) * w + 1, 0xAB);
                svp::sgm_block(lm, rm, cfg, k, buf.data());
                EXPECT_EQ(buf.back(), 0xAB) << "sgm_block wrote past its rows";
                long bad = 0;
                for (int y = rows.begin; y < rows.end; ++y)
                    for (int x = 0; x < w; ++x)
                        if (buf[size_t(y - rows.begin) * w + x] != want[size_t(y) * w + x]) ++bad;
                EXPECT_EQ(bad, 0) << "block " << k;
            }
        }
        total_pixels += long(w) * h;
    }
    EXPECT_GT(total_pixels, 0);
}

// Upper edges: D = 256 with w = 9 (80-bit codes, CMAX 80, saturation at 255).
TEST_P(SgmReference, D256Window9) {
    std::mt19937 rng(7);
    const int w = 290, h = 14;
    ref::Params p;
    p.disparities = 256;
    p.window = 9;
    p.p1 = 40;
    p.p2 = 255;
    p.blocks = 2;
    ref::Image left = ref::smooth(ref::noise(rng, w, h), 1);
    ref::Image right = ref::shifted(rng, left, 200, 30, 240);
    const std::vector<int> want = ref::sgm(left, right, p);
    const cv::Mat got = svp::sgm_disparity(to_mat(left), to_mat(right), to_config(p, w, h));
    EXPECT_EQ(compare(got, want, w, h), 0);
    // the test means something: large disparities do occur
    int maxd = 0;
    for (int v : want) maxd = std::max(maxd, v);
    EXPECT_GE(maxd, 150);
}

// The SPEC defaults at 640x480 (D = 92, w = 7, P1 = 8, P2 = 96, N = 5).
// The plain reference at this size takes ~2 s, so it is computed once and
// every target is forced in turn in this one test; a failure names the target.
TEST(SgmReferenceEveryTarget, Default640x480) {
    std::mt19937 rng(640480);
    const int w = 640, h = 480;
    ref::Params p;  // defaults
    ref::Image left = ref::smooth(ref::noise(rng, w, h), 1);
    // a disparity that changes with the row band: 5, 40, 85
    ref::Image right(w, h);
    for (int y = 0; y < h; ++y) {
        const int s = y < 160 ? 5 : y < 320 ? 40 : 85;
        for (int x = 0; x < w; ++x)
            right.at(x, y) = x + s < w ? left.at(x + s, y) : ref::uniform(rng, 0, 255);
    }
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<int> want = ref::sgm(left, right, p);
    const auto t1 = std::chrono::steady_clock::now();
    std::printf("reference %.2f s\n", std::chrono::duration<double>(t1 - t0).count());
    const std::vector<int64_t> targets = svp::test::runnable_kernel_targets();
    ASSERT_FALSE(targets.empty());
    for (int64_t target : targets) {
        hwy::SetSupportedTargetsForTest(target);
        ASSERT_EQ(svp::kernel::dispatched_target(), target);
        SCOPED_TRACE(std::string("target ") + svp::kernel::target_name(target));
        const auto t2 = std::chrono::steady_clock::now();
        const cv::Mat got = svp::sgm_disparity(to_mat(left), to_mat(right), to_config(p, w, h));
        const auto t3 = std::chrono::steady_clock::now();
        EXPECT_EQ(compare(got, want, w, h), 0);
        std::printf("%s: sgm_disparity %.3f s\n", svp::kernel::target_name(target),
                    std::chrono::duration<double>(t3 - t2).count());
    }
    hwy::SetSupportedTargetsForTest(0);
    // the right disparities dominate each band
    long right_d = 0;
    for (int y = 10; y < h - 10; ++y)
        for (int x = 100; x < w - 10; ++x) {
            const int s = y < 160 ? 5 : y < 320 ? 40 : 85;
            if (want[size_t(y) * w + x] == s) ++right_d;
        }
    EXPECT_GT(right_d, long(0.95 * (h - 20) * (w - 110)));
}

// The 255 cap of L matters only when capped entries feed a neighbour whose
// M + P2 exceeds 255: boundaries between regions of different disparity on
// sharp texture with w = 9 and large penalties.
TEST_P(SgmReference, SaturationAtDisparityBoundaries) {
    std::mt19937 rng(255);
    const int w = 72, h = 40;
    long saturated_total = 0, cases_saturating = 0;
    for (int round = 0; round < 4; ++round) {
        const ref::Image left = ref::noise(rng, w, h);
        const int s0 = ref::uniform(rng, 0, 8), s1 = ref::uniform(rng, 9, 23);
        ref::Image right(w, h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const int s = (y < h / 2) == (x < w / 2) ? s0 : s1;  // four quadrants
                right.at(x, y) = x + s < w ? left.at(x + s, y) : ref::uniform(rng, 0, 255);
            }
        for (int p1 : {255, 120, 60, 0}) {
            for (int p2 : {255, 180}) {
                ref::Params p;
                p.disparities = 24;
                p.window = round % 2 ? 9 : 7;
                p.p1 = std::min(p1, p2);
                p.p2 = p2;
                p.blocks = 1 + round;
                SCOPED_TRACE("round " + std::to_string(round) + ": " + describe(p, w, h, "quadrants"));
                long saturated = 0;
                const std::vector<int> want = ref::sgm(left, right, p, &saturated);
                saturated_total += saturated;
                cases_saturating += saturated > 0;
                const cv::Mat got = svp::sgm_disparity(to_mat(left), to_mat(right), to_config(p, w, h));
                EXPECT_EQ(compare(got, want, w, h), 0);
            }
        }
    }
    // the cap is exercised (a reference without it fails this test)
    EXPECT_GT(saturated_total, 10000);
    EXPECT_GE(cases_saturating, 8);
    std::printf("%ld of 32 cases reach the 255 cap, %ld entries in all\n", cases_saturating, saturated_total);
}

// The board-arithmetic options (census_compare = le, out_col_shift,
// section_overlap), alone and together, against the plain reference with the
// options read as config.h describes them.
TEST_P(SgmReference, BoardOptionsBitExact) {
    std::mt19937 rng(1010);
    for (int i = 0; i < 24; ++i) {
        const int w = ref::uniform(rng, 24, 70), h = ref::uniform(rng, 8, 40);
        ref::Params p;
        p.window = 3 + 2 * ref::uniform(rng, 0, 3);
        p.disparities = ref::uniform(rng, 1, std::min(w, 40));
        p.p1 = ref::uniform(rng, 0, 30);
        p.p2 = ref::uniform(rng, p.p1, 200);
        p.blocks = ref::uniform(rng, 1, std::min(6, h));
        p.census_le = i % 2 == 1 || i % 7 == 0;
        switch (i % 4) {
            case 0: p.out_col_shift = 0; break;
            case 1: p.out_col_shift = p.window / 2; break;  // the board's
            case 2: p.out_col_shift = ref::uniform(rng, -8, 8); break;
            default: p.out_col_shift = ref::uniform(rng, -std::min(64, w + 2), std::min(64, w + 2)); break;  // some >= W: all 0
        }
        switch ((i / 4) % 3) {
            case 0: p.section_overlap = 0; break;
            case 1: p.section_overlap = ref::uniform(rng, 1, std::min(12, h)); break;
            default: p.section_overlap = h; break;  // the largest allowed: back to row 0 for every block
        }
        // 3 grey levels make equal neighbours common, so < and <= differ
        ref::Image left = i % 3 == 0 ? ref::noise(rng, w, h, 3) : ref::smooth(ref::noise(rng, w, h), 1);
        ref::Image right = ref::shifted(rng, left, ref::uniform(rng, 0, std::min(p.disparities - 1, 9)),
                                        ref::uniform(rng, 0, std::min(p.disparities - 1, 9)), ref::uniform(rng, 0, w), 1);
        std::ostringstream what;
        what << describe(p, w, h, "options") << " le=" << p.census_le << " shift=" << p.out_col_shift
             << " overlap=" << p.section_overlap;
        SCOPED_TRACE("case " + std::to_string(i) + ": " + what.str());
        const svp::SgmConfig cfg = to_config(p, w, h);
        ASSERT_NO_THROW(cfg.validate());
        const std::vector<int> want = ref::sgm(left, right, p);
        EXPECT_EQ(compare(svp::sgm_disparity(to_mat(left), to_mat(right), cfg, unsigned(i % 3)), want, w, h), 0);
    }
    // the options matter on these inputs: each alone changes the output
    std::mt19937 rng2(3);
    const int w = 60, h = 30;
    const ref::Image left = ref::noise(rng2, w, h, 3), right = ref::shifted(rng2, left, 3, 3, w, 1);
    ref::Params base;
    base.disparities = 16;
    base.blocks = 3;
    const std::vector<int> plain = ref::sgm(left, right, base);
    ref::Params le = base, shift = base, overlap = base;
    le.census_le = true;
    shift.out_col_shift = 3;
    overlap.section_overlap = 8;
    EXPECT_NE(ref::sgm(left, right, le), plain);
    EXPECT_NE(ref::sgm(left, right, shift), plain);
    EXPECT_NE(ref::sgm(left, right, overlap), plain);
}

// The right image's codes in the kernel's mirrored byte planes (column x at
// index W-1-x), against the plain bits, with the pads 0.
TEST_P(SgmReference, MirroredCensusPlanesMatchPlainBits) {
    std::mt19937 rng(4321);
    for (int window : {3, 5, 7, 9}) {
        const int w = ref::uniform(rng, 20, 150), h = ref::uniform(rng, 10, 20);
        const ref::Image img = ref::noise(rng, w, h, window == 5 ? 3 : 256);
        const ref::Census want = ref::census(img, window);
        const cv::Mat m = to_mat(img);
        for (bool mirrored : {false, true}) {
            SCOPED_TRACE("window " + std::to_string(window) + (mirrored ? " mirrored" : ""));
            svp::kernel::CensusPlanes planes;
            svp::kernel::census_planes(m.ptr<uint8_t>(), m.step, w, h, window, 1, h - 1, mirrored, planes);
            ASSERT_EQ(planes.planes, (window * window - 1 + 7) / 8);
            long bad = 0, pad = 0;
            for (int y = 1; y < h - 1; ++y)
                for (int j = 0; j < planes.planes; ++j) {
                    const uint8_t* row = planes.plane(y, j);
                    for (int x = 0; x < w; ++x) {
                        const int byte = row[mirrored ? w - 1 - x : x];
                        for (int b = 0; b < 8; ++b) {
                            const int k = 8 * j + b;
                            const int expect = k < want.nbits && want.valid(x, y) ? want.bit(x, y, k) : 0;
                            bad += ((byte >> b) & 1) != expect;
                        }
                    }
                    for (size_t i = size_t(w); i < planes.pitch; ++i) pad += row[i] != 0;
                }
            EXPECT_EQ(bad, 0);
            EXPECT_EQ(pad, 0);
        }
    }
}

// S >> 2 in 8-bit lanes (the kernel's QuarterSum, proof in sgm_kernel.cpp)
// against (a + b + c + e) >> 2: every (a, b) pair with (c, e) over values
// that cover every residue mod 4 at the low, middle and top of the range,
// then random quadruples.
TEST_P(SgmReference, QuarterSumExact) {
    const int cs[] = {0, 1, 2, 3, 126, 127, 128, 129, 252, 253, 254, 255};
    const size_t exhaustive = size_t(12 * 12) << 16, random = size_t(1) << 18;
    std::vector<uint8_t> a(exhaustive + random), b(a.size()), c(a.size()), e(a.size());
    size_t n = 0;
    for (int x : cs)
        for (int z : cs)
            for (int u = 0; u < 256; ++u)
                for (int v = 0; v < 256; ++v, ++n) {
                    a[n] = uint8_t(u);
                    b[n] = uint8_t(v);
                    c[n] = uint8_t(x);
                    e[n] = uint8_t(z);
                }
    std::mt19937 rng(44);
    for (; n < a.size(); ++n) {
        const uint32_t word = rng();
        a[n] = uint8_t(word);
        b[n] = uint8_t(word >> 8);
        c[n] = uint8_t(word >> 16);
        e[n] = uint8_t(word >> 24);
    }
    ASSERT_EQ(a.size() % 64, 0u);  // whole vectors on every target: no scalar tail
    std::vector<uint8_t> got(a.size());
    svp::kernel::quarter_sum(a.data(), b.data(), c.data(), e.data(), a.size(), got.data());
    long bad = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        const int want = (a[i] + b[i] + c[i] + e[i]) >> 2;
        if (got[i] != want && ++bad <= 5)
            ADD_FAILURE() << int(a[i]) << "+" << int(b[i]) << "+" << int(c[i]) << "+" << int(e[i]) << ": " << int(got[i])
                          << ", want " << want;
    }
    EXPECT_EQ(bad, 0);
}

// The arithmetic knobs (sgm.cost_bits, sgm.paths) against the plain reference
// with the knobs read as config.h / the README define them: every non-empty
// set of paths, every width 5..8, on random small images of every kind.
TEST_P(SgmReference, ArithmeticKnobsBitExact) {
    std::mt19937 rng(1313);
    long saturated_total = 0, low_bits_cases = 0;
    for (int i = 0; i < 45; ++i) {
        const int w = ref::uniform(rng, 20, 70), h = ref::uniform(rng, 6, 40);
        ref::Params p;
        p.window = 3 + 2 * ref::uniform(rng, 0, 3);
        p.disparities = ref::uniform(rng, 1, std::min(w, i % 3 == 0 ? 80 : 40));
        p.p1 = ref::uniform(rng, 0, 30);
        p.p2 = ref::uniform(rng, p.p1, i % 4 == 0 ? 255 : 100);
        p.blocks = ref::uniform(rng, 1, std::min(5, h));
        p.cost_bits = 5 + i % 4;
        const unsigned set = 1 + unsigned(i % 15);  // every non-empty subset, three times
        for (int n = 0; n < 4; ++n) p.path[n] = (set >> n) & 1;
        ref::Image left, right;
        if (i % 3 == 0) {
            left = ref::noise(rng, w, h);
            right = ref::noise(rng, w, h);
        } else {
            left = ref::smooth(ref::noise(rng, w, h), 1 + i % 2);
            // one draw a statement: the order of a call's arguments is unspecified (g++ and
            // clang differ), and the cases must be the same in every build
            const int d0 = ref::uniform(rng, 0, std::min(p.disparities - 1, 12));
            const int d1 = ref::uniform(rng, 0, std::min(p.disparities - 1, 12));
            const int x_split = ref::uniform(rng, 0, w);
            right = ref::shifted(rng, left, d0, d1, x_split, i % 3);
        }
        SCOPED_TRACE("case " + std::to_string(i) + ": " + describe(p, w, h, "knobs"));
        const svp::SgmConfig cfg = to_config(p, w, h);
        ASSERT_NO_THROW(cfg.validate());
        long saturated = 0;
        const std::vector<int> want = ref::sgm(left, right, p, &saturated);
        saturated_total += saturated;
        low_bits_cases += p.cost_bits < 8 && saturated > 0;
        EXPECT_EQ(compare(svp::sgm_disparity(to_mat(left), to_mat(right), cfg, unsigned(i % 3)), want, w, h), 0);
        // one SGM block alone gives its rows too
        if (i % 7 == 0) {
            const int k = p.blocks - 1;
            const svp::RowRange rows = svp::section_rows(h, p.blocks, k);
            std::vector<uint8_t> buf(size_t(rows.size()) * w, 0xAB);
            svp::sgm_block(to_mat(left), to_mat(right), cfg, k, buf.data());
            long bad = 0;
            for (int y = rows.begin; y < rows.end; ++y)
                for (int x = 0; x < w; ++x) bad += buf[size_t(y - rows.begin) * w + x] != want[size_t(y) * w + x];
            EXPECT_EQ(bad, 0) << "block " << k;
        }
    }
    // the narrow caps are really reached (a kernel that forgot to clamp fails)
    std::printf("%ld of 34 cases below 8 bits reach their cap, %ld entries in all\n", low_bits_cases, saturated_total);
    EXPECT_GE(low_bits_cases, 10);  // 11 with this seed, in g++ and clang builds alike
    EXPECT_GT(saturated_total, 10000);
    // and the knobs change the output on these inputs: each alone
    std::mt19937 rng2(8);
    const int w = 60, h = 30;
    const ref::Image left = ref::smooth(ref::noise(rng2, w, h), 1), right = ref::shifted(rng2, left, 4, 9, 30, 2);
    ref::Params base;
    base.disparities = 24;
    base.blocks = 2;
    const std::vector<int> plain = ref::sgm(left, right, base);
    ref::Params bits = base, paths = base;
    bits.cost_bits = 5;
    paths.path[0] = false;
    EXPECT_NE(ref::sgm(left, right, bits), plain);
    EXPECT_NE(ref::sgm(left, right, paths), plain);
}

// The knobs on the built-in scene at 640x480 (SPEC defaults otherwise), every
// target forced in turn for each configuration. One test per configuration,
// so CTest spreads them over the cores: as one test they took ~100 s under
// ASan and could be the suite's last test, running alone.
struct ArithmeticKnobs {
    int bits;
    unsigned paths;  // bit n: path n on
};

class SgmReferenceKnobs : public ::testing::TestWithParam<ArithmeticKnobs> {};

TEST_P(SgmReferenceKnobs, BuiltinSceneEveryTarget) {
    const svp::Scene scene = svp::make_scene(svp::builtin_scene_options(640, 480, 92));
    ref::Image left(640, 480), right(640, 480);
    for (int y = 0; y < 480; ++y)
        for (int x = 0; x < 640; ++x) {
            left.at(x, y) = scene.left.at<uint8_t>(y, x);
            right.at(x, y) = scene.right.at<uint8_t>(y, x);
        }
    const ArithmeticKnobs k = GetParam();
    ref::Params p;  // SPEC defaults
    p.cost_bits = k.bits;
    for (int n = 0; n < 4; ++n) p.path[n] = (k.paths >> n) & 1;
    const std::vector<int> want = ref::sgm(left, right, p);
    for (int64_t target : svp::test::runnable_kernel_targets()) {
        hwy::SetSupportedTargetsForTest(target);
        ASSERT_EQ(svp::kernel::dispatched_target(), target);
        SCOPED_TRACE(describe(p, 640, 480, "built-in scene") + std::string(", target ") +
                     svp::kernel::target_name(target));
        EXPECT_EQ(compare(svp::sgm_disparity(scene.left, scene.right, to_config(p, 640, 480)), want, 640, 480), 0);
    }
    hwy::SetSupportedTargetsForTest(0);
}

// (the names start with "Sgm": scripts/sanitize.sh's TSAN_TESTS runs them under TSan too)
INSTANTIATE_TEST_SUITE_P(SgmKnobs, SgmReferenceKnobs,
                         ::testing::Values(ArithmeticKnobs{6, 0xF}, ArithmeticKnobs{5, 0x5}, ArithmeticKnobs{8, 0x1},
                                           ArithmeticKnobs{7, 0xE}),
                         [](const ::testing::TestParamInfo<ArithmeticKnobs>& i) {
                             return "bits" + std::to_string(i.param.bits) + "_paths" + std::to_string(i.param.paths);
                         });
