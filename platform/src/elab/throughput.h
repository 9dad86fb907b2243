#pragma once
// The design's throughput from the simulated schedule (issue 21): the rate
// every stage allows, and the steady-state rate the run shows when it is long
// enough to show one. The report's `fps` and the power model both come from
// here, so a short run never shows one stage's figure as the design's.
//
// Two kinds of work share the design's resources:
//   frame-driven: the remap IPs, the SGM blocks and the firmware do a fixed
//                 amount of work per frame (per run of a block), so at a rate
//                 of F frames/s a block is busy  F / P x (busy per run)
//                 (P pipelines, frames dealt in turn, a block runs for 1 in P);
//   time-driven:  the camera captures at camera.fps and the VGA reads a whole
//                 framebuffer every refresh, whatever the frame rate.
// A stage's bound is the frame rate at which it would be 100 % busy, after
// what the time-driven work leaves of it. The steady state needs three
// completed frames in every pipeline (one frame period each, the last frame
// left out: it drains the pipeline, see throughput.cpp): shorter runs report
// the bound and say so.
#include <string>
#include <vector>
#include "elab/soc.h"

namespace svp {

struct StageBound {
    std::string stage;   // SGM_GreyCost_3, remap_hls_0, camera, firmware, smartconnect, ddr
    std::string kind;    // an IP kind's title ("SGM block", "remap IP", "median filter"), "camera", "firmware (ARM)", "interconnect", "DDR"
    double fps = 0;      // the design's frame rate at which this stage would be 100 % busy (inf: no frame work)
    double busy_pct = 0; // how busy it is at the design's fps (DDR: bytes/s of peak x burst efficiency)
};

struct Throughput {
    double fps = 0;            // measured steady state, or the bound when the run is too short
    bool measured = false;
    std::string basis;         // one line: how `fps` was obtained
    double bound_fps = 0;      // the tightest stage's bound
    std::string limited_by;    // that stage
    std::vector<StageBound> stages;  // every stage, tightest first
    int pipelines = 1;
    size_t frames = 0;         // complete frames
    size_t frames_needed = 0;  // complete frames a measurement needs (3 per pipeline)
    // steady-state activity at `fps`, for the power model (0..1)
    double block_activity(const std::string& name) const;
    double interconnect_activity(const std::string& name) const;
    double cpu_active = 0;
    double ddr_bytes_per_s = 0;
    std::vector<std::pair<std::string, double>> activity_;  // name -> busy fraction (blocks, interconnects)
};

Throughput throughput(const Soc& soc);

}  // namespace svp
