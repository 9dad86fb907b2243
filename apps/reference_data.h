#pragma once
// The shared reference data the accuracy and agreement commands read
// (SHARED/reference, README there): the Middlebury scenes under the authors'
// input protocol, their occlusion masks, and the disparity maps read back
// from the authors' board with the build each one came from.
#include <filesystem>
#include <string>
#include <vector>
#include <opencv2/core.hpp>

namespace svp::refdata {

// SHARED/reference from --shared (default SVP_SHARED_DIR); throws svp::Error
// naming the missing folder.
std::filesystem::path reference_dir(const std::string& shared, const char* sub);

struct MiddleburyScene {
    const char* name;
    const char* left;
    const char* right;
    const char* gt;        // left-view ground truth
    const char* gt_right;  // right-view ground truth (for the left-right occlusion check)
    int gt_div;            // stored value / gt_div = disparity at the original size
    const char* occl;      // Middlebury's own occlusion mask (255 = not occluded), or nullptr
};
const std::vector<MiddleburyScene>& middlebury_scenes();
const MiddleburyScene* find_scene(const std::string& name);

// A scene as the authors fed it to the board (mgm_overlay_test_image.py):
// views read IMREAD_GRAYSCALE and cv::resize'd to `size` (INTER_LINEAR); the
// ground truth resized INTER_NEAREST in stored units (0 = unknown).
struct SceneData {
    cv::Size original;
    cv::Mat left, right;
    cv::Mat gt_stored;      // CV_8U or CV_16U at `size`, stored units
    double gt_div = 1;      // stored / gt_div = disparity at the original size
    double width_ratio = 1; // size.width / original.width
    // 255 = not occluded, at `size`: Middlebury's occl.png where it exists,
    // else from a left-right check of the two ground truths (|dL(x) - dR(x - dL)| <= 1 px).
    cv::Mat nonocc;
    bool nonocc_from_file = false;
};
SceneData load_scene(const std::filesystem::path& middlebury_dir, const MiddleburyScene& s, cv::Size size);

// A disparity map read back from the board (fpga/outputs) and the build and
// input it came from (docs/fidelity.md: how each was found).
struct Dump {
    const char* file;
    const char* scene;        // Middlebury scene, nullptr = not recorded
    const char* input_left;   // fpga/inputs file, nullptr = the Middlebury views resized
    const char* input_right;
    int disparities, window, p1, p2, d_skip_top;
    int sum_bits;             // sgm.sum_bits of the build (8: the D = 92 builds; fitted like P1/P2)
    bool argmin_visible;      // sgm.argmin_visible of the build (fitted; the 7s_7ws and 7sr_5ws builds: false)
    const char* build;        // what the file name and the dump say
    const char* penalties;    // where P1/P2 come from
};
const std::vector<Dump>& dumps();

}  // namespace svp::refdata
