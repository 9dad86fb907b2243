// sweep --slurm: the sweep as a Slurm job array of shards and a dependent merge job (issue 12).
//
//   DIR/slurm/sweep.sbatch   the array job: task K runs `sweep --shard K/N --out DIR/slurm/shard-K`
//   DIR/slurm/merge.sbatch   `sweep --merge DIR/slurm/shard-* --out DIR` (afterok on the array)
//   DIR/slurm/submit.sh      both sbatch calls, for --slurm-script (nothing submitted)
//   DIR/slurm/jobs.json      what was submitted: the sweep's definition, N, the job ids
//   DIR/slurm/logs/          shard-K.log, merge.log (the jobs' stdout and stderr)
//
// The submitting process follows the jobs with `scontrol show job` (works
// without slurmdbd; a finished job stays visible for MinJobAge, and a shard
// whose job is gone is judged by its records). Every job's final state is
// checked: a shard that did not end COMPLETED is named with its log's last
// line and the merge is cancelled (`sbatch --wait` would return 0 even when a
// dependency is never satisfied). A shard is complete when its folder holds an
// "ok" record of every one of its points with the configuration this sweep
// resolves it to; a rerun submits only the shards that are not, or follows
// the jobs of an earlier submission that are still queued.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>
#include <algorithm>
#include <regex>
#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>
#include "apps/sweep/slurm.h"
#include "util/signals.h"

extern char** environ;

