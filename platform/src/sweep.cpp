#include "sweep.h"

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
#include "platform_config.h"
#include "resources.h"
#include "run.h"
#include "svp/golden/error.h"
#include "svp/golden/scene.h"

extern char** environ;

namespace fs = std::filesystem;
using nlohmann::json;

namespace svp {
namespace {

using Clock = std::chrono::steady_clock;

// Limits on what a record file may hold (bounded time and memory on any input).
constexpr size_t kMaxPoints = 100000;       // as --grid
constexpr int kMaxDepth = 64;               // JSON nesting (ours is at most ~6 deep)
constexpr size_t kMaxLine = 64u << 20;      // one record (ours: ~20 kB)
constexpr size_t kMaxLines = 16 * kMaxPoints + 1;  // records, retries included
constexpr const char* kRecords = "sweep.jsonl";

// ---------------------------------------------------------------- the grid

struct Axis {
    std::string key;
    std::vector<std::string> values;
};

struct Point {
    size_t index = 0;
    std::vector<std::string> values;  // one per axis
    std::vector<std::string> sets;    // base --set then the grid values
    std::string config;               // the resolved platform (JSON text): identity of the point
    Resources res;
    std::string label;                // "sgm.blocks=3 pl.clock_mhz=150"
};

std::string one_line(std::string s) {
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s;
}

std::vector<Axis> parse_grid(const std::vector<std::string>& grid) {
    std::vector<Axis> axes;
    for (const std::string& g : grid) {
        const auto eq = g.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == g.size())
            throw Error("--grid '" + g + "': expected KEY=V1,V2,...");
        Axis a;
        a.key = g.substr(0, eq);
        if (!find_key(a.key)) throw Error("--grid '" + g + "': unknown key '" + a.key + "'");
        for (const Axis& b : axes)
            if (b.key == a.key) throw Error("--grid: key '" + a.key + "' is given twice");
        std::stringstream ss(g.substr(eq + 1));
        std::string v;
        while (std::getline(ss, v, ',')) {
            if (v.empty()) throw Error("--grid '" + g + "': empty value");
            if (std::find(a.values.begin(), a.values.end(), v) != a.values.end())
                throw Error("--grid '" + g + "': value '" + v + "' is given twice");
            a.values.push_back(v);
        }
        if (g.back() == ',') throw Error("--grid '" + g + "': empty value");
        axes.push_back(std::move(a));
    }
    return axes;
}

json config_json(const PlatformConfig& c) {
    json j = json::object();
    for (const auto& [k, v] : c.values()) j[k] = v;
    return j;
}

// The values of point `index` of the grid (the first axis varies slowest).
std::vector<std::string> values_at(const std::vector<Axis>& axes, size_t index) {
    std::vector<std::string> v(axes.size());
    for (size_t k = axes.size(); k-- > 0;) {
        v[k] = axes[k].values[index % axes[k].values.size()];
        index /= axes[k].values.size();
    }
    return v;
}

std::string label_of(const std::vector<Axis>& axes, const std::vector<std::string>& v) {
    std::string l;
    for (size_t k = 0; k < axes.size(); ++k) l += (k ? " " : "") + axes[k].key + "=" + v[k];
    return l;
}

// Every point of the grid, validated: throws before anything runs.
std::vector<Point> expand(const SweepRequest& req, const std::vector<Axis>& axes) {
    std::vector<std::string> base_sets = req.sets;
    PlatformConfig base = load_platform(req.platform, base_sets);  // validates --platform and --set
    // --frames in the range of the key it sets (firmware.frames, 1..100000)
    if (req.frames_set) base.set("firmware.frames", std::to_string(req.frames), "--frames");
    // each value alone first, so the message names the grid entry
    for (const Axis& a : axes)
        for (const std::string& v : a.values) {
            PlatformConfig c = base;
            c.set(a.key, v, "--grid");
        }
    size_t total = 1;
    for (const Axis& a : axes) {
        total *= a.values.size();
        if (total > kMaxPoints) throw Error("--grid: more than 100000 points");
    }
    std::vector<Point> pts;
    std::set<std::string> seen;
    for (size_t i = 0; i < total; ++i) {
        Point p;
        p.index = i;
        p.values = values_at(axes, i);
        p.sets = base_sets;
        PlatformConfig c = base;
        for (size_t k = 0; k < axes.size(); ++k) {
            p.sets.push_back(axes[k].key + "=" + p.values[k]);
            c.set(axes[k].key, p.values[k], "--grid");
        }
        p.label = label_of(axes, p.values);
        p.config = config_json(c).dump();  // (as text: a few kB a point, not a tree of strings)
        if (!seen.insert(p.config).second) throw Error("--grid: point " + p.label + " repeats an earlier point");
        try {
            p.res = estimate_resources(c);
        } catch (const Error& e) {
            p.res.feasible = false;
            p.res.reason = one_line(e.what());
        }
        pts.push_back(std::move(p));
    }
    return pts;
}

json sweep_definition(const SweepRequest& req, const std::vector<Axis>& axes, size_t points) {
    json g = json::array();
    for (const Axis& a : axes) g.push_back({{"key", a.key}, {"values", a.values}});
    return {{"platform", req.platform}, {"sets", req.sets}, {"frames", req.frames_set ? req.frames : 0},
            {"grid", g}, {"points", points}};
}

std::vector<Axis> axes_of(const json& def) {
    std::vector<Axis> axes;
    for (const json& g : def.at("grid")) axes.push_back({g.at("key").get<std::string>(), g.at("values").get<std::vector<std::string>>()});
    return axes;
}

// ---------------------------------------------------------------- rows

const std::vector<std::string> kReportColumns = {
    "fps",           "latency_ms.min", "latency_ms.mean",   "latency_ms.max",   "resources.bram18k",
    "resources.bram36", "resources.bram_pct", "resources.lut", "resources.ff", "resources.dsp",
    "power_w.pl",    "power_w.ps",     "power_w.total"};

bool known_value_column(const std::string& k) {
    return std::find(kReportColumns.begin(), kReportColumns.end(), k) != kReportColumns.end() ||
           k.rfind("power_w.", 0) == 0 || k.rfind("energy", 0) == 0;
}

void flatten_numbers(const std::string& prefix, const json& j, json& out) {
    if (j.is_number()) out[prefix] = j;
    else if (j.is_object())
        for (const auto& [k, v] : j.items()) flatten_numbers(prefix + "." + k, v, out);
}

json number_or_null(const json& r, const std::string& a, const std::string& b = "") {
    if (!r.is_object() || !r.contains(a)) return nullptr;
    const json& v = b.empty() ? r.at(a) : (r.at(a).is_object() && r.at(a).contains(b) ? r.at(a).at(b) : json());
    return v.is_number() ? v : json();
}

// A point's outcome: "ok" (simulated; infeasible designs too), "failed" (the
// run refused or stopped with an error), "crashed" (no result: a signal or an
// exit). Resume keeps "ok" and runs the others again.
json make_row(const Point& p, const std::vector<Axis>& axes, const json* report, const std::string& error,
              const std::string& status, double wall_s) {
    json values = json::object();
    for (const std::string& c : kReportColumns) values[c] = nullptr;
    const Resources& res = p.res;
    values["resources.bram18k"] = res.bram18;
    values["resources.bram36"] = res.bram36;
    values["resources.bram_pct"] = res.bram_pct;
    values["resources.lut"] = res.lut;
    values["resources.ff"] = res.ff;
    values["resources.dsp"] = res.dsp;
    if (report) {
        const json& r = *report;
        values["fps"] = number_or_null(r, "fps");
        for (const char* s : {"min", "mean", "max"}) values[std::string("latency_ms.") + s] = number_or_null(r, "latency_ms", s);
        for (const char* s : {"bram18k", "bram36", "bram_pct", "lut", "ff", "dsp"}) {
            const json v = number_or_null(r, "resources", s);
            if (!v.is_null()) values[std::string("resources.") + s] = v;
        }
        if (r.contains("power_w") && r.at("power_w").is_object())  // its numeric fields, whatever they are
            for (const auto& [k, v] : r.at("power_w").items())
                if (v.is_number() && k != "fps") values["power_w." + k] = v;
        for (const auto& [k, v] : r.items())  // energy per frame, wherever the report puts it
            if (k.rfind("energy", 0) == 0) flatten_numbers(k, v, values);
    }
    json point = json::object();
    for (size_t k = 0; k < axes.size(); ++k) point[axes[k].key] = p.values[k];
    json row = {{"index", p.index},
                {"point", point},
                {"status", status},
                {"values", values},
                {"feasible", error.empty() && res.feasible},
                {"reason", error.empty() ? res.reason : error},
                {"simulated", report != nullptr},
                {"device", res.device.name},
                {"bram36_capacity", res.device.bram36},
                {"wall_s", wall_s},
                {"config", json::parse(p.config)}};
    if (report) {
        json r = *report;
        r.erase("config");  // it is the row's config
        row["report"] = r;
    }
    return row;
}

// What the CSV, the summary and the plots use of a record (not its config and report).
json lean(const json& record) {
    json r = json::object();
    for (const char* k : {"index", "point", "status", "values", "feasible", "reason", "simulated", "device",
                          "bram36_capacity", "wall_s"})
        if (record.contains(k)) r[k] = record.at(k);
    return r;
}

std::vector<std::string> columns_of(const std::vector<Axis>& axes, const std::vector<json>& rows) {
    std::vector<std::string> cols;
    for (const Axis& a : axes) cols.push_back(a.key);
    std::set<std::string> fixed(kReportColumns.begin(), kReportColumns.end());
    std::set<std::string> power_extra, other_extra;
    for (const json& r : rows)
        for (const auto& [k, v] : r.at("values").items()) {
            if (fixed.count(k)) continue;
            (k.rfind("power_w.", 0) == 0 ? power_extra : other_extra).insert(k);
        }
    cols.insert(cols.end(), kReportColumns.begin(), kReportColumns.end());
    cols.insert(cols.end(), power_extra.begin(), power_extra.end());
    cols.insert(cols.end(), other_extra.begin(), other_extra.end());
    cols.push_back("feasible");
    cols.push_back("reason");
    return cols;
}

std::string format_number(const json& v) {
    if (v.is_null()) return "";
    if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
    if (v.is_number_integer()) return v.dump();
    if (!v.is_number()) return v.is_string() ? v.get<std::string>() : v.dump();
    const double d = v.get<double>();
    if (!std::isfinite(d)) return "";
    char b[64];
    if (d == std::floor(d) && std::fabs(d) < 1e15) std::snprintf(b, sizeof b, "%.0f", d);
    else std::snprintf(b, sizeof b, "%.6g", d);
    return b;
}

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::string make_csv(const std::vector<Axis>& axes, const std::vector<json>& rows) {
    const std::vector<std::string> cols = columns_of(axes, rows);
    std::string out;
    for (size_t i = 0; i < cols.size(); ++i) out += (i ? "," : "") + csv_field(cols[i]);
    out += "\n";
    for (const json& r : rows) {
        for (size_t i = 0; i < cols.size(); ++i) {
            std::string cell;
            if (i < axes.size()) cell = r.at("point").at(cols[i]).get<std::string>();
            else if (cols[i] == "feasible") cell = r.at("feasible").get<bool>() ? "true" : "false";
            else if (cols[i] == "reason") cell = r.at("reason").get<std::string>();
            else if (r.at("values").contains(cols[i])) cell = format_number(r.at("values").at(cols[i]));
            out += (i ? "," : "") + csv_field(cell);
        }
        out += "\n";
    }
    return out;
}

// ---------------------------------------------------------------- signals, leftovers, children
//
// SIGINT, SIGTERM and SIGCHLD are blocked while a sweep runs and taken with
// sigtimedwait: no handler runs at an arbitrary moment, and a stop request is
// seen between two steps. A stop kills and reaps the children, removes the
// temporary files and leaves --out as it was, apart from complete records
// appended to sweep.jsonl; then the sweep dies of the same signal (exit
// status 128 + n in a shell). Children start with the caller's signal mask
// and dispositions and die with the sweep (PR_SET_PDEATHSIG).

struct Stopped {
    int signo;
};

class Signals {
  public:
    Signals() {
        sigemptyset(&set_);
        sigaddset(&set_, SIGINT);
        sigaddset(&set_, SIGTERM);
        sigaddset(&set_, SIGCHLD);
        pthread_sigmask(SIG_BLOCK, &set_, &old_mask_);
        struct sigaction dfl {};
        dfl.sa_handler = SIG_DFL;
        sigemptyset(&dfl.sa_mask);
        sigaction(SIGCHLD, &dfl, &old_chld_);  // waitpid must see our children's status
    }
    ~Signals() {
        sigaction(SIGCHLD, &old_chld_, nullptr);
        pthread_sigmask(SIG_SETMASK, &old_mask_, nullptr);
    }
    // In a forked child, before anything else.
    void restore_in_child() const {
        sigaction(SIGCHLD, &old_chld_, nullptr);
        pthread_sigmask(SIG_SETMASK, &old_mask_, nullptr);
    }
    const sigset_t& caller_mask() const { return old_mask_; }
    // Throws Stopped when SIGINT or SIGTERM is pending.
    void check() const {
        sigset_t p;
        sigpending(&p);
        for (int s : {SIGINT, SIGTERM})
            if (sigismember(&p, s)) throw Stopped{s};
    }
    // Waits up to `ms` for a child to end or a stop request; returns whether a child ended.
    bool wait_child(int ms) const {
        check();
        timespec ts{ms / 1000, long(ms % 1000) * 1000000L};
        const int s = sigtimedwait(&set_, nullptr, &ts);
        if (s == SIGINT || s == SIGTERM) throw Stopped{s};
        return s == SIGCHLD;
    }

