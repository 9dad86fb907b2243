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
    // (2r). Penalties: fitted on each dump with the board profile, the figure
    // behind each value in its note (% equal, `agreement --only DUMP --set
    // sgm.p1=..`, stop 31, sgm.top_pad = wrap and sgm.near_lag); the file names are hints
    // only (docs/fidelity.md section 7).
    static const std::vector<Dump> d = {
        {"disp_im_buffer_teddy_7sr_7ws.png", "Teddy", "teddy_left.ppm", "teddy_right.ppm", 92, 7, 4, 72, 2,
         "D=92, 7x7 (max 89, 6 zero rows)",
         "fitted: P1=1..6 at P2=72: 64.49 74.61 82.07 86.54 82.45 78.41; P2 at P1=4: 16 83.57, 32 85.65, 48 86.29, "
         "64 86.50, 72 86.54, 80 86.53, 96 86.16"},
        {"disp_im_buffer_teddy_7sr_7ws_p1_1_8bit.png", "Teddy", "teddy_left.ppm", "teddy_right.ppm", 92, 7, 1, 40, 2,
         "D=92, 7x7, P1=1",
         "fitted (the name's P1=1 agrees): P1=1..6 at P2=40: 84.84 74.49 68.03 64.06 61.27 59.29; P2 at P1=1: 8 83.07, "
         "20 84.57, 32 84.80, 40 84.84, 48 84.72, 64 84.47, 96 84.38"},
        {"disp_im_buffer_books_7sr.png", "Books", nullptr, nullptr, 92, 7, 2, 20, 2, "D=92, 7x7 (max 89)",
         "fitted: P1=1..6 at P2=20: 69.73 80.13 73.01 68.00 64.64 62.32; P2 at P1=2: 16 80.09, 20 80.13, 24 79.56, "
         "96 76.33"},
        {"disp_im_buffer_Dolls.png", "Dolls", nullptr, nullptr, 92, 7, 2, 20, 2, "D=92, 7x7 (max 89, 6 zero rows)",
         "fitted: P1=1..6 at P2=20: 71.76 83.61 75.30 69.01 64.54 61.22; P2 at P1=2: 16 83.53, 20 83.61, 24 83.11, "
         "96 79.82"},
        {"disp_im_buffer_books_7sr_5wins.png", "Books", nullptr, nullptr, 92, 5, 4, 72, 2, "D=92, 5x5 (4 zero rows)",
         "fitted: P1=1..6 at P2=72: 48.59 60.25 69.85 77.69 71.70 67.18; P2 at P1=4: 20 75.36, 48 77.29, 64 77.51, "
         "72 77.69, 80 77.62, 96 77.55"},
        {"disp_im_buffer_books_80sr.png", "Books", nullptr, nullptr, 80, 7, 3, 32, 1, "D=80 (max 78)",
         "fitted: P1=1..6 at P2=32: 46.48 55.29 59.07 58.47 56.54 54.68; P2 at P1=3: 20 58.74, 24 58.96, 32 59.07, "
         "40 58.93"},
        {"disp_im_buffer_books.png", "Books", nullptr, nullptr, 128, 9, 4, 80, 1, "earlier build: D=128 (max 126), 9x9",
         "fitted: P1=1..6 at P2=80: 61.25 70.23 76.73 80.98 77.13 73.20; P2 at P1=4: 48 80.55, 64 80.85, 72 80.94, "
         "80 80.98, 96 80.58"},
        {"disp_im_buffer_cones.png", "Cones", "cones_left.bmp", "cones_right.bmp", 64, 9, 4, 48, 1,
         "earlier build: D=64 (max 62), 9x9",
         "fitted: P1=1..6 at P2=48: 67.45 74.15 78.85 81.15 77.68 73.94; P2 at P1=4: 32 80.26, 40 81.11, 48 81.15, "
         "64 80.62, 96 79.13"},
        {"disp_im_buffer_art.png", "Art", "art_left.bmp", "art_right.bmp", 64, 9, 4, 40, 1,
         "earlier build: D=64 (max 62), 9x9",
         "fitted: P1=1..6 at P2=40: 50.50 58.04 63.86 66.08 62.59 58.31; P2 at P1=4: 32 65.30, 40 66.08, 48 66.03, "
         "64 65.03, 96 62.92"},
    };
    return d;
}

}  // namespace svp::refdata
