#pragma once
// `stereo-vp sweep`: design-space exploration over a grid of platform keys.
//
//     stereo-vp sweep [--platform FILE] [--set KEY=VALUE]... --grid KEY=V1,V2,... [--grid ...]
//                     [--frames N] [--jobs N] [--shard K/N] --out DIR
//     stereo-vp sweep --merge DIR1 DIR2 ... --out DIR
//
// The grid is the cartesian product of the --grid lists, the first --grid
// varying slowest. Every point is validated before anything runs. Each point
// is simulated in its own child process (SystemC elaborates once per
// process), --jobs at a time. DIR/sweep.csv and DIR/sweep.json are rewritten
// atomically after each point; points already in DIR/sweep.json (same
// resolved configuration) are skipped, so an interrupted sweep resumes.
// Plots (gnuplot, PNG) are written next to the CSV.
#include <string>
#include <utility>
#include <vector>

namespace CLI {
class App;
}

namespace svp {

struct SweepRequest {
    std::string platform;                 // empty = built-in Zedboard defaults
    std::vector<std::string> sets;        // fixed KEY=VALUE overrides
    std::vector<std::string> grid;        // "KEY=V1,V2,..." each
    int frames = 0;                       // 0 = firmware.frames of the platform
    int jobs = 0;                         // 0 = number of cores
    std::string shard;                    // "K/N" (1-based K), empty = all points
    std::vector<std::string> merge;       // shard folders to join instead of running
    std::string out;                      // output folder
};

// Runs (or merges) the sweep; throws svp::Error with a one-line message on bad input.
void run_sweep(const SweepRequest& req);

namespace cli {
void add_sweep_command(CLI::App& app);
}

}  // namespace svp