  private:
    sigset_t set_, old_mask_;
    struct sigaction old_chld_ {};
};

// Temporary files and folders of this sweep, removed unless released.
class Leftovers {
  public:
    ~Leftovers() { remove_all(); }
    const fs::path& add(const fs::path& p) { return paths_.emplace_back(p); }
    void release(const fs::path& p) { paths_.erase(std::remove(paths_.begin(), paths_.end(), p), paths_.end()); }
    void remove_all() {
        std::error_code ec;
        for (auto it = paths_.rbegin(); it != paths_.rend(); ++it) fs::remove_all(*it, ec);
        paths_.clear();
    }

  private:
    std::vector<fs::path> paths_;
};

[[noreturn]] void io_error(const fs::path& p, const std::string& what, int err) {
    throw Error(p.string() + ": " + what + " (" + std::strerror(err) + ")");
}

void write_all(int fd, const std::string& data, const fs::path& p) {
    size_t done = 0;
    while (done < data.size()) {
        const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) io_error(p, "write failed", n < 0 ? errno : ENOSPC);
        done += size_t(n);
    }
}

// Writes `text` to a hidden temporary next to `path`, flushed to the disk, and renames it into place.
void write_atomic(const fs::path& path, const std::string& text, Leftovers& left) {
    const fs::path tmp = path.parent_path() / ("." + path.filename().string() + ".tmp-" + std::to_string(getpid()));
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) io_error(path, "cannot write", errno);
    left.add(tmp);
    try {
        write_all(fd, text, path);
        if (::fsync(fd) != 0) io_error(path, "write failed", errno);
    } catch (...) {
        ::close(fd);
        throw;
    }
    if (::close(fd) != 0) io_error(path, "write failed", errno);
    if (::rename(tmp.c_str(), path.c_str()) != 0) io_error(path, "cannot replace", errno);
    left.release(tmp);
}

// The running points' processes: killed and reaped if the sweep stops or fails.
struct Child {
    size_t point;
    int result_fd = -1, log_fd = -1;  // memfds: no file, nothing left behind
    Clock::time_point t0;
};

