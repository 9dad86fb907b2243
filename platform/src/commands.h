#pragma once
#include <string>
#include <vector>
#include <CLI/CLI.hpp>
#include "svp/golden/config.h"

namespace svp::cli {
// `--set KEY=VALUE` list -> validated SgmConfig for an image of width x height.
SgmConfig sgm_config_from_sets(const std::vector<std::string>& sets, int width, int height);
void add_golden_commands(CLI::App& app);
void add_platform_commands(CLI::App& app);
// `accuracy` (cmd_accuracy.cpp) and `agreement` (cmd_agreement.cpp): the reference data.
void add_accuracy_command(CLI::App& app);
void add_agreement_command(CLI::App& app);
}  // namespace svp::cli
