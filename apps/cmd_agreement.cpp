// `stereo-vp agreement`: the golden model against the disparity maps read
// back from the authors' board (reference/fpga/outputs), per dump and per
// image region, for the SPEC and for --profile board, with a colour-coded
// difference image per dump. The build and input of each dump are in
// reference_data.cpp (docs/fidelity.md says how each was found).
#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include "apps/commands.h"
#include "util/install_paths.h"
#include "elab/profile.h"
#include "apps/reference_data.h"
#include "svp/golden/disparity.h"
#include "svp/golden/error.h"
#include "svp/golden/image_io.h"


namespace svp::cli {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// Regions of a 640x480 dump (README "Agreement with the real FPGA").
const char* kRegions[] = {"all", "x<100", "interior", "section rows", "depth edges"};
constexpr int kNumRegions = 5;

struct Regions {
    cv::Mat mask[kNumRegions];  // 255 = in the region
};

// section rows: where the driver's 94-row sections of a 5-block board would
// restart (rows 94k-4 .. 94k+11, k = 1..4); depth edges: within 2 pixels of a
// ground-truth jump of more than 2 px (at 640 columns); interior: x >= 100,
// above the 2r dropped rows, neither of those. All but "all" and "x<100" are
// x >= 100.
Regions regions_of(const cv::Size size, int r, const refdata::SceneData* sd) {
    Regions g;
    for (auto& m : g.mask) m = cv::Mat(size, CV_8UC1, cv::Scalar(0));
    g.mask[0].setTo(255);
    g.mask[1](cv::Rect(0, 0, 100, size.height)).setTo(255);
    for (int k = 1; k < 5; ++k) {
        const int y0 = std::max(0, 94 * k - 4), y1 = std::min(size.height, 94 * k + 12);
        g.mask[3](cv::Rect(100, y0, size.width - 100, y1 - y0)).setTo(255);
    }
    if (sd) {
        cv::Mat gt;
        sd->gt_stored.convertTo(gt, CV_32F, sd->width_ratio / sd->gt_div);
        cv::Mat jump(size, CV_8UC1, cv::Scalar(0));
        for (int y = 1; y + 1 < size.height; ++y)
            for (int x = 1; x + 1 < size.width; ++x) {
                const float c = gt.at<float>(y, x);
                if (c <= 0) continue;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const float n = gt.at<float>(y + dy, x + dx);
                        if (n > 0 && std::abs(n - c) > 2) jump.at<uint8_t>(y, x) = 255;
                    }
            }
        cv::dilate(jump, g.mask[4], cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
        g.mask[4](cv::Rect(0, 0, 100, size.height)).setTo(0);
    }
    g.mask[2](cv::Rect(100, 0, size.width - 100, std::max(0, size.height - 2 * r))).setTo(255);
    g.mask[2].setTo(0, g.mask[3]);
    g.mask[2].setTo(0, g.mask[4]);
    return g;
}

struct Agreement {
    double eq = 0, w1 = 0;
    long pixels = 0;
};

// In a region: % of pixels where the board is 1 below / 1 above the model,
// and "salt": the board at either end of the searched range (its first two or
// last three disparities) more than 8 away from the model.
struct Bias {
    double lower1 = 0, higher1 = 0, salt = 0;
};
Bias bias(const cv::Mat& board, const cv::Mat& model, const cv::Mat& mask, int d_first, int d_last) {
    long lo = 0, hi = 0, salt = 0, n = 0;
    for (int y = 0; y < board.rows; ++y)
        for (int x = 0; x < board.cols; ++x) {
            if (!mask.at<uint8_t>(y, x)) continue;
            const int b = board.at<uint8_t>(y, x), m = model.at<uint8_t>(y, x);
            lo += b == m - 1;
            hi += b == m + 1;
            salt += (b <= d_first + 1 || b >= d_last - 2) && std::abs(b - m) > 8;
            ++n;
        }
    const double k = n ? 100.0 / n : 0;
    return {lo * k, hi * k, salt * k};
}
Agreement agreement(const cv::Mat& a, const cv::Mat& b, const cv::Mat& mask) {
    long eq = 0, w1 = 0, n = 0;
    for (int y = 0; y < a.rows; ++y)
        for (int x = 0; x < a.cols; ++x) {
            if (!mask.at<uint8_t>(y, x)) continue;
            const int d = std::abs(int(a.at<uint8_t>(y, x)) - int(b.at<uint8_t>(y, x)));
            eq += d == 0;
            w1 += d <= 1;
            ++n;
        }
    return {n ? 100.0 * eq / n : 0, n ? 100.0 * w1 / n : 0, n};
}

// Board dump | model | difference, side by side. Difference colours: the
// dump's grey where equal, yellow where 1 apart, red where the board is
// higher by more than 1, blue where it is lower by more than 1.
cv::Mat difference_image(const cv::Mat& board, const cv::Mat& model, const std::string& title) {
    cv::Mat b3, m3, diff(board.size(), CV_8UC3);
    cv::Mat bg = board * 2, mg = model * 2;
    cv::cvtColor(bg, b3, cv::COLOR_GRAY2BGR);
    cv::cvtColor(mg, m3, cv::COLOR_GRAY2BGR);
    for (int y = 0; y < board.rows; ++y)
        for (int x = 0; x < board.cols; ++x) {
            const int bv = board.at<uint8_t>(y, x), mv = model.at<uint8_t>(y, x);
            const uint8_t grey = uint8_t(std::min(255, 2 * bv));
            cv::Vec3b c = {grey, grey, grey};
            if (bv - mv == 1 || mv - bv == 1) c = {0, 220, 255};
            else if (bv > mv) c = {40, 40, 255};
            else if (bv < mv) c = {255, 90, 0};
            diff.at<cv::Vec3b>(y, x) = c;
        }
    cv::Mat row;
    cv::hconcat(std::vector<cv::Mat>{b3, m3, diff}, row);
    cv::Mat out(row.rows + 24, row.cols, CV_8UC3, cv::Scalar(0, 0, 0));
    row.copyTo(out(cv::Rect(0, 24, row.cols, row.rows)));
    const std::string labels[3] = {"board: " + title, "model (--profile board)",
                                   "difference: red board higher, blue lower, yellow +-1"};
    for (int i = 0; i < 3; ++i)
        cv::putText(out, labels[i], cv::Point(i * board.cols + 6, 17), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                    cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    return out;
}

}  // namespace

void add_agreement_command(CLI::App& app) {
    auto* cmd = app.add_subcommand("agreement", "the golden model against the board's own disparity dumps, per region");
    auto shared = std::make_shared<std::string>(default_shared_dir());
    auto only = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    auto json_out = std::make_shared<bool>(false);
    auto sets = std::make_shared<std::vector<std::string>>();
    cmd->add_option("--shared", *shared, std::string("the shared/ folder with reference/ (") + kSharedDefaultHelp + ")");
    cmd->add_option("--only", *only, "only dumps whose file name contains this");
    cmd->add_option("--out", *out, "folder for the difference images (DUMP_diff.png) and agreement.md");
    cmd->add_option("--set", *sets, "KEY=VALUE on top of the board row's keys (to try a hypothesis)");
    cmd->add_flag("--json", *json_out, "print one JSON document instead of Markdown");
    cmd->callback([=] {
        const fs::path ref = refdata::reference_dir(*shared, "fpga");
        const fs::path mb = refdata::reference_dir(*shared, "middlebury");
        const std::vector<std::string> profile = profile_sets("board");
        {  // bad --set values fail here, before any data is read
            std::vector<std::string> all = profile;
            all.insert(all.end(), sets->begin(), sets->end());
            sgm_config_from_sets(all, 640, 480);
        }
        std::vector<const refdata::Dump*> todo;
        for (const refdata::Dump& d : refdata::dumps())
            if (only->empty() || std::string(d.file).find(*only) != std::string::npos) todo.push_back(&d);
        if (todo.empty()) throw Error("--only " + *only + ": no dump matches");
        if (!out->empty()) fs::create_directories(*out);

        json j;
        j["dumps"] = json::array();
        std::ostringstream md, summary;
        summary << "| dump | input | build | SPEC eq / +-1 % | board eq / +-1 % | board interior eq % | board x<100 eq % "
                   "| board salt % (share of the unequal) |\n"
                   "|---|---|---|---:|---:|---:|---:|---:|\n";
        // the mean over the D = 92 dumps (the paper's build and its variants): the figure the
        // fidelity goal is stated in
        struct Mean {
            int n = 0;
            double eq = 0, w1 = 0, interior = 0, left = 0, salt = 0;
        } mean;
        for (const refdata::Dump* d : todo) {
            const fs::path fpath = ref / "outputs" / d->file;
            if (!fs::is_regular_file(fpath)) throw Error("no FPGA dump: " + fpath.string() + " is missing");
            const cv::Mat fpga = read_unchanged(fpath.string());
            if (fpga.type() != CV_8UC1 || fpga.cols != 640 || fpga.rows != 480)
                throw Error(fpath.string() + ": expected an 8-bit 640x480 disparity map");
            const refdata::MiddleburyScene* sc = refdata::find_scene(d->scene);
            const refdata::SceneData sd = refdata::load_scene(mb / sc->name, *sc, fpga.size());
            cv::Mat l = sd.left, r = sd.right;
            std::string input = std::string("Middlebury ") + sc->name + " resized";
            if (d->input_left) {
                // the driver: cv2.imread(file, 0), cv2.resize to 640x480
                l = read_grey((ref / "inputs" / d->input_left).string());
                r = read_grey((ref / "inputs" / d->input_right).string());
                if (l.size() != fpga.size()) cv::resize(l, l, fpga.size(), 0, 0, cv::INTER_LINEAR);
                if (r.size() != fpga.size()) cv::resize(r, r, fpga.size(), 0, 0, cv::INTER_LINEAR);
                input = std::string("fpga/inputs/") + d->input_left;
            }
            const std::vector<std::string> build = {
                "sgm.disparities=" + std::to_string(d->disparities), "sgm.window=" + std::to_string(d->window)};
            // SPEC: the SPEC defaults with the build's D and window.
            const SgmConfig spec = sgm_config_from_sets(build, fpga.cols, fpga.rows);
            // board: the profile, the build's constants, one block (census_mgm_bit), then --set.
            std::vector<std::string> bsets = profile;
            bsets.insert(bsets.end(), build.begin(), build.end());
            for (const std::string& kv : {"sgm.p1=" + std::to_string(d->p1), "sgm.p2=" + std::to_string(d->p2),
                                          "sgm.d_skip_top=" + std::to_string(d->d_skip_top),
                                          "sgm.sum_bits=" + std::to_string(d->sum_bits),
                                          std::string("sgm.argmin_visible=") + (d->argmin_visible ? "true" : "false"),
                                          std::string("sgm.blocks=1")})
                bsets.push_back(kv);
            bsets.insert(bsets.end(), sets->begin(), sets->end());
            const SgmConfig board = sgm_config_from_sets(bsets, fpga.cols, fpga.rows);

            const cv::Mat ms = disparity(l, r, spec, 2), mbd = disparity(l, r, board, 2);
            const Regions rg = regions_of(fpga.size(), d->window / 2, &sd);
            std::string keys;
            for (size_t i = profile.size(); i < bsets.size(); ++i) keys += " --set " + bsets[i];
            json dj = {{"file", d->file}, {"scene", d->scene}, {"input", input}, {"build", d->build},
                       {"penalties", d->penalties}, {"board_keys", "--profile board" + keys}};
            md << "\n### " << d->file << "\n\nInput " << input << "; build " << d->build << "; P1=" << d->p1
               << ", P2=" << d->p2 << ", S " << (d->sum_bits ? std::to_string(d->sum_bits) + "-bit" : std::string("exact"))
               << ", argmin over " << (d->argmin_visible ? "d <= x" : "all d") << " (" << d->penalties
               << "). Board row: `stereo-vp match --profile board" << keys << "`.\n\n| model | " << kRegions[0];
            for (int i = 1; i < kNumRegions; ++i) md << " | " << kRegions[i];
            md << " | interior: board 1 lower / 1 higher / salt % |\n|---";
            for (int i = 0; i <= kNumRegions; ++i) md << "|---:";
            md << "|\n";
            Agreement a_spec[kNumRegions], a_board[kNumRegions];
            for (int which = 0; which < 2; ++which) {
                const cv::Mat& m = which ? mbd : ms;
                Agreement* a = which ? a_board : a_spec;
                md << "| " << (which ? "--profile board" : "SPEC") << " (eq / +-1 %)";
                json rj;
                for (int i = 0; i < kNumRegions; ++i) {
                    a[i] = agreement(m, fpga, rg.mask[i]);
                    md << " | " << fmt(a[i].eq, 1) << " / " << fmt(a[i].w1, 1);
                    rj[kRegions[i]] = {{"eq_pct", a[i].eq}, {"within1_pct", a[i].w1}, {"pixels", a[i].pixels}};
                }
                const Bias bs = bias(fpga, m, rg.mask[2], board.d_first, board.d_last());
                rj["interior_bias"] = {{"board_1_lower_pct", bs.lower1}, {"board_1_higher_pct", bs.higher1},
                                       {"salt_pct", bs.salt}};
                const double salt_all = bias(fpga, m, rg.mask[0], board.d_first, board.d_last()).salt;
                rj["salt_pct"] = salt_all;  // of all pixels
                rj["salt_share_of_unequal_pct"] = a[0].eq < 100 ? 100.0 * salt_all / (100.0 - a[0].eq) : 0.0;
                md << " | " << fmt(bs.lower1, 1) << " / " << fmt(bs.higher1, 1) << " / " << fmt(bs.salt, 1) << " |\n";
                dj[which ? "board" : "spec"] = rj;
            }
            md << "| pixels";
            for (int i = 0; i < kNumRegions; ++i) md << " | " << a_spec[i].pixels;
            md << " | |\n";
            const double salt = dj["board"]["salt_pct"], share = dj["board"]["salt_share_of_unequal_pct"];
            summary << "| " << d->file << " | " << input << " | " << d->build << " | " << fmt(a_spec[0].eq) << " / "
                    << fmt(a_spec[0].w1) << " | " << fmt(a_board[0].eq) << " / " << fmt(a_board[0].w1) << " | "
                    << fmt(a_board[2].eq) << " | " << fmt(a_board[1].eq) << " | " << fmt(salt) << " (" << fmt(share, 1)
                    << ") |\n";
            if (d->disparities == 92) {
                ++mean.n;
                mean.eq += a_board[0].eq, mean.w1 += a_board[0].w1, mean.interior += a_board[2].eq;
                mean.left += a_board[1].eq, mean.salt += salt;
            }
            if (!out->empty()) {
                std::string stem = d->file;
                stem = stem.substr(0, stem.size() - 4);
                const std::string png = (fs::path(*out) / (stem + "_diff.png")).string();
                write_image(png, difference_image(fpga, mbd, stem));
                dj["difference_image"] = png;
            }
            j["dumps"].push_back(dj);
        }
        if (mean.n > 0) {
            const double k = 1.0 / mean.n;
            summary << "| **mean of the " << mean.n << " D=92 dumps** | | | | " << fmt(mean.eq * k) << " / "
                    << fmt(mean.w1 * k) << " | " << fmt(mean.interior * k) << " | " << fmt(mean.left * k) << " | "
                    << fmt(mean.salt * k) << " |\n";
            j["mean_d92"] = {{"dumps", mean.n},           {"eq_pct", mean.eq * k},      {"within1_pct", mean.w1 * k},
                             {"interior_eq_pct", mean.interior * k}, {"x<100_eq_pct", mean.left * k},
                             {"salt_pct", mean.salt * k}};
        }
        std::ostringstream doc;
        doc << "## Agreement with the board's own disparity maps\n\n% of pixels equal / within 1 of the dump. "
               "SPEC: SPEC defaults with the build's D and window. Board: --profile board with the build's constants "
               "and one block.\n\n"
            << summary.str() << md.str();
        if (!out->empty()) write_text((fs::path(*out) / "agreement.md").string(), doc.str());
        if (*json_out) std::printf("%s\n", j.dump(2).c_str());
        else std::printf("%s", doc.str().c_str());
    });
}

}  // namespace svp::cli