class Children {
  public:
    ~Children() { kill_all(); }
    std::map<pid_t, Child> running;
    void kill_all() {
        for (auto& [pid, c] : running) ::kill(pid, SIGKILL);
        for (auto& [pid, c] : running) {
            int st;
            while (::waitpid(pid, &st, 0) < 0 && errno == EINTR) {
            }
            close_fds(c);
        }
        running.clear();
    }
    static void close_fds(Child& c) {
        if (c.result_fd >= 0) ::close(c.result_fd);
        if (c.log_fd >= 0) ::close(c.log_fd);
        c.result_fd = c.log_fd = -1;
    }
};

std::string read_fd(int fd, size_t max) {
    std::string s;
    char buf[65536];
    off_t off = 0;
    for (;;) {
        const ssize_t n = ::pread(fd, buf, sizeof buf, off);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        s.append(buf, size_t(n));
        off += n;
        if (s.size() > max) break;
    }
    return s;
}

// ---------------------------------------------------------------- reading records
//
// Every file a sweep reads back (its own sweep.jsonl on resume, the shards'
// on --merge, a sweep.json of the earlier format) is untrusted: lines are
// bounded, nesting is counted before the JSON parser sees the text (the
// parser's values are recursive), every field is checked, and any problem is
// one line naming the file and the line.

// Throws when `s` nests arrays/objects deeper than kMaxDepth.
void check_depth(const std::string& s, const std::string& where) {
    int depth = 0;
    bool str = false, esc = false;
    for (char c : s) {
        if (str) {
            if (esc) esc = false;
            else if (c == '\\') esc = true;
            else if (c == '"') str = false;
        } else if (c == '"') {
            str = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxDepth) throw Error(where + ": nested more than " + std::to_string(kMaxDepth) + " deep");
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
}

json parse_json(const std::string& s, const std::string& where) {
    check_depth(s, where);
    try {
        return json::parse(s);
    } catch (const json::exception&) {
        throw Error(where + ": not valid JSON");
    }
}

// A line-by-line reader with a bound on the line length and on the lines.
class LineReader {
  public:
    explicit LineReader(const fs::path& p) : path_(p) {
        fd_ = ::open(p.c_str(), O_RDONLY | O_CLOEXEC);
        if (fd_ < 0) io_error(p, "cannot read", errno);
        struct stat st {};
        if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
            ::close(fd_);
            throw Error(p.string() + ": not a regular file");
        }
    }
    ~LineReader() { ::close(fd_); }
    // The next line without its '\n'; `complete` is false for a last line without one.
    bool next(std::string& line, bool& complete) {
        line.clear();
        for (;;) {
            const size_t nl = buf_.find('\n', pos_);
            if (nl != std::string::npos) {
                line.append(buf_, pos_, nl - pos_);
                pos_ = nl + 1;
                offset_ += line.size() + 1;
                complete = true;
                return count();
            }
            line.append(buf_, pos_, std::string::npos);
            buf_.clear();
            pos_ = 0;
            if (line.size() > kMaxLine)
                throw Error(where() + ": longer than " + std::to_string(kMaxLine >> 20) + " MB");
            char b[1 << 16];
            ssize_t n;
            while ((n = ::read(fd_, b, sizeof b)) < 0 && errno == EINTR) {
            }
            if (n < 0) io_error(path_, "cannot read", errno);
            if (n == 0) {
                if (line.empty()) return false;
                offset_ += line.size();
                complete = false;
                return count();
            }
            buf_.assign(b, size_t(n));
        }
    }
    std::string where() const { return path_.string() + ": line " + std::to_string(line_ + 1); }
    size_t line_number() const { return line_; }
    uint64_t offset() const { return offset_; }  // just after the line returned

  private:
    bool count() {
        if (++line_ > kMaxLines) throw Error(path_.string() + ": more than " + std::to_string(kMaxLines) + " lines");
        return true;
    }
    fs::path path_;
    int fd_ = -1;
    std::string buf_;
    size_t pos_ = 0, line_ = 0;
    uint64_t offset_ = 0;
};

const json& field(const json& j, const char* k, const std::string& where) {
    if (!j.contains(k)) throw Error(where + ": no '" + k + "'");
    return j.at(k);
}
const std::string& text_field(const json& j, const char* k, const std::string& where) {
    const json& v = field(j, k, where);
    if (!v.is_string()) throw Error(where + ": '" + k + "' must be text");
    return v.get_ref<const std::string&>();
}
bool bool_field(const json& j, const char* k, const std::string& where) {
    const json& v = field(j, k, where);
    if (!v.is_boolean()) throw Error(where + ": '" + k + "' must be true or false");
    return v.get<bool>();
}
double number_field(const json& j, const char* k, const std::string& where) {
    const json& v = field(j, k, where);
    if (!v.is_number() || v.get<double>() < 0) throw Error(where + ": '" + k + "' must be a number >= 0");
    return v.get<double>();
}
// A whole number in [0, limit).
size_t whole_field(const json& j, const char* k, size_t limit, const std::string& where) {
    const json& v = field(j, k, where);
    if (!(v.is_number_unsigned() || (v.is_number_integer() && v.get<int64_t>() >= 0)) || v.get<uint64_t>() >= limit)
        throw Error(where + ": '" + k + "' must be a whole number of 0.." + std::to_string(limit - 1) + ", not " +
                    v.dump().substr(0, 40));
    return size_t(v.get<uint64_t>());
}
void only_keys(const json& j, std::initializer_list<const char*> keys, const std::string& where) {
    for (const auto& [k, v] : j.items())
        if (std::none_of(keys.begin(), keys.end(), [&](const char* a) { return k == a; }))
            throw Error(where + ": unknown field '" + k.substr(0, 60) + "'");
}

// The sweep definition (--platform, --set, --frames, --grid, points): throws naming what is wrong.
void validate_definition(const json& d, const std::string& where) {
    const std::string w = where + ": sweep definition";
    if (!d.is_object()) throw Error(w + " is not an object");
    only_keys(d, {"platform", "sets", "frames", "grid", "points"}, w);
    text_field(d, "platform", w);
    const json& sets = field(d, "sets", w);
    if (!sets.is_array() || !std::all_of(sets.begin(), sets.end(), [](const json& s) { return s.is_string(); }))
        throw Error(w + ": 'sets' must be a list of KEY=VALUE texts");
    whole_field(d, "frames", 100001, w);
    const json& grid = field(d, "grid", w);
    if (!grid.is_array() || grid.empty()) throw Error(w + ": 'grid' must be a non-empty list of {key, values}");
    const PlatformConfig defaults = PlatformConfig::defaults();
    std::set<std::string> keys;
    size_t total = 1;
    for (const json& g : grid) {
        if (!g.is_object()) throw Error(w + ": 'grid' must be a non-empty list of {key, values}");
        only_keys(g, {"key", "values"}, w + ": grid");
        const std::string& key = text_field(g, "key", w + ": grid");
        if (!find_key(key)) throw Error(w + ": grid: unknown key '" + key.substr(0, 60) + "'");
        if (!keys.insert(key).second) throw Error(w + ": grid: key '" + key + "' is given twice");
        const json& vs = field(g, "values", w + ": grid " + key);
        if (!vs.is_array() || vs.empty()) throw Error(w + ": grid " + key + ": 'values' must be a non-empty list");
        std::set<std::string> seen;
        for (const json& v : vs) {
            if (!v.is_string() || v.get_ref<const std::string&>().empty())
                throw Error(w + ": grid " + key + ": values must be non-empty texts");
            if (!seen.insert(v.get<std::string>()).second)
                throw Error(w + ": grid " + key + ": value '" + v.get<std::string>() + "' is given twice");
            PlatformConfig c = defaults;
            c.set(key, v.get<std::string>(), w + ": grid");  // in the key's range
        }
        total *= vs.size();
        if (total > kMaxPoints) throw Error(w + ": more than 100000 points");
    }
    const size_t points = whole_field(d, "points", kMaxPoints + 1, w);
    if (points != total)
        throw Error(w + ": 'points' is " + std::to_string(points) + " but the grid has " + std::to_string(total));
}

