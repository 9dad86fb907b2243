// `stereo-vp run | sweep | regress`: the virtual platform.
#include <cstdio>
#include "commands.h"
#include "regress.h"
#include "report.h"
#include "run.h"
#include "sweep.h"
#include "svp/golden/error.h"

namespace svp::cli {

void add_platform_commands(CLI::App& app) {
    auto* cmd = app.add_subcommand("run", "simulate the SoC running the firmware");
    auto req = std::make_shared<RunRequest>();
    auto json_out = std::make_shared<bool>(false);
    cmd->add_option("--platform", req->platform, "platform description (YAML; default platform/zedboard.yml)");
    cmd->add_option("--set", req->sets, "KEY=VALUE override of any platform key");
    cmd->add_option("--left", req->left, "left input image (rectified unless --calib)");
    cmd->add_option("--right", req->right, "right input image");
    cmd->add_option("--calib", req->calib, "OpenCV stereo calibration: the inputs are raw, the remaps rectify");
    cmd->add_option("--frames", req->frames, "disparity frames to produce (firmware.frames)");
    cmd->add_option("--out", req->out, "output folder (report.json, disparity_NNNN.png, vga.png)");
    cmd->add_option("--vcd", req->vcd, "write a VCD waveform");
    cmd->add_option("--timeline", req->timeline, "write a Chrome/Perfetto trace-event JSON");
    cmd->add_flag("--json", *json_out, "print the report JSON instead of the table");
    cmd->callback([=] {
        const nlohmann::json r = run_platform(*req);
        if (*json_out) std::printf("%s\n", r.dump(2).c_str());
        else std::printf("%s", summary_table(r).c_str());
        if (!req->out.empty()) std::printf("results in %s\n", req->out.c_str());
    });
    add_sweep_command(app);
    add_regress_command(app);
}

}  // namespace svp::cli
