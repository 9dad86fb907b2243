#pragma once
// The remote CPU port: a program outside the simulator process is the PS's
// CPU master (the design libsystemctlm-soc's remote-port uses to put QEMU on
// a SystemC SoC). The SoC runs in a child process (`stereo-vp run
// --remote-port MAILBOX --ddr-file DDR`); its ARM model's firmware is this
// port's server loop, which executes the external program's requests one at
// a time on the CPU's thread: register reads and writes over M_AXI_GP0 (each
// costing ps.gp_read_ns / ps.gp_write_ns of simulated time, as the firmware's
// do), sleeps, interrupt waits. The DDR's storage is the shared file DDR,
// which the program maps as well (as PYNQ maps its contiguous buffers from
// physical memory), so buffers are never copied.
//
// Synchronous: the kernel only advances while it executes a request, so it
// is always at the program's local time, never past it, and two runs of one
// program give the same register trace, outputs and figures.
//
// The mailbox: one 4 KiB shared file, little-endian, the layout below (the
// Python client, python/stereo_vp/pynq/_port.py, mirrors these offsets; a
// test checks the two agree). A request: the client writes op and args, then
// req_seq = previous + 1; the server executes it, writes status, results and
// the simulated time, then rep_seq = req_seq. Each side spins briefly and
// then sleeps on the other's sequence word with futex(2); *_waiting say who
// sleeps so the other wakes it.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace svp {

class ArmCpu;

namespace remote_port {

constexpr uint32_t kMagic = 0x50505653;  // "SVPP"
constexpr uint32_t kVersion = 1;
constexpr size_t kMailboxBytes = 4096;

// byte offsets in the mailbox
constexpr size_t kOffMagic = 0, kOffVersion = 4, kOffReqSeq = 8, kOffRepSeq = 12, kOffServerWaiting = 16,
                 kOffClientWaiting = 20, kOffState = 24, kOffOp = 32, kOffA0 = 40, kOffA1 = 48, kOffA2 = 56,
                 kOffStatus = 64, kOffR0 = 72, kOffTimePs = 80, kOffText = 88;
constexpr size_t kTextBytes = kMailboxBytes - kOffText;

// server state (kOffState)
enum State : uint32_t { kStarting = 0, kServing = 1, kFinished = 2 };

enum Op : uint32_t {
    kRead32 = 1,     // a0 address -> r0 value (ps.gp_read_ns on GP0/GP1)
    kWrite32 = 2,    // a0 address, a1 value (ps.gp_write_ns)
    kSleep = 3,      // a0 picoseconds of simulated time
    kTime = 4,       // nothing: every reply carries the simulated time
    kIrqEnable = 5,  // a0 GIC interrupt ID (IRQ_F2P[n] = 61 + n, ...)
    kWaitIrq = 6,    // a0 timeout in ps (0 = none) -> r0 1 when nIRQ is high, 0 on timeout
    kQuit = 7,       // a0 exit status of the program; the server loop returns it
};

enum Status : int32_t {
    kOk = 0,
    kAxiError = 1,   // the access got an AXI error response (text says which)
    kTimeLimit = 2,  // the request would pass the simulated-time limit (text says what it waited for)
    kBadRequest = 3,
    kStalled = 4,    // the program polls a register that cannot change (below; text says which)
};

// A program waits for ever when it only reads registers (sleeping between
// reads or not), each always returning what it returned before, while no IP
// runs: nothing in the SoC can change them (the classic case: ap_done,
// clear-on-read, consumed by an earlier read). After kStallReads such reads
// spanning at least kStallPs of simulated time the read is refused with
// kStalled instead of spinning on to --max-sim-s.
constexpr uint64_t kStallReads = 1000;
constexpr uint64_t kStallPs = 10'000'000'000;  // 10 ms

// The server end, in the simulator's process.
class Server {
  public:
    // Maps the mailbox file (created, 4 KiB, by the client); throws svp::Error.
    // max_sim_ps: requests that would take the simulation past it are refused
    // with kTimeLimit (0 = no limit).
    Server(const std::string& mailbox_path, uint64_t max_sim_ps);
    ~Server();
    Server(const Server&) = delete;
    Server& operator=(const Server&) = delete;

    // The CPU's firmware: serves requests until kQuit (its a0 is returned) or
    // until the client is gone (returns -1).
    int serve(ArmCpu& cpu);

    // Text the client finds in the mailbox once the server serves (the
    // platform's instances, as JSON).
    void set_info(std::string info) { info_ = std::move(info); }
    // True while anything in the SoC can change a register (an IP runs); for the stall rule.
    void set_activity(std::function<bool()> active) { active_ = std::move(active); }
    // True once the process was asked to stop (SIGINT/SIGTERM): the server stops waiting.
    void set_stop_check(std::function<bool()> stop) { stop_ = std::move(stop); }
    uint64_t requests() const { return requests_; }
    bool client_quit() const { return quit_; }
    double quit_time_s() const { return quit_time_s_; }

  private:
    bool wait_request(uint32_t last);
    bool stalled(uint64_t addr, uint32_t value, std::string& text);
    void reply(uint32_t seq);

    uint8_t* mb_ = nullptr;
    uint64_t max_ps_;
    uint64_t requests_ = 0;
    bool quit_ = false;
    double quit_time_s_ = 0;
    int parent_ = 0;
    std::string info_;
    std::function<bool()> active_, stop_;
    // the stall rule: reads since the last write, IRQ wait or IP activity, all unchanged
    std::vector<std::pair<uint64_t, uint32_t>> polled_;  // address, last value
    uint64_t same_count_ = 0, same_since_ps_ = 0;
};

}  // namespace remote_port
}  // namespace svp