// One point record, every field checked against the sweep it belongs to.
// Returns its status (a record of the earlier sweep.json has none: ok if simulated).
std::string validate_record(const json& r, const std::vector<Axis>& axes, size_t points, const std::string& where) {
    if (!r.is_object()) throw Error(where + ": a record must be an object");
    only_keys(r, {"index", "point", "status", "values", "feasible", "reason", "simulated", "device", "bram36_capacity",
                  "wall_s", "config", "report"},
              where);
    const size_t index = whole_field(r, "index", points, where);
    const json& pt = field(r, "point", where);
    if (!pt.is_object()) throw Error(where + ": 'point' must be an object of the swept keys");
    const std::vector<std::string> expect = values_at(axes, index);
    for (const Axis& a : axes)
        if (!pt.contains(a.key)) throw Error(where + ": 'point' has no " + a.key);
    for (const auto& [k, v] : pt.items()) {
        const auto a = std::find_if(axes.begin(), axes.end(), [&](const Axis& x) { return x.key == k; });
        if (a == axes.end()) throw Error(where + ": 'point' has '" + k.substr(0, 60) + "', which is not swept");
        const std::string& e = expect[size_t(a - axes.begin())];
        if (!v.is_string() || v.get_ref<const std::string&>() != e)
            throw Error(where + ": point " + std::to_string(index + 1) + " has " + k + " = " + v.dump().substr(0, 40) +
                        ", the grid says " + e);
    }
    const json& values = field(r, "values", where);
    if (!values.is_object()) throw Error(where + ": 'values' must be an object");
    for (const auto& [k, v] : values.items()) {
        if (!known_value_column(k)) throw Error(where + ": 'values' has an unknown column '" + k.substr(0, 60) + "'");
        if (!v.is_null() && !v.is_number()) throw Error(where + ": value " + k + " must be a number or null");
    }
    bool_field(r, "feasible", where);
    text_field(r, "reason", where);
    const bool simulated = bool_field(r, "simulated", where);
    text_field(r, "device", where);
    number_field(r, "bram36_capacity", where);
    number_field(r, "wall_s", where);
    const json& cfg = field(r, "config", where);
    if (!cfg.is_object()) throw Error(where + ": 'config' must be an object");
    for (const auto& [k, v] : cfg.items()) {
        if (!find_key(k)) throw Error(where + ": 'config' has an unknown key '" + k.substr(0, 60) + "'");
        if (!v.is_string()) throw Error(where + ": config " + k + " must be text");
    }
    if (r.contains("report") && !r.at("report").is_object()) throw Error(where + ": 'report' must be an object");
    if (!r.contains("status")) return simulated ? "ok" : "failed";
    const std::string& st = text_field(r, "status", where);
    if (st != "ok" && st != "failed" && st != "crashed")
        throw Error(where + ": 'status' must be ok, failed or crashed, not '" + st.substr(0, 40) + "'");
    if ((st == "ok") != simulated) throw Error(where + ": 'status' " + st + " disagrees with 'simulated'");
    return st;
}

// What a record folder holds: its definition and its records (the last one of
// each point wins), each kept as where its line is in the file.
struct Record {
    size_t index;
    std::string status;
    std::string config;  // the resolved configuration (dump): identity of the point
    json lean;           // what the CSV, summary and plots use
    uint64_t offset = 0, length = 0;  // its line in the file (sweep.jsonl)
    std::string line;    // the line itself, for a record of a legacy sweep.json
};

struct RecordFile {
    fs::path path;
    bool legacy = false;  // a sweep.json of the earlier format
    json def;
    std::string shard;
    std::map<size_t, Record> records;  // by index, the latest
    uint64_t valid_bytes = 0;          // up to the last complete line (a torn last line is dropped)
};

json header_line(const json& def, const std::string& shard) {
    return {{"stereo_vp_sweep_records", 1}, {"sweep", def}, {"shard", shard}};
}

void read_header(const json& h, RecordFile& f, const std::string& where) {
    if (!h.is_object() || !h.contains("stereo_vp_sweep_records")) throw Error(where + ": not a stereo-vp sweep record file");
    only_keys(h, {"stereo_vp_sweep_records", "sweep", "shard"}, where);
    if (h.at("stereo_vp_sweep_records") != 1) throw Error(where + ": unknown record format version");
    validate_definition(field(h, "sweep", where), where);
    f.def = h.at("sweep");
    f.shard = text_field(h, "shard", where);
}

void add_record(RecordFile& f, const std::vector<Axis>& axes, json r, const std::string& where, uint64_t off, uint64_t len) {
    const std::string status = validate_record(r, axes, f.def.at("points").get<size_t>(), where);
    Record rec;
    rec.index = r.at("index").get<size_t>();
    rec.status = status;
    rec.config = r.at("config").dump();
    rec.offset = off;
    rec.length = len;
    r["status"] = status;
    rec.lean = lean(r);
    if (f.legacy) rec.line = r.dump() + "\n";
    f.records[rec.index] = std::move(rec);
}

// DIR/sweep.jsonl, or else DIR/sweep.json of the earlier format; `must` = a missing one is an error.
bool read_records(const fs::path& dir, RecordFile& f, bool must) {
    f.path = dir / kRecords;
    if (fs::exists(f.path)) {
        LineReader in(f.path);
        std::string line;
        bool complete = false;
        if (!in.next(line, complete) || !complete) throw Error(f.path.string() + ": empty or incomplete (no header line)");
        read_header(parse_json(line, in.where()), f, f.path.string() + ": line 1");
        const std::vector<Axis> axes = axes_of(f.def);
        f.valid_bytes = in.offset();
        while (true) {
            const uint64_t start = in.offset();
            if (!in.next(line, complete)) break;
            if (!complete) break;  // a last line torn by a crash or a full disk: not a record
            const std::string where = f.path.string() + ": line " + std::to_string(in.line_number());
            add_record(f, axes, parse_json(line, where), where, start, line.size() + 1);
            f.valid_bytes = in.offset();
        }
        return true;
    }
    const fs::path old = dir / "sweep.json";
    if (!fs::exists(old)) {
        if (must) throw Error(dir.string() + ": no " + kRecords + " (not a sweep output folder)");
        return false;
    }
    // the earlier format: one JSON document {sweep, shard, columns, rows}, rewritten after every point
    f.path = old;
    f.legacy = true;
    std::string text;
    {
        const int fd = ::open(old.c_str(), O_RDONLY | O_CLOEXEC);
        if (fd < 0) io_error(old, "cannot read", errno);
        struct stat st {};
        if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
            ::close(fd);
            throw Error(old.string() + ": not a regular file");
        }
        if (uint64_t(st.st_size) > 4 * uint64_t(kMaxLine)) {
            ::close(fd);
            throw Error(old.string() + ": larger than " + std::to_string(4 * (kMaxLine >> 20)) + " MB");
        }
        text = read_fd(fd, 4 * kMaxLine);
        ::close(fd);
    }
    const json j = parse_json(text, old.string());
    if (!j.is_object() || !j.contains("sweep") || !j.contains("rows") || !j.at("rows").is_array())
        throw Error(old.string() + ": not a stereo-vp sweep");
    if (j.contains("records")) {  // a summary of this format: the records are in sweep.jsonl
        throw Error(old.string() + ": a summary; its records (" + std::string(kRecords) + ") are missing");
    }
    validate_definition(j.at("sweep"), old.string());
    f.def = j.at("sweep");
    f.shard = j.contains("shard") && j.at("shard").is_string() ? j.at("shard").get<std::string>() : "";
    const std::vector<Axis> axes = axes_of(f.def);
    size_t n = 0;
    for (const json& r : j.at("rows")) {
        const std::string where = old.string() + ": row " + std::to_string(++n);
        add_record(f, axes, r, where, 0, 0);
    }
    return true;
}

