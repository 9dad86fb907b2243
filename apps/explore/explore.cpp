// `stereo-vp explore`: the evaluator (designs through the sweep's point runner,
// the cache, the records), the outputs and the command.
#include "apps/explore/explore.h"
#include "apps/commands.h"  // frames_default

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <csignal>
#include <malloc.h>
#include <thread>
#include <CLI/CLI.hpp>
#include "apps/explore/internal.h"
#include "apps/sweep/slurm.h"
#include "elab/platform_config.h"
#include "svp/golden/error.h"
#include "svp/golden/image_io.h"

namespace svp {
namespace explore_impl {

using sweep_impl::WallClock;
using sweep_impl::Leftovers;
using sweep_impl::RecordFile;
using sweep_impl::Signals;

namespace {

constexpr size_t kNone = size_t(-1);

// How far a design is over its device: the worst resource's use over its capacity, minus 1 (0 = fits).
double overshoot(const Resources& r) {
    double worst = 1;
    const Device& d = r.device;
    for (const auto& [used, cap] : {std::pair{r.bram36, d.bram36}, {r.lut, d.lut}, {r.ff, d.ff}, {r.dsp, d.dsp}})
        if (cap > 0) worst = std::max(worst, used / cap);
    return worst - 1;
}

// The design `index` of the space, or kNone when `config` is no design of it.
size_t index_of(const std::string& config, const SweepRequest& sreq, const PlatformConfig& base, const std::vector<Axis>& axes) {
    json c;
    try {
        c = json::parse(config);
    } catch (const json::exception&) {
        return kNone;
    }
    size_t index = 0;
    for (const Axis& a : axes) {
        if (!c.contains(a.key) || !c.at(a.key).is_string()) return kNone;
        const auto it = std::find(a.values.begin(), a.values.end(), c.at(a.key).get<std::string>());
        if (it == a.values.end()) return kNone;
        index = index * a.values.size() + size_t(it - a.values.begin());
    }
    return sweep_impl::make_point(sreq, base, axes, index).config == config ? index : kNone;
}

std::string fmt(double v) {
    char b[48];
    std::snprintf(b, sizeof b, "%.4g", v);
    return b;
}

}  // namespace

class Explorer {
  public:
    Explorer(const ExploreRequest& req) : req_(req) {}
    void run();

  private:
    const ExploreRequest& req_;
    SweepRequest sreq_;
    std::unique_ptr<QualitySet> qset_;        // --quality
    std::map<std::string, json> quality_;     // the scores of the generation being run, by arithmetic_key
    PlatformConfig base_;
    std::vector<Axis> axes_;
    std::vector<Objective> objs_;
    size_t space_ = 1, budget_ = 0;
    int jobs_ = 1;
    std::map<std::string, json> cache_;  // resolved configuration -> lean row of an "ok" record
    std::map<size_t, size_t> visited_;   // design index -> position in evals_
    std::vector<Evaluated> evals_;
    std::vector<double> overshoot_;      // per evals_ entry
    size_t ran_ = 0, complete_ = 0;
    WallClock::time_point t0_;
    Evaluator ev_;
    Signals* sig_ = nullptr;
    sweep_impl::RecordAppender* records_ = nullptr;
    std::function<void()> on_record_;
    std::unique_ptr<SlurmRunner> slurm_;  // --slurm

    json def_;                  // the sweep definition of the space (its records' header)
    bool whole_ = false;        // the budget covers the space: every design, no search
    int population_ = 0;        // NSGA-II's
    struct Earlier {            // the folder's records before this run
        RecordFile old;
        bool have = false, rewrite = false;
        std::map<size_t, std::string> kept;
    };

