#pragma once
// The sweep's parts, shared by its files (apps/sweep/):
//   grid.cpp     the grid: axes, points, each point's resolved configuration
//   table.cpp    a record's values, the CSV and the summary (sweep.csv, sweep.json)
//   records.cpp  sweep.jsonl: checked reading (resume, merge) and appending; file I/O
//   plots.cpp    the gnuplot plots
//   merge.cpp    sweep --merge
//   sweep.cpp    running the points (the process pool, util/process_pool.h), the command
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
#include <string>
#include <vector>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <nlohmann/json.hpp>
#include "apps/quality.h"
#include "apps/sweep/sweep.h"
#include "elab/platform_config.h"
#include "elab/resources.h"
#include "svp/golden/error.h"
#include "svp/golden/image_io.h"  // write_text: the one atomic writer (durable for the sweep's files)

namespace svp {
struct Design;  // elab/soc.h
}

namespace svp::sweep_impl {

namespace fs = std::filesystem;
using nlohmann::json;

using WallClock = std::chrono::steady_clock;  // not svp::Clock, the models' clock

// Limits on what a record file may hold (bounded time and memory on any input).
constexpr size_t kMaxPoints = 100000;       // as --grid
constexpr int kMaxDepth = 64;               // JSON nesting (ours is at most ~6 deep)
constexpr size_t kMaxLine = 64u << 20;      // one record (ours: ~20 kB)
constexpr size_t kMaxLines = 16 * kMaxPoints + 1;  // records, retries included
constexpr const char* kRecords = "sweep.jsonl";

struct Axis {
    std::string key;
    std::vector<std::string> values;
};

struct Point {
    size_t index = 0;
    std::vector<std::string> values;  // one per axis
    std::vector<std::string> sets;    // base --set then the grid values
    std::string config;               // the resolved platform (JSON text): identity of the point
    std::string label;                // "sgm.blocks=3 pl.clock_mhz=150"
    // Its design (elab/soc.h), elaborated once (elaborate_point) when the point
    // is about to run, and shared with the process that runs it (forked: no
    // copy, no second elaboration; issue 22 item 3); `res` its resources,
    // or infeasible with the reason when it could not be placed at all.
    std::shared_ptr<const Design> design;
    Resources res;
    bool elaborated = false;
};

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
// After a stop (sweep.cpp): says where the records are, then the process dies of the same signal.
[[noreturn]] void die_of(const Stopped& s, const char* what, const std::string& out);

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

// slurm.cpp
void run_slurm(const SweepRequest& req);
// sweep.cpp
fs::path prepare_out(const std::string& out);
// Creates the output folder (and its parents); true when it did not exist, and it is
// then in `left` (removed again unless released: nothing was recorded).
bool create_out(const fs::path& out, Leftovers& left);
void parse_shard(const std::string& s, size_t& k, size_t& n);
void warm_builtin_inputs(const std::vector<Point>& points, const std::vector<size_t>& todo);
// --quality: the scores of the distinct arithmetics among points[todo], by arithmetic_key (DIR/quality.jsonl as a cache)
std::map<std::string, json> score_points(const QualitySet& set, const std::vector<Point>& points, const std::vector<size_t>& todo,
                                         const fs::path& out, int jobs, const Signals& sig, const char* who = "sweep");
void run_in_pool(const SweepRequest& req, const PlatformConfig& base, const std::vector<Axis>& axes, const std::vector<Point*>& todo, int jobs,
                 const Signals& sig, const std::function<void(const Point&, const json& row, const json& result)>& done,
                 const std::function<void(const Point&, json& result)>& amend = {});
// table.cpp: what `sweep --json` prints (the folder, the files, the points by status)
json sweep_result_json(const fs::path& out, const std::vector<json>& rows, size_t ran, size_t skipped, size_t merged_from,
                       double wall_s);
// grid.cpp
std::string flat_line(std::string s);
std::vector<Axis> parse_grid(const std::vector<std::string>& grid);
json config_json(const PlatformConfig& c);
std::vector<std::string> values_at(const std::vector<Axis>& axes, size_t index);
std::string label_of(const std::vector<Axis>& axes, const std::vector<std::string>& v);
PlatformConfig base_config(const SweepRequest& req);
// Point `index` of the grid (validated; not elaborated: that is elaborate_point's, once, for the points that run).
Point make_point(const SweepRequest& req, const PlatformConfig& base, const std::vector<Axis>& axes, size_t index);
void elaborate_point(const PlatformConfig& base, const std::vector<Axis>& axes, Point& p);
std::vector<Point> expand(const SweepRequest& req, const PlatformConfig& base, const std::vector<Axis>& axes);
json sweep_definition(const SweepRequest& req, const std::vector<Axis>& axes, size_t points);
std::vector<Axis> axes_of(const json& def);
// table.cpp
bool known_value_column(const std::string& k);
void flatten_numbers(const std::string& prefix, const json& j, json& out);
json number_or_null(const json& r, const std::string& a, const std::string& b = "");
json make_row(const Point& p, const std::vector<Axis>& axes, const json* report, const std::string& error,
              const std::string& status, double wall_s);
json lean(const json& record);
std::vector<std::string> columns_of(const std::vector<Axis>& axes, const std::vector<json>& rows);
std::string format_number(const json& v);
std::string csv_field(const std::string& s);
std::string make_csv(const std::vector<Axis>& axes, const std::vector<json>& rows);
void write_outputs(const fs::path& dir, const json& def, const std::string& shard, const std::vector<Axis>& axes,
                   std::vector<json> rows, const json& first_config, const Signals& sig, Leftovers& left,
                   bool plots = true);
// records.cpp
[[noreturn]] void io_error(const fs::path& p, const std::string& what, int err);
void write_all(int fd, const std::string& data, const fs::path& p);
std::string read_fd(int fd, size_t max, off_t from = 0);  // from `from` on, at most ~max bytes
void check_depth(const std::string& s, const std::string& where);
json parse_json(const std::string& s, const std::string& where);
const json& field(const json& j, const char* k, const std::string& where);
bool bool_field(const json& j, const char* k, const std::string& where);
double number_field(const json& j, const char* k, const std::string& where);
size_t whole_field(const json& j, const char* k, size_t limit, const std::string& where);
void only_keys(const json& j, std::initializer_list<const char*> keys, const std::string& where);
void validate_definition(const json& d, const std::string& where);
std::string validate_record(const json& r, const std::vector<Axis>& axes, size_t points, const std::string& where);
json header_line(const json& def, const std::string& shard);
void read_header(const json& h, RecordFile& f, const std::string& where);
void add_record(RecordFile& f, const std::vector<Axis>& axes, json r, const std::string& where, uint64_t off, uint64_t len);
bool read_records(const fs::path& dir, RecordFile& f, bool must);
std::string record_line(const RecordFile& f, const Record& rec);
// plots.cpp
bool numeric(const std::string& s);
double value(const json& row, const std::string& col);
std::string gp_quote(const std::string& s);
std::string num(double d);
std::string axis_label(const std::string& key);
std::string find_in_path(const std::string& name);
std::string run_gnuplot(const std::string& gnuplot, const fs::path& dir, const std::string& script, const Signals& sig,
                        Leftovers& left);
void write_plots(const fs::path& dir, const std::vector<Axis>& axes, const std::vector<json>& rows_in, const json& config,
                 const Signals& sig, Leftovers& left);
// merge.cpp
void run_merge(const SweepRequest& req);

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

}  // namespace svp::sweep_impl
