#pragma once
#include <string>
#include <vector>
#include <CLI/CLI.hpp>
#include "apps/match.h"  // sgm_config_from_sets, match_disparity

namespace svp::cli {
void add_golden_commands(CLI::App& app);
void add_platform_commands(CLI::App& app);
// `accuracy` (cmd_accuracy.cpp) and `agreement` (cmd_agreement.cpp): the reference data.
void add_accuracy_command(CLI::App& app);
void add_agreement_command(CLI::App& app);
}  // namespace svp::cli
