#pragma once
// The parts of `stereo-vp explore` (apps/explore/):
//   space.cpp    the decision space (--grid) and the objectives (--objectives)
//   explore.cpp  the evaluator (points through the sweep's runner, the cache, the records), the command
//   search.cpp   pagmo: the problem, the batch evaluator, NSGA-II generation by generation
//   output.cpp   the Pareto filter, explore.csv, front.csv, the front plots
//   slurm.cpp    --slurm: each generation's new designs as a Slurm job array
#include <functional>
#include <map>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>
#include "apps/explore/explore.h"
#include "apps/sweep/internal.h"

namespace svp::explore_impl {

using sweep_impl::Axis;
using sweep_impl::Point;
using nlohmann::json;
namespace fs = std::filesystem;

// One objective: a column of the sweep's records, minimised or maximised.
struct Objective {
    std::string name;    // as given: fps, power, ...
    std::string column;  // the record's value column: fps, power_w.total, ...
    bool maximise = false;
    std::string unit;    // for labels
};

// Fitness of designs that are not on the table: far above any objective
// value, so every feasible design dominates them; an infeasible design's grows
// with how far it is over the device (the search is led back), a failed run's
// is worse still. (pagmo minimises; a maximised objective is negated.)
constexpr double kInfeasible = 1e12;  // x (1 + overshoot of the worst resource)
constexpr double kFailed = 1e15;      // the run failed or crashed, or an objective has no value
constexpr double kOverBudget = 1e18;  // asked for after the budget was spent: not evaluated, not recorded

// space.cpp
std::vector<Axis> parse_space(const std::vector<std::string>& grid, const PlatformConfig& base);
std::vector<Objective> parse_objectives(const std::string& list);
std::string known_objectives();

// One design the search evaluated.
struct Evaluated {
    size_t index = 0;         // in the space (the grid index of the records)
    size_t order = 0;         // 1-based: the order the search first asked for it
    unsigned generation = 0;  // 0 = the initial population
    bool from_records = false;  // its result came from DIR/sweep.jsonl (not simulated by this run)
    json row;                 // the lean record (sweep_impl::lean)
    std::vector<double> fitness;  // what pagmo sees
    bool pareto = false;
};

// The designs' evaluation, shared by the pagmo problem and batch evaluator.
class Evaluator {
  public:
    // decision vectors (the batch, flattened) -> fitness vectors (flattened)
    std::function<std::vector<double>(const std::vector<double>&)> batch;
    size_t dims = 0, nobj = 0;
    std::vector<double> upper;  // per dimension: number of values - 1
    unsigned generation = 0;    // what the search is at (set by search())
};

// search.cpp: NSGA-II until the budget is spent, the space is exhausted or the
// search stalls; returns why it stopped, `generations` the number evolved.
std::string search(Evaluator& ev, size_t budget, size_t space, int population, unsigned seed,
                   const std::function<size_t()>& evaluated, unsigned& generations);

// output.cpp
void mark_pareto(std::vector<Evaluated>& evals);
std::string explore_csv(const std::vector<Axis>& axes, const std::vector<Objective>& objs, const std::vector<Evaluated>& evals,
                        bool front_only);
// The front plot(s): front.png/.svg (the first two objectives), front_<a>_<b> for other pairs. Returns their names.
std::vector<std::string> write_front_plots(const fs::path& dir, const std::vector<Axis>& axes, const std::vector<Objective>& objs,
                                           const std::vector<Evaluated>& evals, const std::string& subtitle,
                                           const sweep_impl::Signals& sig, sweep_impl::Leftovers& left);

// slurm.cpp: explore --slurm. run() gives every design of `pts` to `got`
// (its record line, from a task's sweep.jsonl) or throws: CLI::RuntimeError(1)
// after naming the failed tasks, Stopped when asked to stop (the jobs go on).
class SlurmRunner {
  public:
    using Got = std::function<void(const Point&, const std::string& record_line)>;
    // `sreq`: the space as `sweep` takes it (absolute paths); `def`: its definition
    SlurmRunner(const ExploreRequest& req, const SweepRequest& sreq, const json& def, const fs::path& out);
    // `keep`: called once jobs were submitted (a new DIR is then not removed on a stop)
    void run(unsigned generation, const std::vector<Point>& pts, const sweep_impl::Signals& sig, const Got& got,
             const std::function<void()>& keep);

  private:
    void scan(const fs::path& where, const std::function<void(const std::string&, std::string)>& take) const;
    void harvest(const fs::path& where, std::map<std::string, const Point*>& left, const Got& got) const;
    std::map<std::string, std::string> earlier_;  // config -> record line, of the runs before this one
    const ExploreRequest& req_;
    const SweepRequest& sreq_;
    json def_;
    fs::path dir_;
    int jobs_ = 1;
    json jobs_doc_;
    const std::string who_ = "explore --slurm";
};

}  // namespace svp::explore_impl
