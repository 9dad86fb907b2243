#pragma once
#include <cstdio>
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
// a figure with `prec` decimals, for the tables of accuracy and agreement (one copy: each had its own)
inline std::string fmt(double v, int prec = 2) {
    char b[32];
    std::snprintf(b, sizeof b, "%.*f", prec, v);
    return b;
}

// Options written once for the commands that take them (issue 22 item 6: run, sweep and explore
// each declared them). `each` names what the option applies to ("point", "design").
CLI::Option* add_platform_option(CLI::App* cmd, std::string& platform);
CLI::Option* add_profile_option(CLI::App* cmd, std::string& profile);
// --frames N, checked 1..100000 (firmware.frames' range) with the default in words
CLI::Option* add_frames_option(CLI::App* cmd, int& frames, const std::string& what);
}  // namespace svp::cli
