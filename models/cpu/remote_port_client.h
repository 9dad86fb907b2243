#pragma once
// A C++ client of the remote CPU port (remote_port.h), header-only and
// SystemC-free: a program outside the simulator that is the PS's CPU. It
// starts `stereo-vp run --remote-port MAILBOX --ddr-file DDR ARGS...`, maps
// the mailbox and the DDR (physical address = offset into ddr()), and issues
// one request at a time. The Python client (python/stereo_vp/pynq/_port.py)
// is the same protocol.
//
//     svp::remote_port::Client cpu("build/stereo-vp", {"--platform", "design_1.hwh"});
//     std::memcpy(cpu.ddr() + 0x18000000, left.data, 640 * 480);
//     cpu.write32(0x43C20010, 0x18000000);        // inL, 60 ns of simulated time
//     cpu.write32(0x43C20000, 1);                 // ap_start
//     while (!(cpu.read32(0x43C20000) & 2)) {}    // ap_done, 200 ns a read
//     std::string report = cpu.quit();            // the run's --json report (when asked for)
#include <fcntl.h>
#include <linux/futex.h>
#include <sched.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <stdexcept>
#include <string>
#include <vector>

#include "cpu/remote_port.h"

extern char** environ;

namespace svp::remote_port {

// A refused request: status is kAxiError, kTimeLimit or kBadRequest; what() the platform's text.
struct RequestError : std::runtime_error {
    int status;
    RequestError(int s, const std::string& what) : std::runtime_error(what), status(s) {}
};

class Client {
  public:
    static constexpr uint64_t kDdrBytes = 512ull << 20;

