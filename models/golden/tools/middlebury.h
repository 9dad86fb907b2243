#pragma once
// The Middlebury scenes in reference/middlebury and the paper's protocol for
// them, shared by svp-accuracy and svp-fpga-agreement: views read grey and
// cv::resize'd (INTER_LINEAR), ground truth resized with INTER_NEAREST (0 =
// unknown stays 0) and its scale at the new width.
#include <filesystem>
#include <string>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include "svp/golden/error.h"
#include "svp/golden/image_io.h"

namespace svp::tools {

struct MiddleburyScene {
    const char* name;
    const char* left;
    const char* right;
    const char* gt;
    int gt_div;  // stored value / gt_div = disparity at the original size
};

inline const MiddleburyScene kMiddlebury[] = {
    {"Teddy", "im2.png", "im6.png", "disp2.png", 4},   {"Cones", "im2.png", "im6.png", "disp2.png", 4},
    {"Art", "view1.png", "view5.png", "disp1.png", 3}, {"Books", "view1.png", "view5.png", "disp1.png", 3},
    {"Dolls", "view1.png", "view5.png", "disp1.png", 3},
};

struct ProtocolInput {
    cv::Size original;
    cv::Mat left, right, gt;  // at `size`
    double gt_scale = 1;      // gt value / gt_scale = disparity at `size`
};

inline cv::Mat resized(const cv::Mat& m, cv::Size size, int interp) {
    if (m.size() == size) return m;
    cv::Mat o;
    cv::resize(m, o, size, 0, 0, interp);
    return o;
}

// Scene `s` from `dir` (= reference/middlebury/NAME); throws svp::Error naming a missing file.
inline ProtocolInput paper_protocol(const std::filesystem::path& dir, const MiddleburyScene& s, cv::Size size) {
    for (const char* f : {s.left, s.right, s.gt})
        if (!std::filesystem::is_regular_file(dir / f))
            throw Error("no Middlebury data: " + (dir / f).string() + " is missing");
    ProtocolInput p;
    const cv::Mat l0 = read_grey((dir / s.left).string());
    const cv::Mat g0 = read_unchanged((dir / s.gt).string());
    p.original = l0.size();
    p.left = resized(l0, size, cv::INTER_LINEAR);
    p.right = resized(read_grey((dir / s.right).string()), size, cv::INTER_LINEAR);
    p.gt = resized(g0, size, cv::INTER_NEAREST);
    // disparity at the new width = value / div * width / w0 = value / (div * w0 / width)
    p.gt_scale = double(s.gt_div) * g0.cols / size.width;
    return p;
}

}  // namespace svp::tools
