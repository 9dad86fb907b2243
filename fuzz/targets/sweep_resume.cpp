// A sweep resumed over an existing --out: the input is DIR/sweep.jsonl (or,
// when its first line is "sweep.json", the rest of it is DIR/sweep.json of the
// earlier format), then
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
    const std::string in(reinterpret_cast<const char*>(data), size), legacy = "sweep.json\n";
    if (in.compare(0, legacy.size(), legacy) == 0)
        svp::fuzz::write_text(out + "/sweep.json", in.substr(legacy.size()));
    else
        svp::fuzz::write_text(out + "/sweep.jsonl", in);
    if (svp::fuzz::refusal_ok("sweep_resume", [&] { svp::run_sweep(svp::fuzz::tiny_sweep(out)); })) {
        svp::fuzz::note_accepted();
        if (!std::filesystem::is_regular_file(out + "/sweep.csv"))
            svp::fuzz::broken("sweep_resume", "sweep succeeded but wrote no sweep.csv");
    }
    return 0;
}
