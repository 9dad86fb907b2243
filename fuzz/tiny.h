#pragma once
// The smallest design the platform runs (80x64 built-in scene, rectified,
// D=16, 3x3 census, 1 frame: ~20 ms of simulation): the sweep the sweep
// targets resume and merge, and the run whose real outputs the fake
// `stereo-vp run` of the scenario target hands back. Shared by the targets
// and the seed generator, so the seeds are shards of the very sweep the
// harness runs.
#include <sys/wait.h>
#include <unistd.h>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>
#include "apps/run.h"
#include "util/process_pool.h"
#include "apps/sweep/sweep.h"

namespace svp::fuzz {

inline std::vector<std::string> tiny_sets() {
    return {"image.width=80", "image.height=64", "sgm.disparities=16", "sgm.window=3", "camera.mode=rectified",
            "remap.count=0"};
}

inline SweepRequest tiny_sweep(const std::string& out) {
    SweepRequest r;
    r.sets = tiny_sets();
    r.grid = {"sgm.blocks=1,2"};
    r.frames = 1;
    r.jobs = 1;
    r.out = out;
    return r;
}

// A real `stereo-vp run --out DIR` of the tiny design, in a forked child
// (SystemC elaborates once per process). Returns false when it failed.
inline bool tiny_run(const std::string& dir) {
    const ChildResult r = ProcessPool::run([&](int) {
        RunRequest req;
        req.sets = tiny_sets();
        req.frames = 2;
        req.out = dir;
        req.quiet = true;
        run_platform(req);
        return 0;
    });
    return r.exited_ok() && std::filesystem::is_regular_file(dir + "/report.json");
}

}  // namespace svp::fuzz
