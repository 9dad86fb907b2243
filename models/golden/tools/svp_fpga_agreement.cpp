// svp-fpga-agreement: the golden model against the disparity maps read back
// from the authors' board (SHARED/reference/fpga/outputs).
//
// For every dump: the build parameters its name and statistics imply, each
// candidate input (the Middlebury views read grey and cv::resize'd to 640x480
// INTER_LINEAR, and the fpga/inputs file where there is one), and a ladder of
// golden-model configurations (the SPEC default, each hardware-matching option
// of svp::SgmConfig alone, then all together). Per row: % of the 640x480
// pixels equal to the FPGA's and within 1 of it, and RMSE / % off by > 5 px
// against Middlebury ground truth (svp-accuracy's protocol: known gt only,
// invalid 0 counts as an error); the FPGA dump itself is scored the same way.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>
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

// The authors' own 640x480 inputs (fpga/inputs) for a scene, if any.
struct FpgaInputs {
    const char* left;
    const char* right;
};
FpgaInputs fpga_inputs(const std::string& scene) {
    if (scene == "Teddy") return {"teddy_left.ppm", "teddy_right.ppm"};
    if (scene == "Cones") return {"cones_left.bmp", "cones_right.bmp"};
    if (scene == "Art") return {"art_left.bmp", "art_right.bmp"};
    return {nullptr, nullptr};
}

// Build parameters per dump, from the file names and the dumps' own statistics
// (maximum value, zero rows at the bottom = 2r): see README.
struct Dump {
    const char* file;
    const char* scene;   // nullptr: not recorded, try every scene
    int d, window, p1, p2;
    const char* why;
};
const Dump kDumps[] = {
    {"disp_im_buffer_teddy_7sr_7ws.png", "Teddy", 92, 7, 8, 96, "7sr_7ws: D=92, 7x7"},
    {"disp_im_buffer_teddy_7sr_7ws_p1_1_8bit.png", "Teddy", 92, 7, 1, 96, "D=92, 7x7, P1=1"},
    {"disp_im_buffer_books_7sr.png", "Books", 92, 7, 8, 96, "7sr: D=92, 7x7 (max 89, 6 zero rows)"},
    {"disp_im_buffer_books_7sr_5wins.png", "Books", 92, 5, 8, 96, "5wins: 5x5 census (4 zero rows)"},
    {"disp_im_buffer_books_80sr.png", "Books", 80, 7, 8, 96, "80sr: D=80 (max 78)"},
    {"disp_im_buffer_Dolls.png", "Dolls", 92, 7, 8, 96, "no suffix, but max 89 and 6 zero rows: D=92, 7x7"},
    {"disp_im_buffer_p12_p2_20_II1.png", nullptr, 92, 7, 12, 20, "P1=12, P2=20, D=92, 7x7; scene not recorded"},
    {"disp_im_buffer_books.png", "Books", 128, 9, 8, 96, "earlier build: max 126 -> D=128; 8 zero rows -> 9x9"},
    {"disp_im_buffer_cones.png", "Cones", 64, 9, 8, 96, "earlier build: max 62 -> D=64; 8 zero rows -> 9x9"},
    {"disp_im_buffer_art.png", "Art", 64, 9, 8, 96, "earlier build: max 62 -> D=64; 8 zero rows -> 9x9"},
};

struct Variant {
    std::string label;
    std::vector<std::pair<std::string, std::string>> keys;  // applied on top of the build's params
};
std::vector<Variant> variants(int r) {
    const std::string rs = std::to_string(r);
    return {
        {"SPEC (N=5)", {}},
        {"census_compare=le", {{"sgm.census_compare", "le"}}},
        {"out_col_shift=r", {{"sgm.out_col_shift", rs}}},
        {"blocks=1", {{"sgm.blocks", "1"}}},
        {"section_overlap=48", {{"sgm.section_overlap", "48"}}},
        {"le + shift r + overlap 48", {{"sgm.census_compare", "le"}, {"sgm.out_col_shift", rs},
                                       {"sgm.section_overlap", "48"}}},
        {"le + shift r + blocks=1", {{"sgm.census_compare", "le"}, {"sgm.out_col_shift", rs},
                                     {"sgm.blocks", "1"}}},
    };
}

struct Agree {
    double eq = 0, w1 = 0;
};
Agree agreement(const cv::Mat& a, const cv::Mat& b) {
    long eq = 0, w1 = 0;
    for (int y = 0; y < a.rows; ++y)
        for (int x = 0; x < a.cols; ++x) {
            const int d = std::abs(int(a.at<uint8_t>(y, x)) - int(b.at<uint8_t>(y, x)));
            eq += d == 0;
            w1 += d <= 1;
        }
    const double n = double(a.total());
    return {100.0 * eq / n, 100.0 * w1 / n};
}

std::string fmt(double v, int prec = 2) {
    char b[32];
    std::snprintf(b, sizeof b, "%.*f", prec, v);
    return b;
}

void usage() {
    std::cout << "usage: svp-fpga-agreement [--shared DIR] [--out FILE.md] [--only SUBSTRING]\n"
                 "  Golden model vs the FPGA dumps in SHARED/reference/fpga/outputs: Markdown tables\n"
                 "  of pixel agreement and accuracy per dump, input and model option.\n"
                 "  --shared DIR  the shared/ folder (default " SVP_SHARED_DIR ")\n"
                 "  --out FILE    also write the tables to FILE\n"
                 "  --only S      only dumps whose file name contains S\n";
}

}  // namespace

