// svp-accuracy: the paper's accuracy protocol (its Table "Accuracy metric ...")
// on the Middlebury scenes in SHARED/reference/middlebury, for the golden model
// (SPEC defaults) and for OpenCV's StereoSGBM on the same inputs.
//
// Protocol (the paper gives only "640x480, RMSE, % erroneous with a 5 px
// tolerance, no post-processing"; the rest is fixed here):
//   * left/right read as 8-bit grey (IMREAD_GRAYSCALE) and cv::resize'd to
//     640x480 with INTER_LINEAR (as the authors' driver does before the board);
//   * ground truth read unchanged, cv::resize'd to 640x480 with INTER_NEAREST
//     (so 0 = unknown stays 0 and no value is blended across edges), divided by
//     the set's factor (4 for the 2003 quarter-size sets, 3 for the 2005
//     third-size sets) and multiplied by 640 / original width;
//   * golden model: D=92, census 7x7, P1=8, P2=96, 5 sections (SPEC defaults);
//   * metrics over every pixel with known ground truth (gt > 0), the whole
//     frame, no occlusion mask: RMSE, % with |d - gt| > 5 px and > 1 px;
//   * invalid disparities (0) count as a prediction of 0, i.e. as errors
//     (svp::evaluate's rule); their share is reported, and a second table gives
//     the same metrics over valid pixels only.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include "svp/golden/config.h"
#include "svp/golden/error.h"
#include "svp/golden/eval.h"
#include "svp/golden/image_io.h"
#include "svp/golden/sgm.h"
#include "middlebury.h"

#ifndef SVP_SHARED_DIR
#define SVP_SHARED_DIR "../shared"
#endif

namespace fs = std::filesystem;

namespace {

// The paper's table (< 0: scene not in the paper).
struct PaperFigures {
    double rmse, bad5;
};
PaperFigures paper_figures(const std::string& scene) {
    if (scene == "Teddy") return {5.43, 11};
    if (scene == "Art") return {9.24, 30};
    if (scene == "Books") return {6.82, 20};
    if (scene == "Dolls") return {6.79, 17};
    return {-1, -1};
}

struct Metrics {
    svp::EvalResult all, valid;
};

Metrics measure(const cv::Mat& disp, const cv::Mat& gt, double gt_scale) {
    svp::EvalOptions opt;
    opt.gt_scale = gt_scale;
    opt.thresholds = {5.0, 1.0};
    Metrics m;
    m.all = svp::evaluate(disp, gt, opt);
    opt.mask = disp != 0;
    m.valid = svp::evaluate(disp, gt, opt);
    return m;
}

cv::Mat run_sgbm(const cv::Mat& l, const cv::Mat& r, int bs) {
    // numDisparities must be a multiple of 16: 96 >= the model's 92.
    // No post-processing (the paper has none): uniqueness, speckle and the
    // left-right check are off; preFilterCap 63 as in OpenCV's stereo_match sample.
    auto sgbm = cv::StereoSGBM::create(0, 96, bs, 8 * bs * bs, 32 * bs * bs, /*disp12MaxDiff*/ 0,
                                       /*preFilterCap*/ 63, /*uniquenessRatio*/ 0,
                                       /*speckleWindowSize*/ 0, /*speckleRange*/ 0,
                                       cv::StereoSGBM::MODE_SGBM);
    cv::Mat d16;
    sgbm->compute(l, r, d16);  // CV_16S, disparity * 16, invalid < 0
    cv::Mat d(d16.size(), CV_8UC1);
    for (int y = 0; y < d16.rows; ++y)
        for (int x = 0; x < d16.cols; ++x) {
            const int v = d16.at<int16_t>(y, x);
            d.at<uint8_t>(y, x) = v <= 0 ? 0 : uint8_t(std::min(255, (v + 8) / 16));
        }
    return d;
}

std::string fmt(double v, int prec = 2) {
    char b[32];
    std::snprintf(b, sizeof b, "%.*f", prec, v);
    return b;
}

void usage() {
    std::cout << "usage: svp-accuracy [--shared DIR] [--out FILE.md] [--sgbm-block 5|7] [--save-dir DIR]\n"
                 "  Runs the paper's accuracy protocol on SHARED/reference/middlebury and prints a\n"
                 "  Markdown table (golden model with the SPEC defaults vs the paper vs StereoSGBM).\n"
                 "  --shared DIR   the shared/ folder (default " SVP_SHARED_DIR ")\n"
                 "  --out FILE     also write the tables to FILE\n"
                 "  --sgbm-block N StereoSGBM blockSize (default 5)\n"
                 "  --save-dir DIR write each scene's disparity maps (PNG) there\n";
}

}  // namespace

