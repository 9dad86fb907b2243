#pragma once
// One pool of child processes for everything in stereo-vp that forks: sweep
// (one design point per child), regress (one scenario per child, which execs
// `stereo-vp run`), the tests and the fuzz harness (one simulation per child:
// SystemC elaborates once per process, so every simulation needs its own).
//
// Each child gets two memfds, nothing on disk: its output (what its body
// writes to `out_fd`) and its log (its stdout and stderr, the first 1 MB).
// The child dies with the parent (PR_SET_PDEATHSIG). At most `jobs` children
// run; a pool that is destroyed (an exception, a stop request) kills and
// reaps every child it still has, so none outlives the command. Children
// run with TMPDIR set to a folder of the pool's own (tmp_dir), which the
// pool removes once they are reaped: a child killed with SIGKILL cannot
// remove its temporary files itself (a stopped sweep left the built-in
// scene's calibration file behind, issue 23).
#include <sys/types.h>

#include <csignal>
#include <chrono>
#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>

namespace svp {

struct ChildResult {
    size_t tag = 0;
    int status = 0;      // as waitpid gives it
    std::string output;  // what the body wrote to out_fd
    std::string log;     // its stdout and stderr (at most 1 MB)
    double wall_s = 0;   // fork to reaping
    bool exited_ok() const;        // exited with status 0
    std::string last_log_line() const;  // the last non-blank line of the log, one line, at most 300 characters
    // "exited with status N: <last log line>" or "crashed (signal N): <last log line>"
    std::string failure() const;
};

class ProcessPool {
  public:
    // Runs in the child; its return value is the child's exit status. An
    // exception escaping it is printed (one line) to the log, exit status 1.
    using Body = std::function<int(int out_fd)>;

    explicit ProcessPool(int jobs, size_t max_output = 64u << 20);
    ~ProcessPool();  // SIGKILL and reap whatever still runs
    ProcessPool(const ProcessPool&) = delete;
    ProcessPool& operator=(const ProcessPool&) = delete;

    // What the parent does while children run and none has ended: wait up to
    // `ms` for one to end (sweep: sigtimedwait on SIGCHLD, throwing on a stop
    // request). Without it the pool blocks in waitpid and calls `on_eintr`
    // (which may throw) when a signal interrupts it.
    void set_waiter(std::function<void(int ms)> waiter) { waiter_ = std::move(waiter); }
    void set_on_eintr(std::function<void()> f) { on_eintr_ = std::move(f); }
    // The first thing every child does (restore a signal mask, malloc tuning).
    void set_child_setup(std::function<void()> f) { setup_ = std::move(f); }

    int jobs() const { return jobs_; }
    size_t running() const { return kids_.size(); }
    bool full() const { return int(kids_.size()) >= jobs_; }

    // Forks a child for `body` now (the caller checks full() first). Throws svp::Error when fork fails.
    void start(size_t tag, Body body);
    // Waits for one child to end and returns it; nothing when none runs.
    std::optional<ChildResult> wait_one();
    // Sends `sig` to every child, reaps them all and forgets them.
    void stop_all(int sig = SIGKILL);

    // The children's TMPDIR: made (mkdtemp in this process's TMPDIR) at the first
    // start, removed with everything in it when the pool is destroyed.
    const std::string& tmp_dir();

    // Writes all of `s` to a child's out_fd (EINTR retried); false when it could not.
    static bool write_output(int out_fd, const std::string& s);

    // One child, waited for: the tests' and the fuzz harness's simulation in a
    // process. Its log is copied to this process's stderr (a test's messages).
    static ChildResult run(Body body);

  private:
    struct Kid {
        size_t tag;
        int out_fd, log_fd;
        std::chrono::steady_clock::time_point t0;
    };
    ChildResult collect(pid_t pid, int status);
    int jobs_;
    size_t max_output_;
    pid_t parent_;
    std::string tmp_dir_;
    std::map<pid_t, Kid> kids_;
    std::function<void(int)> waiter_;
    std::function<void()> on_eintr_, setup_;
};

}  // namespace svp
