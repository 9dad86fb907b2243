// Command-line options that several subcommands take, declared once (issue 22 item 6).
#include <CLI/CLI.hpp>
#include "apps/commands.h"
#include "apps/sweep/sweep.h"

namespace svp::cli {

CLI::Option* add_platform_option(CLI::App* cmd, std::string& platform) {
    return cmd->add_option("--platform", platform, "platform description: YAML or a Vivado .hwh (default platform/zedboard.yml)");
}

CLI::Option* add_profile_option(CLI::App* cmd, std::string& profile) {
    return cmd->add_option("--profile", profile, "named key set applied before --set: board (platform/profiles/board.yml) or a YAML file");
}

CLI::Option* add_frames_option(CLI::App* cmd, int& frames, const std::string& what) {
    // the default in words; CLI11's own "INT:INT in [1 - 100000]" is left out of the help (issue 24)
    return cmd->add_option("--frames", frames, what + ", 1..100000 (default: " + frames_default() + ")")
        ->check(CLI::Range(1, 100000).description(""));
}

void add_slurm_job_options(CLI::App* cmd, SlurmRequest& req) {
    cmd->add_option("--partition", req.partition, "with --slurm: the partition (sbatch --partition)");
    cmd->add_option("--sbatch-arg", req.sbatch_args,
                    "with --slurm: one more sbatch option for every job, written as an #SBATCH line (e.g. --sbatch-arg=--time=30)");
    cmd->add_option("--time", req.time_limit,
                    "with --slurm: every job's time limit (sbatch --time: MINUTES, HH:MM:SS, DAYS-HH:MM; default: the partition's)");
    cmd->add_option("--mem", req.mem, "with --slurm: every job's memory (sbatch --mem, e.g. 2G; default: the partition's)");
}

}  // namespace svp::cli
