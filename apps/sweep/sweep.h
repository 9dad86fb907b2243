#pragma once
// `stereo-vp sweep`: design-space exploration over a grid of platform keys.
//
//     stereo-vp sweep [--platform FILE] [--set KEY=VALUE]... --grid KEY=V1,V2,... [--grid ...]
//                     [--frames N] [--jobs N] [--shard K/N | --points I,J,...] --out DIR
//     stereo-vp sweep --merge DIR1 DIR2 ... --out DIR
//     stereo-vp sweep --slurm [--partition P] [--tasks N] [--sbatch-arg ARG]... [--slurm-script] --grid ... --out DIR
//
// The grid is the cartesian product of the --grid lists, the first --grid
// varying slowest. Every point is validated before anything runs. Each point
// is simulated in its own child process, forked from the sweep (SystemC
// elaborates once per process; the built-in scene is made once, before the
// fork), --jobs at a time.
//
// DIR/sweep.jsonl holds the records, append-only: a header line (the sweep's
// definition) then one line per finished point (its values, status ok /
// failed / crashed, resolved configuration and report). At the end,
// DIR/sweep.csv (SPEC 12), the summary DIR/sweep.json (no configurations or
// reports) and the plots (gnuplot, PNG) are written once. A rerun skips the
// points recorded "ok" (matched by resolved configuration; infeasible designs
// are simulated, so they are "ok") and runs the failed and crashed ones
// again, so an interrupted sweep resumes. SIGINT/SIGTERM stop the children,
// remove the temporary files, leave DIR as it was apart from complete records
// and end the sweep with the same signal. --merge reads the shards' records
// and writes nothing unless every folder and field checks out.
#include <string>
#include <utility>
#include <vector>

namespace CLI {
class App;
}

namespace svp {

// What sweep and explore both take: the fixed part of the space, where the
// results go and how they are scored (explore hands its own to the sweep's
// point runner as they are).
struct PointsRequest {
    std::string platform;                 // empty = built-in Zedboard defaults
    std::vector<std::string> sets;        // fixed KEY=VALUE overrides
    int frames = 0;                       // with frames_set: firmware.frames for every point (1..100000)
    bool frames_set = false;              // --frames given (else firmware.frames of the platform)
    int jobs = 0;                         // 0 = number of cores
    std::string out;                      // output folder
    bool json = false;                    // --json: stdout holds one JSON document
    // --quality SET (apps/quality.h): every point's arithmetic scored, once per distinct arithmetic
    std::string quality;
    double quality_gt_scale = 1;
    std::string shared;
};

// --slurm and its options, the same for sweep and explore (sweep/slurm.h)
struct SlurmRequest {
    bool slurm = false;
    std::string partition;                // --partition P
    int tasks = 0;                        // --tasks N: array tasks; with tasks_set
    bool tasks_set = false;
    std::vector<std::string> sbatch_args; // --sbatch-arg ARG: one more #SBATCH line each
    std::string time_limit, mem;          // --time T, --mem M: sbatch's, for every job (many clusters require both)
};

struct SweepRequest : PointsRequest, SlurmRequest {
    std::vector<std::string> grid;        // "KEY=V1,V2,..." each
    std::string shard;                    // "K/N" (1-based K), empty = all points
    std::string points;                   // "I,J,...": only these points (0-based row of the full grid, first --grid slowest); explore --slurm
    std::vector<std::string> merge;       // shard folders to join instead of running
    // --slurm (slurm.cpp): the points as a Slurm job array of shards (--tasks of them) plus a dependent merge job
    bool slurm_script = false;            // --slurm-script: write the batch scripts, submit nothing
};

// Runs (or merges) the sweep; throws svp::Error with a one-line message on bad input.
void run_sweep(const SweepRequest& req);

namespace cli {
void add_sweep_command(CLI::App& app);
// --partition, --sbatch-arg, --time, --mem: what every job of a --slurm sweep or explore gets
void add_slurm_job_options(CLI::App* cmd, SlurmRequest& req);
}

}  // namespace svp
