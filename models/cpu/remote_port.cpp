#include "cpu/remote_port.h"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <sched.h>
#include <fcntl.h>
#include <linux/futex.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>
#include <systemc>
#include "cpu/arm_cpu.h"
#include "svp/vp/axi.h"
#include "svp/golden/error.h"

namespace svp::remote_port {

namespace {

uint32_t* word(uint8_t* mb, size_t off) { return reinterpret_cast<uint32_t*>(mb + off); }
uint32_t load(uint8_t* mb, size_t off) { return __atomic_load_n(word(mb, off), __ATOMIC_SEQ_CST); }
void store(uint8_t* mb, size_t off, uint32_t v) { __atomic_store_n(word(mb, off), v, __ATOMIC_SEQ_CST); }
uint64_t get64(const uint8_t* mb, size_t off) {
    uint64_t v;
    std::memcpy(&v, mb + off, 8);
    return v;
}
void put64(uint8_t* mb, size_t off, uint64_t v) { std::memcpy(mb + off, &v, 8); }

long futex(uint32_t* addr, int op, uint32_t val, const timespec* timeout) {
    return ::syscall(SYS_futex, addr, op, val, timeout, nullptr, 0);
}

uint64_t now_ps() { return uint64_t(sc_core::sc_time_stamp().value() / (sc_core::sc_time(1, sc_core::SC_PS).value())); }

}  // namespace

Server::Server(const std::string& path, uint64_t max_sim_ps) : max_ps_(max_sim_ps), parent_(int(::getppid())) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
    struct stat st {};
    if (fd < 0 || ::fstat(fd, &st) != 0 || size_t(st.st_size) < kMailboxBytes) {
        if (fd >= 0) ::close(fd);
        throw Error(path + ": not a remote-port mailbox (a 4096-byte file the client creates)");
    }
    void* m = ::mmap(nullptr, kMailboxBytes, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
    ::close(fd);
    if (m == MAP_FAILED) throw Error(path + ": cannot map the remote-port mailbox (" + std::strerror(errno) + ")");
    mb_ = static_cast<uint8_t*>(m);
    if (load(mb_, kOffMagic) != kMagic || load(mb_, kOffVersion) != kVersion) {
        ::munmap(mb_, kMailboxBytes);
        mb_ = nullptr;
        throw Error(path + ": remote-port mailbox of another version (magic/version differ from the simulator's " +
                    std::to_string(kVersion) + ")");
    }
}

Server::~Server() {
    if (mb_) {
        store(mb_, kOffState, kFinished);
        futex(word(mb_, kOffRepSeq), FUTEX_WAKE, INT_MAX, nullptr);
        ::munmap(mb_, kMailboxBytes);
    }
}

// A register poll loop sends its next request within microseconds: spin a
// few microseconds, then keep looking while yielding the core (on a loaded
// machine the client may be waiting for it), then sleep on req_seq in 2 ms
// steps, checking that the client (the parent) is alive.
bool Server::wait_request(uint32_t last) {
    for (int i = 0; i < 256; ++i) {
        if (load(mb_, kOffReqSeq) != last) return true;
        __builtin_ia32_pause();
    }
    for (int i = 0; i < 2000; ++i) {
        if (load(mb_, kOffReqSeq) != last) return true;
        ::sched_yield();
    }
    if (stop_ && stop_()) return false;
    for (;;) {
        store(mb_, kOffServerWaiting, 1);
        if (load(mb_, kOffReqSeq) != last) break;
        const timespec t{0, 2'000'000};
        futex(word(mb_, kOffReqSeq), FUTEX_WAIT, last, &t);
        if (load(mb_, kOffReqSeq) != last) break;
        if (int(::getppid()) != parent_ || (stop_ && stop_())) {  // the client is gone, or a stop signal
            store(mb_, kOffServerWaiting, 0);
            return false;
        }
    }
    store(mb_, kOffServerWaiting, 0);
    return true;
}

void Server::reply(uint32_t seq) {
    put64(mb_, kOffTimePs, now_ps());
    store(mb_, kOffRepSeq, seq);
    if (load(mb_, kOffClientWaiting)) futex(word(mb_, kOffRepSeq), FUTEX_WAKE, 1, nullptr);
}

// One read for the stall rule (remote_port.h): true, with the refusal's text,
// once the reads since the last reset have all returned what their address
// returned before, no IP has run, and there are enough of them over long
// enough; the rule then starts afresh.
bool Server::stalled(uint64_t addr, uint32_t value, std::string& text) {
    const uint64_t t = now_ps();
    auto restart = [&] {
        polled_.clear();
        polled_.emplace_back(addr, value);
        same_count_ = 1;
        same_since_ps_ = t;
        return false;
    };
    if (active_ && active_()) return restart();
    auto it = std::find_if(polled_.begin(), polled_.end(), [&](const auto& p) { return p.first == addr; });
    if (it != polled_.end() && it->second != value) return restart();
    if (it == polled_.end()) {
        if (polled_.size() >= 64) return restart();
        if (polled_.empty()) same_since_ps_ = t;
        polled_.emplace_back(addr, value);
    }
    if (++same_count_ < kStallReads || t - same_since_ps_ < kStallPs) return false;
    char b[200];
    std::snprintf(b, sizeof b, "reading %s returns 0x%08x unchanged (%llu reads over %.1f ms) while no IP runs",
                  addr_hex(addr).c_str(), unsigned(value), (unsigned long long)same_count_,
                  double(t - same_since_ps_) * 1e-9);
    text = b;
    polled_.clear();
    same_count_ = 0;
    return true;
}

int Server::serve(ArmCpu& cpu) {
    uint32_t last = load(mb_, kOffReqSeq);
    put64(mb_, kOffTimePs, now_ps());
    const std::string info = info_.substr(0, kTextBytes - 1);
    std::memcpy(mb_ + kOffText, info.c_str(), info.size() + 1);
    store(mb_, kOffState, kServing);
    futex(word(mb_, kOffRepSeq), FUTEX_WAKE, INT_MAX, nullptr);
    const sc_core::sc_time ps(1, sc_core::SC_PS);
    for (;;) {
        if (!wait_request(last)) return -1;
        const uint32_t seq = load(mb_, kOffReqSeq);
        last = seq;
        ++requests_;
        const uint32_t op = load(mb_, kOffOp);
        if (op != kRead32 && op != kSleep && op != kTime) polled_.clear(), same_count_ = 0;  // a write, an IRQ wait
        const uint64_t a0 = get64(mb_, kOffA0), a1 = get64(mb_, kOffA1);
        int32_t status = kOk;
        uint64_t r0 = 0;
        std::string text;
        const uint64_t t = now_ps();
        const bool past = max_ps_ && t >= max_ps_;
        auto limit = [&](const std::string& what) {
            status = kTimeLimit;
            text = what;
        };
        try {
            switch (op) {
                case kRead32:
                    if (past) {
                        limit("reading " + addr_hex(a0));
                        break;
                    }
                    r0 = cpu.read32(a0);
                    if (stalled(a0, uint32_t(r0), text)) status = kStalled;
                    break;
                case kWrite32:
                    if (a1 > 0xFFFFFFFFull) {
                        status = kBadRequest;
                        text = "a 32-bit register write of " + std::to_string(a1);
                    } else if (past) {
                        limit("writing " + addr_hex(a0));
                    } else {
                        cpu.write32(a0, uint32_t(a1));
                    }
                    break;
                case kSleep:
                    if (max_ps_ && t + a0 > max_ps_) {
                        if (max_ps_ > t) sc_core::wait((max_ps_ - t) * ps);
                        char b[48];
                        std::snprintf(b, sizeof b, "sleeping %g s", double(a0) * 1e-12);
                        limit(b);
                    } else {
                        sc_core::wait(a0 * ps);
                    }
                    break;
                case kTime:
                    break;
                case kIrqEnable:
                    if (a0 >= 96) {
                        status = kBadRequest;
                        text = "GIC interrupt ID " + std::to_string(a0) + " (the Zynq's are 0..95)";
                    } else {
                        cpu.irq_enable(int(a0));
                    }
                    break;
                case kWaitIrq: {
                    // up to the timeout, or to the time limit
                    uint64_t budget = a0;
                    bool capped = false;
                    if (max_ps_) {
                        const uint64_t left = max_ps_ > t ? max_ps_ - t : 0;
                        if (budget == 0 || budget > left) budget = left, capped = true;
                    }
                    if (cpu.irq.read()) {
                        r0 = 1;
                    } else if (budget == 0 && !capped) {
                        sc_core::wait(cpu.irq.posedge_event());
                        r0 = 1;
                    } else {
                        if (budget) sc_core::wait(budget * ps, cpu.irq.posedge_event());
                        r0 = cpu.irq.read() ? 1 : 0;
                        if (!r0 && capped) limit("waiting for an interrupt");
                    }
                    break;
                }
                case kQuit:
                    quit_ = true;
                    quit_time_s_ = sc_core::sc_time_stamp().to_seconds();
                    break;
                default:
                    status = kBadRequest;
                    text = "unknown request " + std::to_string(op);
            }
        } catch (const sc_core::sc_report& e) {  // an AXI error response (axi_transport)
            status = kAxiError;
            text = e.get_msg();
        }
        store(mb_, kOffStatus, uint32_t(status));
        put64(mb_, kOffR0, r0);
        text.resize(std::min(text.size(), kTextBytes - 1));
        std::memcpy(mb_ + kOffText, text.c_str(), text.size() + 1);
        reply(seq);
        if (op == kQuit) return int(int32_t(a0));
    }
}

}  // namespace svp::remote_port
