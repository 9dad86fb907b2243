// `stereo-vp match | remap | eval`: the golden models alone, no simulation.
#include "apps/commands.h"
#include "apps/match.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <iostream>
#include <opencv2/imgproc.hpp>
#include "svp/golden/error.h"
#include "svp/golden/eval.h"
#include "svp/golden/image_io.h"
#include "svp/golden/remap.h"
#include "elab/profile.h"
#include "svp/golden/disparity.h"

namespace svp::cli {

void add_golden_commands(CLI::App& app) {
    {
        auto* cmd = app.add_subcommand("match", "golden disparity of a rectified pair (no SystemC)");
        auto left = std::make_shared<std::string>(), right = std::make_shared<std::string>(),
             out = std::make_shared<std::string>();
        auto sets = std::make_shared<std::vector<std::string>>();
        auto threads = std::make_shared<unsigned>(0);
        auto profile = std::make_shared<std::string>();
        cmd->add_option("--left", *left, "left (reference) image")->required();
        cmd->add_option("--right", *right, "right image")->required();
        cmd->add_option("--set", *sets, "KEY=VALUE of an sgm.* key (stereo-vp keys lists them)");
        add_profile_option(cmd, *profile);
        cmd->add_option("--out", *out, "disparity PNG/PGM")->required();
        cmd->add_option("--jobs,--threads", *threads, "worker threads for the sections, 0..256 (0 = all cores; default 0)")->check(CLI::Range(0, 256).description(""));
        auto json = std::make_shared<bool>(false);
        auto colour = std::make_shared<std::string>();
        cmd->add_flag("--json", *json, "print one JSON object (size, valid pixels, output file)");
        cmd->add_option("--colour", *colour, "also write a colour-mapped PNG with its disparity scale");
        cmd->callback([=] {
            const cv::Mat l = read_grey(*left), r = read_grey(*right);
            if (l.size() != r.size())
                throw Error("left " + *left + " is " + std::to_string(l.cols) + "x" + std::to_string(l.rows) +
                            " but right " + *right + " is " + std::to_string(r.cols) + "x" + std::to_string(r.rows));
            std::vector<std::string> all = profile->empty() ? std::vector<std::string>{} : profile_sets(*profile);
            all.insert(all.end(), sets->begin(), sets->end());
            // a key match does not take, named with the registry's nearest sgm.* key (issue 24 item 5;
            // apps/match.cpp is the Python module's too, which has no key registry)
            for (const std::string& kv : all) {
                const size_t eq = kv.find('=');
                if (eq == std::string::npos || eq == 0) continue;  // (match_disparity says what is wrong with it)
                const std::string key = kv.substr(0, eq);
                SgmConfig probe;
                if (probe.set(key, kv.substr(eq + 1))) continue;
                const std::string near = did_you_mean_key(key);
                if (near.rfind(" (did you mean 'sgm.", 0) == 0) throw Error("unknown key '" + key + "'" + near);
            }
            const cv::Mat d = match_disparity(l, r, all, *threads);
            write_image(*out, d);
            if (!colour->empty())
                write_image(*colour, colour_disparity(d, sgm_config_from_sets(all, l.cols, l.rows).disparities - 1));
            if (*json)
                std::printf("{\"out\": %s, \"width\": %d, \"height\": %d, \"valid_pixels\": %d}\n",
                            nlohmann::json(*out).dump().c_str(), d.cols, d.rows, cv::countNonZero(d));
        });
    }
    {
        auto* cmd = app.add_subcommand(
            "remap", "fixed-point remap of one image, as the board's remap IP computes it (or cv::remap's, a key)");
        auto in = std::make_shared<std::string>(), map = std::make_shared<std::string>(),
             out = std::make_shared<std::string>();
        auto sets = std::make_shared<std::vector<std::string>>();
        cmd->add_option("--in", *in, "raw image")->required();
        cmd->add_option("--map", *map,
                        "OpenCV FileStorage map (map1/map2 or rmap0/rmap1), or the board's DDR words (.bin, 4 bytes a pixel)")
            ->required();
        cmd->add_option("--set", *sets, "remap.arithmetic=board (default: the board's IP) or opencv (bit-exact with cv::remap)");
        cmd->add_option("--out", *out, "rectified PNG/PGM")->required();
        auto json = std::make_shared<bool>(false);
        cmd->add_flag("--json", *json, "print one JSON object (size, arithmetic, output file)");
        cmd->callback([=] {
            RemapArithmetic arithmetic = RemapArithmetic::board;
            for (const std::string& kv : *sets) {  // checked before any file is read
                const auto eq = kv.find('=');
                if (eq == std::string::npos || eq == 0) throw Error("--set '" + kv + "': expected KEY=VALUE");
                if (kv.compare(0, eq, "remap.arithmetic") != 0)
                    throw Error("unknown key '" + kv.substr(0, eq) + "' (remap takes remap.arithmetic)");
                arithmetic = remap_arithmetic_from(kv.substr(eq + 1));
            }
            const cv::Mat src = read_grey(*in);
            // a .bin has no header: it is the map of a frame of the raw image's size
            const FixedMap m = load_map(*map, src.cols, src.rows);
            if (m.width() != src.cols || m.height() != src.rows)
                throw Error(*map + ": map is " + std::to_string(m.width()) + "x" + std::to_string(m.height()) +
                            " but " + *in + " is " + std::to_string(src.cols) + "x" + std::to_string(src.rows));
            write_image(*out, remap_fixed(src, m, arithmetic));
            if (*json)
                std::printf("{\"out\": %s, \"width\": %d, \"height\": %d, \"arithmetic\": \"%s\"}\n",
                            nlohmann::json(*out).dump().c_str(), m.width(), m.height(), remap_arithmetic_name(arithmetic));
        });
    }
    {
        auto* cmd = app.add_subcommand("eval", "accuracy of a disparity map against ground truth");
        auto disp = std::make_shared<std::string>(), gt = std::make_shared<std::string>(),
             mask = std::make_shared<std::string>();
        auto opt = std::make_shared<EvalOptions>();
        auto json = std::make_shared<bool>(false);
        cmd->add_option("--disparity,--in", *disp, "8-bit disparity image")->required();
        cmd->add_option("--gt", *gt, "ground-truth image (0, NaN and Inf = unknown)")->required();
        cmd->add_option("--gt-scale", opt->gt_scale, "ground-truth value per pixel of disparity, in [1e-6, 1e6]")->required();
        cmd->add_option("--mask", *mask, "evaluate only where the mask is nonzero");
        cmd->add_option("--x-min", opt->x_min, "ignore columns left of this");
        cmd->add_option("--threshold", opt->thresholds, "bad-pixel thresholds in pixels (default 1 5)");
        cmd->add_flag("--valid-only", opt->valid_only,
                      "leave invalid (0) disparities out of RMSE and bad-T (still counted as invalid): the paper's protocol");
        cmd->add_flag("--json", *json, "print one JSON object");
        cmd->callback([=] {
            EvalOptions o = *opt;
            const cv::Mat d = read_unchanged(*disp), g = read_unchanged(*gt);
            if (d.depth() != CV_8U)
                throw Error(*disp + ": a disparity map is 8-bit (SPEC 1); this one has " + std::to_string(8 * d.elemSize1()) +
                            "-bit values");
            if (!mask->empty()) {
                o.mask = read_unchanged(*mask);
                if (o.mask.depth() != CV_8U) throw Error(*mask + ": mask must be 8-bit");
            }
            const EvalResult r = evaluate(d, g, o);
            if (r.pixels == 0)
                throw Error(*gt + ": no pixel has known ground truth (a finite value > 0) inside the mask at x >= --x-min");
            if (*json) {
                std::printf("{\"pixels\": %ld, \"rmse\": %.4f, \"invalid\": %ld", r.pixels, r.rmse, r.invalid);
                for (size_t i = 0; i < o.thresholds.size(); ++i)
                    std::printf(", \"bad_%g_pct\": %.4f", o.thresholds[i], r.bad_pct[i]);
                std::printf("}\n");
            } else {
                std::printf("pixels %ld  rmse %.3f", r.pixels, r.rmse);
                for (size_t i = 0; i < o.thresholds.size(); ++i)
                    std::printf("  bad>%g %.2f%%", o.thresholds[i], r.bad_pct[i]);
                std::printf("  invalid %ld\n", r.invalid);
            }
        });
    }
}

}  // namespace svp::cli