int main(int argc, char** argv) {
    std::string shared = SVP_SHARED_DIR, out_file, save_dir;
    int bs = 5;
    try {
        for (int i = 1; i < argc; ++i) {
            const std::string a = argv[i];
            auto value = [&]() -> std::string {
                if (i + 1 >= argc) throw svp::Error(a + " needs a value");
                return argv[++i];
            };
            if (a == "--shared") shared = value();
            else if (a == "--out") out_file = value();
            else if (a == "--save-dir") save_dir = value();
            else if (a == "--sgbm-block") bs = svp::parse_int(value(), "--sgbm-block");
            else if (a == "-h" || a == "--help") { usage(); return 0; }
            else throw svp::Error("unknown argument '" + a + "' (see --help)");
        }
        if (bs < 1 || bs % 2 == 0 || bs > 11) throw svp::Error("--sgbm-block must be odd, 1..11");
        const fs::path mb = fs::path(shared) / "reference" / "middlebury";
        if (!fs::is_directory(mb))
            throw svp::Error("no Middlebury data: " + mb.string() + " is missing (pass --shared DIR)");
        if (!save_dir.empty()) fs::create_directories(save_dir);

        svp::SgmConfig cfg;  // SPEC defaults: 640x480, D=92, w=7, P1=8, P2=96, N=5
        std::ostringstream t1, t2;
        t1 << "| Scene | original | paper RMSE | paper >5 px % | golden RMSE | golden >5 px % | golden >1 px % "
              "| golden invalid % | SGBM RMSE | SGBM >5 px % | SGBM >1 px % | SGBM invalid % |\n"
              "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
        t2 << "| Scene | golden RMSE | golden >5 px % | golden >1 px % | SGBM RMSE | SGBM >5 px % | SGBM >1 px % |\n"
              "|---|---:|---:|---:|---:|---:|---:|\n";
        for (const svp::tools::MiddleburyScene& s : svp::tools::kMiddlebury) {
            const svp::tools::ProtocolInput in =
                svp::tools::paper_protocol(mb / s.name, s, cv::Size(cfg.width, cfg.height));
            const cv::Mat &l = in.left, &r = in.right, &g = in.gt;
            const double gt_scale = in.gt_scale;
            const PaperFigures paper = paper_figures(s.name);

            const cv::Mat dg = svp::sgm_disparity(l, r, cfg, 2);
            const cv::Mat ds = run_sgbm(l, r, bs);
            if (!save_dir.empty()) {
                svp::write_image((fs::path(save_dir) / (std::string(s.name) + "_golden.png")).string(), dg);
                svp::write_image((fs::path(save_dir) / (std::string(s.name) + "_sgbm.png")).string(), ds);
            }
            const Metrics mg = measure(dg, g, gt_scale), ms = measure(ds, g, gt_scale);
            auto inv = [](const svp::EvalResult& e) { return 100.0 * e.invalid / std::max(1L, e.pixels); };
            t1 << "| " << s.name << " | " << in.original.width << "x" << in.original.height << " | "
               << (paper.rmse < 0 ? "-" : fmt(paper.rmse)) << " | "
               << (paper.bad5 < 0 ? "-" : fmt(paper.bad5, 0)) << " | " << fmt(mg.all.rmse) << " | "
               << fmt(mg.all.bad_pct[0], 1) << " | " << fmt(mg.all.bad_pct[1], 1) << " | " << fmt(inv(mg.all), 1)
               << " | " << fmt(ms.all.rmse) << " | " << fmt(ms.all.bad_pct[0], 1) << " | "
               << fmt(ms.all.bad_pct[1], 1) << " | " << fmt(inv(ms.all), 1) << " |\n";
            t2 << "| " << s.name << " | " << fmt(mg.valid.rmse) << " | " << fmt(mg.valid.bad_pct[0], 1) << " | "
               << fmt(mg.valid.bad_pct[1], 1) << " | " << fmt(ms.valid.rmse) << " | "
               << fmt(ms.valid.bad_pct[0], 1) << " | " << fmt(ms.valid.bad_pct[1], 1) << " |\n";
        }
        std::ostringstream doc;
        doc << "Accuracy on Middlebury, 640x480 (paper protocol; all pixels with known ground truth, "
               "invalid = 0 counts as an error)\n\n"
            << t1.str() << "\nSame, over valid (non-zero) disparities only\n\n" << t2.str()
            << "\ngolden: SPEC defaults D=" << cfg.disparities << ", census " << cfg.window << "x" << cfg.window
            << ", P1=" << cfg.p1 << ", P2=" << cfg.p2 << ", " << cfg.blocks << " sections. "
            << "SGBM: OpenCV " << CV_VERSION << " StereoSGBM MODE_SGBM, minDisparity 0, numDisparities 96, "
            << "blockSize " << bs << ", P1=" << 8 * bs * bs << ", P2=" << 32 * bs * bs
            << ", preFilterCap 63, uniquenessRatio 0, speckle off, disp12MaxDiff 0 (LR check off); "
               "disparity = round(value/16), value < 0 -> 0.\n";
        std::cout << doc.str();
        if (!out_file.empty()) svp::write_text(out_file, doc.str());
    } catch (const svp::Error& e) {
        std::cerr << "svp-accuracy: " << e.what() << "\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "svp-accuracy: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