int main(int argc, char** argv) {
    std::string shared = SVP_SHARED_DIR, out_file, only;
    try {
        for (int i = 1; i < argc; ++i) {
            const std::string a = argv[i];
            auto value = [&]() -> std::string {
                if (i + 1 >= argc) throw svp::Error(a + " needs a value");
                return argv[++i];
            };
            if (a == "--shared") shared = value();
            else if (a == "--out") out_file = value();
            else if (a == "--only") only = value();
            else if (a == "-h" || a == "--help") { usage(); return 0; }
            else throw svp::Error("unknown argument '" + a + "' (see --help)");
        }
        const fs::path ref = fs::path(shared) / "reference";
        for (const char* sub : {"middlebury", "fpga/outputs"})
            if (!fs::is_directory(ref / sub))
                throw svp::Error("no reference data: " + (ref / sub).string() + " is missing (pass --shared DIR)");

        std::ostringstream doc;
        doc << "Golden model vs the FPGA dumps (reference/fpga/outputs). eq / +-1: % of all 640x480 "
               "pixels equal to / within 1 of the FPGA's. RMSE, >5 px: against Middlebury ground truth "
               "(known pixels, invalid 0 = error).\n";
        for (const Dump& dump : kDumps) {
            if (!only.empty() && std::string(dump.file).find(only) == std::string::npos) continue;
            const fs::path fpath = ref / "fpga" / "outputs" / dump.file;
            if (!fs::is_regular_file(fpath)) throw svp::Error("no FPGA dump: " + fpath.string() + " is missing");
            const cv::Mat fpga = svp::read_unchanged(fpath.string());
            if (fpga.type() != CV_8UC1 || fpga.cols != 640 || fpga.rows != 480)
                throw svp::Error(fpath.string() + ": expected an 8-bit 640x480 disparity map");

            svp::SgmConfig base;
            base.disparities = dump.d;
            base.window = dump.window;
            base.p1 = dump.p1;
            base.p2 = dump.p2;

            // Inputs to try: (scene, label, left, right).
            // Inputs to try, each with its scene's ground truth under the paper's protocol.
            struct Input { std::string label; cv::Mat l, r, gt; double gt_scale; };
            std::vector<Input> inputs;
            for (const svp::tools::MiddleburyScene& s : svp::tools::kMiddlebury) {
                if (dump.scene && std::string(dump.scene) != s.name) continue;
                const svp::tools::ProtocolInput p =
                    svp::tools::paper_protocol(ref / "middlebury" / s.name, s, cv::Size(640, 480));
                inputs.push_back({std::string(s.name) + " Middlebury resized", p.left, p.right, p.gt, p.gt_scale});
                const FpgaInputs fpi = fpga_inputs(s.name);
                if (fpi.left && dump.scene) {
                    const fs::path fi = ref / "fpga" / "inputs";
                    inputs.push_back({std::string("fpga/inputs/") + fpi.left, svp::read_grey((fi / fpi.left).string()),
                                      svp::read_grey((fi / fpi.right).string()), p.gt, p.gt_scale});
                }
            }

            doc << "\n### " << dump.file << "\n\nBuild: D=" << dump.d << ", census " << dump.window << "x"
                << dump.window << ", P1=" << dump.p1 << ", P2=" << dump.p2 << " (" << dump.why << ").\n\n";
            doc << "| input | model | eq % | +-1 % | model RMSE | model >5 px % | FPGA RMSE | FPGA >5 px % |\n"
                   "|---|---|---:|---:|---:|---:|---:|---:|\n";
            for (const Input& in : inputs) {
                const cv::Mat& gt = in.gt;
                svp::EvalOptions eo;
                eo.gt_scale = in.gt_scale;
                eo.thresholds = {5.0};
                const svp::EvalResult ef = svp::evaluate(fpga, gt, eo);
                // An unrecorded scene: the SPEC row only, to identify it.
                const auto vs = variants(base.radius());
                const size_t nv = dump.scene ? vs.size() : 1;
                for (size_t v = 0; v < nv; ++v) {
                    svp::SgmConfig cfg = base;
                    for (const auto& kv : vs[v].keys) cfg.set(kv.first, kv.second);
                    const cv::Mat d = svp::sgm_disparity(in.l, in.r, cfg, 2);
                    const Agree ag = agreement(d, fpga);
                    const svp::EvalResult em = svp::evaluate(d, gt, eo);
                    doc << "| " << in.label << " | " << vs[v].label << " | " << fmt(ag.eq) << " | " << fmt(ag.w1)
                        << " | " << fmt(em.rmse) << " | " << fmt(em.bad_pct[0], 1) << " | " << fmt(ef.rmse)
                        << " | " << fmt(ef.bad_pct[0], 1) << " |\n";
                }
            }
        }
        std::cout << doc.str();
        if (!out_file.empty()) svp::write_text(out_file, doc.str());
    } catch (const std::exception& e) {
        std::cerr << "svp-fpga-agreement: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
