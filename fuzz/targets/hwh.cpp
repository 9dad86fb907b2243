// The Vivado hardware handoff importer (`--platform design.hwh`): load_hwh
// (libxml2), then check_platform on what it imported.
#include "../fuzz_common.h"
#include "elab/hwh.h"
#include "elab/soc.h"

SVP_FUZZ_TARGET(hwh, nullptr) {
    const std::string path = svp::fuzz::write_input("design.hwh", data, size);
    svp::PlatformConfig cfg = svp::PlatformConfig::defaults();
    if (!svp::fuzz::refusal_ok("hwh", [&] { cfg = svp::load_hwh(path, {}); }, path)) return 0;
    svp::fuzz::note_accepted();
    svp::fuzz::refusal_ok("hwh (check_platform)", [&] { svp::check_platform(cfg); });
    return 0;
}
