#include "apps/sweep/sweep.h"
#include "apps/commands.h"  // frames_default

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <thread>
#include <fcntl.h>
#include <malloc.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/core/utility.hpp>
#include "elab/platform_config.h"
#include "elab/resources.h"
#include "apps/quality.h"
#include "apps/run.h"
#include "svp/golden/error.h"
#include "svp/golden/scene.h"

#include "apps/sweep/internal.h"
#include "util/process_pool.h"
#include "util/temp_file.h"

namespace svp {
namespace sweep_impl {

// A point in its forked process (the pool's child: its stdout and stderr are
// the pool's log memfd, it dies with the sweep): the report, or the error,
// as JSON into `out_fd`.
int point_main(const SweepRequest& req, const Point& p, int out_fd) {
    // OpenCV's own threads (TBB) would be started afresh in every point, for
    // nothing: the points already run --jobs at a time (results are the same)
    cv::setNumThreads(0);
    json out;
    const auto t0 = WallClock::now();
    try {
        RunRequest rr;
        rr.platform = req.platform;
        if (p.design) {
            rr.design = p.design;  // the parent's elaboration (elaborate_point), shared through the fork
        } else {
            // not placed: the same first refusal, from the run's own checks
            rr.sets = p.sets;
            rr.frames = req.frames_set ? req.frames : 0;
        }
        rr.quiet = true;
        rr.write_images = false;
        rr.ignore_capacity = true;  // simulate what would not fit: the row still says infeasible
        out["report"] = run_platform(rr);
    } catch (const std::exception& e) {
        out["error"] = one_line(e.what());
    } catch (...) {
        out["error"] = "unknown error";
    }
    out["wall_s"] = std::chrono::duration<double>(WallClock::now() - t0).count();
    std::fflush(nullptr);
    try {
        return ProcessPool::write_output(out_fd, out.dump()) ? 0 : 3;
    } catch (...) {
        return 3;
    }
}

void parse_shard(const std::string& s, size_t& k, size_t& n) {
    const auto slash = s.find('/');
    auto bad = [&] { return Error("--shard '" + s + "': expected K/N with 1 <= K <= N"); };
    if (slash == std::string::npos) throw bad();
    try {
        size_t a = 0, b = 0;
        const long kk = std::stol(s.substr(0, slash), &a), nn = std::stol(s.substr(slash + 1), &b);
        if (a != slash || b != s.size() - slash - 1 || kk < 1 || nn < 1 || kk > nn) throw bad();
        k = size_t(kk);
        n = size_t(nn);
    } catch (const std::logic_error&) {
        throw bad();
    }
}

bool create_out(const fs::path& out, Leftovers& left) {
    const bool created = !fs::exists(out);
    std::error_code ec;
    fs::create_directories(out, ec);
    if (!fs::is_directory(out)) throw Error(out.string() + ": cannot create (" + ec.message() + ")");
    if (created) left.add(out);  // removed again if nothing was recorded
    return created;
}

fs::path prepare_out(const std::string& out) {
    if (out.empty()) throw Error("sweep: --out DIR is required");
    const fs::path p = fs::absolute(out);
    if (fs::exists(p) && !fs::is_directory(p)) throw Error(out + ": exists and is not a folder");
    if (!fs::is_directory(p.parent_path())) throw Error(out + ": parent folder " + p.parent_path().string() + " does not exist");
    return p;
}

// The built-in scene (and its rectification maps) of every distinct image
// size, D and camera mode among the points, made once here: the forked points
// find them (make_scene_shared and the others).
void warm_builtin_inputs(const std::vector<Point>& points, const std::vector<size_t>& todo) {
    // without OpenCV's thread pool: the forked points could not use one started here
    cv::setNumThreads(0);
    std::vector<std::string> done;
    for (size_t i : todo) {
        const json c = json::parse(points[i].config);
        auto get = [&](const char* k) { return c.contains(k) ? c.at(k).get<std::string>() : std::string(); };
        const std::string key = get("image.width") + "x" + get("image.height") + " D" + get("sgm.disparities") + " " + get("camera.mode");
        if (std::find(done.begin(), done.end(), key) != done.end()) continue;
        if (done.size() == 4) break;  // as many as the shared copies hold
        done.push_back(key);
        try {
            const int w = std::stoi(get("image.width")), h = std::stoi(get("image.height")), d = std::stoi(get("sgm.disparities"));
            const Scene s = make_scene_shared(builtin_scene_options(w, h, d));
            if (get("camera.mode") == "raw") {
                // its calibration file is not needed here: a temporary file, as
                // `run` uses (not a memfd: the atomic writer renames onto the
                // path, which /proc/self/fd/N refuses, and the raw scene was then
                // made again by every point)
                const TempFile calib("svp-sweep-calib-");
                try {
                    make_raw_scene_shared(s, calib.path());
                    maps_from_calibration_shared(calib.path());
                } catch (...) {
                }
            }
        } catch (const std::exception&) {
            // the point itself will report it
        }
    }
}

// Quality of every distinct arithmetic among `todo`, by arithmetic_key: from
// DIR/quality.jsonl where it was scored before (same key: same sgm.* keys, same
// set files), else computed now and added there.
std::map<std::string, json> score_points(const QualitySet& set, const std::vector<Point>& points, const std::vector<size_t>& todo,
                                         const fs::path& out, int jobs, const Signals& sig, const char* who) {
    const auto t0 = WallClock::now();
    const fs::path cache_path = out / "quality.jsonl";
    std::map<std::string, json> cache, result;
    std::string text;
    if (fs::exists(cache_path)) {
        const int fd = ::open(cache_path.c_str(), O_RDONLY | O_CLOEXEC);
        if (fd < 0) io_error(cache_path, "cannot read", errno);
        text = read_fd(fd, kMaxLine);
        ::close(fd);
        std::stringstream ss(text);
        std::string line;
        while (std::getline(ss, line)) {  // a torn or foreign line is not trusted: that arithmetic is scored again
            try {
                const json j = json::parse(line);
                if (j.is_object() && j.contains("key") && j["key"].is_string() && j.contains("quality") && j["quality"].is_object())
                    cache[j["key"].get<std::string>()] = j["quality"];
            } catch (const std::exception&) {
            }
        }
    }
    size_t computed = 0, reused = 0;
    std::string added;
    for (size_t i : todo) {
        const json config = json::parse(points[i].config);
        const std::string key = arithmetic_key(set, config);
        if (result.count(key)) continue;
        sig.check();
        auto it = cache.find(key);
        if (it != cache.end()) {
            result[key] = it->second;
            ++reused;
            continue;
        }
        json q;
        try {
            q = compute_quality(set, config, unsigned(jobs));
        } catch (const Error& e) {
            throw Error("--quality " + set.spec + ": point " + std::to_string(i + 1) + " (" + points[i].label + "): " + e.what());
        }
        result[key] = q;
        cache[key] = q;
        added += json{{"key", key}, {"quality", q}}.dump() + "\n";
        ++computed;
    }
    if (!added.empty()) {
        std::string keep;  // the complete lines already there, then the new ones
        const size_t end = text.rfind('\n');
        if (end != std::string::npos) keep = text.substr(0, end + 1);
        write_text(cache_path.string(), keep + added, true);
    }
    std::fprintf(stderr, "%s: quality on %s: %zu distinct arithmetic(s), %zu scored in %.2f s, %zu from %s\n", who, set.spec.c_str(),
                 computed + reused, computed, std::chrono::duration<double>(WallClock::now() - t0).count(), reused,
                 cache_path.filename().c_str());
    return result;
}

// Runs `todo` in forked processes (point_main), --jobs at a time, and calls
// `done` with each point's record (make_row: status ok / failed / crashed) and
// its result ({report} or {error}) as it finishes, in the order they finish.
// A stop request (SIGINT/SIGTERM through `sig`) throws Stopped: the children
// are killed and reaped, and what ended meanwhile is not handed to `done`.
void run_in_pool(const SweepRequest& req, const PlatformConfig& base, const std::vector<Axis>& axes, const std::vector<Point*>& todo, int jobs,
                 const Signals& sig, const std::function<void(const Point&, const json& row, const json& result)>& done,
                 const std::function<void(const Point&, json& result)>& amend) {
    // the points' processes: at most --jobs at once; killed and reaped if the sweep stops or fails
    ProcessPool pool(jobs, kMaxLine);
    pool.set_waiter([&](int ms) { sig.wait_child(ms); });  // SIGCHLD or a stop request (Stopped)
    pool.set_child_setup([&] {
        sig.restore_in_child();  // the caller's signal mask and dispositions
        ::mallopt(M_MXFAST, 64 * sizeof(size_t) / 4);  // glibc's default again
    });
    size_t next = 0;
    while (next < todo.size() || pool.running() > 0) {
        sig.check();
        while (next < todo.size() && !pool.full()) {
            Point& p = *todo[next];
            elaborate_point(base, axes, p);  // (once: the child runs this design)
            pool.start(next++, [&req, &p](int out_fd) { return point_main(req, p, out_fd); });
            p.design.reset();  // the child has its copy; the row needs only p.res
        }
        // a child that ended, or a stop request
        const ChildResult r = *pool.wait_one();
        sig.check();  // stopped: what ended now is not recorded
        const Point& p = *todo[r.tag];
        const double wall = r.wall_s;

        json result;
        std::string error, st = "ok";
        if (r.exited_ok() && !r.output.empty()) {
            try {
                result = parse_json(r.output, "result");
            } catch (const Error&) {
                error = "simulation wrote an unreadable result";
                st = "crashed";
            }
        } else {
            error = "simulation " + r.failure();
            st = "crashed";
        }
        if (result.contains("error") && result.at("error").is_string()) error = result.at("error").get<std::string>(), st = "failed";
        if (amend) amend(p, result);  // e.g. the point's quality into its report (sweep --quality)
        const json* report = result.contains("report") && result.at("report").is_object() ? &result.at("report") : nullptr;
        if (!report && st == "ok") st = "failed", error = "simulation gave no report";
        done(p, make_row(p, axes, report, error, st, wall), result);
    }
}

// "3,17,5": grid indices, each < n, none twice.
std::set<size_t> parse_points(const std::string& s, size_t n) {
    std::set<size_t> out;
    std::stringstream ss(s);
    std::string part;
    while (std::getline(ss, part, ',')) {
        size_t used = 0;
        unsigned long long v = 0;
        try {
            if (part.empty() || part.find_first_not_of("0123456789") != std::string::npos) throw std::invalid_argument("");
            v = std::stoull(part, &used);
        } catch (const std::logic_error&) {
            throw Error("--points '" + one_line(s) + "': expected point indices I,J,... (0-based rows of the full grid, first --grid slowest)");
        }
        if (v >= n) throw Error("--points: " + part + " is not a point of this sweep (indices 0.." + std::to_string(n - 1) + ")");
        if (!out.insert(size_t(v)).second) throw Error("--points: " + part + " given twice");
    }
    if (out.empty() || s.back() == ',') throw Error("--points '" + one_line(s) + "': expected point indices I,J,... (0-based rows of the full grid, first --grid slowest)");
    return out;
}

void run_points(const SweepRequest& req) {
    if (req.grid.empty()) throw Error("sweep: give at least one --grid KEY=V1,V2,... (or --merge DIR...)");
    if (req.jobs < 0) throw Error("--jobs " + std::to_string(req.jobs) + ": must be >= 1");
    size_t shard_k = 1, shard_n = 1;
    if (!req.shard.empty()) parse_shard(req.shard, shard_k, shard_n);
    if (!req.shard.empty() && !req.points.empty()) throw Error("sweep: --shard or --points, not both");
    const fs::path out = prepare_out(req.out);

    // everything validated before anything runs or is written
    const std::vector<Axis> axes = parse_grid(req.grid);
    const PlatformConfig base = base_config(req);
    std::vector<Point> points = expand(req, base, axes);
    const json def = sweep_definition(req, axes, points.size());
    const std::string shard = shard_n > 1 ? req.shard : "";
    // --points: a subset of the same sweep (its records are the sweep's: a plain sweep completes them)
    std::set<size_t> only;
    if (!req.points.empty()) only = parse_points(req.points, points.size());
    std::unique_ptr<QualitySet> qset;
    if (!req.quality.empty()) qset = std::make_unique<QualitySet>(load_quality_set(req.quality, req.shared, req.quality_gt_scale));

    // resume: records of a previous run of this sweep, matched by resolved configuration
    std::map<std::string, size_t> by_config;
    for (const Point& p : points) by_config[p.config] = p.index;
    RecordFile old;
    const bool have_old = fs::is_directory(out) && read_records(out, old, false);
    std::map<size_t, json> done;       // lean rows of the points with a result
    std::map<size_t, std::string> kept;  // their record lines, if the file must be rewritten
    if (have_old) {
        size_t foreign = 0;
        std::string example;
        for (const auto& [i, r] : old.records) {
            auto it = by_config.find(r.config);
            if (it == by_config.end()) {
                if (!foreign++) example = r.lean.contains("point") ? label_of(axes_of(old.def), values_at(axes_of(old.def), i)) : "";
                continue;
            }
            if (r.status != "ok") continue;  // failed or crashed: run again
            const Point& p = points[it->second];
            json row = r.lean;
            row["index"] = p.index;
            json point = json::object();
            for (size_t k = 0; k < axes.size(); ++k) point[axes[k].key] = p.values[k];
            row["point"] = point;
            done[p.index] = row;
            if (old.legacy || old.def != def || old.shard != shard) {
                json full = json::parse(record_line(old, r));
                full["index"] = p.index;
                full["point"] = point;
                full["status"] = "ok";
                kept[p.index] = full.dump() + "\n";
            }
        }
        if (foreign)
            throw Error(old.path.string() + " holds " + std::to_string(foreign) + " point(s) that are not in this sweep (e.g. " +
                        (example.empty() ? std::string("another configuration") : example) +
                        "); use another --out or remove it");
    }

    std::vector<size_t> todo;
    size_t mine = 0, skipped = 0;
    for (const Point& p : points) {
        if (p.index % shard_n != shard_k - 1) continue;
        if (!only.empty() && !only.count(p.index)) continue;
        ++mine;
        if (done.count(p.index)) ++skipped;
        else todo.push_back(p.index);
    }
    const int jobs = req.jobs > 0 ? req.jobs : std::max(1, int(std::thread::hardware_concurrency()));

    // The parent's own allocations run between forks: glibc's fastbin
    // consolidation would then write all over heap pages the children still
    // share (a copy-on-write fault per page); without fastbins it does not.
    ::mallopt(M_MXFAST, 0);
    Signals sig;  // from here on a stop request is honoured
    Leftovers left;
    const bool created = create_out(out, left);
    // the record file: appended to, or (new header, earlier format) written afresh with the kept records
    const fs::path rec_path = out / kRecords;
    uint64_t valid = 0;
    if (have_old && !old.legacy && old.def == def && old.shard == shard) {
        valid = old.valid_bytes;
    } else {
        std::string text = header_line(def, shard).dump() + "\n";
        for (const auto& [i, l] : kept) text += l;
        write_text(rec_path.string(), text, true);
        valid = text.size();
    }
    RecordAppender records(rec_path, valid);
    bool recorded = false;  // a new --out is removed again if the sweep stops before its first record

    if (skipped)
        std::fprintf(stderr, "sweep: skipped %zu of %zu points already in %s\n", skipped, mine, rec_path.string().c_str());
    std::fprintf(stderr, "sweep: %zu point(s) to run%s, %d at a time\n", todo.size(),
                 shard_n > 1 ? (" (shard " + req.shard + " of " + std::to_string(points.size()) + ")").c_str() : "", jobs);

    const auto t_start = WallClock::now();
    // --quality: the golden model once per distinct arithmetic among the points to run,
    // remembered in DIR/quality.jsonl for the points a later run adds
    std::map<std::string, json> quality;
    if (qset) quality = score_points(*qset, points, todo, out, jobs, sig);
    warm_builtin_inputs(points, todo);
    const double warm_s = std::chrono::duration<double>(WallClock::now() - t_start).count();
    size_t finished = skipped;
    double child_wall = 0, child_run = 0, child_sim = 0, record_s = 0;
    std::vector<Point*> batch;
    for (size_t i : todo) batch.push_back(&points[i]);
    run_in_pool(req, base, axes, batch, jobs, sig, [&](const Point& p, const json& row, const json& result) {
        const auto t_rec = WallClock::now();
        const double wall = row.at("wall_s").get<double>();
        const std::string error = row.at("status") == "ok" ? "" : row.at("reason").get<std::string>();
        const json* report = row.contains("report") ? &result.at("report") : nullptr;
        records.append(row.dump() + "\n");
        if (created && !recorded) left.release(out);
        recorded = true;
        done[p.index] = lean(row);
        child_wall += wall;
        if (result.contains("wall_s") && result.at("wall_s").is_number()) child_run += result.at("wall_s").get<double>();
        if (report && report->contains("sim") && report->at("sim").is_object() && report->at("sim").contains("wall_s") &&
            report->at("sim").at("wall_s").is_number())
            child_sim += report->at("sim").at("wall_s").get<double>();
        record_s += std::chrono::duration<double>(WallClock::now() - t_rec).count();

        ++finished;
        std::string what;
        const json& fps = row.at("values").at("fps");
        if (fps.is_number()) {
            char b[48];
            std::snprintf(b, sizeof b, "%.3g fps", fps.get<double>());
            what = b;
        }
        if (!error.empty()) what += (what.empty() ? "" : " ") + std::string("failed: ") + error;
        else if (!row.at("feasible").get<bool>()) what += " (infeasible: " + row.at("reason").get<std::string>() + ")";
        // progress: elapsed and an ETA from this run's rate (skipped points excluded)
        const double el = std::chrono::duration<double>(WallClock::now() - t_start).count();
        const size_t ran = finished - skipped, left_n = mine - finished;
        char eta[64] = "";
        if (ran > 0 && left_n > 0) std::snprintf(eta, sizeof eta, ", ETA %.0f s", el / double(ran) * double(left_n));
        std::fprintf(stderr, "[%zu/%zu] %s: %s (%.0f s%s)\n", finished, mine, p.label.c_str(), what.c_str(), el, eta);
    }, [&](const Point& p, json& result) {
        if (qset && result.contains("report") && result.at("report").is_object())
            result["report"]["quality"] = quality.at(arithmetic_key(*qset, json::parse(p.config)));
    });
    records.close();
    if (created && !recorded) left.release(out);
    const double wall = std::chrono::duration<double>(WallClock::now() - t_start).count();
    std::vector<json> rows;
    for (auto& [i, r] : done) rows.push_back(r);
    const json first_config = rows.empty() ? json::object() : json::parse(points[rows.front().at("index").get<size_t>()].config);
    write_outputs(out, def, shard, axes, rows, first_config, sig, left, req.points.empty());
    std::fprintf(stderr, "sweep: %zu point(s) in %.1f s (%zu run, %zu skipped); results in %s\n", mine, wall, todo.size(),
                 skipped, (out / "sweep.csv").string().c_str());
    if (req.json) std::printf("%s\n", sweep_result_json(out, rows, todo.size(), skipped, 0, wall).dump(1).c_str());
    if (!todo.empty()) {
        rusage ru{};
        ::getrusage(RUSAGE_CHILDREN, &ru);
        const double cpu = double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) + 1e-6 * double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
        const double n = double(todo.size());
        std::fprintf(stderr,
                     "sweep: per point %.3f s wall in its process (run %.3f s, of which simulation %.3f s; fork, exit and "
                     "result %.3f s), %.2f ms to record, %.3f s CPU; built-in inputs made once in %.2f s\n",
                     child_wall / n, child_run / n, child_sim / n, (child_wall - child_run) / n, 1e3 * record_s / n,
                     cpu / n, warm_s);
    }
}

void die_of(const Stopped& s, const char* what, const std::string& out) {
    // children reaped, temporary files removed (by the unwinding); die of the same signal
    std::fprintf(stderr, "stereo-vp: %s stopped by %s; complete records are in %s/%s: the same command resumes\n", what,
                 s.signo == SIGINT ? "SIGINT" : "SIGTERM", out.c_str(), kRecords);
    std::fflush(nullptr);
    std::signal(s.signo, SIG_DFL);
    sigset_t u;
    sigemptyset(&u);
    sigaddset(&u, s.signo);
    pthread_sigmask(SIG_UNBLOCK, &u, nullptr);
    ::raise(s.signo);
    _exit(128 + s.signo);
}

}  // namespace sweep_impl