    // Starts the platform: `exe run --remote-port M --ddr-file D args...`;
    // the child's stdout (its --json report, if asked for) goes to `stdout_path`.
    Client(const std::string& exe, const std::vector<std::string>& args, const std::string& stdout_path = "/dev/null") {
        char tmpl[] = "/dev/shm/svp-port-XXXXXX";
        if (!::mkdtemp(tmpl)) throw std::runtime_error(std::string("remote port: mkdtemp: ") + std::strerror(errno));
        dir_ = tmpl;
        mailbox_path_ = dir_ + "/mailbox";
        ddr_path_ = dir_ + "/ddr";
        mb_ = static_cast<uint8_t*>(map_file(mailbox_path_, kMailboxBytes));
        uint32_t head[2] = {kMagic, kVersion};
        std::memcpy(mb_, head, 8);
        ddr_ = static_cast<uint8_t*>(map_file(ddr_path_, kDdrBytes));
        std::vector<std::string> argv_s = {exe, "run", "--remote-port", mailbox_path_, "--ddr-file", ddr_path_};
        argv_s.insert(argv_s.end(), args.begin(), args.end());
        std::vector<char*> argv;
        for (auto& s : argv_s) argv.push_back(s.data());
        argv.push_back(nullptr);
        posix_spawn_file_actions_t fa;
        posix_spawn_file_actions_init(&fa);
        posix_spawn_file_actions_addopen(&fa, 1, stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int rc = posix_spawn(&pid_, exe.c_str(), &fa, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&fa);
        if (rc != 0) throw std::runtime_error("remote port: cannot start " + exe + ": " + std::strerror(rc));
        while (load(kOffState) == kStarting) {
            if (child_exited()) throw std::runtime_error("remote port: the platform did not start (exit " +
                                                         std::to_string(status_) + ")");
            wait_word(kOffRepSeq, load(kOffRepSeq), 20'000'000);
        }
        info_ = text();
        // both sides have the files mapped: nothing is left behind, however either ends
        ::unlink(mailbox_path_.c_str());
        ::unlink(ddr_path_.c_str());
        ::rmdir(dir_.c_str());
    }
    ~Client() {
        if (pid_ > 0 && !exited_) {
            ::kill(pid_, SIGTERM);
            ::waitpid(pid_, &status_, 0);
        }
        if (mb_) ::munmap(mb_, kMailboxBytes);
        if (ddr_) ::munmap(ddr_, kDdrBytes);
        ::unlink(mailbox_path_.c_str());
        ::unlink(ddr_path_.c_str());
        ::rmdir(dir_.c_str());
    }
    Client(const Client&) = delete;
    Client& operator=(const Client&) = delete;

    uint8_t* ddr() { return ddr_; }  // physical address 0
    const std::string& info() const { return info_; }  // the platform's instances (JSON)
    uint64_t time_ps() const { return time_ps_; }      // simulated time after the last request

    uint32_t read32(uint64_t addr) { return uint32_t(call(kRead32, addr)); }
    void write32(uint64_t addr, uint32_t v) { call(kWrite32, addr, v); }
    void sleep_ps(uint64_t ps) { call(kSleep, ps); }
    void irq_enable(int id) { call(kIrqEnable, uint64_t(id)); }
    bool wait_irq(uint64_t timeout_ps = 0) { return call(kWaitIrq, timeout_ps) != 0; }
    // Ends the run; returns the child's exit status once it has finished.
    int quit(int status = 0) {
        call(kQuit, uint64_t(uint32_t(status)));
        ::waitpid(pid_, &status_, 0);
        exited_ = true;
        return WIFEXITED(status_) ? WEXITSTATUS(status_) : 128 + WTERMSIG(status_);
    }

    uint64_t call(uint32_t op, uint64_t a0 = 0, uint64_t a1 = 0, uint64_t a2 = 0) {
        const uint32_t seq = ++seq_;
        std::memcpy(mb_ + kOffOp, &op, 4);
        std::memcpy(mb_ + kOffA0, &a0, 8);
        std::memcpy(mb_ + kOffA1, &a1, 8);
        std::memcpy(mb_ + kOffA2, &a2, 8);
        store(kOffReqSeq, seq);
        if (load(kOffServerWaiting)) futex(kOffReqSeq, FUTEX_WAKE, 1, nullptr);
        for (int i = 0; load(kOffRepSeq) != seq; ++i) {
            if (i < 256) {  // a register access answers in about a microsecond
                __builtin_ia32_pause();
                continue;
            }
            if (i < 2256) {  // the simulation is busy: keep looking, yielding the core
                ::sched_yield();
                continue;
            }
            store(kOffClientWaiting, 1);
            while (load(kOffRepSeq) != seq) {
                wait_word(kOffRepSeq, load(kOffRepSeq), 20'000'000);
                if (load(kOffRepSeq) != seq && child_exited()) {
                    store(kOffClientWaiting, 0);
                    throw std::runtime_error("remote port: the platform stopped (exit " + std::to_string(status_) + ")");
                }
            }
            store(kOffClientWaiting, 0);
        }
        int32_t status;
        uint64_t r0;
        std::memcpy(&status, mb_ + kOffStatus, 4);
        std::memcpy(&r0, mb_ + kOffR0, 8);
        std::memcpy(&time_ps_, mb_ + kOffTimePs, 8);
        if (status != kOk) throw RequestError(status, text());
        return r0;
    }

  private:
    static void* map_file(const std::string& path, size_t bytes) {
        const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
        if (fd < 0 || ::ftruncate(fd, off_t(bytes)) != 0) throw std::runtime_error("remote port: cannot create " + path);
        void* m = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_NORESERVE, fd, 0);
        ::close(fd);
        if (m == MAP_FAILED) throw std::runtime_error("remote port: cannot map " + path);
        return m;
    }
    uint32_t* word(size_t off) const { return reinterpret_cast<uint32_t*>(mb_ + off); }
    uint32_t load(size_t off) const { return __atomic_load_n(word(off), __ATOMIC_SEQ_CST); }
    void store(size_t off, uint32_t v) { __atomic_store_n(word(off), v, __ATOMIC_SEQ_CST); }
    long futex(size_t off, int op, uint32_t v, const timespec* t) {
        return ::syscall(SYS_futex, word(off), op, v, t, nullptr, 0);
    }
    void wait_word(size_t off, uint32_t v, long ns) {
        const timespec t{0, ns};
        futex(off, FUTEX_WAIT, v, &t);
    }
    bool child_exited() {
        if (exited_) return true;
        if (::waitpid(pid_, &status_, WNOHANG) == pid_) exited_ = true;
        return exited_;
    }
    std::string text() const {
        const char* t = reinterpret_cast<const char*>(mb_ + kOffText);
        return std::string(t, strnlen(t, kTextBytes));
    }

    std::string dir_, mailbox_path_, ddr_path_, info_;
    uint8_t* mb_ = nullptr;
    uint8_t* ddr_ = nullptr;
    pid_t pid_ = -1;
    int status_ = 0;
    bool exited_ = false;
    uint32_t seq_ = 0;
    uint64_t time_ps_ = 0;
};

}  // namespace svp::remote_port
