// `stereo-vp run | sweep | regress`: the virtual platform.
#include "commands.h"
#include "svp/golden/error.h"

namespace svp::cli {
void add_platform_commands(CLI::App& app) {
    auto* run = app.add_subcommand("run", "simulate the SoC (being built)");
    run->allow_extras();
    run->callback([] { throw Error("run: the virtual platform is not built yet"); });
}
}  // namespace svp::cli
