#pragma once
// `stereo-vp explore`: a multi-objective search of the key space (pagmo2's NSGA-II).
//
//     stereo-vp explore [--objectives fps,power,...] --budget N [--grid KEY[=V1,V2,...|=LO:HI[:STEP]]]...
//                       [--set KEY=VALUE]... [--platform P] [--frames F] [--jobs J] [--seed S]
//                       [--population P] [--slurm [--partition P] [--tasks N] [--sbatch-arg ARG]...] --out DIR [--json]
//
// The space is the cartesian product of the --grid keys' values (a bare KEY
// takes its range or choices from the key registry); each key is one integer
// decision variable of pagmo (the index of its value). Every design the
// algorithm asks for is a point of that grid, run by the sweep's own point
// runner (apps/sweep: one forked process per point, --jobs at a time) and
// recorded in DIR/sweep.jsonl in the sweep's format, whose header is the
// sweep definition of the whole space: `stereo-vp sweep` with the same --grid
// lists reads the folder (and runs only what explore did not). A design is
// simulated at most once: repeated designs come from the cache (by resolved
// configuration), and a rerun of the same command replays the search (same
// --seed) with the recorded points taken from the records. --budget caps the
// distinct designs evaluated.
//
// --slurm: the designs of each generation that are not in the records run as
// one Slurm job array (a task runs some of them as `sweep --points`), followed
// to the end; their records join DIR/sweep.jsonl as a local run's would.
//
// Outputs: DIR/explore.csv (every design evaluated, in order, with a pareto
// 0/1 column over the feasible ones), DIR/front.csv, DIR/explore.json, the
// front plot(s) DIR/front*.png/.svg, and the sweep's files over the records
// (sweep.csv, sweep.json, its plots).
#include <string>
#include <vector>

#include "apps/sweep/sweep.h"  // PointsRequest, SlurmRequest

namespace CLI {
class App;
}

namespace svp {

// platform, sets, frames, jobs, out, json, quality: as sweep's (PointsRequest);
// --slurm: each generation's new designs as a Slurm job array, --tasks of them at most (default 16)
struct ExploreRequest : PointsRequest, SlurmRequest {
    std::vector<std::string> grid;      // "KEY", "KEY=V1,V2,..." or "KEY=LO:HI[:STEP]" each
    std::string objectives = "fps,power";  // with --quality also bad5, bad1, rmse, invalid_pct
    long budget = 0;                    // distinct designs evaluated at most (>= 1)
    long seed = 1;                      // pagmo's seed: the same seed replays the same search
    int population = 0;                 // 0 = from the budget (a multiple of 4, >= 8)
};

// Runs the search; throws svp::Error with a one-line message on bad input.
void run_explore(const ExploreRequest& req);

namespace cli {
void add_explore_command(CLI::App& app);
}

}  // namespace svp
