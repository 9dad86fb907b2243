// SPEC 7: the fixed-point remap in its two arithmetics: OpenCV's against
// cv::remap and a plain reading of the formula; the board's against a plain
// reading of its formula, hand-worked taps and the board's own captures
// (reference/fpga/remap/); and the board's 32-bit DDR map word and .bin file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "svp/golden/error.h"
#include "svp/golden/remap.h"

namespace {

int uniform(std::mt19937& rng, int lo, int hi) { return lo + int(rng() % uint32_t(hi - lo + 1)); }
double unit(std::mt19937& rng) { return rng() / 4294967296.0; }  // [0, 1)
float between(std::mt19937& rng, double lo, double hi) { return float(lo + (hi - lo) * unit(rng)); }

cv::Mat noise_image(std::mt19937& rng, int w, int h) {
    cv::Mat m(h, w, CV_8UC1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) m.at<uint8_t>(y, x) = uint8_t(uniform(rng, 0, 255));
    return m;
}

// SPEC 7 read literally: p = source pixel or 0 outside, weights in 1/32.
cv::Mat plain_remap(const cv::Mat& src, const cv::Mat& map1, const cv::Mat& map2) {
    cv::Mat out(map1.rows, map1.cols, CV_8UC1);
    auto p = [&](int x, int y) -> int {
        if (x < 0 || y < 0 || x >= src.cols || y >= src.rows) return 0;
        return src.at<uint8_t>(y, x);
    };
    for (int y = 0; y < map1.rows; ++y)
        for (int x = 0; x < map1.cols; ++x) {
            const int xi = map1.at<cv::Vec2s>(y, x)[0], yi = map1.at<cv::Vec2s>(y, x)[1];
            const int index = map2.at<uint16_t>(y, x);
            const int fx = index % 32, fy = index / 32;
            const int sum = (32 - fx) * (32 - fy) * p(xi, yi) + fx * (32 - fy) * p(xi + 1, yi) +
                            (32 - fx) * fy * p(xi, yi + 1) + fx * fy * p(xi + 1, yi + 1) + 512;
            out.at<uint8_t>(y, x) = uint8_t(sum >> 10);
        }
    return out;
}

// The board's separable formula of SPEC 7 read literally.
cv::Mat plain_board_remap(const cv::Mat& src, const cv::Mat& map1, const cv::Mat& map2) {
    cv::Mat out(map1.rows, map1.cols, CV_8UC1);
    auto p = [&](int x, int y) -> int {
        if (x < 0 || y < 0 || x >= src.cols || y >= src.rows) return 0;
        return src.at<uint8_t>(y, x);
    };
    for (int y = 0; y < map1.rows; ++y)
        for (int x = 0; x < map1.cols; ++x) {
            const int xi = map1.at<cv::Vec2s>(y, x)[0], yi = map1.at<cv::Vec2s>(y, x)[1];
            const int index = map2.at<uint16_t>(y, x);
            const int fx = index % 32, fy = index / 32;
            const int a = ((32 - fx) * p(xi, yi) + fx * p(xi + 1, yi)) / 32;  // non-negative: / is >> 5
            const int b = ((32 - fx) * p(xi, yi + 1) + fx * p(xi + 1, yi + 1)) / 32;
            out.at<uint8_t>(y, x) = uint8_t(((32 - fy) * a + fy * b) / 32);
        }
    return out;
}

cv::Mat opencv_remap(const cv::Mat& src, const svp::FixedMap& m) {
    cv::Mat dst;
    cv::remap(src, dst, m.map1, m.map2, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
    return dst;
}

long differing(const cv::Mat& a, const cv::Mat& b) {
    if (a.size() != b.size() || a.type() != b.type()) return -1;
    cv::Mat ne;
    cv::compare(a, b, ne, cv::CMP_NE);
    return cv::countNonZero(ne);
}

const std::string kBoard = std::string(SVP_SHARED_DIR) + "/reference/board/";

// One hand-worked tap: source position (xi + fx/32, yi + fy/32), expected output.
struct Tap {
    int xi, yi, fx, fy, expected;
};
// A 1 x n map of the taps.
svp::FixedMap tap_map(const Tap* taps, int n) {
    svp::FixedMap m;
    m.map1.create(1, n, CV_16SC2);
    m.map2.create(1, n, CV_16UC1);
    for (int i = 0; i < n; ++i) {
        m.map1.at<cv::Vec2s>(0, i) = cv::Vec2s(int16_t(taps[i].xi), int16_t(taps[i].yi));
        m.map2.at<uint16_t>(0, i) = uint16_t(taps[i].fy * 32 + taps[i].fx);
    }
    return m;
}

}  // namespace

// Random float maps through convertMaps(CV_16SC2), with coordinates inside,
// partly outside (within one pixel of an edge), fully outside and far away.
TEST(Remap, RandomMapsMatchOpenCV) {
    std::mt19937 rng(4242);
    struct Size { int sw, sh, mw, mh; };
    for (Size s : {Size{64, 48, 64, 48}, Size{50, 40, 80, 30}, Size{17, 61, 33, 20}, Size{1, 1, 9, 9}}) {
        SCOPED_TRACE("src " + std::to_string(s.sw) + "x" + std::to_string(s.sh) + " map " +
                     std::to_string(s.mw) + "x" + std::to_string(s.mh));
        const cv::Mat src = noise_image(rng, s.sw, s.sh);
        cv::Mat mapx(s.mh, s.mw, CV_32FC1), mapy(s.mh, s.mw, CV_32FC1);
        long outside = 0, partly = 0;
        for (int y = 0; y < s.mh; ++y)
            for (int x = 0; x < s.mw; ++x) {
                float fx, fy;
                switch (uniform(rng, 0, 9)) {
                    case 0:  // fully outside, left/top
                        fx = between(rng, -1000, -1.01);
                        fy = between(rng, -5, s.sh + 5);
                        ++outside;
                        break;
                    case 1:  // fully outside, right/bottom
                        fx = between(rng, -5, s.sw + 5);
                        fy = between(rng, s.sh + 0.01, s.sh + 1000);
                        ++outside;
                        break;
                    case 2:  // straddling an edge: one or two taps outside
                        fx = uniform(rng, 0, 1) ? between(rng, -1, 0) : between(rng, s.sw - 1, s.sw);
                        fy = uniform(rng, 0, 1) ? between(rng, -1, 0) : between(rng, s.sh - 1, s.sh);
                        ++partly;
                        break;
                    case 3:  // far away (saturates the 16-bit integer part)
                        fx = between(rng, -40000, 40000);
                        fy = between(rng, -40000, 40000);
                        break;
                    case 4:  // exact integers and half-way points
                        fx = float(uniform(rng, -1, s.sw) + 0.5 * uniform(rng, 0, 1));
                        fy = float(uniform(rng, -1, s.sh) + 0.5 * uniform(rng, 0, 1));
                        break;
                    default:
                        fx = between(rng, 0, s.sw - 1);
                        fy = between(rng, 0, s.sh - 1);
                        break;
                }
                mapx.at<float>(y, x) = fx;
                mapy.at<float>(y, x) = fy;
            }
        EXPECT_GT(outside, 0);
        EXPECT_GT(partly, 0);
        cv::Mat m1, m2;
        cv::convertMaps(mapx, mapy, m1, m2, CV_16SC2, false);
        const svp::FixedMap fixed = svp::fixed_from_float(mapx, mapy);
        ASSERT_EQ(differing(fixed.map1.reshape(1), m1.reshape(1)), 0);
        ASSERT_EQ(differing(fixed.map2, m2), 0);

        const cv::Mat got = svp::remap_fixed(src, fixed, svp::RemapArithmetic::opencv);
        EXPECT_EQ(differing(got, opencv_remap(src, fixed)), 0);
        EXPECT_EQ(differing(got, plain_remap(src, m1, m2)), 0);
    }
}

// A real distortion model at 640x480 (fx = 600, k1 = -0.3, k2 = 0.1): with
// the same camera matrix (all inside) and with a wider new camera (f = 400,
// the corners sample outside the image).
TEST(Remap, DistortionModel640x480MatchesOpenCV) {
    std::mt19937 rng(600);
    const cv::Size size(640, 480);
    cv::Mat src = noise_image(rng, size.width, size.height);
    cv::GaussianBlur(src, src, cv::Size(5, 5), 1.0);
    const cv::Mat K = (cv::Mat_<double>(3, 3) << 600, 0, 320, 0, 600, 240, 0, 0, 1);
    const cv::Mat dist = (cv::Mat_<double>(1, 5) << -0.3, 0.1, 0, 0, 0);
    const cv::Mat K_wide = (cv::Mat_<double>(3, 3) << 400, 0, 320, 0, 400, 240, 0, 0, 1);
    for (const cv::Mat& newK : {K, K_wide}) {
        svp::FixedMap m;
        cv::initUndistortRectifyMap(K, dist, cv::Mat::eye(3, 3, CV_64F), newK, size, CV_16SC2, m.map1, m.map2);
        ASSERT_EQ(m.map1.type(), CV_16SC2);
        ASSERT_EQ(m.map2.type(), CV_16UC1);
        const cv::Mat got = svp::remap_fixed(src, m, svp::RemapArithmetic::opencv);
        EXPECT_EQ(differing(got, opencv_remap(src, m)), 0) << "of " << size.area();
        EXPECT_EQ(differing(got, plain_remap(src, m.map1, m.map2)), 0);
        // rows of the output, as one remap block streams them
        std::vector<uint8_t> rows(size_t(100) * size.width);
        svp::remap_rows(src, m, 200, 300, rows.data(), svp::RemapArithmetic::opencv);
        EXPECT_EQ(differing(cv::Mat(100, size.width, CV_8UC1, rows.data()), got.rowRange(200, 300)), 0);
    }
    // the wide case does exercise the border
    svp::FixedMap wide;
    cv::initUndistortRectifyMap(K, dist, cv::Mat::eye(3, 3, CV_64F), K_wide, size, CV_16SC2, wide.map1, wide.map2);
    const cv::Vec2s corner = wide.map1.at<cv::Vec2s>(0, 0);
    EXPECT_TRUE(corner[0] < 0 || corner[1] < 0);
}

// SPEC 7 by hand on a 2x2 source  [10 20]
//                                 [30 40]
TEST(Remap, HandWorked2x2) {
    const cv::Mat src = (cv::Mat_<uint8_t>(2, 2) << 10, 20, 30, 40);
    const Tap taps[] = {
        // (24*16*10 + 8*16*20 + 24*16*30 + 8*16*40) = 23040 = 22.5 * 1024; +512 -> 23 (half rounds up)
        {0, 0, 8, 16, 23},
        // integer position: (32*32*30 + 512) >> 10 = 30
        {0, 1, 0, 0, 30},
        // (1.5, 1.5): only p(1,1) = 40 is inside: (16*16*40 + 512) >> 10 = 10752 >> 10 = 10
        {1, 1, 16, 16, 10},
        // x = -1 + 31/32: p(-1,0) = 0, p(0,0) = 10 with weight 31*32: (9920 + 512) >> 10 = 10
        {-1, 0, 31, 0, 10},
        // fully outside
        {5, -7, 3, 9, 0},
        // (0.5, 0.5): (16*16*(10+20+30+40) + 512) >> 10 = (25600 + 512) >> 10 = 25
        {0, 0, 16, 16, 25},
        // (0 + 1/32, 0): (31*32*10 + 1*32*20 + 512) >> 10 = (9920 + 640 + 512) >> 10 = 10
        {0, 0, 1, 0, 10},
        // (0 + 31/32, 31/32): (1*1*10 + 31*1*20 + 1*31*30 + 31*31*40 + 512) >> 10
        //  = (10 + 620 + 930 + 38440 + 512) >> 10 = 40512 >> 10 = 39
        {0, 0, 31, 31, 39},
    };
    const int n = int(sizeof(taps) / sizeof(taps[0]));
    const svp::FixedMap m = tap_map(taps, n);
    const cv::Mat got = svp::remap_fixed(src, m, svp::RemapArithmetic::opencv);
    const cv::Mat cvout = opencv_remap(src, m);
    for (int i = 0; i < n; ++i) {
        EXPECT_EQ(int(got.at<uint8_t>(0, i)), taps[i].expected) << "tap " << i;
        EXPECT_EQ(int(cvout.at<uint8_t>(0, i)), taps[i].expected) << "cv::remap, tap " << i;
    }
}

// The board's arithmetic by hand on the same 2x2 source [10 20; 30 40]:
// a = ((32-fx) p00 + fx p01) >> 5 on row yi, b on row yi+1, out = ((32-fy) a + fy b) >> 5.
TEST(RemapBoard, HandWorked2x2) {
    const cv::Mat src = (cv::Mat_<uint8_t>(2, 2) << 10, 20, 30, 40);
    const Tap taps[] = {
        // a = (24*10 + 8*20) >> 5 = 400 >> 5 = 12, b = (24*30 + 8*40) >> 5 = 1040 >> 5 = 32,
        // out = (16*12 + 16*32) >> 5 = 704 >> 5 = 22 (OpenCV: 23)
        {0, 0, 8, 16, 22},
        // integer position: a = 30, b = 0 (row 2 is outside), out = 32*30 >> 5 = 30
        {0, 1, 0, 0, 30},
        // (1.5, 1.5): a = 16*40 >> 5 = 20, b = 0, out = 16*20 >> 5 = 10
        {1, 1, 16, 16, 10},
        // x = -1 + 31/32: a = 31*10 >> 5 = 310 >> 5 = 9, out = 32*9 >> 5 = 9 (OpenCV: 10)
        {-1, 0, 31, 0, 9},
        // fully outside
        {5, -7, 3, 9, 0},
        // (0.5, 0.5): a = 480 >> 5 = 15, b = 1120 >> 5 = 35, out = (16*15 + 16*35) >> 5 = 25
        {0, 0, 16, 16, 25},
        // (1/32, 0): a = (31*10 + 20) >> 5 = 330 >> 5 = 10, out = 10
        {0, 0, 1, 0, 10},
        // (31/32, 31/32): a = (10 + 620) >> 5 = 19, b = (30 + 1240) >> 5 = 39,
        // out = (1*19 + 31*39) >> 5 = 1228 >> 5 = 38 (OpenCV: 39)
        {0, 0, 31, 31, 38},
    };
    const int n = int(sizeof(taps) / sizeof(taps[0]));
    const cv::Mat got = svp::remap_fixed(src, tap_map(taps, n), svp::RemapArithmetic::board);
    for (int i = 0; i < n; ++i) EXPECT_EQ(int(got.at<uint8_t>(0, i)), taps[i].expected) << "tap " << i;
}

// Random maps, every kind of position (as RandomMapsMatchOpenCV), against the
// literal formula; rows as one remap block streams them.
TEST(RemapBoard, RandomMapsMatchPlainFormula) {
    std::mt19937 rng(31);
    for (const cv::Size s : {cv::Size(64, 48), cv::Size(17, 61), cv::Size(1, 1)}) {
        const cv::Mat src = noise_image(rng, s.width, s.height);
        const int mw = 53, mh = 29;
        svp::FixedMap m;
        m.map1.create(mh, mw, CV_16SC2);
        m.map2.create(mh, mw, CV_16UC1);
        for (int y = 0; y < mh; ++y)
            for (int x = 0; x < mw; ++x) {
                m.map1.at<cv::Vec2s>(y, x) =
                    cv::Vec2s(int16_t(uniform(rng, -3, s.width + 2)), int16_t(uniform(rng, -3, s.height + 2)));
                m.map2.at<uint16_t>(y, x) = uint16_t(uniform(rng, 0, 1023));
            }
        const cv::Mat got = svp::remap_fixed(src, m, svp::RemapArithmetic::board);
        EXPECT_EQ(differing(got, plain_board_remap(src, m.map1, m.map2)), 0);
        std::vector<uint8_t> rows(size_t(10) * mw);
        svp::remap_rows(src, m, 7, 17, rows.data(), svp::RemapArithmetic::board);
        EXPECT_EQ(differing(cv::Mat(10, mw, CV_8UC1, rows.data()), got.rowRange(7, 17)), 0);
        // the two arithmetics do differ (the board truncates twice)
        EXPECT_GT(differing(got, svp::remap_fixed(src, m, svp::RemapArithmetic::opencv)), 0);
    }
}

TEST(RemapBoard, ArithmeticNames) {
    EXPECT_EQ(svp::remap_arithmetic_from("board"), svp::RemapArithmetic::board);
    EXPECT_EQ(svp::remap_arithmetic_from("opencv"), svp::RemapArithmetic::opencv);
    EXPECT_STREQ(svp::remap_arithmetic_name(svp::RemapArithmetic::opencv), "opencv");
    EXPECT_THROW(svp::remap_arithmetic_from("OpenCV"), svp::Error);
}

// The board's own records: what its two remap_hls IPs read (raw) and wrote
// (rec) through the ELP maps' DDR words, two captures. The board arithmetic
// must equal every pixel; OpenCV's equals about a quarter of them.
TEST(RemapBoard, BoardCapturesBitExact) {
    const std::string cap = std::string(SVP_SHARED_DIR) + "/reference/fpga/remap/";
    if (!std::filesystem::exists(cap + "52fe7f8_raw_iml.png"))
        GTEST_SKIP() << cap << " not found (shared reference folder absent)";
    int checked = 0;
    for (const char* commit : {"52fe7f8", "6c84c44"})
        for (const auto& [side, tag] : {std::pair{"left", "iml"}, std::pair{"right", "imr"}}) {
            SCOPED_TRACE(std::string(commit) + " " + side);
            const cv::Mat raw = cv::imread(cap + commit + "_raw_" + tag + ".png", cv::IMREAD_UNCHANGED);
            const cv::Mat rec = cv::imread(cap + commit + "_rec_" + tag + ".png", cv::IMREAD_UNCHANGED);
            ASSERT_EQ(raw.type(), CV_8UC1);
            ASSERT_EQ(rec.type(), CV_8UC1);
            ASSERT_EQ(raw.size(), cv::Size(640, 480));
            const svp::FixedMap m = svp::load_map(kBoard + "elp640_" + side + "_rmap.bin", 640, 480);
            const cv::Mat board = svp::remap_fixed(raw, m, svp::RemapArithmetic::board);
            const long off = differing(board, rec);
            const long off_cv = differing(svp::remap_fixed(raw, m, svp::RemapArithmetic::opencv), rec);
            std::printf("[ capture  ] %s %s: board arithmetic %ld, opencv %ld of %d pixels differ\n", commit, side, off,
                        off_cv, 640 * 480);
            EXPECT_EQ(off, 0);
            EXPECT_GT(off_cv, 640 * 480 / 2);  // the measured 26 % equal: OpenCV's is not the board's
            EXPECT_EQ(differing(board, plain_board_remap(raw, m.map1, m.map2)), 0);
            ++checked;
        }
    EXPECT_EQ(checked, 4);
}

TEST(MapFile, BinNeedsItsSizeAndExactLength) {
    const std::string path = kBoard + "elp640_left_rmap.bin";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not found (shared reference folder absent)";
    EXPECT_EQ(svp::load_map(path, 640, 480).width(), 640);
    for (const auto& [w, h] : {std::pair{0, 0}, std::pair{640, 479}, std::pair{320, 240}}) {
        try {
            svp::load_map(path, w, h);
            ADD_FAILURE() << w << "x" << h << " accepted";
        } catch (const svp::Error& e) {
            const std::string msg = e.what();
            EXPECT_NE(msg.find(path), std::string::npos) << msg;
            EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
            if (w > 0) {
                EXPECT_NE(msg.find("1228800 bytes"), std::string::npos) << msg;
            }
        }
    }
    EXPECT_THROW(svp::load_map("/nonexistent/map.bin", 640, 480), svp::Error);
}

// Board word: [31:21] y, [20:10] x (unsigned), [9:0] fy*32 + fx.
// 0x07C07F2B = 0000 0111 110|0 0000 0111 11|11 0010 1011
//   y = 000 0011 1110 = 62, x = 000 0001 1111 = 31, index = 11 0010 1011 = 811
//   811 = 25*32 + 11: fy = 25, fx = 11.
TEST(MapWord, HandWorked) {
    int16_t x = -1, y = -1;
    uint16_t idx = 0;
    svp::unpack_map_word(0x07C07F2Bu, x, y, idx);
    EXPECT_EQ(x, 31);
    EXPECT_EQ(y, 62);
    EXPECT_EQ(idx, 811);
    EXPECT_EQ(idx % 32, 11);  // fx
    EXPECT_EQ(idx / 32, 25);  // fy
    EXPECT_EQ(svp::pack_map_word(31, 62, 25 * 32 + 11), 0x07C07F2Bu);
    // extremes of the fields
    EXPECT_EQ(svp::pack_map_word(2047, 2047, 1023), 0xFFFFFFFFu);
    EXPECT_EQ(svp::pack_map_word(0, 0, 0), 0u);
    EXPECT_EQ(svp::pack_map_word(1, 0, 0), 1u << 10);
    EXPECT_EQ(svp::pack_map_word(0, 1, 0), 1u << 21);
    // negative positions clamp to 0 (the field is unsigned)
    EXPECT_EQ(svp::pack_map_word(-5, -1, 3), 3u);
    EXPECT_EQ(svp::pack_map_word(-5, 7, 0), 7u << 21);
    EXPECT_EQ(svp::pack_map_word(9, -300, 1), (9u << 10) | 1u);
}

TEST(MapWord, RoundTripInRange) {
    std::mt19937 rng(2047);
    const int w = 37, h = 23;
    svp::FixedMap m;
    m.map1.create(h, w, CV_16SC2);
    m.map2.create(h, w, CV_16UC1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            m.map1.at<cv::Vec2s>(y, x) = cv::Vec2s(int16_t(uniform(rng, 0, 2047)), int16_t(uniform(rng, 0, 2047)));
            m.map2.at<uint16_t>(y, x) = uint16_t(uniform(rng, 0, 1023));
        }
    const std::vector<uint32_t> words = svp::map_to_ddr(m);
    ASSERT_EQ(words.size(), size_t(w) * h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const cv::Vec2s p = m.map1.at<cv::Vec2s>(y, x);
            const uint32_t want = (uint32_t(p[1]) << 21) | (uint32_t(p[0]) << 10) | m.map2.at<uint16_t>(y, x);
            ASSERT_EQ(words[size_t(y) * w + x], want) << x << "," << y;  // row-major, one word per pixel
        }
    const svp::FixedMap back = svp::map_from_ddr(words.data(), w, h);
    ASSERT_EQ(back.width(), w);
    ASSERT_EQ(back.height(), h);
    EXPECT_EQ(differing(back.map1.reshape(1), m.map1.reshape(1)), 0);
    EXPECT_EQ(differing(back.map2, m.map2), 0);

    // negatives: those coordinates come back as 0, nothing else changes
    svp::FixedMap neg;
    neg.map1 = m.map1.clone();
    neg.map2 = m.map2.clone();
    neg.map1.at<cv::Vec2s>(3, 4) = cv::Vec2s(-2, 100);
    neg.map1.at<cv::Vec2s>(5, 6) = cv::Vec2s(7, -1);
    const std::vector<uint32_t> nw = svp::map_to_ddr(neg);
    const svp::FixedMap nb = svp::map_from_ddr(nw.data(), w, h);
    EXPECT_EQ(nb.map1.at<cv::Vec2s>(3, 4), cv::Vec2s(0, 100));
    EXPECT_EQ(nb.map1.at<cv::Vec2s>(5, 6), cv::Vec2s(7, 0));
    EXPECT_EQ(nb.map2.at<uint16_t>(3, 4), m.map2.at<uint16_t>(3, 4));
    cv::Mat d1 = nb.map1.reshape(1) != neg.map1.reshape(1);  // the two clamped fields
    EXPECT_EQ(cv::countNonZero(d1), 2);
}

// The authors' DDR map file: 640x480 little-endian words.
TEST(MapWord, BoardElpMapFile) {
    const std::string path = kBoard + "elp640_left_rmap.bin";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not found (shared reference folder absent)";
    const int w = 640, h = 480;
    std::ifstream f(path, std::ios::binary);
    std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    ASSERT_EQ(bytes.size(), size_t(w) * h * 4);
    std::vector<uint32_t> words(size_t(w) * h);
    for (size_t i = 0; i < words.size(); ++i)
        words[i] = uint32_t(bytes[4 * i]) | uint32_t(bytes[4 * i + 1]) << 8 | uint32_t(bytes[4 * i + 2]) << 16 |
                   uint32_t(bytes[4 * i + 3]) << 24;
    EXPECT_EQ(words[0], 0x07C07F2Bu);  // the hand-worked word is the file's first

    long mismatched = 0;
    for (uint32_t word : words) {
        int16_t x, y;
        uint16_t idx;
        svp::unpack_map_word(word, x, y, idx);
        if (svp::pack_map_word(x, y, idx) != word) ++mismatched;
    }
    EXPECT_EQ(mismatched, 0);

    // Decoded positions in 1/32 px; second differences along rows.
    const svp::FixedMap m = svp::map_from_ddr(words.data(), w, h);
    auto pos = [&](int x, int y, int c) {
        const cv::Vec2s p = m.map1.at<cv::Vec2s>(y, x);
        const int idx = m.map2.at<uint16_t>(y, x);
        return c == 0 ? p[0] * 32 + idx % 32 : p[1] * 32 + idx / 32;
    };
    long smooth = 0, total = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 1; x + 1 < w; ++x) {
            bool ok = true;
            for (int c = 0; c < 2; ++c)
                ok = ok && std::abs(pos(x - 1, y, c) - 2 * pos(x, y, c) + pos(x + 1, y, c)) <= 1;
            smooth += ok;
            ++total;
        }
    std::printf("%ld of %ld pixels have row second differences <= 1/32 px\n", smooth, total);
    EXPECT_GE(double(smooth), 0.999 * double(total));
}

TEST(MapFile, LoadZedCalibrationMaps) {
    const std::string path = kBoard + "zed_left_calibration.yml";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not found (shared reference folder absent)";
    const svp::FixedMap m = svp::load_map(path);
    EXPECT_EQ(m.width(), 672);
    EXPECT_EQ(m.height(), 376);
    EXPECT_EQ(m.map1.type(), CV_16SC2);
    EXPECT_EQ(m.map2.type(), CV_16UC1);
    double lo, hi;
    cv::minMaxLoc(m.map2, &lo, &hi);
    EXPECT_LE(hi, 1023);
    // the first entries of rmap0 in the file: (51, 28), (51, 28), (52, 28)
    EXPECT_EQ(m.map1.at<cv::Vec2s>(0, 0), cv::Vec2s(51, 28));
    EXPECT_EQ(m.map1.at<cv::Vec2s>(0, 2), cv::Vec2s(52, 28));
}

TEST(MapFile, MissingFileIsAnError) {
    EXPECT_THROW(svp::load_map("/nonexistent/map.yml"), svp::Error);
}