    fs::path plan();
    Earlier read_earlier(const fs::path& out);
    void write_results(const fs::path& out, const std::string& stopped, unsigned generations, Signals& sig, Leftovers& left);
    std::vector<double> fitness(const Evaluated& e, double over) const;
    std::vector<size_t> evaluate(const std::vector<size_t>& indices);
    void recorded(const sweep_impl::Point& p, const json& row);
    std::string progress(const Evaluated& e) const;
};

std::vector<double> Explorer::fitness(const Evaluated& e, double over) const {
    const size_t n = objs_.size();
    if (e.row.at("status") != "ok") return std::vector<double>(n, kFailed);
    if (!e.row.at("feasible").get<bool>()) return std::vector<double>(n, kInfeasible * (1 + over));
    std::vector<double> f;
    const json& v = e.row.at("values");
    for (const Objective& o : objs_) {
        if (!v.contains(o.column)) {
            if (o.column.rfind("quality.", 0) == 0)
                throw Error("explore: objective " + o.name + " needs the " + o.column + " column: the records were made without --quality");
            throw Error("explore: the records have no " + o.column + " column (objective " + o.name + ")");
        }
        const json& x = v.at(o.column);
        if (!x.is_number() || !std::isfinite(x.get<double>())) return std::vector<double>(n, kFailed);
        f.push_back(o.maximise ? -x.get<double>() : x.get<double>());
    }
    return f;
}

std::string Explorer::progress(const Evaluated& e) const {
    std::string what;
    for (const Objective& o : objs_) {
        const json& v = e.row.at("values");
        if (v.contains(o.column) && v.at(o.column).is_number())
            what += (what.empty() ? "" : ", ") + o.name + " " + fmt(v.at(o.column).get<double>());
    }
    if (e.row.at("status") != "ok") what += (what.empty() ? "" : " ") + std::string("failed: ") + e.row.at("reason").get<std::string>();
    else if (!e.row.at("feasible").get<bool>()) what += " (infeasible: " + e.row.at("reason").get<std::string>() + ")";
    return what;
}

// A design's record, appended to DIR/sweep.jsonl: its result, a progress line.
void Explorer::recorded(const sweep_impl::Point& p, const json& row) {
    on_record_();
    Evaluated& e = evals_[visited_.at(p.index)];
    e.row = sweep_impl::lean(row);
    ++ran_;
    ++complete_;
    const double el = std::chrono::duration<double>(WallClock::now() - t0_).count();
    char eta[64] = "";
    if (complete_ < budget_)  // for the whole budget: the search may stop sooner
        std::snprintf(eta, sizeof eta, ", ETA <= %.0f s", el / double(ran_) * double(budget_ - complete_));
    std::fprintf(stderr, "[%zu/%zu] gen %u: %s: %s (%.0f s%s)\n", complete_, budget_, e.generation, p.label.c_str(),
                 progress(e).c_str(), el, eta);
}

// The designs `indices` (a generation, in pagmo's order): their positions in
// evals_, kNone for a new design beyond the budget (not evaluated). New
// designs come from the records' cache or are run, --jobs at a time.
std::vector<size_t> Explorer::evaluate(const std::vector<size_t>& indices) {
    std::vector<size_t> slot(indices.size(), kNone);
    std::vector<sweep_impl::Point> to_run;
    to_run.reserve(indices.size());
    size_t fresh = 0, cached = 0;
    for (size_t i = 0; i < indices.size(); ++i) {
        const auto it = visited_.find(indices[i]);
        if (it != visited_.end()) {
            slot[i] = it->second;
            continue;
        }
        if (evals_.size() >= budget_) continue;
        Evaluated e;
        e.index = indices[i];
        e.order = evals_.size() + 1;
        e.generation = ev_.generation;
        sweep_impl::Point p = sweep_impl::make_point(sreq_, base_, axes_, e.index);
        sweep_impl::elaborate_point(base_, axes_, p);  // (the search's resources; a run uses this design)
        overshoot_.push_back(overshoot(p.res));
        const auto c = cache_.find(p.config);
        if (c != cache_.end()) {
            e.row = c->second;
            e.from_records = true;
            ++cached;
            ++complete_;
        } else {
            if (slurm_) p.design.reset();  // (a Slurm task elaborates its own)
            to_run.push_back(std::move(p));
        }
        slot[i] = visited_[e.index] = evals_.size();
        evals_.push_back(std::move(e));
        ++fresh;
    }
    if (!to_run.empty() && slurm_) {
        slurm_->run(ev_.generation, to_run, *sig_, [&](const sweep_impl::Point& p, const std::string& line) {
            records_->append(line);
            recorded(p, json::parse(line));
        }, on_record_);
    } else if (!to_run.empty()) {
        std::vector<sweep_impl::Point*> todo;
        for (sweep_impl::Point& p : to_run) todo.push_back(&p);
        {
            std::vector<size_t> all(to_run.size());
            for (size_t k = 0; k < all.size(); ++k) all[k] = k;
            sweep_impl::warm_builtin_inputs(to_run, all);
            if (qset_) quality_ = sweep_impl::score_points(*qset_, to_run, all, fs::absolute(req_.out), jobs_, *sig_, "explore");
        }
        sweep_impl::run_in_pool(sreq_, base_, axes_, todo, jobs_, *sig_, [&](const sweep_impl::Point& p, const json& row, const json&) {
            records_->append(row.dump() + "\n");
            recorded(p, row);
        }, [&](const sweep_impl::Point& p, json& result) {
            if (qset_ && result.contains("report") && result.at("report").is_object())
                result["report"]["quality"] = quality_.at(arithmetic_key(*qset_, json::parse(p.config)));
        });
    }
    for (size_t i = 0; i < indices.size(); ++i)
        if (slot[i] != kNone && evals_[slot[i]].fitness.empty())
            evals_[slot[i]].fitness = fitness(evals_[slot[i]], overshoot_[slot[i]]);
    if (fresh)
        std::fprintf(stderr, "explore: generation %u: %zu designs asked, %zu new (%zu run, %zu from the records); %zu of %zu evaluated\n",
                     ev_.generation, indices.size(), fresh, fresh - cached, cached, evals_.size(), budget_);
    return slot;
}

void Explorer::run() {
    t0_ = WallClock::now();
    const fs::path out = plan();
    const Earlier earlier = read_earlier(out);
    ::mallopt(M_MXFAST, 0);  // as the sweep: no fastbin consolidation over pages the children share
    Signals sig;             // from here on a stop request is honoured
    sig_ = &sig;
    Leftovers left;
    const bool created = sweep_impl::create_out(out, left);
    const fs::path rec_path = out / sweep_impl::kRecords;
    uint64_t valid = 0;
    if (earlier.have && !earlier.rewrite) {
        valid = earlier.old.valid_bytes;
    } else {
        std::string text = sweep_impl::header_line(def_, "").dump() + "\n";
        for (const auto& [i, l] : earlier.kept) text += l;
        write_text(rec_path.string(), text, true);
        valid = text.size();
    }
    sweep_impl::RecordAppender records(rec_path, valid);
    records_ = &records;
    bool recorded = false;
    on_record_ = [&] {
        if (created && !recorded) left.release(out);
        recorded = true;
    };

    std::fprintf(stderr, "explore: %zu designs in the space (%zu key(s)), budget %zu, %s, %d at a time%s\n", space_, axes_.size(),
                 budget_, whole_ ? "every design (the budget covers the space)" : ("NSGA-II population " + std::to_string(population_) +
                                                                                     ", seed " + std::to_string(req_.seed)).c_str(),
                 jobs_, cache_.empty() ? "" : (", " + std::to_string(cache_.size()) + " in the records").c_str());

    ev_.dims = axes_.size();
    ev_.nobj = objs_.size();
    for (const Axis& a : axes_) ev_.upper.push_back(double(a.values.size() - 1));
    ev_.batch = [&](const std::vector<double>& dvs) {
        const size_t n = dvs.size() / ev_.dims;
        std::vector<size_t> indices(n);
        for (size_t i = 0; i < n; ++i) {
            size_t index = 0;
            for (size_t k = 0; k < ev_.dims; ++k) {
                const double x = std::clamp(std::round(dvs[i * ev_.dims + k]), 0.0, ev_.upper[k]);
                index = index * axes_[k].values.size() + size_t(x);
            }
            indices[i] = index;
        }
        const std::vector<size_t> slot = evaluate(indices);
        std::vector<double> f;
        f.reserve(n * ev_.nobj);
        for (size_t s : slot) {
            if (s == kNone) f.insert(f.end(), ev_.nobj, kOverBudget);
            else f.insert(f.end(), evals_[s].fitness.begin(), evals_[s].fitness.end());
        }
        return f;
    };

    std::string stopped;
    unsigned generations = 0;
    if (whole_) {
        std::vector<size_t> all(space_);
        for (size_t i = 0; i < space_; ++i) all[i] = i;
        evaluate(all);
        stopped = "the budget covers the space: every design evaluated, no search";
    } else {
        stopped = search(ev_, budget_, space_, population_, unsigned(req_.seed), [&] { return evals_.size(); }, generations);
    }
    records.close();
    if (created && !recorded) left.release(out);

    write_results(out, stopped, generations, sig, left);
}

// Everything validated before anything runs or is written: the space, the
// objectives, the budget and population, the Slurm options; returns the folder.
fs::path Explorer::plan() {
    // everything validated before anything runs or is written
    if (req_.budget < 1) throw Error("--budget " + std::to_string(req_.budget) + ": must be >= 1 (distinct designs evaluated)");
    if (req_.budget > long(sweep_impl::kMaxPoints)) throw Error("--budget " + std::to_string(req_.budget) + ": at most 100000");
    if (req_.jobs < 0) throw Error("--jobs " + std::to_string(req_.jobs) + ": must be >= 1");
    if (req_.seed < 0 || req_.seed > long(UINT_MAX)) throw Error("--seed " + std::to_string(req_.seed) + ": must be 0.." + std::to_string(UINT_MAX));
    if (req_.population != 0 && (req_.population < 8 || req_.population % 4 != 0 || req_.population > 1000))
        throw Error("--population " + std::to_string(req_.population) + ": NSGA-II needs a multiple of 4 of 8..1000");
    objs_ = parse_objectives(req_.objectives);
    for (const Objective& o : objs_)
        if (o.column.rfind("quality.", 0) == 0 && req_.quality.empty())
            throw Error("--objectives: " + o.name + " is a depth-quality objective: give --quality SET (builtin, middlebury or a folder)");
    const fs::path out = sweep_impl::prepare_out(req_.out);
    if (!req_.quality.empty())
        qset_ = std::make_unique<QualitySet>(load_quality_set(req_.quality, req_.shared, req_.quality_gt_scale));
    static_cast<PointsRequest&>(sreq_) = req_;  // the space's fixed part, out, quality (jobs and json: unused by the point runner)
    if (!req_.slurm && (!req_.partition.empty() || req_.tasks_set || !req_.sbatch_args.empty() || !req_.time_limit.empty() ||
                        !req_.mem.empty()))
        throw Error("explore: --partition, --tasks, --time, --mem and --sbatch-arg go with --slurm");
    if (req_.slurm) {
        // the files as the Slurm tasks see them (their script names them absolutely): the
        // definition their records carry is then this one
        if (!sreq_.platform.empty()) sreq_.platform = fs::absolute(sreq_.platform).string();
        if (!sreq_.quality.empty() && sreq_.quality != "builtin" && sreq_.quality != "middlebury")
            sreq_.quality = fs::absolute(sreq_.quality).string();
        if (!sreq_.shared.empty()) sreq_.shared = fs::absolute(sreq_.shared).string();
        if (req_.tasks_set && (req_.tasks < 1 || req_.tasks > sweep_impl::slurm::kMaxTasks))
            throw Error("--tasks " + std::to_string(req_.tasks) + ": must be 1.." + std::to_string(sweep_impl::slurm::kMaxTasks) +
                        " (array tasks per generation)");
    }
    base_ = sweep_impl::base_config(sreq_);
    axes_ = parse_space(req_.grid, base_);
    for (const Axis& a : axes_) {
        space_ *= a.values.size();
        std::string g = a.key + "=";
        for (size_t i = 0; i < a.values.size(); ++i) g += (i ? "," : "") + a.values[i];
        sreq_.grid.push_back(g);
    }
    budget_ = std::min(size_t(req_.budget), space_);
    whole_ = size_t(req_.budget) >= space_;
    // population: about a quarter of the budget, a multiple of 4 of 8..100
    population_ = req_.population ? req_.population : std::clamp(4 * int(std::lround(double(budget_) / 16)), 8, 100);
    def_ = sweep_impl::sweep_definition(sreq_, axes_, space_);
    jobs_ = req_.jobs > 0 ? req_.jobs : req_.slurm ? 1 : std::max(1, int(std::thread::hardware_concurrency()));
    if (req_.slurm) slurm_ = std::make_unique<SlurmRunner>(req_, sreq_, def_, out);
    return out;
}

// The records of earlier runs (explore or sweep over this space): the cache, and the
// lines kept when the record file is written afresh (another definition).
Explorer::Earlier Explorer::read_earlier(const fs::path& out) {
    Earlier e;
    e.have = fs::is_directory(out) && sweep_impl::read_records(out, e.old, false);
    e.rewrite = e.have && (e.old.legacy || e.old.def != def_ || !e.old.shard.empty());
    RecordFile& old = e.old;
    const bool have_old = e.have, rewrite = e.rewrite;
    std::map<size_t, std::string>& kept = e.kept;
    if (have_old) {
        size_t foreign = 0;
        for (const auto& [i, r] : old.records) {
            const size_t idx = old.def == def_ ? i : index_of(r.config, sreq_, base_, axes_);
            if (idx == kNone || (old.def == def_ && sweep_impl::make_point(sreq_, base_, axes_, idx).config != r.config)) {
                ++foreign;
                continue;
            }
            if (r.status != "ok") continue;  // failed or crashed: run again
            const sweep_impl::Point p = sweep_impl::make_point(sreq_, base_, axes_, idx);
            json row = r.lean, point = json::object();
            for (size_t k = 0; k < axes_.size(); ++k) point[axes_[k].key] = p.values[k];
            row["index"] = idx;
            row["point"] = point;
            cache_[r.config] = row;
            if (rewrite) {
                json full = json::parse(sweep_impl::record_line(old, r));
                full["index"] = idx;
                full["point"] = point;
                full["status"] = "ok";
                kept[idx] = full.dump() + "\n";
            }
        }
        if (foreign)
            throw Error(old.path.string() + " holds " + std::to_string(foreign) +
                        " design(s) that are not in this space (other keys, values, --set, --platform or --frames); use another --out or remove it");
    }
    return e;
}

// explore's outputs, then the sweep's over every ok record of the folder, and the summary
void Explorer::write_results(const fs::path& out, const std::string& stopped, unsigned generations, Signals& sig, Leftovers& left) {
    mark_pareto(evals_);
    sig.check();
    write_text((out / "explore.csv").string(), explore_csv(axes_, objs_, evals_, false), true);
    write_text((out / "front.csv").string(), explore_csv(axes_, objs_, evals_, true), true);
    std::vector<json> rows;
    std::set<size_t> seen;
    for (const Evaluated& e : evals_) rows.push_back(e.row), seen.insert(e.index);
    for (const auto& [config, row] : cache_)
        if (!seen.count(row.at("index").get<size_t>())) rows.push_back(row);
    std::sort(rows.begin(), rows.end(), [](const json& a, const json& b) { return a.at("index") < b.at("index"); });
    const json first_config =
        rows.empty() ? json::object() : json::parse(sweep_impl::make_point(sreq_, base_, axes_, rows.front().at("index")).config);
    sweep_impl::write_outputs(out, def_, "", axes_, rows, first_config, sig, left);

    std::string subtitle = base_.text("platform.name") + " " + base_.text("platform.device") + ", " + base_.text("image.width") + "x" +
                           base_.text("image.height") + ", budget " + std::to_string(budget_) + " of " + std::to_string(space_) +
                           (whole_ ? "" : ", seed " + std::to_string(req_.seed));
    const std::vector<std::string> plots = write_front_plots(out, axes_, objs_, evals_, subtitle, sig, left);

    size_t ran_failed = 0, infeasible = 0, front_n = 0, from_records = 0;
    json front = json::array();
    for (const Evaluated& e : evals_) {
        ran_failed += e.row.at("status") != "ok";
        infeasible += e.row.at("status") == "ok" && !e.row.at("feasible").get<bool>();
        from_records += e.from_records;
        if (!e.pareto) continue;
        ++front_n;
        json o = json::object();
        for (const Objective& ob : objs_) o[ob.name] = e.row.at("values").at(ob.column);
        front.push_back({{"eval", e.order}, {"point", e.row.at("point")}, {"objectives", o}});
    }
    std::sort(front.begin(), front.end(), [&](const json& a, const json& b) {
        const double x = a.at("objectives").at(objs_[0].name), y = b.at("objectives").at(objs_[0].name);
        return objs_[0].maximise ? x > y : x < y;
    });
    json objectives = json::array(), grid = json::array();
    for (const Objective& o : objs_)
        objectives.push_back({{"name", o.name}, {"column", o.column}, {"direction", o.maximise ? "max" : "min"}});
    for (const Axis& a : axes_) grid.push_back({{"key", a.key}, {"values", a.values}});
    const double wall = std::chrono::duration<double>(WallClock::now() - t0_).count();
    const json doc = {
        {"explore",
         {{"platform", req_.platform}, {"sets", req_.sets}, {"frames", req_.frames_set ? req_.frames : 0}, {"grid", grid},
          {"space", space_}, {"objectives", objectives}, {"budget", req_.budget}, {"seed", req_.seed},
          {"algorithm", whole_ ? "none (every design)" : "NSGA-II (pagmo2)"}, {"population", whole_ ? 0 : population_}}},
        {"out", out.string()},
        {"files",
         {{"explore", (out / "explore.csv").string()}, {"front", (out / "front.csv").string()},
          {"records", (out / sweep_impl::kRecords).string()}, {"sweep_csv", (out / "sweep.csv").string()}, {"plots", plots}}},
        {"evaluated", evals_.size()}, {"ran", ran_}, {"from_records", from_records}, {"failed", ran_failed},
        {"infeasible", infeasible}, {"generations", generations}, {"engine", req_.slurm ? "slurm" : "local"}, {"stopped", stopped}, {"front_size", front_n},
        {"front", front}, {"wall_s", wall}};
    write_text((out / "explore.json").string(), doc.dump(1) + "\n", true);
    std::fprintf(stderr,
                 "explore: %zu designs evaluated of %zu (%zu run, %zu from the records; %zu infeasible, %zu failed) in %u generations, "
                 "%.1f s; stopped: %s; front: %zu designs in %s\n",
                 evals_.size(), space_, ran_, from_records, infeasible, ran_failed, generations, wall, stopped.c_str(), front_n,
                 (out / "front.csv").string().c_str());
    if (req_.json) std::printf("%s\n", doc.dump(1).c_str());
}

}  // namespace explore_impl

void run_explore(const ExploreRequest& req) {
    try {
        explore_impl::Explorer(req).run();
    } catch (const sweep_impl::Stopped& s) {
        sweep_impl::die_of(s, "explore", req.out);
    }
}

namespace cli {

void add_explore_command(CLI::App& app) {
    auto* cmd = app.add_subcommand("explore", "multi-objective search of the key space for the Pareto front (pagmo2 NSGA-II)");
    auto req = std::make_shared<ExploreRequest>();
    cmd->add_option("--objectives", req->objectives,
                    "comma-separated, two or more: " + explore_impl::known_objectives() + " (fps is maximised, the others minimised)")
        ->capture_default_str();
    cmd->add_option("--budget", req->budget, "distinct designs evaluated at most")->required();
    cmd->add_option("--grid", req->grid,
                    "KEY (its registry range or choices), KEY=V1,V2,... or KEY=LO:HI[:STEP]: a decision variable (repeatable)");
    cmd->add_option("--set", req->sets, "KEY=VALUE override fixed for every design");
    cli::add_platform_option(cmd, req->platform);
    auto* frames = cli::add_frames_option(cmd, req->frames, "disparity frames per design");
    cmd->add_option("--jobs", req->jobs, "designs run in parallel (default: number of cores)");
    cmd->add_option("--seed", req->seed, "seed of the search: the same seed replays the same search")->capture_default_str();
    cmd->add_option("--population", req->population, "NSGA-II population, a multiple of 4 >= 8 (default: from the budget)");
    cmd->add_option("--out", req->out, "output folder (explore.csv, front.csv, front.png/.svg, sweep.jsonl, sweep.csv)")->required();
    add_quality_options(cmd, req->quality, req->quality_gt_scale, req->shared, "every design");
    cmd->add_flag("--json", req->json, "print one JSON document (explore.json: the search, its files, the front) on stdout");
    cmd->add_flag("--slurm", req->slurm,
                  "run each generation's new designs as a Slurm job array (DIR/slurm/sub-S), followed to the end; a rerun takes "
                  "what finished and follows what is still queued");
    auto* tasks = cmd->add_option("--tasks", req->tasks, "with --slurm: array tasks per generation at most (default 16)");
    cli::add_slurm_job_options(cmd, *req);
    cmd->callback([=] {
        req->frames_set = frames->count() > 0;
        req->tasks_set = tasks->count() > 0;
        sweep_impl::slurm::fold_limits(*req);  // --time, --mem: #SBATCH lines of every generation's job
        run_explore(*req);
    });
}

}  // namespace cli
}  // namespace svp
