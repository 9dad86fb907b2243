#include "util/process_pool.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include "svp/golden/error.h"

namespace svp {
namespace {

constexpr size_t kLogBytes = 1u << 20;

int make_memfd(const char* name) {
    const int fd = ::memfd_create(name, MFD_CLOEXEC);
    if (fd < 0) throw Error(std::string("memfd_create failed: ") + std::strerror(errno));
    return fd;
}

std::string read_fd(int fd, size_t max) {
    std::string s;
    char buf[65536];
    off_t off = 0;
    while (s.size() < max) {
        const ssize_t n = ::pread(fd, buf, std::min(sizeof buf, max - s.size()), off);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        s.append(buf, size_t(n));
        off += n;
    }
    return s;
}

}  // namespace

bool ChildResult::exited_ok() const { return WIFEXITED(status) && WEXITSTATUS(status) == 0; }

std::string ChildResult::last_log_line() const {
    std::string l, last;
    std::stringstream ss(std::string(log.c_str()));  // (a sealed log is padded with zeros)
    while (std::getline(ss, l))
        if (l.find_first_not_of(" \t\r") != std::string::npos) last = l;
    return one_line(last.substr(0, 300));
}

std::string ChildResult::failure() const {
    std::string s = WIFSIGNALED(status) ? "crashed (signal " + std::to_string(WTERMSIG(status)) + ")"
                                        : "exited with status " + std::to_string(WEXITSTATUS(status));
    const std::string tail = last_log_line();
    return tail.empty() ? s : s + ": " + tail;
}

bool ProcessPool::write_output(int out_fd, const std::string& s) {
    size_t done = 0;
    while (done < s.size()) {
        const ssize_t n = ::write(out_fd, s.data() + done, s.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        done += size_t(n);
    }
    return true;
}

ProcessPool::ProcessPool(int jobs, size_t max_output) : jobs_(jobs < 1 ? 1 : jobs), max_output_(max_output), parent_(::getpid()) {}

ProcessPool::~ProcessPool() {
    stop_all(SIGKILL);
    // after the reaping: what the children left in their TMPDIR goes with it
    if (!tmp_dir_.empty()) {
        std::error_code ec;
        std::filesystem::remove_all(tmp_dir_, ec);
    }
}

const std::string& ProcessPool::tmp_dir() {
    if (tmp_dir_.empty()) {
        namespace fs = std::filesystem;
        std::error_code ec;
        const fs::path base = fs::temp_directory_path(ec);
        if (ec) throw Error("TMPDIR is not a usable folder: " + ec.message());
        std::string t = (base / "svp-children-XXXXXX").string();
        if (!::mkdtemp(t.data()))
            throw Error("cannot create a folder for the child processes' temporary files in " + base.string() + ": " +
                        std::strerror(errno));
        tmp_dir_ = t;
    }
    return tmp_dir_;
}

void ProcessPool::start(size_t tag, Body body) {
    const std::string& tmp = tmp_dir();  // (first: nothing to undo when it throws)
    Kid k{tag, make_memfd("svp-child-output"), -1, std::chrono::steady_clock::now()};
    try {
        k.log_fd = make_memfd("svp-child-log");
    } catch (...) {
        ::close(k.out_fd);
        throw;
    }
    // the log is kept to 1 MB: a runaway child cannot fill memory with messages
    if (::ftruncate(k.log_fd, kLogBytes) == 0) ::fcntl(k.log_fd, F_ADD_SEALS, F_SEAL_GROW | F_SEAL_SHRINK);
    std::fflush(nullptr);
    k.t0 = std::chrono::steady_clock::now();
    const pid_t pid = ::fork();
    if (pid < 0) {
        const int e = errno;
        ::close(k.out_fd);
        ::close(k.log_fd);
        throw Error(std::string("fork failed: ") + std::strerror(e));
    }
    if (pid == 0) {
        if (setup_) setup_();
        ::setenv("TMPDIR", tmp.c_str(), 1);  // the pool's folder (see tmp_dir)
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (::getppid() != parent_) _exit(1);  // the parent died before the line above
        ::dup2(k.log_fd, 1);
        ::dup2(k.log_fd, 2);
        int rc = 1;
        try {
            rc = body(k.out_fd);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "%s\n", one_line(e.what()).c_str());
        } catch (...) {
            std::fprintf(stderr, "unknown error\n");
        }
        std::fflush(nullptr);
        _exit(rc);
    }
    kids_[pid] = k;
}

ChildResult ProcessPool::collect(pid_t pid, int status) {
    const auto it = kids_.find(pid);
    Kid k = it->second;
    kids_.erase(it);  // reaped: never signalled again
    ChildResult r;
    r.tag = k.tag;
    r.status = status;
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - k.t0).count();
    r.output = read_fd(k.out_fd, max_output_);
    r.log = read_fd(k.log_fd, kLogBytes);
    r.log.resize(std::strlen(r.log.c_str()));  // up to the padding
    ::close(k.out_fd);
    ::close(k.log_fd);
    return r;
}

std::optional<ChildResult> ProcessPool::wait_one() {
    while (!kids_.empty()) {
        int status = 0;
        const pid_t pid = ::waitpid(-1, &status, waiter_ ? WNOHANG : 0);
        if (pid == 0) {
            waiter_(1000);
            continue;
        }
        if (pid < 0) {
            if (errno == EINTR) {
                if (on_eintr_) on_eintr_();
                continue;
            }
            throw Error(std::string("waitpid failed: ") + std::strerror(errno));
        }
        if (kids_.count(pid)) return collect(pid, status);
        // a child that is not ours (reaped on behalf of nobody): ignored
    }
    return std::nullopt;
}

void ProcessPool::stop_all(int sig) {
    for (auto& [pid, k] : kids_) ::kill(pid, sig);
    for (auto& [pid, k] : kids_) {
        int st;
        while (::waitpid(pid, &st, 0) < 0 && errno == EINTR) {
        }
        ::close(k.out_fd);
        ::close(k.log_fd);
    }
    kids_.clear();
}

ChildResult ProcessPool::run(Body body) {
    ProcessPool pool(1);
    pool.start(0, std::move(body));
    ChildResult r = *pool.wait_one();
    if (!r.log.empty()) write_output(2, r.log);
    return r;
}

}  // namespace svp
