// The trace scenarios of `stereo-vp regress` (traces/NAME/): the input's parts,
// separated by a line "===", are scenario.yml, expected.yml, timing.yml and
// register_trace.txt of one scenario folder (a missing part: no such file).
// run_regress reads them, "runs" the scenario with svp-fuzz-fake-run (which
// hands back the files of one real run of the tiny design, fuzz/tiny.h) and
// compares: every reference file is parsed and compared as in `make test`.
#include <cstdlib>
#include <filesystem>
#include "../fuzz_common.h"
#include "../tiny.h"
#include "apps/regress.h"

namespace {
std::string g_fixture;
void init() {
    setenv("TMPDIR", svp::fuzz::scratch().c_str(), 1);
    g_fixture = svp::fuzz::fresh_dir("fixture");
    if (!svp::fuzz::tiny_run(g_fixture)) svp::fuzz::broken("scenario", "the tiny design's run failed (fuzz/tiny.h)");
    setenv("SVP_FUZZ_FAKE_RUN_FIXTURE", g_fixture.c_str(), 1);
    // the shared: inputs the project's own scenarios name (regress checks only that they exist)
    const std::string shared = svp::fuzz::fresh_dir("shared");
    for (const char* scene : {"Teddy", "Cones"})
        for (const char* view : {"im2.png", "im6.png"}) {
            const std::string d = shared + "/reference/middlebury/" + scene;
            std::filesystem::create_directories(d);
            svp::fuzz::write_text(d + "/" + view, "");
        }
}
}  // namespace

SVP_FUZZ_TARGET(scenario, init) {
    const std::vector<std::string> parts =
        svp::fuzz::split(std::string(reinterpret_cast<const char*>(data), size), "===");
    const std::string dir = svp::fuzz::fresh_dir("traces/scenario");
    static const char* names[] = {"scenario.yml", "expected.yml", "timing.yml", "register_trace.txt"};
    for (size_t k = 0; k < parts.size() && k < 4; ++k) svp::fuzz::write_text(dir + "/" + names[k], parts[k]);
    svp::RegressOptions opt;
    opt.dir = svp::fuzz::scratch() + "/traces";
    opt.shared = svp::fuzz::scratch() + "/shared";
    opt.exe = SVP_FUZZ_FAKE_RUN;
    if (svp::fuzz::refusal_ok("scenario", [&] { svp::run_regress(opt); }, dir)) svp::fuzz::note_accepted();
    return 0;
}
