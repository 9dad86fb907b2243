#pragma once
// The built-in scene: a deterministic synthetic stereo pair with exact
// ground truth, and a distorted (unrectified) version with its calibration.
#include <cstdint>
#include <string>
#include <opencv2/core.hpp>

namespace svp {

struct SceneOptions {
    int width = 640;
    int height = 480;
    uint32_t seed = 1;
    int max_disparity = 80;  // largest true disparity in the scene (< sgm.disparities)
};

struct Scene {
    cv::Mat left, right;     // rectified, 8-bit grey
    cv::Mat gt;              // left-view disparity, CV_32F, exact, > 0 everywhere
    cv::Mat occlusion;       // 8-bit: 255 where the left pixel is visible in the right view
};

Scene make_scene(const SceneOptions& opt = {});

// The same scene as raw frames of a distorted, slightly misaligned stereo
// camera, with the OpenCV calibration that rectifies them (written to
// `calib_path` as FileStorage: image_width, image_height, M1, D1, M2, D2, R, T).
struct RawScene {
    cv::Mat left_raw, right_raw;
};
RawScene make_raw_scene(const Scene& scene, const std::string& calib_path);

}  // namespace svp
