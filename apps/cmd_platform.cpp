// `stereo-vp run | sweep | regress`: the virtual platform.
#include <cstdio>
#include "apps/commands.h"
#include "apps/quality.h"
#include "apps/regress.h"
#include "elab/report.h"
#include "apps/run.h"
#include "apps/explore/explore.h"
#include "apps/sweep/sweep.h"
#include "elab/platform_config.h"
#include "elab/profile.h"
#include "svp/golden/error.h"

namespace svp::cli {

void add_platform_commands(CLI::App& app) {
    {
        auto* keys = app.add_subcommand("keys", "list every platform key with its default, range and meaning");
        auto json_keys = std::make_shared<bool>(false);
        keys->add_flag("--json", *json_keys, "one JSON array of {key, kind, default, min, max, choices, help}");
        keys->callback([json_keys] {
            if (*json_keys) {
                nlohmann::json a = nlohmann::json::array();
                static const char* kinds[] = {"int", "real", "text", "flag"};
                for (const KeySpec& k : key_registry()) {
                    nlohmann::json j = {{"key", k.key}, {"kind", kinds[k.kind]}, {"default", k.fallback}, {"help", k.help}};
                    if (k.kind == KeySpec::Int || k.kind == KeySpec::Real) {
                        j["min"] = k.min;
                        j["max"] = k.max;
                    }
                    if (!k.choices.empty()) j["choices"] = k.choices;
                    a.push_back(j);
                }
                std::printf("%s\n", a.dump(2).c_str());
                return;
            }
            for (const KeySpec& k : key_registry()) {
                std::string range;
                const bool address = k.kind == KeySpec::Int && k.max >= 0x10000000;  // bases and strides: hex
                if (k.kind == KeySpec::Int && !k.choices.empty()) {
                    for (const auto& c : k.choices) range += (range.empty() ? "" : "|") + c;
                } else if (k.kind == KeySpec::Int) {
                    char b[64];
                    if (address) std::snprintf(b, sizeof b, "[0x%llX, 0x%llX]", (unsigned long long)k.min, (unsigned long long)k.max);
                    else std::snprintf(b, sizeof b, "[%lld, %lld]", (long long)k.min, (long long)k.max);
                    range = b;
                } else if (k.kind == KeySpec::Real) {
                    char b[64];
                    std::snprintf(b, sizeof b, "[%g, %g]", k.min, k.max);
                    range = b;
                } else if (k.kind == KeySpec::Flag) {
                    range = "true|false";
                } else {
                    for (const auto& c : k.choices) range += (range.empty() ? "" : "|") + c;
                }
                std::printf("%-36s %-12s %-26s %s\n", k.key.c_str(), k.fallback.c_str(), range.c_str(), k.help.c_str());
            }
        });
    }
    auto* cmd = app.add_subcommand("run", "simulate the SoC running the firmware");
    auto req = std::make_shared<RunRequest>();
    auto json_out = std::make_shared<bool>(false);
    add_platform_option(cmd, req->platform);
    auto profile = std::make_shared<std::string>();
    cmd->add_option("--set", req->sets, "KEY=VALUE override of any platform key");
    add_profile_option(cmd, *profile);
    cmd->add_option("--left", req->left, "left input image, or a printf pattern of a sequence (rectified unless --calib)");
    cmd->add_option("--right", req->right, "right input image (or pattern)");
    cmd->add_option("--video", req->video, "side-by-side stereo video (left half | right half)");
    cmd->add_option("--calib", req->calib, "OpenCV stereo calibration: the inputs are raw, the remaps rectify");
    cmd->add_option("--left-map", req->left_map,
                    "the left remap's map (FileStorage, or the board's .bin DDR words): the inputs are raw; with --right-map");
    cmd->add_option("--right-map", req->right_map, "the right remap's map (as --left-map)");
    // the remote CPU port (models/cpu/remote_port.h): what `python3 -m stereo_vp.pynq` starts
    cmd->add_option("--remote-port", req->remote_port,
                    "mailbox file of a program outside the simulator that is the CPU (stereo_vp.pynq); no firmware runs");
    cmd->add_option("--ddr-file", req->ddr_file, "with --remote-port: the file the DDR's 512 MiB are shared from");
    cmd->add_option("--max-sim-s", req->max_sim_s, "with --remote-port: simulated seconds the program may run (default 3600)");
    add_frames_option(cmd, req->frames, "disparity frames to produce");
    cmd->add_option("--out", req->out,
                    "output folder (report.json, disparity_NNNN.png, vga.png); a rerun into it replaces the earlier run "
                    "(default: none, only the report on stdout)");
    // "-" is not stdout here (the report or --json owns it): refused, not a file named "-.vcd" (issue 24)
    auto not_stdout = [](const char* what) {
        return CLI::Validator(
            [what](std::string& v) { return v == "-" ? std::string(what) + " goes to a file: give its name, not '-'" : std::string(); },
            "");
    };
    cmd->add_option("--vcd", req->vcd, "write a VCD waveform")->check(not_stdout("the VCD"));
    cmd->add_option("--timeline", req->timeline, "write a Chrome/Perfetto trace-event JSON")->check(not_stdout("the timeline"));
    cmd->add_option("--timeline-max-events", req->timeline_max_events,
                    "spans the timeline keeps, 1..100000000 (default " + std::to_string(Timeline::kDefaultMaxEvents) +
                        "); past it they are counted and the run warns")
        ->check(CLI::Range(size_t(1), size_t(100000000)).description(""))
        ->needs("--timeline");
    cmd->add_flag("--json", *json_out, "print the report JSON instead of the table (stdout: that document only)");
    cmd->add_flag("--quiet,-q", req->quiet, "no progress on stderr");
    add_quality_options(cmd, req->quality, req->quality_gt_scale, req->shared, "the run");
    cmd->callback([=] {
        if (!profile->empty()) {
            std::vector<std::string> sets = profile_sets(*profile);
            sets.insert(sets.end(), req->sets.begin(), req->sets.end());
            req->sets = sets;
        }
        const nlohmann::json r = run_platform(*req);
        if (*json_out) {
            std::printf("%s\n", r.dump(2).c_str());
        } else {
            std::printf("%s", summary_table(r).c_str());
            if (!req->out.empty()) std::printf("results in %s\n", req->out.c_str());
        }
    });
    add_sweep_command(app);
    add_explore_command(app);
    add_regress_command(app);
}

}  // namespace svp::cli