// The line of `rec` as it is in the file (sweep.jsonl), or made from a legacy sweep.json's row.
std::string record_line(const RecordFile& f, const Record& rec) {
    if (f.legacy) return rec.line;
    const int fd = ::open(f.path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) io_error(f.path, "cannot read", errno);
    std::string s(rec.length, '\0');
    size_t done = 0;
    while (done < s.size()) {
        const ssize_t n = ::pread(fd, s.data() + done, s.size() - done, off_t(rec.offset + done));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            ::close(fd);
            throw Error(f.path.string() + ": changed while it was read");
        }
        done += size_t(n);
    }
    ::close(fd);
    return s;
}

// ---------------------------------------------------------------- plots

bool numeric(const std::string& s) {
    try {
        parse_number(s, "");
        return true;
    } catch (const Error&) {
        return false;
    }
}

double value(const json& row, const std::string& col) {
    const json& v = row.at("values");
    if (!v.contains(col) || !v.at(col).is_number()) return NAN;
    return v.at(col).get<double>();
}

std::string gp_quote(const std::string& s) {
    std::string q = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') q += '\\';
        q += c;
    }
    return q + "\"";
}

std::string num(double d) {
    char b[64];
    std::snprintf(b, sizeof b, "%.10g", d);
    return b;
}

std::string axis_label(const std::string& key) {
    static const std::map<std::string, std::string> labels = {
        {"sgm.blocks", "SGM blocks (sgm.blocks)"},
        {"pl.clock_mhz", "PL clock FCLK0 (MHz, pl.clock_mhz)"},
        {"sgm.disparities", "disparity range D (pixels, sgm.disparities)"},
        {"sgm.window", "census window (pixels, sgm.window)"},
        {"image.width", "image width (pixels)"},
        {"image.height", "image height (pixels)"},
        {"ddr.mt_s", "DDR transfer rate (MT/s, ddr.mt_s)"},
        {"ps.cpu_mhz", "CPU clock (MHz, ps.cpu_mhz)"}};
    auto it = labels.find(key);
    return it != labels.end() ? it->second : key;
}

struct Plotter {
    std::vector<Axis> axes;
    std::vector<json> rows;
    std::string subtitle;  // "640x480, D=92, xc7z020"

    // x of a row on axis k: the value if the axis is numeric, else its ordinal
    bool axis_numeric(size_t k) const {
        for (const std::string& v : axes[k].values)
            if (!numeric(v)) return false;
        return true;
    }
    double x_of(const json& row, size_t k) const {
        const std::string v = row.at("point").at(axes[k].key).get<std::string>();
        if (axis_numeric(k)) return parse_number(v, axes[k].key);
        return double(std::find(axes[k].values.begin(), axes[k].values.end(), v) - axes[k].values.begin());
    }
    std::string xtics(size_t k) const {
        if (axis_numeric(k)) return "";
        std::string t = "set xtics (";
        for (size_t i = 0; i < axes[k].values.size(); ++i) t += (i ? ", " : "") + gp_quote(axes[k].values[i]) + " " + std::to_string(i);
        return t + ")\n";
    }
    // rows grouped by the values of every axis but k, in sweep order
    std::vector<std::pair<std::string, std::vector<const json*>>> series(size_t k) const {
        std::vector<std::pair<std::string, std::vector<const json*>>> out;
        for (const json& r : rows) {
            std::string name;
            for (size_t a = 0; a < axes.size(); ++a)
                if (a != k) name += (name.empty() ? "" : " ") + axes[a].key + "=" + r.at("point").at(axes[a].key).get<std::string>();
            auto it = std::find_if(out.begin(), out.end(), [&](const auto& s) { return s.first == name; });
            if (it == out.end()) out.push_back({name, {}}), it = out.end() - 1;
            it->second.push_back(&r);
        }
        return out;
    }

    static std::string header(const std::string& png, const std::string& title) {
        return "set terminal pngcairo noenhanced size 960,640 font \"sans,11\"\nset output " + gp_quote(png) +
               "\nset title " + gp_quote(title) + "\nset grid\nset key outside bottom center horizontal\nset offsets graph 0.05, graph 0.05, graph 0.08, graph 0.08\n";
    }

    // y against axis k; one line per combination of the other axes; infeasible points crossed
    std::string line_plot(const std::string& png, size_t k, const std::string& ycol, const std::string& title,
                          const std::string& ylabel, bool capacity) const {
        std::string s = header(png, title + " (" + subtitle + ")");
        s += "set xlabel " + gp_quote(axis_label(axes[k].key)) + "\nset ylabel " + gp_quote(ylabel) + "\n" + xtics(k);
        if (axis_numeric(k) && axes[k].key == "sgm.blocks") s += "set xtics 1\n";
        std::string plots;
        const auto ser = series(k);
        int n = 0;
        for (const auto& [name, rs] : ser) {
            std::string data;
            for (const json* r : rs) {
                const double y = value(*r, ycol);
                if (std::isfinite(y)) data += num(x_of(*r, k)) + " " + num(y) + "\n";
            }
            if (data.empty()) continue;
            s += "$S" + std::to_string(n) + " << EOD\n" + data + "EOD\n";
            plots += std::string(plots.empty() ? "" : ", ") + "$S" + std::to_string(n) +
                     " using 1:2 with linespoints lw 2 pt 7 ps 1.3 title " + gp_quote(name.empty() ? ycol : name);
            ++n;
        }
        std::string inf;
        for (const json& r : rows)
            if (!r.at("feasible").get<bool>() && std::isfinite(value(r, ycol)))
                inf += num(x_of(r, k)) + " " + num(value(r, ycol)) + "\n";
        if (!inf.empty()) {
            s += "$INF << EOD\n" + inf + "EOD\n";
            plots += std::string(plots.empty() ? "" : ", ") + "$INF using 1:2 with points pt 2 ps 3 lw 3 lc rgb \"#d62728\" title " +
                     gp_quote(capacity ? "does not fit the device" : "infeasible (model prediction)");
        }
        if (capacity) {
            std::map<double, double> cap;
            std::set<std::string> devs;
            for (const json& r : rows) {
                cap[x_of(r, k)] = std::max(cap[x_of(r, k)], r.at("bram36_capacity").get<double>());
                devs.insert(r.at("device").get<std::string>() + ": " + format_number(r.at("bram36_capacity")) + " BRAM36");
            }
            std::string data, dn;
            for (const auto& [x, c] : cap) data += num(x) + " " + num(c) + "\n";
            for (const std::string& d : devs) dn += (dn.empty() ? "" : ", ") + d;
            s += "$CAP << EOD\n" + data + "EOD\n";
            plots += std::string(plots.empty() ? "" : ", ") + "$CAP using 1:2 with lines dt 2 lw 3 lc rgb \"#d62728\" title " +
                     gp_quote("device capacity (" + dn + ")");
            s += "set yrange [0:*]\nset offsets graph 0.05, graph 0.05, graph 0.08, 0\n";
        }
        if (plots.empty()) return "";
        return s + "plot " + plots + "\n";
    }

