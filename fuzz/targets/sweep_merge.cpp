// `stereo-vp sweep --merge DIR... --out DIR`: the records of up to three
// shard folders (the input's parts, separated by a line "--- shard ---"),
// merged through run_sweep as the command line does. A part is the folder's
// sweep.jsonl; a part whose first line is "sweep.json" is the rest of it as a
// sweep.json of the earlier format (read when a folder has no sweep.jsonl).
#include <cstdlib>
#include <filesystem>
#include "../fuzz_common.h"
#include "apps/sweep/sweep.h"

namespace {
void init() {
    // no gnuplot (one process per merged sweep would dominate); plots are not under test
    setenv("PATH", "/nonexistent-svp-fuzz", 1);
    setenv("TMPDIR", svp::fuzz::scratch().c_str(), 1);
}
}  // namespace

SVP_FUZZ_TARGET(sweep_merge, init) {
    const std::vector<std::string> parts =
        svp::fuzz::split(std::string(reinterpret_cast<const char*>(data), size), "--- shard ---");
    svp::SweepRequest req;
    for (size_t k = 0; k < parts.size() && k < 3; ++k) {
        const std::string d = svp::fuzz::fresh_dir("shard" + std::to_string(k));
        const std::string legacy = "sweep.json\n";
        if (parts[k].compare(0, legacy.size(), legacy) == 0)
            svp::fuzz::write_text(d + "/sweep.json", parts[k].substr(legacy.size()));
        else
            svp::fuzz::write_text(d + "/sweep.jsonl", parts[k]);
        req.merge.push_back(d);
    }
    req.out = svp::fuzz::scratch() + "/merged";
    std::error_code ec;
    std::filesystem::remove_all(req.out, ec);
    if (svp::fuzz::refusal_ok("sweep_merge", [&] { svp::run_sweep(req); })) {
        svp::fuzz::note_accepted();
        if (!std::filesystem::is_regular_file(req.out + "/sweep.csv"))
            svp::fuzz::broken("sweep_merge", "merge succeeded but wrote no sweep.csv");
    }
    return 0;
}
