#pragma once
// Every parameter of a platform, typed: one struct per block, each with its
// table of keys (declared next to its fields, in the block's own folder), and
// the platform-level ones here. `Platform` is what the SoC is built from; the
// key registry (`stereo-vp keys`) is the union of the tables.
#include <string>
#include <vector>
#include "app/stereo_app.h"
#include "camera/camera.h"
#include "cpu/arm_cpu.h"
#include "ddr/ddr.h"
#include "svp/golden/config.h"
#include "svp/golden/params.h"
#include "elab/topology.h"

namespace svp {

struct BoardParams {
    std::string name = "zedboard";
    std::string device = "xc7z020";
    double pl_clock_mhz = 100;  // FCLK0: every accelerator's ap_clk
    static const ParamTable<BoardParams>& params();
};

struct SimParams {
    double quantum_ns = 10000;  // TLM global quantum (temporal decoupling)
    int threads = 0;            // golden compute of the SGM blocks at once (0 = all cores)
    static const ParamTable<SimParams>& params();
};

// The firmware's options (sw/app/stereo_app.h AppConfig: board code, so its
// keys are declared here, its defaults there).
const ParamTable<AppConfig>& firmware_params();
// The golden model's (image.*, sgm.*: D, window, penalties, sections, board options).
const ParamTable<SgmConfig>& sgm_params();

struct Platform {
    BoardParams board;
    SgmConfig sgm;  // the golden model's (image.*, sgm.*): the frame, the sections, the arithmetic
    DdrTiming ddr;
    CpuTiming cpu;
    CameraParams camera;
    AppConfig firmware;
    SimParams sim;
    // The IP groups of every registered kind, with each kind's own keys (a
    // kind's timing and function keys, remap.* / sgm.* timing / vga.*, are
    // read by its factory from there, not typed here: elab/ip_kind.h).
    Topology topo;
};

}  // namespace svp
