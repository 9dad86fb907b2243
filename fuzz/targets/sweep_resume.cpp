// A sweep resumed over an existing --out: the input is DIR/sweep.json, then
// run_sweep of the tiny sweep (fuzz/tiny.h: sgm.blocks=1,2 on an 80x64
// design), as `stereo-vp sweep ... --out DIR` run a second time. Points the
// file does not hold are simulated (forked children, ~20 ms each).
#include <cstdlib>
#include <filesystem>
#include "../fuzz_common.h"
#include "../tiny.h"

namespace {
void init() {
    setenv("PATH", "/nonexistent-svp-fuzz", 1);  // no gnuplot: plots are not under test
    setenv("TMPDIR", svp::fuzz::scratch().c_str(), 1);
}
}  // namespace

SVP_FUZZ_TARGET(sweep_resume, init) {
    const std::string out = svp::fuzz::fresh_dir("resume");
    svp::fuzz::write_input("resume/sweep.json", data, size);
    if (svp::fuzz::refusal_ok("sweep_resume", [&] { svp::run_sweep(svp::fuzz::tiny_sweep(out)); })) {
        svp::fuzz::note_accepted();
        if (!std::filesystem::is_regular_file(out + "/sweep.csv"))
            svp::fuzz::broken("sweep_resume", "sweep succeeded but wrote no sweep.csv");
    }
    return 0;
}
