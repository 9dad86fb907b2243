// `--set KEY=VALUE` parsing: one override per input line, applied as `run`
// applies them (load_platform with the default board file), then the checks
// a run makes before it builds anything (check_platform).
#include <sstream>
#include "../fuzz_common.h"
#include "apps/run.h"
#include "elab/soc.h"

SVP_FUZZ_TARGET(set, nullptr) {
    std::vector<std::string> sets;
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    std::string line;
    while (std::getline(in, line) && sets.size() < 64) sets.push_back(line);
    svp::PlatformConfig cfg = svp::PlatformConfig::defaults();
    if (!svp::fuzz::refusal_ok("set", [&] { cfg = svp::load_platform("", sets); }, sets.empty() ? "" : "--set")) return 0;
    svp::fuzz::note_accepted();
    svp::fuzz::refusal_ok("set (check_platform)", [&] { svp::check_platform(cfg); });
    return 0;
}
