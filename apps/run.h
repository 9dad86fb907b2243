#pragma once
// One simulation run: inputs resolved, platform checked, SoC simulated,
// outputs written all-or-nothing.
#include <memory>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>
#include "elab/platform_config.h"
#include "svp/vp/timeline.h"

namespace svp {

struct Design;  // elab/soc.h

struct RunRequest {
    std::string platform;              // YAML (or .hwh) file, empty = built-in Zedboard defaults
    std::vector<std::string> sets;     // KEY=VALUE overrides
    std::string left, right, calib;    // inputs; empty = built-in scene. With a printf
                                       // pattern (left_%04d.png) an image sequence
    std::string video;                 // side-by-side stereo video (instead of left/right)
    std::string left_map, right_map;   // raw inputs rectified through these maps (FileStorage or the
                                       // board's .bin DDR words) instead of a --calib's
    int frames = 0;                    // 0 = firmware.frames from the platform
    std::string out;                   // output folder (empty: no files)
    std::string vcd, timeline;         // optional traces
    // --timeline-max-events: the timeline's cap on spans (Timeline::kDefaultMaxEvents); spans
    // past it are counted, not kept, and the run says so on stderr (issue 24 item 4)
    size_t timeline_max_events = Timeline::kDefaultMaxEvents;
    bool quiet = false;
    bool write_images = true;
    // Simulate even when the design does not fit the device (BRAM etc.), so a
    // sweep can show what the architecture would do on a bigger part; the
    // report still says resources.feasible = false and why.
    bool ignore_capacity = false;
    // --quality SET (apps/quality.h): the point's arithmetic scored on an
    // evaluation set, into the report's "quality"
    std::string quality;
    double quality_gt_scale = 1;       // a folder set's ground truth per pixel of disparity
    std::string shared;                // the shared/ folder (middlebury); empty = the build's default
    // The remote CPU port (models/cpu/remote_port.h): a program outside this
    // process is the CPU. remote_port = its mailbox file, ddr_file = the
    // shared file the DDR is mapped from; no camera input, no firmware.
    std::string remote_port, ddr_file;
    double max_sim_s = 0;              // remote port: simulated seconds a program may run (0 = 3600)
    // The design already elaborated from the platform and sets (a sweep or
    // explore point's: its parent elaborated it and the forked child shares
    // it): used as it is, with its checks' refusal (Design::error) thrown as
    // elaborate() would, instead of elaborating the same description again
    // (issue 22 item 3). `sets` and `frames` must then be empty: they are in
    // the design (`platform` only names its file in the report); so must the
    // inputs, the VCD and the remote port, which would change its keys.
    std::shared_ptr<const Design> design;
};

// Runs and returns the report; throws svp::Error (bad input, AXI errors).
nlohmann::json run_platform(const RunRequest& req);

// The platform file of the default board.
std::string default_platform_file();
PlatformConfig load_platform(const std::string& path, const std::vector<std::string>& sets);

}  // namespace svp