namespace svp::sweep_impl {

namespace slurm {

namespace {

struct Output {
    int status = -1;  // exit status, or -1 when it did not run or died of a signal
    std::string text; // stdout and stderr
};

// Runs argv (PATH searched) and collects its output; what a shell would do, without one.
Output capture(const std::vector<std::string>& argv) {
    Output o;
    int p[2];
    if (::pipe2(p, O_CLOEXEC) != 0) throw Error(std::string("pipe: ") + std::strerror(errno));
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, p[1], 1);
    posix_spawn_file_actions_adddup2(&fa, p[1], 2);
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    posix_spawnattr_t at;
    posix_spawnattr_init(&at);
    sigset_t none, dfl;
    sigemptyset(&none);
    sigemptyset(&dfl);
    sigaddset(&dfl, SIGPIPE);
    posix_spawnattr_setsigmask(&at, &none);
    posix_spawnattr_setsigdefault(&at, &dfl);
    posix_spawnattr_setflags(&at, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    pid_t pid = -1;
    const int rc = ::posix_spawnp(&pid, args[0], &fa, &at, args.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    posix_spawnattr_destroy(&at);
    ::close(p[1]);
    if (rc != 0) {
        ::close(p[0]);
        throw Error("Slurm: cannot run " + argv[0] + ": " + std::strerror(rc));
    }
    char buf[4096];
    while (true) {
        const ssize_t n = ::read(p[0], buf, sizeof buf);
        if (n > 0) {
            if (o.text.size() < (1u << 24)) o.text.append(buf, size_t(n));
            continue;
        }
        if (n < 0 && errno == EINTR) continue;
        break;
    }
    ::close(p[0]);
    int st = 0;
    while (::waitpid(pid, &st, 0) < 0 && errno == EINTR) {
    }
    o.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    return o;
}

std::string last_line(const std::string& text) {
    size_t end = text.find_last_not_of(" \t\r\n");
    if (end == std::string::npos) return "";
    size_t start = text.rfind('\n', end);
    return one_line(text.substr(start == std::string::npos ? 0 : start + 1, end + 1 - (start == std::string::npos ? 0 : start + 1)));
}

// What a Slurm command said: its first "error:" line, else its first line
// ("sbatch: unrecognized option '--x'", before "Try sbatch --help").
std::string said(const std::string& text) {
    std::stringstream ss(text);
    std::string line, first;
    while (std::getline(ss, line)) {
        if (line.find("error:") != std::string::npos) return one_line(line);
        if (first.empty() && line.find_first_not_of(" \t\r") != std::string::npos) first = one_line(line);
    }
    return first.empty() ? "no output" : first;
}

std::string field_of(const std::string& line, const std::string& key) {
    size_t at = 0;
    while ((at = line.find(key + "=", at)) != std::string::npos) {
        if (at == 0 || line[at - 1] == ' ') {
            const size_t v = at + key.size() + 1;
            return line.substr(v, line.find(' ', v) - v);
        }
        at += key.size();
    }
    return "";
}

// Indices of an ArrayTaskId field: "3", "2-4", "1,3,5-7", "2-4%2".
std::vector<int> task_ids(std::string s) {
    std::vector<int> ids;
    s = s.substr(0, s.find('%'));
    std::stringstream ss(s);
    std::string part;
    while (std::getline(ss, part, ',')) {
        const size_t dash = part.find('-');
        try {
            const int a = std::stoi(part.substr(0, dash)), b = dash == std::string::npos ? a : std::stoi(part.substr(dash + 1));
            for (int k = a; k <= b && k - a <= kMaxTasks; ++k) ids.push_back(k);
        } catch (const std::logic_error&) {
        }
    }
    return ids;
}

// Sleeps `ms`, waking for a stop request.
void nap(int ms, const std::function<void()>& check) {
    for (int t = 0; t < ms; t += 100) {
        check();
        std::this_thread::sleep_for(std::chrono::milliseconds(std::min(100, ms - t)));
    }
    check();
}

// quick while things move, then at most every tenth of the time so far (1..30 s): a
// long run does not keep slurmctld busy
int next_poll(int poll, bool changed, WallClock::time_point t0) {
    const double el_ms = 1e3 * std::chrono::duration<double>(WallClock::now() - t0).count();
    return changed ? 250 : std::min(poll * 2, int(std::clamp(el_ms / 10, 1000.0, 30000.0)));
}

}  // namespace

bool final_state(const std::string& s) {
    return s == "COMPLETED" || s == "FAILED" || s == "CANCELLED" || s == "TIMEOUT" || s == "NODE_FAIL" || s == "PREEMPTED" ||
           s == "OUT_OF_MEMORY" || s == "BOOT_FAIL" || s == "DEADLINE" || s == "SPECIAL_EXIT" || s == "REVOKED";
}

void check_options(const std::string& who, const std::string& partition, const std::vector<std::string>& sbatch_args,
                   bool submitting) {
    for (const std::string& a : sbatch_args)
        if (a.size() < 2 || a[0] != '-' || a.find_first_of("\n\r") != std::string::npos)
            throw Error("--sbatch-arg '" + one_line(a) + "': expected one sbatch option, e.g. --sbatch-arg=--time=10");
    if (partition.find_first_of(" \t\n\r'\"") != std::string::npos || (!partition.empty() && partition[0] == '-'))
        throw Error("--partition '" + one_line(partition) + "': not a partition name");
    if (submitting)
        for (const char* prog : {"sbatch", "scontrol", "scancel"})
            if (find_in_path(prog).empty())
                throw Error(who + ": " + prog + " not found in PATH (install slurm-client" +
                            (who.rfind("sweep", 0) == 0 ? ", or write the scripts with --slurm-script)" : ")"));
}

void fold_limits(SlurmRequest& r) {
    std::vector<std::string> limits;
    if (!r.time_limit.empty()) {
        // sbatch(1): minutes, minutes:seconds, hours:minutes:seconds, days-hours,
        // days-hours:minutes, days-hours:minutes:seconds; or UNLIMITED
        static const std::regex t("[0-9]+(:[0-9]+){0,2}|[0-9]+-[0-9]+(:[0-9]+){0,2}|UNLIMITED|unlimited|INFINITE|infinite");
        if (!std::regex_match(r.time_limit, t))
            throw Error("--time '" + one_line(r.time_limit) + "': expected a Slurm time limit: MINUTES, HH:MM:SS or DAYS-HH[:MM[:SS]] (e.g. --time 30)");
        limits.push_back("--time=" + r.time_limit);
    }
    if (!r.mem.empty()) {
        static const std::regex m("[0-9]+[KMGTkmgt]?");  // sbatch --mem: a size, megabytes without a unit
        if (!std::regex_match(r.mem, m)) throw Error("--mem '" + one_line(r.mem) + "': expected a size such as 2G or 500M (sbatch --mem)");
        limits.push_back("--mem=" + r.mem);
    }
    r.sbatch_args.insert(r.sbatch_args.begin(), limits.begin(), limits.end());
}

std::string job_name(const std::string& what, const std::string& out) {
    const fs::path p = fs::absolute(out).lexically_normal();
    std::string n = (p.filename().empty() ? p.parent_path() : p).filename().string(), s;
    for (unsigned char c : n) {
        if (s.size() >= 40) break;
        s += std::isalnum(c) || c == '.' || c == '_' || c == '-' ? char(c) : '_';
    }
    return s.empty() ? what : what + "-" + s;
}

std::string sbatch_lines(const std::string& name, const fs::path& log, int cpus, const std::string& partition,
                         const std::vector<std::string>& sbatch_args) {
    std::string s = "#SBATCH --job-name=" + name + "\n#SBATCH --output=" + log.string() + "\n";
    if (cpus > 1) s += "#SBATCH --cpus-per-task=" + std::to_string(cpus) + "\n";
    if (!partition.empty()) s += "#SBATCH --partition=" + partition + "\n";
    for (const std::string& a : sbatch_args) s += "#SBATCH " + a + "\n";
    return s;
}

std::string sweep_args(const SweepRequest& req) {
    std::string args;
    if (!req.platform.empty()) args += " --platform " + sh_quote(req.platform);
    for (const std::string& s : req.sets) args += " --set " + sh_quote(s);
    for (const std::string& g : req.grid) args += " --grid " + sh_quote(g);
    if (req.frames_set) args += " --frames " + std::to_string(req.frames);
    if (!req.quality.empty()) {
        args += " --quality " + sh_quote(req.quality);
        if (req.quality_gt_scale != 1) args += " --quality-gt-scale " + cv::format("%.17g", req.quality_gt_scale);
        if (!req.shared.empty()) args += " --shared " + sh_quote(req.shared);
    }
    return args;
}

// A word for a POSIX shell: 'it'\''s'.
std::string sh_quote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

std::string self_exe(const std::string& who) {
    std::error_code ec;
    const fs::path p = fs::read_symlink("/proc/self/exe", ec);
    if (ec) throw Error(who + ": cannot find the stereo-vp executable (/proc/self/exe): " + ec.message());
    return p.string();
}

std::string array_spec(const std::vector<int>& ks) {
    std::string s;
    for (size_t i = 0; i < ks.size();) {
        size_t j = i;
        while (j + 1 < ks.size() && ks[j + 1] == ks[j] + 1) ++j;
        if (!s.empty()) s += ",";
        s += std::to_string(ks[i]);
        if (j > i) s += "-" + std::to_string(ks[j]);
        i = j + 1;
    }
    return s;
}

// The job id sbatch --parsable prints: "12" or "12;cluster".
std::string submit(const std::vector<std::string>& args, const std::string& what, const std::string& who) {
    std::vector<std::string> argv = {"sbatch", "--parsable"};
    argv.insert(argv.end(), args.begin(), args.end());
    const Output o = capture(argv);
    std::string id = last_line(o.text);
    id = id.substr(0, id.find(';'));
    if (o.status != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
        throw Error(who + ": sbatch refused the " + what + ": " + said(o.text));
    return id;
}

// One line per job (an array: one per task, pending tasks as a range).
bool query(const std::string& id, std::map<int, JobState>& tasks, JobState& single, std::string& error) {
    const Output o = capture({"scontrol", "show", "job", "-o", id});
    error.clear();
    if (o.status != 0) {
        if (o.text.find("Invalid job id") != std::string::npos) return false;
        error = said(o.text);
        return true;
    }
    std::stringstream ss(o.text);
    std::string line;
    while (std::getline(ss, line)) {
        if (field_of(line, "JobId").empty()) continue;
        JobState js{field_of(line, "JobState"), field_of(line, "Reason"), field_of(line, "ExitCode")};
        const std::string t = field_of(line, "ArrayTaskId");
        if (t.empty()) single = js;
        else
            for (int k : task_ids(t)) tasks[k] = js;
    }
    return true;
}

void cancel(const std::string& id) { capture({"scancel", id}); }

void test_submission(const std::string& who, const std::string& partition, const std::vector<std::string>& sbatch_args) {
    std::vector<std::string> argv = {"sbatch", "--test-only"};
    if (!partition.empty()) argv.push_back("--partition=" + partition);
    argv.insert(argv.end(), sbatch_args.begin(), sbatch_args.end());
    argv.push_back("--wrap=true");
    const Output o = capture(argv);
    if (o.status != 0) throw Error(who + ": sbatch refused the options: " + said(o.text));
}

std::string file_tail(const fs::path& p, size_t max_tail) {
    std::string s;
    const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return s;
    struct stat st {};
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) {
        const off_t from = st.st_size > off_t(max_tail) ? st.st_size - off_t(max_tail) : 0;
        s = read_fd(fd, max_tail, from);
    }
    ::close(fd);
    return s;
}

std::string last_line_of(const fs::path& p) { return last_line(file_tail(p, 1 << 16)); }

size_t records_written(const fs::path& dir) {
    const std::string t = file_tail(dir / kRecords, 64u << 20);
    const size_t n = size_t(std::count(t.begin(), t.end(), '\n'));
    return n > 0 ? n - 1 : 0;
}

std::vector<std::string> follow_array(const Watch& w) {
    const auto t0 = WallClock::now();
    std::map<int, std::string> seen;  // final state printed per task
    size_t last_points = size_t(-1), finished = w.finished_before;
    int failures_in_a_row = 0, poll = 250;
    std::vector<std::string> failed;
    while (true) {
        std::map<int, JobState> tasks;
        JobState single;
        std::string err;
        const bool known = query(w.id, tasks, single, err);
        if (!err.empty()) {
            if (++failures_in_a_row >= 10)
                throw Error(w.who + ": cannot follow the jobs (" + err + "); they may still run: rerun the same command to follow them");
            nap(1000, w.check);
            continue;
        }
        failures_in_a_row = 0;
        bool changed = false, all_final = true;
        size_t points_now = w.points_before;
        for (int k : w.tasks) {
            JobState s = tasks.count(k) ? tasks[k] : JobState{};
            points_now += w.recorded(k);
            // not (or no longer) known to slurmctld: its records say whether it finished
            if (s.state.empty() || !known) s.state = w.complete(k) ? "COMPLETED" : (known ? "" : "GONE");
            if (!final_state(s.state) && s.state != "GONE") {
                all_final = false;
                continue;
            }
            if (seen.count(k)) continue;
            seen[k] = s.state;
            changed = true;
            ++finished;
            const double el = std::chrono::duration<double>(WallClock::now() - t0).count();
            std::string what = s.state;
            if (s.state != "COMPLETED") {
                const fs::path log = w.log(k);
                const std::string ll = last_line_of(log);
                const std::string code = s.exit.empty() || s.exit == "0:0" ? "" : " (exit " + s.exit + ")";
                failed.push_back(w.name(k) + " (job " + w.id + "_" + std::to_string(k) + ") " + s.state + code + ": " +
                                 (ll.empty() ? "its log " + log.string() + " is empty" : ll));
                what += code;
                if (failed.size() == 1 && w.on_failure) w.on_failure();
            }
            std::fprintf(stderr, "[%zu/%zu %s] %s: %s (%.0f s)\n", finished, w.total_tasks, w.unit.c_str(), w.name(k).c_str(),
                         what.c_str(), el);
        }
        points_now = std::min(points_now, w.points);
        if (points_now != last_points) {
            const double el = std::chrono::duration<double>(WallClock::now() - t0).count();
            char eta[48] = "";
            const size_t ran = points_now - w.points_before, left_n = w.points - points_now;
            if (ran > 0 && left_n > 0) std::snprintf(eta, sizeof eta, ", ETA %.0f s", el / double(ran) * double(left_n));
            if (last_points != size_t(-1) || points_now > w.points_before)
                std::fprintf(stderr, "[%zu/%zu points] %.0f s%s\n", points_now, w.points, el, eta);
            last_points = points_now;
            changed = true;
        }
        if (all_final) return failed;
        poll = next_poll(poll, changed, t0);
        nap(poll, w.check);
    }
}

JobState follow_job(const std::string& who, const std::string& id, const std::function<void()>& check,
                    const std::function<std::string()>& gone) {
    const auto t0 = WallClock::now();
    int failures_in_a_row = 0, poll = 250;
    while (true) {
        std::map<int, JobState> none;
        JobState m;
        std::string err;
        const bool known = query(id, none, m, err);
        if (!err.empty()) {
            if (++failures_in_a_row >= 10)
                throw Error(who + ": cannot follow job " + id + " (" + err + "); it may still run: rerun the same command to follow it");
            nap(1000, check);
            continue;
        }
        failures_in_a_row = 0;
        if (!known || m.state.empty()) m.state = gone();
        if (final_state(m.state) || m.state == "GONE") return m;
        poll = next_poll(poll, false, t0);
        nap(poll, check);
    }
}

}  // namespace slurm

using namespace slurm;

namespace {

struct Plan {
    fs::path out, dir, logs;
    json def;
    size_t points = 0;
    int tasks = 0, jobs = 1;
    std::vector<Point> pts;
};

fs::path shard_dir(const Plan& p, int k) { return p.dir / ("shard-" + std::to_string(k)); }

// Points of shard k (1-based) that have an ok record with this sweep's configuration.
size_t shard_done(const Plan& p, int k, size_t& mine) {
    mine = 0;
    for (const Point& pt : p.pts) mine += pt.index % size_t(p.tasks) == size_t(k - 1);
    RecordFile f;
    try {
        if (!read_records(shard_dir(p, k), f, false) || f.legacy || f.def != p.def ||
            f.shard != std::to_string(k) + "/" + std::to_string(p.tasks))
            return 0;
    } catch (const Error&) {
        return 0;  // unreadable: the shard runs again (its own sweep then says what is wrong, if anything)
    }
    size_t n = 0;
    for (const auto& [i, r] : f.records)
        if (i < p.pts.size() && i % size_t(p.tasks) == size_t(k - 1) && r.status == "ok" && r.config == p.pts[i].config) ++n;
    return n;
}

// Has the merge already joined every point of this sweep into DIR (its records, sweep.csv, sweep.json)?
bool merged_complete(const Plan& p) {
    RecordFile f;
    try {
        if (!read_records(p.out, f, false) || f.legacy || f.def != p.def || !f.shard.empty()) return false;
    } catch (const Error&) {
        return false;  // unreadable: the merge runs again and says what is wrong, if anything
    }
    size_t n = 0;
    for (const auto& [i, r] : f.records) n += i < p.pts.size() && r.status == "ok" && r.config == p.pts[i].config;
    std::error_code ec;
    return n == p.points && fs::is_regular_file(p.out / "sweep.csv", ec) && fs::is_regular_file(p.out / "sweep.json", ec);
}

void write_scripts(const Plan& p, const SweepRequest& req) {
    const std::string exe = sh_quote(self_exe("sweep --slurm"));
    const std::string head = "#!/bin/bash\n";
    const std::string args = sweep_args(req);
    const std::string n = std::to_string(p.tasks);
    std::string shard = head +
                        "# stereo-vp sweep through Slurm: array task K runs shard K of " + n +
                        " (written by stereo-vp sweep --slurm;\n# submit with sbatch --array=1-" + n +
                        ", or any subset of 1.." + n + ")\n" +
                        sbatch_lines(job_name("svp-sweep", p.out.string()), p.logs / "shard-%a.log", p.jobs, req.partition, req.sbatch_args) + "set -eu\n" +
                        "K=${SLURM_ARRAY_TASK_ID:?submit this script with sbatch --array=1-" + n + "}\n" + "exec " + exe +
                        " sweep" + args + " --jobs " + std::to_string(p.jobs) + " --shard \"$K/" + n + "\" --out " +
                        sh_quote(p.dir.string()) + "/shard-\"$K\"\n";
    std::string merge = head + "# stereo-vp sweep through Slurm: joins the " + n +
                        " shards into the sweep's folder (after every shard ended COMPLETED)\n" +
                        sbatch_lines(job_name("svp-merge", p.out.string()), p.logs / "merge.log", 1, req.partition, req.sbatch_args) + "set -eu\n" +
                        "exec " + exe + " sweep --merge";
    for (int k = 1; k <= p.tasks; ++k) merge += " " + sh_quote(shard_dir(p, k).string());
    merge += " --out " + sh_quote(p.out.string()) + "\n";
    std::string submit = head +
                         "# Submits the sweep as `stereo-vp sweep --slurm` would: the shards as a job array, then the\n"
                         "# merge once every shard ended COMPLETED. Prints both job ids.\n"
                         "set -eu\ncd \"$(dirname \"$0\")\"\n"
                         "array=$(sbatch --parsable --array=1-" + n + " sweep.sbatch)\narray=${array%%;*}\n"
                         "merge=$(sbatch --parsable --dependency=afterok:$array --kill-on-invalid-dep=yes merge.sbatch)\n"
                         "echo \"shards: job $array, merge: job ${merge%%;*}\"\n";
    std::error_code ec;
    fs::create_directories(p.logs, ec);
    if (!fs::is_directory(p.logs)) throw Error(p.logs.string() + ": cannot create (" + ec.message() + ")");
    write_text((p.dir / "sweep.sbatch").string(), shard, true);
    write_text((p.dir / "merge.sbatch").string(), merge, true);
    write_text((p.dir / "submit.sh").string(), submit, true);
    for (const char* f : {"sweep.sbatch", "merge.sbatch", "submit.sh"}) ::chmod((p.dir / f).c_str(), 0755);
}

}  // namespace

namespace {

// The request as the shards see it (files named absolutely: the definition the shards record
// is then this one), validated, and the sweep's plan: points, shards, folders.
Plan plan_of(SweepRequest& req) {
    if (!req.platform.empty()) req.platform = fs::absolute(req.platform).string();
    if (!req.quality.empty() && req.quality != "builtin" && req.quality != "middlebury")
        req.quality = fs::absolute(req.quality).string();
    if (!req.shared.empty()) req.shared = fs::absolute(req.shared).string();
    if (!req.shard.empty()) throw Error("sweep --slurm makes its own shards: it takes no --shard");
    if (!req.points.empty()) throw Error("sweep --slurm runs every point: it takes no --points");
    if (req.grid.empty()) throw Error("sweep: give at least one --grid KEY=V1,V2,... (or --merge DIR...)");
    if (req.jobs < 0) throw Error("--jobs " + std::to_string(req.jobs) + ": must be >= 1");
    fold_limits(req);
    check_options("sweep --slurm", req.partition, req.sbatch_args, !req.slurm_script);
    Plan p;
    p.out = prepare_out(req.out);
    p.dir = p.out / "slurm";
    p.logs = p.dir / "logs";
    const std::vector<Axis> axes = parse_grid(req.grid);
    p.pts = expand(req, base_config(req), axes);
    p.points = p.pts.size();
    p.def = sweep_definition(req, axes, p.points);
    const size_t max_tasks = std::min<size_t>(p.points, kMaxTasks);
    if (req.tasks_set && (req.tasks < 1 || size_t(req.tasks) > max_tasks))
        throw Error("--tasks " + std::to_string(req.tasks) + ": must be 1.." + std::to_string(max_tasks) + " (the sweep has " +
                    std::to_string(p.points) + " points)");
    p.tasks = req.tasks_set ? req.tasks : int(std::min<size_t>(max_tasks, 16));
    p.jobs = req.jobs > 0 ? req.jobs : 1;
    return p;
}

// DIR/slurm/jobs.json: the submissions so far, refused when DIR holds another sweep (or
// this one in another number of shards, or another sweep's records).
json read_jobs(const Plan& p, const SweepRequest& req) {
    const fs::path jobs_path = p.dir / "jobs.json";
    json jobs = {{"definition", p.def}, {"tasks", p.tasks}, {"submissions", json::array()}};
    if (fs::exists(jobs_path)) {
        json old;
        try {
            old = parse_json(file_tail(jobs_path, kMaxLine), jobs_path.string());
        } catch (const Error& e) {
            throw Error(jobs_path.string() + ": unreadable (" + e.what() + "); remove it or use another --out");
        }
        if (!old.is_object() || !old.contains("definition") || old["definition"] != p.def)
            throw Error(req.out + " holds another sweep (grid, --set, --platform or --frames differ); use another --out");
        if (!old.contains("tasks") || !old["tasks"].is_number_integer() || old["tasks"].get<int>() != p.tasks)
            throw Error(req.out + " holds this sweep in " + (old.contains("tasks") ? old["tasks"].dump() : std::string("?")) +
                        " shards: rerun with that --tasks, or use another --out");
        if (old.contains("submissions") && old["submissions"].is_array()) jobs["submissions"] = old["submissions"];
    }
    RecordFile here;
    bool have = false;
    try {
        have = read_records(p.out, here, false);
    } catch (const Error&) {
        have = true;
        here.def = json();
    }
    if (have && here.def != p.def) throw Error(req.out + " holds the records of another sweep (" + kRecords + "); use another --out");
    return jobs;
}

// The jobs of one submission: the shards' array (none when every shard was complete) and the merge.
struct Submission {
    std::string array_id, merge_id;
    std::vector<int> shards;  // the array's tasks
};

// The last submission when its merge is still queued or running: followed rather than submitted again.
bool attach_earlier(const json& jobs, Submission& s) {
    if (jobs["submissions"].empty()) return false;
    const json& last = jobs["submissions"].back();
    std::map<int, JobState> t;
    JobState m;
    std::string err;
    const std::string mid = last.value("merge", std::string());
    if (mid.empty() || !query(mid, t, m, err) || !err.empty() || m.state.empty() || final_state(m.state)) return false;
    s.merge_id = mid;
    s.array_id = last.value("array", std::string());
    for (const json& k : last.value("shards", json::array())) s.shards.push_back(k.get<int>());
    std::fprintf(stderr, "sweep: following the jobs submitted earlier (shards: job %s, merge: job %s)\n",
                 s.array_id.empty() ? "none" : s.array_id.c_str(), s.merge_id.c_str());
    return true;
}

// Submits the shards in `missing` (none: only the merge) and the merge after them.
Submission submit_jobs(const Plan& p, const std::vector<int>& missing) {
    const std::string who = "sweep --slurm";
    Submission s;
    s.shards = missing;
    if (!missing.empty()) s.array_id = submit({"--array=" + array_spec(missing), (p.dir / "sweep.sbatch").string()}, "shards", who);
    std::vector<std::string> b;
    if (!s.array_id.empty()) {
        b.push_back("--dependency=afterok:" + s.array_id);
        b.push_back("--kill-on-invalid-dep=yes");
    }
    b.push_back((p.dir / "merge.sbatch").string());
    try {
        s.merge_id = submit(b, "merge job", who);
    } catch (...) {
        if (!s.array_id.empty()) cancel(s.array_id);
        throw;
    }
    return s;
}

// Follows the shards as they change state and record points, then the merge; throws
// CLI::RuntimeError(1), the reason on stderr, when a shard or the merge failed.
void follow_submission(const Plan& p, const Submission& s, const std::vector<size_t>& mine, size_t already) {
    const std::string who = "sweep --slurm", n = std::to_string(p.tasks);
    std::vector<std::string> failed;
    JobState merge;
    try {
        if (!s.array_id.empty()) {
            Watch w;
            w.who = who;
            w.id = s.array_id;
            w.tasks = s.shards;
            w.total_tasks = size_t(p.tasks);
            w.finished_before = size_t(p.tasks) - s.shards.size();
            w.name = [&](int k) { return "shard " + std::to_string(k) + "/" + n; };
            w.complete = [&](int k) {
                size_t m = 0;
                return shard_done(p, k, m) == mine[size_t(k)];
            };
            w.recorded = [&](int k) { return std::min(records_written(shard_dir(p, k)), mine[size_t(k)]); };
            w.log = [&](int k) { return p.logs / ("shard-" + std::to_string(k) + ".log"); };
            w.points = p.points;
            w.points_before = already;
            w.on_failure = [&] { cancel(s.merge_id); };
            w.check = throw_if_stopped;
            failed = follow_array(w);
        }
        if (failed.empty())
            merge = follow_job(who, s.merge_id, throw_if_stopped,
                               [&] { return fs::exists(p.out / "sweep.csv") ? std::string("COMPLETED") : std::string("GONE"); });
    } catch (const Interrupted&) {
        std::fprintf(stderr, "stereo-vp: stopped following; the jobs go on (shards: job %s, merge: job %s): rerun the same command to "
                             "follow them, or scancel them\n",
                     s.array_id.empty() ? "none" : s.array_id.c_str(), s.merge_id.c_str());
        throw;
    }
    if (!failed.empty()) {
        for (const std::string& f : failed) std::fprintf(stderr, "stereo-vp: error: %s\n", f.c_str());
        std::fprintf(stderr, "stereo-vp: error: %zu of %d shard(s) failed; the merge (job %s) did not run; rerun the same command "
                             "to submit the missing shards\n",
                     failed.size(), p.tasks, s.merge_id.c_str());
        std::fflush(stderr);
        throw CLI::RuntimeError(1);
    }
    if (merge.state != "COMPLETED") {
        const std::string ll = last_line_of(p.logs / "merge.log");
        std::fprintf(stderr, "stereo-vp: error: the merge (job %s) ended %s%s: %s\n", s.merge_id.c_str(), merge.state.c_str(),
                     merge.exit.empty() || merge.exit == "0:0" ? "" : (" (exit " + merge.exit + ")").c_str(),
                     ll.empty() ? ("its log " + (p.logs / "merge.log").string() + " is empty").c_str() : ll.c_str());
        std::fflush(stderr);
        throw CLI::RuntimeError(1);
    }
}

// --json: the merged sweep's result document with what went through Slurm.
void print_json(const Plan& p, const Submission& s, size_t ran, size_t already, double wall) {
    RecordFile f;
    read_records(p.out, f, true);
    std::vector<json> rows;
    for (const auto& [i, r] : f.records) rows.push_back(r.lean);
    json j = sweep_result_json(p.out, rows, ran, already, size_t(p.tasks), wall);
    j["slurm"] = {{"shards", p.tasks}, {"submitted", s.shards}, {"array_job", s.array_id}, {"merge_job", s.merge_id},
                  {"folder", p.dir.string()}};
    std::printf("%s\n", j.dump(1).c_str());
}

}  // namespace

void run_slurm(const SweepRequest& req_in) {
    SweepRequest req = req_in;
    const Plan p = plan_of(req);
    json jobs = read_jobs(p, req);
    // a folder made here is removed again if nothing gets submitted (bad partition, sbatch refusing an option...)
    Leftovers left;
    if (!fs::exists(p.out)) left.add(p.out);
    else if (!fs::exists(p.dir)) left.add(p.dir);
    write_scripts(p, req);
    if (req.slurm_script) {
        left.release(p.out);
        left.release(p.dir);
        std::fprintf(stderr, "sweep: Slurm scripts for %zu point(s) in %d shard(s) written to %s (nothing submitted): "
                             "submit with bash %s\n",
                     p.points, p.tasks, p.dir.string().c_str(), (p.dir / "submit.sh").string().c_str());
        if (req.json)
            std::printf("%s\n", json{{"out", p.out.string()},
                                     {"scripts", {(p.dir / "sweep.sbatch").string(), (p.dir / "merge.sbatch").string(),
                                                  (p.dir / "submit.sh").string()}},
                                     {"points", p.points},
                                     {"tasks", p.tasks},
                                     {"submitted", false}}
                                    .dump(1)
                                    .c_str());
        return;
    }

    // points per shard, and those already recorded by shards this run does not (re)submit
    std::vector<size_t> mine(size_t(p.tasks) + 1, 0);
    size_t already = 0;
    Submission s;
    if (attach_earlier(jobs, s)) {
        for (int k = 1; k <= p.tasks; ++k) {
            const size_t d = shard_done(p, k, mine[size_t(k)]);
            if (std::find(s.shards.begin(), s.shards.end(), k) == s.shards.end()) already += d;
        }
    } else {
        std::vector<int> missing;
        for (int k = 1; k <= p.tasks; ++k) {
            const size_t d = shard_done(p, k, mine[size_t(k)]);
            if (d < mine[size_t(k)]) missing.push_back(k);
            else already += d;
        }
        // every shard complete and merged: nothing to submit (issue 24: a rerun queued a needless merge job)
        if (missing.empty() && merged_complete(p)) {
            left.release(p.out);
            left.release(p.dir);
            std::fprintf(stderr, "sweep: all %d shards of %s are complete and merged; nothing submitted; results in %s\n", p.tasks,
                         req.out.c_str(), (p.out / "sweep.csv").string().c_str());
            if (req.json) print_json(p, Submission{}, 0, p.points, 0);
            return;
        }
        s = submit_jobs(p, missing);
        jobs["submissions"].push_back({{"array", s.array_id}, {"shards", s.shards}, {"merge", s.merge_id}});
        write_text((p.dir / "jobs.json").string(), jobs.dump(1) + "\n", true);
        left.release(p.out);
        left.release(p.dir);
        if (missing.empty())
            std::fprintf(stderr, "sweep: all %d shards of %s are complete; merge: job %s\n", p.tasks, req.out.c_str(), s.merge_id.c_str());
        else
            std::fprintf(stderr, "sweep: submitted %zu of %d shard(s) (%zu point(s) to run, %d at a time each): job %s; merge: job %s\n",
                         missing.size(), p.tasks, p.points - already, p.jobs, s.array_id.c_str(), s.merge_id.c_str());
    }

    const auto t0 = WallClock::now();
    follow_submission(p, s, mine, already);
    const double wall = std::chrono::duration<double>(WallClock::now() - t0).count();
    std::fprintf(stderr, "sweep: %zu point(s) through Slurm in %.1f s (%d shards, %zu submitted); results in %s\n", p.points, wall,
                 p.tasks, s.shards.size(), (p.out / "sweep.csv").string().c_str());
    if (req.json) print_json(p, s, p.points - already, already, wall);
}

}  // namespace svp::sweep_impl