    std::string pareto_plot(const std::string& png) const {
        std::string s = header(png, "Total power vs throughput, Pareto front (" + subtitle + ")");
        s += "set xlabel \"throughput (frames/s)\"\nset ylabel \"total power (W, power_w.total)\"\n";
        std::string feas, inf, labels;
        std::vector<std::pair<double, double>> cand;
        for (const json& r : rows) {
            const double f = value(r, "fps"), p = value(r, "power_w.total");
            if (!std::isfinite(f) || !std::isfinite(p)) continue;
            std::string lbl;
            for (const Axis& a : axes) lbl += (lbl.empty() ? "" : " ") + r.at("point").at(a.key).get<std::string>();
            labels += num(f) + " " + num(p) + " " + gp_quote(lbl) + "\n";
            if (r.at("feasible").get<bool>()) {
                feas += num(f) + " " + num(p) + "\n";
                cand.push_back({f, p});
            } else {
                inf += num(f) + " " + num(p) + "\n";
            }
        }
        if (feas.empty() && inf.empty()) return "";
        // Pareto front: max fps, min power, over the feasible points
        std::sort(cand.begin(), cand.end(), [](auto a, auto b) { return a.first != b.first ? a.first > b.first : a.second < b.second; });
        std::vector<std::pair<double, double>> front;
        double best = INFINITY;
        for (const auto& c : cand)
            if (c.second < best) front.push_back(c), best = c.second;
        std::reverse(front.begin(), front.end());
        std::string plots;
        if (!feas.empty()) {
            s += "$F << EOD\n" + feas + "EOD\n";
            plots += "$F using 1:2 with points pt 7 ps 1.6 lc rgb \"#1f77b4\" title \"feasible\"";
        }
        if (!inf.empty()) {
            s += "$INF << EOD\n" + inf + "EOD\n";
            plots += std::string(plots.empty() ? "" : ", ") +
                     "$INF using 1:2 with points pt 2 ps 2.5 lw 3 lc rgb \"#d62728\" title \"infeasible on the device (predicted)\"";
        }
        if (!front.empty()) {
            std::string d;
            for (const auto& f : front) d += num(f.first) + " " + num(f.second) + "\n";
            s += "$P << EOD\n" + d + "EOD\n";
            plots += ", $P using 1:2 with linespoints lw 2 pt 4 ps 2.4 lc rgb \"#2ca02c\" title \"Pareto front (max fps, min power)\"";
        }
        if (rows.size() <= 40) {
            std::string names;
            for (const Axis& a : axes) names += (names.empty() ? "" : " ") + a.key;
            s += "$L << EOD\n" + labels + "EOD\n";
            plots += ", $L using 1:2:3 with labels offset 0,1.2 font \"sans,9\" notitle";
            s += "set label 1 " + gp_quote("labels: " + names) + " at graph 0.01, graph 0.97 font \"sans,9\"\n";
        }
        return s + "plot " + plots + "\n";
    }
};

std::string find_in_path(const std::string& name) {
    const char* path = std::getenv("PATH");
    std::stringstream ss(path ? path : "/usr/bin:/bin");
    std::string d;
    while (std::getline(ss, d, ':')) {
        const fs::path p = fs::path(d.empty() ? "." : d) / name;
        if (access(p.c_str(), X_OK) == 0 && fs::is_regular_file(p)) return p.string();
    }
    return "";
}

void write_plots(const fs::path& dir, const std::vector<Axis>& axes, const std::vector<json>& rows_in, const json& config,
                 const Signals& sig, Leftovers& left) {
    if (rows_in.empty() || axes.empty()) return;
    const std::string gnuplot = find_in_path("gnuplot");
    if (gnuplot.empty()) {
        std::fprintf(stderr, "stereo-vp: warning: gnuplot is not installed: no plots (sweep.csv and sweep.json are written)\n");
        return;
    }
    Plotter pl;
    pl.axes = axes;
    pl.rows = rows_in;
    std::sort(pl.rows.begin(), pl.rows.end(),
              [](const json& a, const json& b) { return a.at("index").get<size_t>() < b.at("index").get<size_t>(); });
    {
        const json& c = config;  // of the first point
        auto get = [&](const char* k) { return c.contains(k) ? c.at(k).get<std::string>() : std::string("?"); };
        auto swept = [&](const char* k) {
            return std::any_of(axes.begin(), axes.end(), [&](const Axis& a) { return a.key == k; });
        };
        pl.subtitle = (swept("image.width") || swept("image.height") ? std::string("image swept")
                                                                       : get("image.width") + "x" + get("image.height"));
        if (!swept("sgm.disparities")) pl.subtitle += ", D=" + get("sgm.disparities");
        if (!swept("platform.device")) pl.subtitle += ", " + get("platform.device");
        if (!swept("pl.clock_mhz")) pl.subtitle += ", " + get("pl.clock_mhz") + " MHz";
    }
    const std::string tag = std::to_string(getpid());
    std::vector<std::pair<fs::path, fs::path>> outputs;  // temp -> final
    std::string script;
    auto add = [&](const std::string& name, const std::function<std::string(const std::string&)>& make) {
        const fs::path fin = dir / name, tmp = dir / ("." + name + ".tmp-" + tag);
        left.add(tmp);
        const std::string s = make(tmp.string());
        if (s.empty()) return;
        script += s + "set output\nunset label\nset xtics autofreq\nset autoscale\n\n";
        outputs.push_back({tmp, fin});
    };
    for (size_t k = 0; k < axes.size(); ++k) {
        if (axes[k].key == "sgm.blocks")
            add("fps_vs_sgm_blocks.png", [&](const std::string& p) {
                return pl.line_plot(p, k, "fps", "Throughput vs SGM blocks", "throughput (frames/s)", false);
            });
        if (axes[k].key == "pl.clock_mhz")
            add("fps_vs_pl_clock_mhz.png", [&](const std::string& p) {
                return pl.line_plot(p, k, "fps", "Throughput vs PL clock", "throughput (frames/s)", false);
            });
    }
    add("power_vs_fps.png", [&](const std::string& p) { return pl.pareto_plot(p); });
    std::string first = axes[0].key;
    std::replace(first.begin(), first.end(), '.', '_');
    add("bram36_vs_" + first + ".png", [&](const std::string& p) {
        return pl.line_plot(p, 0, "resources.bram36", "BRAM36 used vs " + axes[0].key, "BRAM36 tiles (resources.bram36)", true);
    });
    if (outputs.empty()) return;

    const fs::path gp = dir / (".sweep-plots.gp.tmp-" + tag), log = dir / (".sweep-plots.log.tmp-" + tag);
    left.add(log);
    write_atomic(gp, script, left);
    left.add(gp);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    std::string gps = gp.string();
    char* argv[] = {const_cast<char*>(gnuplot.c_str()), const_cast<char*>(gps.c_str()), nullptr};
    // gnuplot starts with the caller's signal mask; a stop request kills it
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    posix_spawnattr_setsigmask(&attr, &sig.caller_mask());
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK);
    pid_t pid = 0;
    int status = 0;
    const int rc = posix_spawn(&pid, gnuplot.c_str(), &fa, &attr, argv, environ);
    posix_spawn_file_actions_destroy(&fa);
    posix_spawnattr_destroy(&attr);
    if (rc == 0) {
        try {
            while (::waitpid(pid, &status, WNOHANG) == 0) sig.wait_child(200);
        } catch (const Stopped&) {
            ::kill(pid, SIGKILL);
            while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
            }
            throw;
        }
    }
    std::string first_err;
    {
        std::ifstream f(log);
        std::string l;
        while (std::getline(f, l))
            if (first_err.empty() && l.find_first_not_of(" \t") != std::string::npos && l.find("arning") == std::string::npos)
                first_err = l;
    }
    std::error_code ec;
    fs::remove(gp, ec);
    fs::remove(log, ec);
    left.release(gp);
    left.release(log);
    if (rc != 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        std::fprintf(stderr, "stereo-vp: warning: gnuplot failed (%s): no plots\n",
                     rc ? std::strerror(rc) : one_line(first_err).c_str());
        for (const auto& o : outputs) fs::remove(o.first, ec), left.release(o.first);
        return;
    }
    std::string names;
    for (const auto& [tmp, fin] : outputs) {
        fs::rename(tmp, fin, ec);
        if (!ec) names += " " + fin.filename().string(), left.release(tmp);
    }
    std::fprintf(stderr, "sweep: plots:%s\n", names.c_str());
}

// ---------------------------------------------------------------- outputs

// sweep.csv, the summary sweep.json and the plots, from the lean rows sorted by index.
void write_outputs(const fs::path& dir, const json& def, const std::string& shard, const std::vector<Axis>& axes,
                   std::vector<json> rows, const json& first_config, const Signals& sig, Leftovers& left) {
    std::sort(rows.begin(), rows.end(),
              [](const json& a, const json& b) { return a.at("index").get<size_t>() < b.at("index").get<size_t>(); });
    sig.check();
    write_atomic(dir / "sweep.csv", make_csv(axes, rows), left);
    sig.check();
    const json summary = {{"sweep", def},  {"shard", shard}, {"records", kRecords},
                          {"columns", columns_of(axes, rows)}, {"rows", rows}};
    write_atomic(dir / "sweep.json", summary.dump(1) + "\n", left);
    sig.check();
    write_plots(dir, axes, rows, first_config, sig, left);
}

