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
    // sgm.p1=..`, stop 31, sgm.top_pad = wrap); the file names are hints
    // only (docs/fidelity.md section 7).
    static const std::vector<Dump> d = {
        {"disp_im_buffer_teddy_7sr_7ws.png", "Teddy", "teddy_left.ppm", "teddy_right.ppm", 92, 7, 4, 80, 2,
         "D=92, 7x7 (max 89, 6 zero rows)",
         "fitted: P1=1..6 at P2=80: 64.03 74.03 81.41 85.90 81.84 77.82; P2 at P1=4: 16 82.95, 32 84.96, 48 85.60, "
         "64 85.84, 72 85.89, 80 85.90, 96 85.56"},
        {"disp_im_buffer_teddy_7sr_7ws_p1_1_8bit.png", "Teddy", "teddy_left.ppm", "teddy_right.ppm", 92, 7, 1, 40, 2,
         "D=92, 7x7, P1=1",
         "fitted (the name's P1=1 agrees): P1=1..6 at P2=40: 84.22 73.92 67.60 63.69 60.95 59.01; P2 at P1=1: 8 82.46, "
         "20 83.97, 32 84.19, 40 84.22, 48 84.11, 64 83.86, 96 83.77"},
        {"disp_im_buffer_books_7sr.png", "Books", nullptr, nullptr, 92, 7, 2, 20, 2, "D=92, 7x7 (max 89)",
         "fitted: P1=1..6 at P2=20: 69.23 79.67 72.61 67.65 64.33 62.01; P2 at P1=2: 16 79.60, 20 79.67, 24 79.11, "
         "96 75.96"},
        {"disp_im_buffer_Dolls.png", "Dolls", nullptr, nullptr, 92, 7, 2, 20, 2, "D=92, 7x7 (max 89, 6 zero rows)",
         "fitted: P1=1..6 at P2=20: 71.30 83.14 74.86 68.65 64.21 60.92; P2 at P1=2: 16 82.97, 20 83.14, 24 82.64, "
         "96 79.58"},
        {"disp_im_buffer_books_7sr_5wins.png", "Books", nullptr, nullptr, 92, 5, 4, 72, 2, "D=92, 5x5 (4 zero rows)",
         "fitted: P1=1..6 at P2=72: 48.51 60.18 69.76 77.64 71.63 67.10; P2 at P1=4: 20 75.26, 48 77.24, 64 77.46, "
         "72 77.64, 80 77.58, 96 77.50"},
        {"disp_im_buffer_books_80sr.png", "Books", nullptr, nullptr, 80, 7, 3, 24, 1, "D=80 (max 78)",
         "fitted: P1=1..6 at P2=24: 46.58 55.18 58.79 58.37 56.70 54.68; P2 at P1=3: 20 58.46, 24 58.79, 32 58.79"},
        {"disp_im_buffer_books.png", "Books", nullptr, nullptr, 128, 9, 4, 80, 1, "earlier build: D=128 (max 126), 9x9",
         "fitted: P1=1..6 at P2=80: 60.84 69.76 76.26 80.49 76.68 72.80; P2 at P1=4: 48 80.07, 64 80.34, 72 80.47, "
         "80 80.49, 96 80.10"},
        {"disp_im_buffer_cones.png", "Cones", "cones_left.bmp", "cones_right.bmp", 64, 9, 4, 48, 1,
         "earlier build: D=64 (max 62), 9x9",
         "fitted: P1=1..6 at P2=48: 67.04 73.63 78.27 80.55 77.11 73.47; P2 at P1=4: 32 79.57, 40 80.47, 48 80.55, "
         "64 80.14, 96 78.82"},
        {"disp_im_buffer_art.png", "Art", "art_left.bmp", "art_right.bmp", 64, 9, 4, 48, 1,
         "earlier build: D=64 (max 62), 9x9",
         "fitted: P1=1..6 at P2=48: 48.92 56.27 61.90 64.32 60.87 56.66; P2 at P1=4: 32 63.20, 40 64.10, 48 64.32, "
         "64 63.57, 96 61.76"},
    };
    return d;
}

}  // namespace svp::refdata
