#pragma once
// The board remap IP's arithmetic (SPEC 7) written plainly for the tests,
// independent of the model's code (models/golden/src/remap.cpp): separable
// bilinear, 5-bit weights, each pass truncated, 0 outside the frame. It
// equals the board's own captures (RemapBoard.BoardCapturesBitExact).
#include <cstdint>
#include <opencv2/core.hpp>
#include "svp/golden/remap.h"

namespace svp::test {

inline cv::Mat plain_board_remap(const cv::Mat& src, const FixedMap& m) {
    cv::Mat out(m.map1.rows, m.map1.cols, CV_8UC1);
    auto p = [&](int x, int y) -> int {
        return (x < 0 || y < 0 || x >= src.cols || y >= src.rows) ? 0 : src.at<uint8_t>(y, x);
    };
    for (int y = 0; y < out.rows; ++y)
        for (int x = 0; x < out.cols; ++x) {
            const cv::Vec2s s = m.map1.at<cv::Vec2s>(y, x);
            const int i = m.map2.at<uint16_t>(y, x), fx = i % 32, fy = i / 32;
            const int a = ((32 - fx) * p(s[0], s[1]) + fx * p(s[0] + 1, s[1])) / 32;
            const int b = ((32 - fx) * p(s[0], s[1] + 1) + fx * p(s[0] + 1, s[1] + 1)) / 32;
            out.at<uint8_t>(y, x) = uint8_t(((32 - fy) * a + fy * b) / 32);
        }
    return out;
}

}  // namespace svp::test
