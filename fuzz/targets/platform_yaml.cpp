// The platform YAML loader (`--platform FILE.yml`): PlatformConfig::load, then
// the checks a run makes on a loaded platform before it builds anything
// (check_platform: golden-model parameters, address map, interrupts, device
// capacity).
#include "../fuzz_common.h"
#include "elab/platform_config.h"
#include "elab/soc.h"

SVP_FUZZ_TARGET(platform_yaml, nullptr) {
    const std::string path = svp::fuzz::write_input("platform.yml", data, size);
    svp::PlatformConfig cfg = svp::PlatformConfig::defaults();
    if (!svp::fuzz::refusal_ok("platform_yaml", [&] { cfg = svp::PlatformConfig::load(path, {}); }, path)) return 0;
    svp::fuzz::note_accepted();
    svp::fuzz::refusal_ok("platform_yaml (check_platform)", [&] { svp::check_platform(cfg); });
    return 0;
}
