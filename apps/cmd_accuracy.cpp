// `stereo-vp accuracy`: the paper's accuracy table (its Table "Accuracy
// metric of ours disparity image pixels as compared to ground truth") under
// the evaluation protocol that reproduces it best, found by trying every
// protocol of a small space (below) and printed with the search itself.
//
// Inputs as the authors fed the board (reference_data.h). The paper says only
// "RMSE" and "% erroneous disparities, 5 pixel tolerance, no post-processing";
// what it leaves open is the protocol space searched here:
//   columns       all, or x >= D (the band where no disparity can be matched excluded)
//   invalid (0)   counted as a prediction of 0, or left out (valid pixels only)
//   mask          every pixel with known ground truth, or the non-occluded ones
//                 (Middlebury occl.png where it exists), or non-occluded from
//                 occl.png or a left-right check of the two ground truths
//   gt scale      disparity at 640 columns (x 640 / original width), or as stored
//                 (disparity at the original width)
//   gt rounding   exact, or rounded to whole pixels
// and, for the model, the SPEC defaults or --profile board. Distance to the
// paper: the mean over its four scenes of the relative errors of RMSE and
// of "> 5 px", in percent.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <sstream>
#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include "apps/commands.h"
#include "util/install_paths.h"
#include "util/progress.h"
#include "elab/profile.h"
#include "apps/reference_data.h"
#include "svp/golden/disparity.h"
#include "svp/golden/error.h"
#include "svp/golden/image_io.h"


