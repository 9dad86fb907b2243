#pragma once
// The built-in scene: a deterministic synthetic stereo pair with exact
// ground truth, and a distorted (unrectified) version with its calibration.
//
// Geometry (all in left-image pixel coordinates, pixel centres at integers):
// every layer is a planar surface patch, disparity d(x,y) = a + b*x + c*y,
// whose extent is a shape in the left image. Layers: a slanted background
// plane covering everything, and several nearer objects (fronto-parallel
// rectangles, a thin pole and discs at integer disparities, and a rotated
// slanted board at non-integer disparities). A view pixel shows the
// front-most layer (largest disparity) covering its ray; the right pixel xr
// sees the surface point whose left x solves xl - d(xl,y) = xr (solved
// exactly: xl = (xr + a + c*y) / (1 - b)). Intensity is the layer's own
// texture (multi-octave hash value noise, continuous) at (xl, y), so both
// views see the same surface texture, point-sampled at pixel centres, plus
// optional deterministic per-view noise. Everything is integer hashing and
// IEEE double arithmetic (no <random>, no transcendental functions), so the
// output is the same on every machine.
#include <cstdint>
#include <string>
#include <opencv2/core.hpp>
#include "svp/golden/remap.h"

namespace svp {

struct SceneOptions {
    int width = 640;
    int height = 480;
    uint32_t seed = 1;       // texture and object placement
    int max_disparity = 80;  // largest true disparity in the scene (< sgm.disparities)
    int min_disparity = 8;   // smallest true disparity (background, top-left corner)
    int noise = 2;           // per-view deterministic noise, uniform integer in [-noise, noise]
};

struct Scene {
    cv::Mat left, right;     // rectified, 8-bit grey
    cv::Mat gt;              // left-view disparity, CV_32F, exact, > 0 everywhere,
                             // in [min_disparity, max_disparity]
    cv::Mat occlusion;       // 8-bit: 255 where the left pixel is visible in the right view
                             // (xr = x - gt >= 0 and no nearer surface on that right ray), else 0
};

// Throws svp::Error for bad options (size < 64x64, 0 < min < max <= 255, noise 0..16).
Scene make_scene(const SceneOptions& opt = {});

// The same scene as raw frames of a distorted, slightly misaligned stereo
// camera, with the OpenCV calibration that rectifies them (written to
// `calib_path` as FileStorage: image_width, image_height, M1, D1, M2, D2, R, T,
// all matrices CV_64F). Camera: fx = fy ~ 600 (scaled with width/640),
// principal points a few pixels off centre, radial distortion k1 ~ -0.08,
// k2 ~ 0.02 (plus tiny tangential terms), ~0.6 deg rotation between the
// cameras and T = (-0.06, 0.002, 0) m.
// raw_left(u) = scene.left sampled bilinearly at the rectified position of raw
// pixel u (undistortPoints with R1/P1 of the same stereoRectify call as
// maps_from_calibration: CALIB_ZERO_DISPARITY, alpha 0, same size); likewise
// for the right. Rectified positions outside the scene image continue it by
// reflection (BORDER_REFLECT_101), so the raw frames have no blank borders.
// Throws svp::Error when calib_path cannot be written.
struct RawScene {
    cv::Mat left_raw, right_raw;
};
RawScene make_raw_scene(const Scene& scene, const std::string& calib_path);
// Only the calibration file of make_raw_scene (same checks and errors).
void write_raw_calibration(const Scene& scene, const std::string& calib_path);

// The built-in scene a platform of width x height and D disparities runs on
// (max_disparity = min(D - 1, max(8, width / 8)), the other options default).
SceneOptions builtin_scene_options(int width, int height, int disparities);

// make_scene / make_raw_scene remembered for the life of the process (the
// last few, compared by options / by the scene's images): a sweep makes the
// built-in inputs once in its parent and every forked point reuses them
// without copying. The images returned are shared and read-only (clone one
// to change it); make_raw_scene_shared writes calib_path each time.
Scene make_scene_shared(const SceneOptions& opt);
RawScene make_raw_scene_shared(const Scene& scene, const std::string& calib_path);
// maps_from_calibration (remap.h) likewise, remembered by the file's bytes
// (the built-in scene's calibration is the same file in every point).
StereoMaps maps_from_calibration_shared(const std::string& calib_path);

}  // namespace svp
