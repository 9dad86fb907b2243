#include "apps/reference_data.h"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include "svp/golden/error.h"
#include "svp/golden/image_io.h"

namespace fs = std::filesystem;

namespace svp::refdata {

fs::path reference_dir(const std::string& shared, const char* sub) {
    if (shared.empty())
        throw Error("no reference data: pass --shared DIR or set SVP_SHARED_DIR (an installed stereo-vp has no default)");
    const fs::path p = fs::path(shared) / "reference" / sub;
    if (!fs::is_directory(p)) throw Error("no reference data: " + p.string() + " is missing (pass --shared DIR)");
    return p;
}

const std::vector<MiddleburyScene>& middlebury_scenes() {
    static const std::vector<MiddleburyScene> s = {
        {"Teddy", "im2.png", "im6.png", "disp2.png", "disp6.png", 4, "occl.png"},
        {"Cones", "im2.png", "im6.png", "disp2.png", "disp6.png", 4, "occl.png"},
        {"Art", "view1.png", "view5.png", "disp1.png", "disp5.png", 3, nullptr},
        {"Books", "view1.png", "view5.png", "disp1.png", "disp5.png", 3, nullptr},
        {"Dolls", "view1.png", "view5.png", "disp1.png", "disp5.png", 3, nullptr},
    };
    return s;
}

const MiddleburyScene* find_scene(const std::string& name) {
    for (const MiddleburyScene& s : middlebury_scenes())
        if (name == s.name) return &s;
    return nullptr;
}

namespace {
cv::Mat resized(const cv::Mat& m, cv::Size size, int interp) {
    if (m.size() == size) return m.clone();
    cv::Mat o;
    cv::resize(m, o, size, 0, 0, interp);
    return o;
}

// Not occluded where the right view's ground truth at x - dL agrees with dL
// within one pixel (the 2005 sets come without an occlusion mask).
cv::Mat left_right_check(const cv::Mat& gl, const cv::Mat& gr, double div) {
    cv::Mat m(gl.size(), CV_8UC1, cv::Scalar(0));
    for (int y = 0; y < gl.rows; ++y)
        for (int x = 0; x < gl.cols; ++x) {
            const double dl = gl.at<uint8_t>(y, x) / div;
            if (dl <= 0) continue;
            const int xr = int(std::lround(x - dl));
            if (xr < 0 || xr >= gr.cols) continue;
            const double dr = gr.at<uint8_t>(y, xr) / div;
            if (dr > 0 && std::abs(dr - dl) <= 1.0) m.at<uint8_t>(y, x) = 255;
        }
    return m;
}
}  // namespace

SceneData load_scene(const fs::path& dir, const MiddleburyScene& s, cv::Size size) {
    for (const char* f : {s.left, s.right, s.gt})
        if (!fs::is_regular_file(dir / f)) throw Error("no Middlebury data: " + (dir / f).string() + " is missing");
    SceneData d;
    const cv::Mat l0 = read_grey((dir / s.left).string());
    const cv::Mat g0 = read_unchanged((dir / s.gt).string());
    if (g0.type() != CV_8UC1) throw Error((dir / s.gt).string() + ": expected 8-bit ground truth");
    d.original = l0.size();
    d.left = resized(l0, size, cv::INTER_LINEAR);
    d.right = resized(read_grey((dir / s.right).string()), size, cv::INTER_LINEAR);
    d.gt_stored = resized(g0, size, cv::INTER_NEAREST);
    d.gt_div = s.gt_div;
    d.width_ratio = double(size.width) / g0.cols;
    if (s.occl && fs::is_regular_file(dir / s.occl)) {
        const cv::Mat o = read_grey((dir / s.occl).string());
        d.nonocc = resized(o, size, cv::INTER_NEAREST) > 127;
        d.nonocc_from_file = true;
    } else if (fs::is_regular_file(dir / s.gt_right)) {
        const cv::Mat gr = read_unchanged((dir / s.gt_right).string());
        if (gr.type() == CV_8UC1 && gr.size() == g0.size())
            d.nonocc = resized(left_right_check(g0, gr, s.gt_div), size, cv::INTER_NEAREST);
    }
    return d;
}

const std::vector<Dump>& dumps() {
    // Build parameters: the file names, the dumps' maximum value (D-3 for the
    // D = 92 builds, D-2 for the others: sgm.d_skip_top) and their zero rows
    // (2r). Penalties and the S width: fitted on each dump with the board
    // profile, the figure behind each value in its note (% equal, `agreement
    // --only DUMP --set sgm.p1=.. --set sgm.p2=..`, stop 32: sgm.top_pad = wrap,
    // sgm.near_lag, sgm.sum_bits); the file names are hints only (docs/fidelity.md
    // section 7). With an 8-bit S a P2 of 64 or more wraps ordinary sums (4 P2 >= 256),
    // so those builds' P2 scans stop at 63. The output argmin (sgm.argmin_visible) is a build
    // property too: the 7s_7ws build prefers the argmin over all d on both of its scenes (Teddy here,
    // Reindeer in the authors' repository), the 7sr_5ws build too, every other build d <= x.
    static const std::vector<Dump> d = {
        {"disp_im_buffer_teddy_7sr_7ws.png", "Teddy", "teddy_left.ppm", "teddy_right.ppm", 92, 7, 4, 63, 2, 8, false,
         "D=92, 7x7 (max 89, 6 zero rows)",
         "fitted: P1=1..6 at P2=63: 64.43 74.64 82.34 87.55 81.73 77.39; P2 at P1=4: 48 87.34, 56 87.49, 60 87.54, "
         "62 87.54, 63 87.55, 64 86.07, 72 86.42; S exact: 86.82 at P2=72; argmin over d <= x: 87.36 (the same build's "
         "Reindeer dump, rein_7sr_7ws in the authors' repository: 82.73 over all d, 82.36 over d <= x)"},
        {"disp_im_buffer_teddy_7sr_7ws_p1_1_8bit.png", "Teddy", "teddy_left.ppm", "teddy_right.ppm", 92, 7, 1, 40, 2, 8, true,
         "D=92, 7x7, P1=1",
         "fitted (the name's P1=1 agrees): P1=1..6 at P2=40: 84.84 74.33 67.81 63.71 60.90 59.07; P2 at P1=1: 20 84.57, "
         "32 84.80, 40 84.84, 48 84.72, 63 84.48; S exact: the same 84.84 (at P1=1 every wrapped sum stays large); "
         "argmin over all d: 84.80"},
        {"disp_im_buffer_books_7sr.png", "Books", nullptr, nullptr, 92, 7, 2, 20, 2, 8, true, "D=92, 7x7 (max 89)",
         "fitted: P1=1..6 at P2=20: 69.73 80.99 72.44 67.46 64.25 62.01; P2 at P1=2: 16 80.98, 20 80.99, 24 80.41, "
         "32 79.40, 63 77.71; S exact: 80.13; argmin over all d: 80.77"},
        {"disp_im_buffer_Dolls.png", "Dolls", nullptr, nullptr, 92, 7, 2, 20, 2, 8, true, "D=92, 7x7 (max 89, 6 zero rows)",
         "fitted: P1=1..6 at P2=20: 71.76 84.02 74.83 68.50 64.04 60.85; P2 at P1=2: 16 83.94, 20 84.02, 24 83.49, "
         "32 82.38, 63 80.51; S exact: 83.61; argmin over all d: 83.71"},
        {"disp_im_buffer_books_7sr_5wins.png", "Books", nullptr, nullptr, 92, 5, 4, 60, 2, 8, false, "D=92, 5x5 (4 zero rows)",
         "fitted: P1=1..6 at P2=60: 48.65 62.21 72.55 80.98 74.28 69.16; P2 at P1=4: 48 80.70, 56 80.84, 60 80.98, "
         "62 80.93, 63 80.95, 64 79.45, 72 79.82; S exact: 80.33 at P2=72; argmin over d <= x: 78.21"},
        {"disp_im_buffer_books_80sr.png", "Books", nullptr, nullptr, 80, 7, 3, 32, 1, 0, true, "D=80 (max 78)",
         "fitted: P1=1..6 at P2=32: 46.48 55.29 59.07 58.47 56.54 54.68; P2 at P1=3: 20 58.74, 24 58.96, 32 59.07, "
         "40 58.93; S exact kept: an 8-bit S gives at most 58.66 (P1=3, P2=32; 0.41 lower at every P2 tried); argmin "
         "over all d: 58.81"},
        {"disp_im_buffer_books.png", "Books", nullptr, nullptr, 128, 9, 4, 63, 1, 8, true, "earlier build: D=128 (max 126), 9x9",
         "fitted: P1=1..6 at P2=63: 61.46 70.39 76.92 81.43 76.89 72.82; P2 at P1=4: 48 81.17, 56 81.35, 60 81.39, "
         "63 81.43, 64 79.69, 80 79.69; S exact: 80.98 at P2=80; argmin over all d: 81.33"},
        {"disp_im_buffer_cones.png", "Cones", "cones_left.bmp", "cones_right.bmp", 64, 9, 4, 48, 1, 8, true,
         "earlier build: D=64 (max 62), 9x9",
         "fitted: P1=1..6 at P2=48: 67.45 74.18 78.98 81.51 77.08 72.78; P2 at P1=4: 32 80.56, 40 81.39, 48 81.51, "
         "56 81.23, 63 80.94; S exact: 81.15; argmin over all d: 80.92"},
        {"disp_im_buffer_art.png", "Art", "art_left.bmp", "art_right.bmp", 64, 9, 4, 48, 1, 8, true,
         "earlier build: D=64 (max 62), 9x9",
         "fitted: P1=1..6 at P2=48: 50.23 58.01 64.02 66.58 61.73 56.43; P2 at P1=4: 32 65.77, 40 66.56, 48 66.58, "
         "56 66.18, 63 65.65; S exact: 66.08 at P2=40; argmin over all d: 66.31"},
    };
    return d;
}

}  // namespace svp::refdata
