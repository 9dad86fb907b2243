#pragma once
// `stereo-vp regress [DIR=traces] [--update]`: reruns the reference scenarios
// of DIR (one folder each, with scenario.yml = the `run` arguments) in child
// processes and compares what they produce with the stored references:
//   expected.yml        SHA-256 of every disparity frame (exact)
//   register_trace.txt  every firmware register access (exact, first differing line reported)
//   timing.yml          fps, latency, per-block cycles, bytes per port, each with its tolerance
//   thumb_NNNN.png      small picture of each disparity frame, for people (not compared)
// --update rewrites the references from the new runs (tolerances in timing.yml are kept).
#include <string>
#include <CLI/CLI.hpp>

namespace svp {

struct RegressOptions {
    std::string dir = "traces";  // folder of scenario folders (or one scenario folder)
    std::string shared;          // the shared/ folder for `shared:` paths; empty = SVP_SHARED_DIR
    std::string exe;             // stereo-vp to run; empty = /proc/self/exe
    bool update = false;
    int jobs = 1;
    bool json = false;  // stdout: one JSON document (rows, counts) instead of the table
};

// Prints the table; returns 0 when everything matches (skipped scenarios do
// not count), 1 on any difference or failed run.
int run_regress(const RegressOptions& opt);

namespace cli {
void add_regress_command(CLI::App& app);
}

}  // namespace svp
