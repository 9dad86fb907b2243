#pragma once
// Slurm, as sweep --slurm and explore --slurm use it (slurm.cpp): sbatch,
// scontrol and scancel run as child processes (no shell), job arrays followed
// with `scontrol show job -o` (no slurmdbd needed), every final state checked.
#include <functional>
#include <map>
#include <string>
#include <vector>
#include "apps/sweep/internal.h"

namespace svp::sweep_impl::slurm {

constexpr int kMaxTasks = 1000;  // Slurm's default MaxArraySize is 1001 (indices 0..1000)

struct JobState {
    std::string state;   // PENDING, RUNNING, COMPLETED, FAILED, CANCELLED, ... or "" when unknown
    std::string reason;  // Reason=
    std::string exit;    // ExitCode=
};
bool final_state(const std::string& s);

// `who` ("sweep --slurm") starts every message. Refuses a bad --partition or
// --sbatch-arg, and (unless only scripts are written) missing Slurm commands.
void check_options(const std::string& who, const std::string& partition, const std::vector<std::string>& sbatch_args,
                   bool submitting);
// --time and --mem (sbatch's forms, checked here in one line) as the first --sbatch-arg's
// of `r`, so every job and every script carries them.
void fold_limits(SlurmRequest& r);
// A Slurm job name that says which sweep a job is of: "<what>-<the --out folder's name>",
// the name in letters, digits, '.', '_', '-' (others as '_'), at most 40 of them.
std::string job_name(const std::string& what, const std::string& out);
// The #SBATCH lines of a job: name, log, cpus per task, partition, the --sbatch-arg lines.
std::string sbatch_lines(const std::string& name, const fs::path& log, int cpus, const std::string& partition,
                         const std::vector<std::string>& sbatch_args);
// The arguments that make `stereo-vp sweep` the sweep `req` describes (its space and
// fixed keys: --platform, --set, --grid, --frames, --quality), shell-quoted, each after a space.
std::string sweep_args(const SweepRequest& req);
std::string sh_quote(const std::string& s);
std::string self_exe(const std::string& who);
// "1-3,5": an --array value.
std::string array_spec(const std::vector<int>& ks);
// Runs sbatch --parsable with `args`; the job id, or Error("<who>: sbatch refused the <what>: ...").
std::string submit(const std::vector<std::string>& args, const std::string& what, const std::string& who);
// `scontrol show job -o ID`; false when Slurm does not know the job (any more).
bool query(const std::string& id, std::map<int, JobState>& tasks, JobState& single, std::string& error);
void cancel(const std::string& id);
// `sbatch --test-only` with these options: Error("<who>: sbatch refused the options: ...") before anything runs.
void test_submission(const std::string& who, const std::string& partition, const std::vector<std::string>& sbatch_args);
// The last `max_tail` bytes of a file ("" when it cannot be read).
std::string file_tail(const fs::path& p, size_t max_tail);
// The last non-blank line of a file's last 64 kB, on one line ("" when none).
std::string last_line_of(const fs::path& p);
// Lines (records) of a record file written so far, its header excluded.
size_t records_written(const fs::path& dir);

// An array job followed until every task of it ended.
struct Watch {
    std::string who;                           // "sweep --slurm"
    std::string id;                            // the array job
    std::vector<int> tasks;                    // its task ids
    std::string unit = "shards";               // progress: "[3/4 shards] shard 2/4: COMPLETED (5 s)"
    size_t total_tasks = 0, finished_before = 0;  // for "[x/total]": tasks that were complete before
    std::function<std::string(int)> name;      // "shard 2/4"
    std::function<bool(int)> complete;         // by its records: a task Slurm no longer knows
    std::function<size_t(int)> recorded;       // its points recorded so far (progress in points)
    std::function<fs::path(int)> log;
    size_t points = 0, points_before = 0;      // points in all, points done before
    std::function<void()> on_failure;          // the first failure (e.g. cancel the merge)
    std::function<void()> check;               // throws on a stop request
};
// The failures ("shard 2/4 (job 7_2) FAILED (exit 0:9): <its log's last line>"); empty when every task COMPLETED.
std::vector<std::string> follow_array(const Watch& w);
// One job followed until it ended; `gone` says what it was when Slurm no longer knows it.
JobState follow_job(const std::string& who, const std::string& id, const std::function<void()>& check,
                    const std::function<std::string()>& gone);

}  // namespace svp::sweep_impl::slurm
