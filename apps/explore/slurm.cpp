// explore --slurm: each generation's new designs as one Slurm job array (issue 13).
//
//   DIR/slurm/jobs.json             the exploration's definition and every submission:
//                                   generation, array job, the designs of each task
//   DIR/slurm/sub-S/explore.sbatch  submission S: task K runs `sweep --points I,J,... --out sub-S/task-K`
//   DIR/slurm/sub-S/task-K/         that task's records (the sweep's format, this space's definition)
//   DIR/slurm/sub-S/logs/task-K.log
//
// The search needs a generation's results before it asks for the next, so
// the explorer submits, follows (slurm.h: every task's final state checked)
// and then moves the tasks' records into DIR/sweep.jsonl, design by design,
// as a local explore appends them. A task that did not end COMPLETED is named
// with its log's last line, the records of the others are kept, and explore
// exits 1: the same command then resumes: records already in any task folder
// are taken first, and a submission still queued is followed, not repeated.
#include <CLI/CLI.hpp>
#include "apps/explore/internal.h"
#include "apps/sweep/slurm.h"

namespace svp::explore_impl {

using namespace sweep_impl::slurm;

SlurmRunner::SlurmRunner(const ExploreRequest& req, const SweepRequest& sreq, const json& def, const fs::path& out)
    : req_(req), sreq_(sreq), def_(def), dir_(out / "slurm") {
    check_options(who_, req.partition, req.sbatch_args, true);
    test_submission(who_, req.partition, req.sbatch_args);  // a bad partition or option refused before the search starts
    jobs_ = req.jobs > 0 ? req.jobs : 1;
    const fs::path jp = dir_ / "jobs.json";
    jobs_doc_ = {{"definition", def_}, {"submissions", json::array()}};
    if (fs::exists(jp)) {
        json old;
        try {
            old = sweep_impl::parse_json(file_tail(jp, sweep_impl::kMaxLine), jp.string());
        } catch (const Error& e) {
            throw Error(jp.string() + ": unreadable (" + e.what() + "); remove it or use another --out");
        }
        if (!old.is_object() || !old.contains("definition") || old["definition"] != def_)
            throw Error(req.out + " holds the Slurm jobs of another exploration (grid, --set, --platform, --frames or --quality "
                                  "differ); use another --out");
        if (old.contains("submissions") && old["submissions"].is_array()) jobs_doc_["submissions"] = old["submissions"];
    }
    // An earlier run's tasks that finished after it stopped, or before a task failed: their
    // folders are read once, here (this run's own submissions are harvested as they end, so
    // reading all of DIR/slurm every generation was O(G^2)).
    scan(dir_, [&](const std::string& config, std::string line) { earlier_.emplace(config, std::move(line)); });
}

// Every ok record of this space's definition in the task folders under `where`: take(config, record line).
void SlurmRunner::scan(const fs::path& where, const std::function<void(const std::string&, std::string)>& take) const {
    std::error_code ec;
    if (!fs::is_directory(where, ec)) return;
    std::vector<fs::path> dirs;
    for (const auto& d : fs::recursive_directory_iterator(where, ec))
        if (d.is_directory() && d.path().filename().string().rfind("task-", 0) == 0) dirs.push_back(d.path());
    std::sort(dirs.begin(), dirs.end());
    for (const fs::path& d : dirs) {
        sweep_impl::RecordFile f;
        try {
            if (!sweep_impl::read_records(d, f, false) || f.legacy || f.def != def_) continue;
        } catch (const Error&) {
            continue;  // torn or foreign: its designs run again
        }
        for (const auto& [i, r] : f.records) {
            if (r.status != "ok") continue;
            std::string line = sweep_impl::record_line(f, r);
            if (line.empty() || line.back() != '\n') line += '\n';
            take(r.config, std::move(line));
        }
    }
}

// Records of the designs in `left` under `where`, passed to `got`, removed from `left`.
void SlurmRunner::harvest(const fs::path& where, std::map<std::string, const Point*>& left, const Got& got) const {
    if (left.empty()) return;
    scan(where, [&](const std::string& config, std::string line) {
        const auto it = left.find(config);
        if (it == left.end()) return;
        got(*it->second, line);
        left.erase(it);
    });
}

void SlurmRunner::run(unsigned generation, const std::vector<Point>& pts, const sweep_impl::Signals& sig, const Got& got,
                      const std::function<void()>& keep) {
    std::map<std::string, const Point*> left;
    for (const Point& p : pts) left[p.config] = &p;
    for (auto it = left.begin(); it != left.end();) {
        const auto e = earlier_.find(it->first);
        if (e == earlier_.end()) {
            ++it;
            continue;
        }
        got(*it->second, e->second);
        it = left.erase(it);
    }
    if (left.empty()) return;

    // the last submission still queued or running with these designs: follow it
    std::string array_id;
    json sub;
    if (!jobs_doc_["submissions"].empty()) {
        const json& last = jobs_doc_["submissions"].back();
        std::set<size_t> had;
        for (const json& t : last.value("tasks", json::array()))
            for (const json& i : t) had.insert(i.get<size_t>());
        bool covers = true;
        for (const auto& [c, p] : left) covers = covers && had.count(p->index);
        std::map<int, JobState> tasks;
        JobState single;
        std::string err;
        const std::string id = last.value("array", std::string());
        bool live = false;
        if (covers && !id.empty() && query(id, tasks, single, err) && err.empty())
            for (const auto& [k, s] : tasks) live = live || !final_state(s.state);
        if (live) {
            array_id = id;
            sub = last;
            std::fprintf(stderr, "explore: following the jobs submitted earlier for generation %u (job %s)\n", generation, id.c_str());
        }
    }
    if (array_id.empty()) {
        const size_t s = jobs_doc_["submissions"].size() + 1;
        const fs::path sd = dir_ / ("sub-" + std::to_string(s));
        const size_t n = std::min<size_t>(left.size(), req_.tasks_set ? size_t(req_.tasks) : 16);
        // the designs in the order the search asked for them, dealt out to the tasks
        std::vector<const Point*> order;
        for (const Point& p : pts)
            if (left.count(p.config)) order.push_back(&p);
        json tasks = json::array();
        for (size_t k = 0; k < n; ++k) tasks.push_back(json::array());
        for (size_t i = 0; i < order.size(); ++i) tasks[i % n].push_back(order[i]->index);
        std::string cases;
        for (size_t k = 0; k < n; ++k) {
            std::string list;
            for (const json& i : tasks[k]) list += (list.empty() ? "" : ",") + std::to_string(i.get<size_t>());
            cases += std::to_string(k + 1) + ") P=" + list + " ;;\n";
        }
        const std::string nt = std::to_string(n);
        const std::string script =
            "#!/bin/bash\n# stereo-vp explore through Slurm: generation " + std::to_string(generation) + ", " +
            std::to_string(order.size()) + " new design(s) in " + nt + " task(s) (written and submitted by explore --slurm)\n" +
            sbatch_lines(job_name("svp-explore", req_.out) + "-g" + std::to_string(generation), sd / "logs" / "task-%a.log", jobs_, req_.partition,
                         req_.sbatch_args) +
            "set -eu\nK=${SLURM_ARRAY_TASK_ID:?submit this script with sbatch --array=1-" + nt + "}\ncase $K in\n" + cases +
            "*) echo \"explore: no task $K in this submission (1.." + nt + ")\" >&2; exit 2 ;;\nesac\nexec " +
            sh_quote(self_exe(who_)) + " sweep" + sweep_args(sreq_) + " --jobs " + std::to_string(jobs_) +
            " --points \"$P\" --out " + sh_quote(sd.string()) + "/task-\"$K\"\n";
        std::error_code ec;
        fs::create_directories(sd / "logs", ec);
        if (!fs::is_directory(sd / "logs")) throw Error((sd / "logs").string() + ": cannot create (" + ec.message() + ")");
        write_text((sd / "explore.sbatch").string(), script, true);
        try {
            array_id = submit({"--array=1-" + nt, (sd / "explore.sbatch").string()}, "generation's designs", who_);
        } catch (...) {
            fs::remove_all(sd, ec);  // nothing of a submission sbatch refused
            throw;
        }
        keep();  // DIR stays: it names jobs that run
        sub = {{"generation", generation}, {"array", array_id}, {"folder", sd.filename().string()}, {"tasks", tasks}};
        jobs_doc_["submissions"].push_back(sub);
        write_text((dir_ / "jobs.json").string(), jobs_doc_.dump(1) + "\n", true);
        std::fprintf(stderr, "explore: generation %u: %zu new design(s) submitted as job %s (%s task(s), %d at a time each)\n",
                     generation, order.size(), array_id.c_str(), nt.c_str(), jobs_);
    }

    const fs::path sd = dir_ / sub.value("folder", std::string());
    const json& tasks = sub.at("tasks");
    const size_t n = tasks.size();
    auto task_dir = [&](int k) { return sd / ("task-" + std::to_string(k)); };
    auto task_done = [&](int k) {  // every design of task k recorded ok
        std::map<std::string, const Point*> mine;
        for (const json& i : tasks[size_t(k - 1)]) {
            const Point* p = nullptr;
            for (const Point& q : pts) p = q.index == i.get<size_t>() ? &q : p;
            if (!p) return false;
            mine[p->config] = p;
        }
        harvest(task_dir(k), mine, [](const Point&, const std::string&) {});
        return mine.empty();
    };
    Watch w;
    w.who = who_;
    w.id = array_id;
    for (size_t k = 1; k <= n; ++k) w.tasks.push_back(int(k));
    w.unit = "tasks";
    w.total_tasks = n;
    w.name = [&](int k) { return "generation " + std::to_string(generation) + " task " + std::to_string(k) + "/" + std::to_string(n); };
    w.complete = task_done;
    w.recorded = [&](int k) { return std::min(records_written(task_dir(k)), tasks[size_t(k - 1)].size()); };
    w.log = [&](int k) { return sd / "logs" / ("task-" + std::to_string(k) + ".log"); };
    for (const json& t : tasks) w.points += t.size();
    w.check = [&] { sig.check(); };
    std::vector<std::string> failed;
    try {
        failed = follow_array(w);
    } catch (const sweep_impl::Stopped&) {
        std::fprintf(stderr, "stereo-vp: stopped following; the jobs go on (job %s): the same command follows them and goes on, "
                             "or scancel %s\n", array_id.c_str(), array_id.c_str());
        throw;
    }
    harvest(sd, left, got);
    if (!failed.empty()) {
        for (const std::string& f : failed) std::fprintf(stderr, "stereo-vp: error: %s\n", f.c_str());
        std::fprintf(stderr, "stereo-vp: error: %zu of %zu task(s) failed; the designs recorded are kept: the same command resumes "
                             "the search and submits the missing designs\n", failed.size(), n);
        std::fflush(stderr);
        throw CLI::RuntimeError(1);
    }
    if (!left.empty())
        throw Error(who_ + ": every task ended COMPLETED but " + std::to_string(left.size()) + " design(s) have no record (e.g. " +
                    left.begin()->second->label + ", in " + sd.string() + ")");
}

}  // namespace svp::explore_impl
