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
}  // namespace svp::cli