using namespace sweep_impl;

void run_sweep(const SweepRequest& req) {
    try {
        const bool slurm = req.slurm || req.slurm_script;
        if (!slurm && (!req.partition.empty() || req.tasks_set || !req.sbatch_args.empty() || !req.time_limit.empty() || !req.mem.empty()))
            throw Error("sweep: --partition, --tasks, --time, --mem and --sbatch-arg go with --slurm");
        if (slurm && !req.merge.empty()) throw Error("sweep: --slurm runs the points; --merge joins finished shards: not both");
        if (!req.merge.empty()) return run_merge(req);
        if (slurm) return run_slurm(req);
        run_points(req);
    } catch (const Stopped& s) {
        die_of(s, "sweep", req.out);
    }
}

namespace cli {

void add_sweep_command(CLI::App& app) {
    auto* cmd = app.add_subcommand("sweep", "design-space sweep: run the platform over a grid of keys (one process per point)");
    auto req = std::make_shared<SweepRequest>();
    cli::add_platform_option(cmd, req->platform);
    cmd->add_option("--set", req->sets, "KEY=VALUE override fixed for every point");
    cmd->add_option("--grid", req->grid, "KEY=V1,V2,... swept key (repeatable: cartesian product, first slowest)");
    auto* frames = cli::add_frames_option(cmd, req->frames, "disparity frames per point");
    cmd->add_option("--jobs", req->jobs, "points run in parallel (default: number of cores)");
    cmd->add_option("--shard", req->shard, "K/N: run every N-th point starting at point K (1-based); no plots: --merge draws them");
    cmd->add_option("--points", req->points, "I,J,...: run only these points (0-based: the point's row in the full grid, first --grid slowest); no plots");
    cmd->add_option("--merge", req->merge, "join the records (sweep.jsonl) of these shard folders into --out");
    cmd->add_option("--out", req->out, "output folder (sweep.csv, sweep.jsonl, sweep.json, *.png)")->required();
    cmd->add_flag("--json", req->json, "print one JSON object (the folder, its files, the points by status) on stdout");
    add_quality_options(cmd, req->quality, req->quality_gt_scale, req->shared, "every point");
    cmd->add_flag("--slurm", req->slurm,
                  "run the points as a Slurm job array of shards (DIR/slurm/shard-K) and a dependent merge job into --out; "
                  "follows them; a rerun submits only the shards not complete");
    auto* tasks = cmd->add_option("--tasks", req->tasks, "with --slurm: shards = array tasks (default: points, at most 16)");
    cli::add_slurm_job_options(cmd, *req);
    cmd->add_flag("--slurm-script", req->slurm_script,
                  "write DIR/slurm/{sweep.sbatch,merge.sbatch,submit.sh} and submit nothing (clusters with their own conventions)");
    cmd->callback([=] {
        req->frames_set = frames->count() > 0;
        req->tasks_set = tasks->count() > 0;
        run_sweep(*req);
    });
}

}  // namespace cli
}  // namespace svp