// ---------------------------------------------------------------- running

// sweep.jsonl held open for appending whole lines (a line is one write; a
// failed write is cut off again, so the file only ever holds complete records).
class RecordAppender {
  public:
    RecordAppender(const fs::path& p, uint64_t valid_bytes) : path_(p) {
        fd_ = ::open(p.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
        if (fd_ < 0) io_error(p, "cannot write", errno);
        // a torn last line (crash, full disk) is dropped before appending
        if (::ftruncate(fd_, off_t(valid_bytes)) != 0 || ::lseek(fd_, off_t(valid_bytes), SEEK_SET) < 0) {
            const int e = errno;
            ::close(fd_);
            io_error(p, "cannot write", e);
        }
        size_ = valid_bytes;
    }
    ~RecordAppender() {
        if (fd_ >= 0) ::close(fd_);
    }
    void append(const std::string& line) {
        try {
            write_all(fd_, line, path_);
        } catch (...) {
            if (::ftruncate(fd_, off_t(size_)) == 0) ::lseek(fd_, off_t(size_), SEEK_SET);
            throw;
        }
        size_ += line.size();
    }
    void close() {
        if (::fdatasync(fd_) != 0) io_error(path_, "write failed", errno);
        const int fd = fd_;
        fd_ = -1;
        if (::close(fd) != 0) io_error(path_, "write failed", errno);
    }

  private:
    fs::path path_;
    int fd_ = -1;
    uint64_t size_ = 0;
};

// A forked point: its signals as the caller had them, dies with the sweep, the
// run's output into a memfd, the report (or the error) into another.
[[noreturn]] void child_main(const SweepRequest& req, const Point& p, const Child& c, const Signals& sig, pid_t parent) {
    sig.restore_in_child();
    ::mallopt(M_MXFAST, 64 * sizeof(size_t) / 4);  // glibc's default again
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) _exit(1);  // the sweep died before the line above
    ::dup2(c.log_fd, 1);
    ::dup2(c.log_fd, 2);
    // OpenCV's own threads (TBB) would be started afresh in every point, for
    // nothing: the points already run --jobs at a time (results are the same)
    cv::setNumThreads(0);
    json out;
    const auto t0 = Clock::now();
    try {
        RunRequest rr;
        rr.platform = req.platform;
        rr.sets = p.sets;
        rr.frames = req.frames_set ? req.frames : 0;
        rr.quiet = true;
        rr.write_images = false;
        rr.ignore_capacity = true;  // simulate what would not fit: the row still says infeasible
        out["report"] = run_platform(rr);
    } catch (const std::exception& e) {
        out["error"] = one_line(e.what());
    } catch (...) {
        out["error"] = "unknown error";
    }
    out["wall_s"] = std::chrono::duration<double>(Clock::now() - t0).count();
    std::fflush(nullptr);
    try {
        const std::string s = out.dump();
        size_t done = 0;
        while (done < s.size()) {
            const ssize_t n = ::write(c.result_fd, s.data() + done, s.size() - done);
            if (n <= 0) _exit(3);
            done += size_t(n);
        }
    } catch (...) {
        _exit(3);
    }
    _exit(0);
}

std::string last_line(const std::string& log) {
    std::string l, last;
    std::stringstream ss(log);
    while (std::getline(ss, l))
        if (l.find_first_not_of(" \t\r") != std::string::npos) last = l;
    return one_line(last.substr(0, 300));
}

int make_memfd(const char* name) {
    const int fd = ::memfd_create(name, MFD_CLOEXEC);
    if (fd < 0) throw Error(std::string("sweep: memfd_create failed: ") + std::strerror(errno));
    return fd;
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
                // its calibration file is not needed here: written into a memfd
                const int fd = make_memfd("svp-calib");
                const std::string path = "/proc/self/fd/" + std::to_string(fd);
                try {
                    make_raw_scene_shared(s, path);
                    maps_from_calibration_shared(path);
                } catch (...) {
                }
                ::close(fd);
            }
        } catch (const std::exception&) {
            // the point itself will report it
        }
    }
}

void run_merge(const SweepRequest& req) {
    if (!req.grid.empty() || !req.sets.empty() || !req.platform.empty() || !req.shard.empty() || req.frames_set)
        throw Error("sweep --merge joins finished shards: it takes only the shard folders and --out");
    const fs::path out = prepare_out(req.out);
    // everything read and checked before anything is written
    std::vector<RecordFile> files(req.merge.size());
    json def;
    std::string def_from;
    std::map<size_t, std::pair<size_t, const Record*>> chosen;  // index -> (file, record)
    for (size_t f = 0; f < req.merge.size(); ++f) {
        const std::string& d = req.merge[f];
        if (!fs::is_directory(d)) throw Error(d + ": not a folder");
        read_records(d, files[f], true);
        if (def.is_null()) def = files[f].def, def_from = d;
        else if (files[f].def != def)
            throw Error(d + " is not a shard of the same sweep as " + def_from + " (grid, --set, --platform or --frames differ)");
        for (const auto& [i, r] : files[f].records) {
            auto it = chosen.find(i);
            if (it == chosen.end()) {
                chosen[i] = {f, &r};
                continue;
            }
            if (it->second.second->config != r.config)
                throw Error(d + " and " + req.merge[it->second.first] + " disagree on point " + std::to_string(i + 1));
            if (it->second.second->status != "ok" && r.status == "ok") it->second = {f, &r};  // a retry that worked
        }
    }
    const std::vector<Axis> axes = axes_of(def);
    const size_t total = def.at("points").get<size_t>();
    for (size_t i = 0; i < total; ++i)
        if (!chosen.count(i))
            throw Error("merge: point " + std::to_string(i + 1) + " of " + std::to_string(total) + " (" +
                        label_of(axes, values_at(axes, i)) + ") is in none of the folders (a shard missing or unfinished?)");
    std::string records = header_line(def, "").dump() + "\n";
    std::vector<json> rows;
    for (const auto& [i, fr] : chosen) {
        records += record_line(files[fr.first], *fr.second);
        rows.push_back(fr.second->lean);
    }
    const json first_config = json::parse(chosen.begin()->second.second->config);

    // written into a hidden folder (a new --out) or hidden files (an existing one), renamed at the end
    Signals sig;
    Leftovers left;
    const bool existed = fs::exists(out);
    const fs::path dir = existed ? out : out.parent_path() / ("." + out.filename().string() + ".partial-" + std::to_string(getpid()));
    if (!existed) {
        std::error_code ec;
        if (!fs::create_directory(dir, ec)) throw Error(out.string() + ": cannot create (" + ec.message() + ")");
        left.add(dir);
    }
    write_atomic(dir / kRecords, records, left);
    write_outputs(dir, def, "", axes, rows, first_config, sig, left);
    if (!existed) {
        if (::rename(dir.c_str(), out.c_str()) != 0) io_error(out, "cannot create", errno);
        left.release(dir);
    }
    std::fprintf(stderr, "sweep: merged %zu points from %zu folders into %s/sweep.csv\n", rows.size(), req.merge.size(),
                 req.out.c_str());
}

