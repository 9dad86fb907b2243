#pragma once
#include <string>
#include <vector>
#include <CLI/CLI.hpp>
#include "apps/match.h"
#include "elab/platform_config.h"  // find_key  // sgm_config_from_sets, match_disparity

namespace svp::cli {
void add_golden_commands(CLI::App& app);
void add_platform_commands(CLI::App& app);
// `accuracy` (cmd_accuracy.cpp) and `agreement` (cmd_agreement.cpp): the reference data.
void add_accuracy_command(CLI::App& app);
// --frames' default in words, for the help of run, sweep and explore
inline std::string frames_default() {
    const KeySpec* k = find_key("firmware.frames");
    return "the platform's firmware.frames, " + (k ? k->fallback : std::string("?")) + " unless its file sets it";
}
void add_agreement_command(CLI::App& app);
}  // namespace svp::cli