namespace svp::cli {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

struct PaperRow {
    const char* scene;
    double rmse, bad5;
};
// The paper's table, for the scenes in reference/middlebury (it also lists
// Moebius, Laundry and Reindeer, which are not there).
const PaperRow kPaper[] = {{"Teddy", 5.43, 11}, {"Dolls", 6.79, 17}, {"Books", 6.82, 20}, {"Art", 9.24, 30}};
const PaperRow* paper_row(const std::string& s) {
    for (const PaperRow& p : kPaper)
        if (s == p.scene) return &p;
    return nullptr;
}

struct Protocol {
    bool band = false;        // x >= D only
    bool valid_only = false;  // invalid (0) left out
    int mask = 0;             // 0 all known, 1 occl.png, 2 occl.png or left-right check
    bool native = false;      // gt at the original width
    bool rounded = false;     // gt rounded to whole pixels
    std::string name() const {
        static const char* masks[3] = {"all known gt", "nonocc (occl.png)", "nonocc (occl.png | LR check)"};
        return std::string(band ? "x>=D" : "all columns") + ", " + (valid_only ? "valid only" : "invalid=0") + ", " +
               masks[mask] + ", gt " + (native ? "as stored" : "x640/w") + (rounded ? " rounded" : "");
    }
    json to_json() const {
        return {{"columns", band ? "x>=D" : "all"}, {"invalid", valid_only ? "excluded" : "as 0"},
                {"mask", mask == 0 ? "none" : mask == 1 ? "occl.png" : "occl.png or left-right check"},
                {"gt_scale", native ? "as stored" : "640/width"}, {"gt_rounding", rounded ? "rounded" : "exact"}};
    }
};

std::vector<Protocol> protocol_space() {
    std::vector<Protocol> out;
    for (int band = 0; band < 2; ++band)
        for (int valid = 0; valid < 2; ++valid)
            for (int mask = 0; mask < 3; ++mask)
                for (int native = 0; native < 2; ++native)
                    for (int rounded = 0; rounded < 2; ++rounded)
                        out.push_back({band == 1, valid == 1, mask, native == 1, rounded == 1});
    return out;
}

struct Score {
    double rmse = 0, bad5 = 0, bad1 = 0, invalid_pct = 0;
    long pixels = 0;
};

Score score(const cv::Mat& disp, const refdata::SceneData& sd, const Protocol& p, int band_d) {
    double se = 0;
    long n = 0, b5 = 0, b1 = 0, inv = 0;
    const bool have_mask = !sd.nonocc.empty() && (p.mask == 2 || (p.mask == 1 && sd.nonocc_from_file));
    const double scale = p.native ? 1.0 : sd.width_ratio;
    for (int y = 0; y < disp.rows; ++y)
        for (int x = p.band ? band_d : 0; x < disp.cols; ++x) {
            const double stored = sd.gt_stored.depth() == CV_16U ? sd.gt_stored.at<uint16_t>(y, x)
                                                                 : sd.gt_stored.at<uint8_t>(y, x);
            if (stored <= 0) continue;
            if (p.mask && have_mask && sd.nonocc.at<uint8_t>(y, x) == 0) continue;
            double g = stored / sd.gt_div * scale;
            if (p.rounded) g = std::round(g);
            const int d = disp.at<uint8_t>(y, x);
            if (d == 0) {
                ++inv;
                if (p.valid_only) continue;
            }
            const double e = std::abs(d - g);
            se += e * e;
            ++n;
            b5 += e > 5;
            b1 += e > 1;
        }
    Score s;
    s.pixels = n;
    if (n) {
        s.rmse = std::sqrt(se / n);
        s.bad5 = 100.0 * b5 / n;
        s.bad1 = 100.0 * b1 / n;
    }
    s.invalid_pct = 100.0 * inv / std::max(1L, n + (p.valid_only ? inv : 0));
    return s;
}

cv::Mat run_sgbm(const cv::Mat& l, const cv::Mat& r, int bs) {
    // numDisparities must be a multiple of 16: 96 >= the model's 92. No
    // post-processing (the paper has none): uniqueness, speckle and the
    // left-right check off; preFilterCap 63 as in OpenCV's stereo_match sample.
    auto sgbm = cv::StereoSGBM::create(0, 96, bs, 8 * bs * bs, 32 * bs * bs, 0, 63, 0, 0, 0, cv::StereoSGBM::MODE_SGBM);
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

// The algorithms compared, in column order.
enum Algo { kSpec, kBoard, kDump, kSgbm, kAlgos };
const char* kAlgoName[kAlgos] = {"golden SPEC", "golden --profile board", "board's own dump", "OpenCV SGBM"};

struct SceneRun {
    const refdata::MiddleburyScene* scene;
    refdata::SceneData data;
    cv::Mat disp[kAlgos];  // empty: no such map (no dump of the scene)
    std::string dump_file;
    cv::Mat default_disp[2];  // with --set: the two golden models at their defaults (for the protocol search)
};

// Mean relative distance (%) to the paper over its scenes; < 0 when a scene lacks the map.
double distance(const std::vector<SceneRun>& runs, Algo a, const Protocol& p, int band_d) {
    double sum = 0;
    int n = 0;
    for (const SceneRun& r : runs) {
        const PaperRow* pr = paper_row(r.scene->name);
        if (!pr) continue;
        if (r.disp[a].empty()) return -1;
        const Score s = score(r.disp[a], r.data, p, band_d);
        sum += 0.5 * (std::abs(s.rmse - pr->rmse) / pr->rmse + std::abs(s.bad5 - pr->bad5) / pr->bad5);
        ++n;
    }
    return n ? 100.0 * sum / n : -1;
}

}  // namespace

void add_accuracy_command(CLI::App& app) {
    auto* cmd = app.add_subcommand("accuracy", "the paper's Middlebury accuracy table under the protocol that fits it best");
    auto shared = std::make_shared<std::string>(default_shared_dir());
    auto out = std::make_shared<std::string>();
    auto json_out = std::make_shared<bool>(false);
    auto bs = std::make_shared<int>(5);
    auto sets = std::make_shared<std::vector<std::string>>();
    cmd->add_option("--set", *sets,
                    "KEY=VALUE, an sgm.* key applied to both golden models (SPEC defaults and --profile board), "
                    "e.g. sgm.cost_bits=6 (repeatable)");
    cmd->add_option("--shared", *shared, std::string("the shared/ folder with reference/ (") + kSharedDefaultHelp + ")");
    cmd->add_option("--out", *out, "also write the Markdown to this file");
    cmd->add_option("--sgbm-block", *bs, "StereoSGBM blockSize (odd, 1..11; default 5)");
    cmd->add_flag("--json", *json_out, "print one JSON document instead of Markdown");
    cmd->callback([=] {
        if (*bs < 1 || *bs % 2 == 0 || *bs > 11) throw Error("--sgbm-block must be odd, 1..11");
        const fs::path mb = refdata::reference_dir(*shared, "middlebury");
        const fs::path dumps_dir = refdata::reference_dir(*shared, "fpga/outputs");
        // SPEC defaults: 640x480, D=92, 7x7, P1=8, P2=96, 5 sections; --set on top of both models
        const SgmConfig spec = sgm_config_from_sets(*sets, 640, 480);
        std::vector<std::string> board_sets = profile_sets("board");
        board_sets.insert(board_sets.end(), sets->begin(), sets->end());
        const SgmConfig board = sgm_config_from_sets(board_sets, spec.width, spec.height);
        const SgmConfig default_board = sgm_config_from_sets(profile_sets("board"), spec.width, spec.height);
        const cv::Size size(spec.width, spec.height);
        const int band_d = spec.disparities;

        std::vector<SceneRun> runs;
        // progress on stderr (a bar on a terminal, a line every ~10 s otherwise): each
        // scene is matched three times (SPEC, board, SGBM), the longest part
        Progress progress("accuracy", refdata::middlebury_scenes().size(), "scenes");
        for (const refdata::MiddleburyScene& s : refdata::middlebury_scenes()) {
            progress.update(runs.size());
            SceneRun r;
            r.scene = &s;
            r.data = refdata::load_scene(mb / s.name, s, size);
            r.disp[kSpec] = disparity(r.data.left, r.data.right, spec, 2);
            r.disp[kBoard] = disparity(r.data.left, r.data.right, board, 2);
            if (!sets->empty()) {
                r.default_disp[kSpec] = disparity(r.data.left, r.data.right, SgmConfig{}, 2);
                r.default_disp[kBoard] = disparity(r.data.left, r.data.right, default_board, 2);
            }
            r.disp[kSgbm] = run_sgbm(r.data.left, r.data.right, *bs);
            for (const refdata::Dump& d : refdata::dumps()) {  // the first dump of the scene (the D=92 build)
                if (!d.scene || std::string(d.scene) != s.name) continue;
                const fs::path f = dumps_dir / d.file;
                if (!fs::is_regular_file(f)) continue;
                r.disp[kDump] = read_unchanged(f.string());
                if (r.disp[kDump].type() != CV_8UC1 || r.disp[kDump].size() != size)
                    throw Error(f.string() + ": expected an 8-bit " + std::to_string(size.width) + "x" +
                                std::to_string(size.height) + " disparity map");
                r.dump_file = d.file;
                break;
            }
            runs.push_back(std::move(r));
        }

        progress.update(runs.size());
        progress.finish();
        // The search.
        const std::vector<Protocol> space = protocol_space();
        struct Tried {
            Protocol p;
            double dist[kAlgos];
        };
        // The protocol is the paper's, found with the models at their defaults: with --set
        // the search runs on the default models' maps, and the --set models are scored
        // under the protocol it finds (so figures with and without --set compare).
        std::vector<SceneRun> search = runs;
        if (!sets->empty())
            for (SceneRun& r : search)
                for (Algo a : {kSpec, kBoard}) r.disp[a] = r.default_disp[a];
        std::vector<Tried> tried;
        for (const Protocol& p : space) {
            Tried t{p, {}};
            for (int a = 0; a < kAlgos; ++a) t.dist[a] = distance(search, Algo(a), p, band_d);
            tried.push_back(t);
        }
        auto model_best = [](const Tried& t) { return std::min(t.dist[kSpec], t.dist[kBoard]); };
        std::stable_sort(tried.begin(), tried.end(),
                         [&](const Tried& a, const Tried& b) { return model_best(a) < model_best(b); });
        const Tried& best = tried.front();
        const Algo best_algo = best.dist[kBoard] <= best.dist[kSpec] ? kBoard : kSpec;
        const Protocol readme;  // the README's earlier protocol: everything counted, gt at 640
        // `--quality`'s protocol (apps/quality.cpp: x >= D, valid only, every pixel of known
        // ground truth, gt at 640 columns: a folder set has no occlusion mask), whichever wins
        Protocol quality;
        quality.band = true;
        quality.valid_only = true;

        json j;
        j["paper"] = json::array();
        for (const PaperRow& p : kPaper) j["paper"].push_back({{"scene", p.scene}, {"rmse", p.rmse}, {"bad5_pct", p.bad5}});
        j["sets"] = *sets;  // --set, on both models
        j["protocol_from"] = sets->empty() ? "these models" : "the models without --set";
        j["best"] = {{"protocol", best.p.to_json()}, {"name", best.p.name()}, {"model", kAlgoName[best_algo]},
                     {"distance_pct", best.dist[best_algo]}};
        j["readme_protocol"] = readme.to_json();
        j["quality_protocol"] = {{"name", quality.name()}, {"protocol", quality.to_json()}};
        j["scenes"] = json::array();
        std::ostringstream md;
        md << "## Accuracy: the paper's table reproduced\n\n"
           << "Best protocol (of " << space.size() << " tried, with the SPEC defaults and with --profile board): **"
           << best.p.name() << "**, model **" << kAlgoName[best_algo] << "**: mean distance to the paper "
           << fmt(best.dist[best_algo], 1) << " % (relative error of RMSE and of > 5 px, averaged over its scenes).\n\n"
           << "| Scene | paper RMSE | paper >5 px % | " << kAlgoName[best_algo] << " RMSE | >5 px % | board's dump RMSE | >5 px % "
           << "| SGBM RMSE | >5 px % | README protocol, golden SPEC: RMSE | >5 px % |\n"
           << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
        std::ostringstream close;
        for (const SceneRun& r : runs) {
            const PaperRow* pr = paper_row(r.scene->name);
            const Score m = score(r.disp[best_algo], r.data, best.p, band_d);
            const Score sg = score(r.disp[kSgbm], r.data, best.p, band_d);
            const Score old = score(r.disp[kSpec], r.data, readme, band_d);
            Score du;
            if (!r.disp[kDump].empty()) du = score(r.disp[kDump], r.data, best.p, band_d);
            md << "| " << r.scene->name << " | " << (pr ? fmt(pr->rmse) : "-") << " | " << (pr ? fmt(pr->bad5, 0) : "-")
               << " | " << fmt(m.rmse) << " | " << fmt(m.bad5, 1) << " | "
               << (r.disp[kDump].empty() ? "-" : fmt(du.rmse)) << " | " << (r.disp[kDump].empty() ? "-" : fmt(du.bad5, 1))
               << " | " << fmt(sg.rmse) << " | " << fmt(sg.bad5, 1) << " | " << fmt(old.rmse) << " | " << fmt(old.bad5, 1)
               << " |\n";
            if (pr)
                close << (close.tellp() ? "; " : "") << r.scene->name << " RMSE " << fmt(m.rmse) << " vs " << fmt(pr->rmse)
                      << " (" << (m.rmse >= pr->rmse ? "+" : "") << fmt(100 * (m.rmse - pr->rmse) / pr->rmse, 0)
                      << " %), > 5 px " << fmt(m.bad5, 1) << " vs " << fmt(pr->bad5, 0) << " ("
                      << (m.bad5 >= pr->bad5 ? "+" : "") << fmt(m.bad5 - pr->bad5, 1) << " points)";
            json sj = {{"scene", r.scene->name},
                       {"original", std::to_string(r.data.original.width) + "x" + std::to_string(r.data.original.height)},
                       {"nonocc_mask", r.data.nonocc.empty() ? "none" : r.data.nonocc_from_file ? "occl.png" : "left-right check"},
                       {"model", {{"rmse", m.rmse}, {"bad5_pct", m.bad5}, {"bad1_pct", m.bad1}, {"pixels", m.pixels}}},
                       {"sgbm", {{"rmse", sg.rmse}, {"bad5_pct", sg.bad5}}},
                       {"readme_protocol_spec", {{"rmse", old.rmse}, {"bad5_pct", old.bad5}, {"invalid_pct", old.invalid_pct}}}};
            // both golden models under the best protocol (the table shows the closer one)
            for (Algo a : {kSpec, kBoard}) {
                const Score g = score(r.disp[a], r.data, best.p, band_d);
                sj[a == kSpec ? "golden_spec" : "golden_board"] = {{"rmse", g.rmse}, {"bad5_pct", g.bad5}, {"bad1_pct", g.bad1}};
            }
            {
                const Score q = score(r.disp[kBoard], r.data, quality, band_d);
                sj["quality_protocol_board"] = {{"rmse", q.rmse}, {"bad5_pct", q.bad5}, {"bad1_pct", q.bad1}};
            }
            if (pr) sj["paper"] = {{"rmse", pr->rmse}, {"bad5_pct", pr->bad5}};
            if (!r.disp[kDump].empty()) sj["dump"] = {{"file", r.dump_file}, {"rmse", du.rmse}, {"bad5_pct", du.bad5}};
            j["scenes"].push_back(sj);
        }
        // Every dump of a Middlebury scene under the best protocol (the table shows the first).
        md << "\nHow close: " << close.str() << ".\n\nEvery board dump under this protocol:";
        j["dumps"] = json::array();
        for (const refdata::Dump& d : refdata::dumps()) {
            const fs::path f = dumps_dir / d.file;
            const SceneRun* run = nullptr;
            for (const SceneRun& r : runs)
                if (d.scene && std::string(d.scene) == r.scene->name) run = &r;
            if (!run || !fs::is_regular_file(f)) continue;
            const cv::Mat dm = read_unchanged(f.string());
            if (dm.type() != CV_8UC1 || dm.size() != size) throw Error(f.string() + ": expected an 8-bit 640x480 map");
            const Score ds = score(dm, run->data, best.p, band_d);
            md << " " << d.file << " RMSE " << fmt(ds.rmse) << " / " << fmt(ds.bad5, 1) << " %;";
            j["dumps"].push_back({{"file", d.file}, {"scene", d.scene}, {"rmse", ds.rmse}, {"bad5_pct", ds.bad5}});
        }
        md << "\n\n"
           << "Models: golden SPEC = SPEC defaults (D=92, 7x7, P1=8, P2=96, 5 sections); --profile board = "
              "platform/profiles/board.yml"
           << (sets->empty() ? std::string() : [&] {
                  std::string t = "; both with --set";
                  for (const std::string& kv : *sets) t += " " + kv;
                  return t + " (the protocol and the search below: the models without --set)";
              }())
           << ". Board's dumps: reference/fpga/outputs (Teddy: teddy_7sr_7ws, from the "
              "fpga/inputs ppm; Books: books_7sr; Dolls: Dolls; Art: art, an earlier D=64 build; Cones: cones, D=64). "
              "SGBM: OpenCV " CV_VERSION " MODE_SGBM, numDisparities 96, blockSize "
           << *bs << ", P1 " << 8 * *bs * *bs << ", P2 " << 32 * *bs * *bs
           << ", no post-processing. Inputs: Middlebury views read grey and resized to 640x480 (INTER_LINEAR), "
              "ground truth INTER_NEAREST.\n\n"
           << "### The search (distance to the paper, %; lower is closer)\n\n"
           << "| protocol | golden SPEC | golden --profile board | board's dumps | SGBM |\n|---|---:|---:|---:|---:|\n";
        j["search"] = json::array();
        for (const Tried& t : tried) {
            md << "| " << t.p.name();
            json tj = {{"protocol", t.p.to_json()}, {"name", t.p.name()}};
            static const char* keys[kAlgos] = {"spec", "board", "dump", "sgbm"};
            for (int a = 0; a < kAlgos; ++a) {
                md << " | " << (t.dist[a] < 0 ? "-" : fmt(t.dist[a], 1));
                tj["distance_pct"][keys[a]] = t.dist[a];
            }
            md << " |\n";
            j["search"].push_back(tj);
        }
        if (!out->empty()) write_text(*out, md.str());
        if (*json_out) std::printf("%s\n", j.dump(2).c_str());
        else std::printf("%s", md.str().c_str());
    });
}

}  // namespace svp::cli
