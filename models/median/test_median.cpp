// The median filter's function against OpenCV's cv::medianBlur (an independent
// implementation; same replicated border for 8-bit images), bit for bit.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include "median/median.h"

namespace {

cv::Mat filtered(const cv::Mat& in, int window) {
    cv::Mat out(in.size(), CV_8UC1);
    svp::median_frame(in.data, in.cols, in.rows, window, out.data);
    return out;
}

TEST(MedianGolden, EqualsCvMedianBlurOnNoise) {
    cv::RNG rng(22);
    for (int window : {3, 5})
        for (cv::Size s : {cv::Size(5, 5), cv::Size(17, 9), cv::Size(64, 48)}) {
            cv::Mat in(s, CV_8UC1);
            rng.fill(in, cv::RNG::UNIFORM, 0, 256);
            cv::Mat ref;
            cv::medianBlur(in, ref, window);
            EXPECT_EQ(cv::countNonZero(filtered(in, window) != ref), 0) << window << "x" << window << " on " << s;
        }
}

TEST(MedianGolden, EqualsCvMedianBlurOnDisparityLikeFrame) {
    // a few flat planes with salt-and-pepper outliers, what SGM leaves in texture-poor areas
    cv::Mat in(40, 60, CV_8UC1, cv::Scalar(20));
    in(cv::Rect(10, 5, 30, 20)).setTo(45);
    cv::RNG rng(7);
    for (int i = 0; i < 150; ++i) in.at<uint8_t>(rng.uniform(0, 40), rng.uniform(0, 60)) = uint8_t(rng.uniform(0, 2) ? 0 : 63);
    for (int window : {3, 5}) {
        cv::Mat ref;
        cv::medianBlur(in, ref, window);
        EXPECT_EQ(cv::countNonZero(filtered(in, window) != ref), 0) << window;
    }
}

TEST(MedianGolden, HandWorkedCorner) {
    // 3x3 of 1..9 row-major: the corner (0,0) window with replicate is
    // {1,1,2, 1,1,2, 4,4,5} -> sorted 1,1,1,1,2,2,4,4,5 -> median 2; the centre's is 5
    const uint8_t in[9] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
    uint8_t out[9];
    svp::median_frame(in, 3, 3, 3, out);
    EXPECT_EQ(out[0], 2);
    EXPECT_EQ(out[4], 5);
}

TEST(MedianGolden, RowsAreTheFrameSlice) {
    cv::Mat in(30, 20, CV_8UC1);
    cv::RNG(3).fill(in, cv::RNG::UNIFORM, 0, 64);
    const cv::Mat whole = filtered(in, 5);
    cv::Mat part(10, 20, CV_8UC1);
    svp::median_rows(in.data, 20, 30, 5, 12, 22, part.data);
    EXPECT_EQ(cv::countNonZero(part != whole.rowRange(12, 22)), 0);
}

}  // namespace