void run_points(const SweepRequest& req) {
    if (req.grid.empty()) throw Error("sweep: give at least one --grid KEY=V1,V2,... (or --merge DIR...)");
    if (req.jobs < 0) throw Error("--jobs " + std::to_string(req.jobs) + ": must be >= 1");
    size_t shard_k = 1, shard_n = 1;
    if (!req.shard.empty()) parse_shard(req.shard, shard_k, shard_n);
    const fs::path out = prepare_out(req.out);

    // everything validated before anything runs or is written
    const std::vector<Axis> axes = parse_grid(req.grid);
    const std::vector<Point> points = expand(req, axes);
    const json def = sweep_definition(req, axes, points.size());
    const std::string shard = shard_n > 1 ? req.shard : "";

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
    const bool created = !fs::exists(out);
    {
        std::error_code ec;
        fs::create_directories(out, ec);
        if (!fs::is_directory(out)) throw Error(out.string() + ": cannot create (" + ec.message() + ")");
        if (created) left.add(out);  // removed again if nothing was recorded
    }
    // the record file: appended to, or (new header, earlier format) written afresh with the kept records
    const fs::path rec_path = out / kRecords;
    uint64_t valid = 0;
    if (have_old && !old.legacy && old.def == def && old.shard == shard) {
        valid = old.valid_bytes;
    } else {
        std::string text = header_line(def, shard).dump() + "\n";
        for (const auto& [i, l] : kept) text += l;
        write_atomic(rec_path, text, left);
        valid = text.size();
    }
    RecordAppender records(rec_path, valid);
    bool recorded = false;  // a new --out is removed again if the sweep stops before its first record

    if (skipped)
        std::fprintf(stderr, "sweep: skipped %zu of %zu points already in %s\n", skipped, mine, rec_path.string().c_str());
    std::fprintf(stderr, "sweep: %zu point(s) to run%s, %d at a time\n", todo.size(),
                 shard_n > 1 ? (" (shard " + req.shard + " of " + std::to_string(points.size()) + ")").c_str() : "", jobs);

    const auto t_start = Clock::now();
    warm_builtin_inputs(points, todo);
    const double warm_s = std::chrono::duration<double>(Clock::now() - t_start).count();
    Children kids;
    size_t next = 0, finished = skipped;
    double child_wall = 0, child_run = 0, child_sim = 0, record_s = 0;
    const pid_t self = ::getpid();
    while (next < todo.size() || !kids.running.empty()) {
        sig.check();
        while (next < todo.size() && int(kids.running.size()) < jobs) {
            const Point& p = points[todo[next++]];
            Child c;
            c.point = p.index;
            c.result_fd = make_memfd("svp-sweep-result");
            c.log_fd = make_memfd("svp-sweep-log");
            // the run's messages are kept to 1 MB
            if (::ftruncate(c.log_fd, 1 << 20) == 0) ::fcntl(c.log_fd, F_ADD_SEALS, F_SEAL_GROW | F_SEAL_SHRINK);
            c.t0 = Clock::now();
            std::fflush(nullptr);
            const pid_t pid = ::fork();
            if (pid < 0) {
                Children::close_fds(c);
                throw Error(std::string("sweep: fork failed: ") + std::strerror(errno));
            }
            if (pid == 0) child_main(req, p, c, sig, self);
            kids.running[pid] = c;
        }
        // a child that ended, or a stop request
        int status = 0;
        pid_t pid;
        while ((pid = ::waitpid(-1, &status, WNOHANG)) == 0) sig.wait_child(1000);
        if (pid < 0) {
            if (errno == EINTR) continue;
            throw Error(std::string("sweep: waitpid failed: ") + std::strerror(errno));
        }
        auto it = kids.running.find(pid);
        if (it == kids.running.end()) continue;
        Child c = it->second;
        kids.running.erase(it);  // reaped: never signalled again
        try {
            sig.check();  // stopped: what ended now is not recorded
        } catch (const Stopped&) {
            Children::close_fds(c);
            throw;
        }
        const auto t_rec = Clock::now();
        const Point& p = points[c.point];
        const double wall = std::chrono::duration<double>(t_rec - c.t0).count();

        json result;
        std::string error, st = "ok";
        const std::string text = read_fd(c.result_fd, kMaxLine);
        if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !text.empty()) {
            try {
                result = parse_json(text, "result");
            } catch (const Error&) {
                error = "simulation wrote an unreadable result";
                st = "crashed";
            }
        } else {
            const std::string tail = last_line(std::string(read_fd(c.log_fd, 1 << 20).c_str()));  // (up to the zeros)
            error = WIFSIGNALED(status) ? "simulation crashed (signal " + std::to_string(WTERMSIG(status)) + ")"
                                        : "simulation exited with status " + std::to_string(WEXITSTATUS(status));
            if (!tail.empty()) error += ": " + tail;
            st = "crashed";
        }
        Children::close_fds(c);
        if (result.contains("error") && result.at("error").is_string()) error = result.at("error").get<std::string>(), st = "failed";
        const json* report = result.contains("report") && result.at("report").is_object() ? &result.at("report") : nullptr;
        if (!report && st == "ok") st = "failed", error = "simulation gave no report";
        json row = make_row(p, axes, report, error, st, wall);
        records.append(row.dump() + "\n");
        if (created && !recorded) left.release(out);
        recorded = true;
        done[p.index] = lean(row);
        child_wall += wall;
        if (result.contains("wall_s") && result.at("wall_s").is_number()) child_run += result.at("wall_s").get<double>();
        if (report && report->contains("sim") && report->at("sim").is_object() && report->at("sim").contains("wall_s") &&
            report->at("sim").at("wall_s").is_number())
            child_sim += report->at("sim").at("wall_s").get<double>();
        record_s += std::chrono::duration<double>(Clock::now() - t_rec).count();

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
        std::fprintf(stderr, "[%zu/%zu] %s: %s\n", finished, mine, p.label.c_str(), what.c_str());
    }
    records.close();
    if (created && !recorded) left.release(out);
    const double wall = std::chrono::duration<double>(Clock::now() - t_start).count();
    std::vector<json> rows;
    for (auto& [i, r] : done) rows.push_back(r);
    const json first_config = rows.empty() ? json::object() : json::parse(points[rows.front().at("index").get<size_t>()].config);
    write_outputs(out, def, shard, axes, rows, first_config, sig, left);
    std::fprintf(stderr, "sweep: %zu point(s) in %.1f s (%zu run, %zu skipped); results in %s\n", mine, wall, todo.size(),
                 skipped, (out / "sweep.csv").string().c_str());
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

}  // namespace

void run_sweep(const SweepRequest& req) {
    try {
        if (!req.merge.empty()) return run_merge(req);
        run_points(req);
    } catch (const Stopped& s) {
        // children reaped, temporary files removed (by the unwinding); die of the same signal
        std::fprintf(stderr, "stereo-vp: sweep stopped by %s; complete records are in %s/%s: the same command resumes\n",
                     s.signo == SIGINT ? "SIGINT" : "SIGTERM", req.out.c_str(), kRecords);
        std::fflush(nullptr);
        std::signal(s.signo, SIG_DFL);
        sigset_t u;
        sigemptyset(&u);
        sigaddset(&u, s.signo);
        pthread_sigmask(SIG_UNBLOCK, &u, nullptr);
        ::raise(s.signo);
        _exit(128 + s.signo);
    }
}

namespace cli {

void add_sweep_command(CLI::App& app) {
    auto* cmd = app.add_subcommand("sweep", "design-space sweep: run the platform over a grid of keys (one process per point)");
    auto req = std::make_shared<SweepRequest>();
    cmd->add_option("--platform", req->platform, "platform description: YAML or a Vivado .hwh (default platform/zedboard.yml)");
    cmd->add_option("--set", req->sets, "KEY=VALUE override fixed for every point");
    cmd->add_option("--grid", req->grid, "KEY=V1,V2,... swept key (repeatable: cartesian product, first slowest)");
    auto* frames = cmd->add_option("--frames", req->frames, "disparity frames per point (firmware.frames, 1..100000)");
    cmd->add_option("--jobs", req->jobs, "points run in parallel (default: number of cores)");
    cmd->add_option("--shard", req->shard, "K/N: run every N-th point starting at point K (1-based)");
    cmd->add_option("--merge", req->merge, "join the records (sweep.jsonl) of these shard folders into --out");
    cmd->add_option("--out", req->out, "output folder (sweep.csv, sweep.jsonl, sweep.json, *.png)")->required();
    cmd->callback([=] {
        req->frames_set = frames->count() > 0;
        run_sweep(*req);
    });
}

}  // namespace cli
}  // namespace svp
