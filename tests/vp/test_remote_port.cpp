// The remote CPU port (models/cpu/remote_port.h) through its C++ client
// (remote_port_client.h), against the real `stereo-vp run --remote-port`:
// register accesses cost ps.gp_read_ns / gp_write_ns of simulated time and
// nothing else, an SGM block started by the external program computes what
// the golden model does on the bytes the program put in the shared DDR,
// AXI errors and the time limit are refused in one line, and two runs of one
// program give the same trace, times and output.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include "cpu/remote_port_client.h"
#include "svp/golden/disparity.h"
#include "svp/golden/scene.h"

namespace fs = std::filesystem;
using svp::remote_port::Client;
using svp::remote_port::RequestError;

namespace {

constexpr uint64_t kSgm0 = 0x43C20000;  // SGM_GreyCost_0 (SPEC 8)
constexpr uint64_t kBuf = 0x18000000;
const int kW = 160, kH = 120, kD = 32;

std::vector<std::string> small_platform(std::vector<std::string> extra = {}) {
    std::vector<std::string> a = {"--quiet", "--set", "image.width=160", "--set", "image.height=120", "--set",
                                  "sgm.disparities=32", "--set", "sgm.blocks=1"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
}

struct Pair {
    cv::Mat left, right;
};
Pair scene() {
    svp::SceneOptions o;
    o.width = kW;
    o.height = kH;
    o.max_disparity = kD - 4;
    o.min_disparity = 2;
    const svp::Scene s = svp::make_scene(o);
    return {s.left, s.right};
}

// One frame of SGM_GreyCost_0 driven from outside; returns the disparity and
// the simulated time after each request.
struct Frame {
    cv::Mat disparity;
    std::vector<uint64_t> times;
    int polls = 0;
};
Frame one_frame(Client& cpu, const Pair& p) {
    Frame f;
    std::memcpy(cpu.ddr() + kBuf, p.left.data, size_t(kW) * kH);
    std::memcpy(cpu.ddr() + kBuf + kW * kH, p.right.data, size_t(kW) * kH);
    auto t = [&] { f.times.push_back(cpu.time_ps()); };
    cpu.write32(kSgm0 + 0x10, uint32_t(kBuf));  // inL
    t();
    cpu.write32(kSgm0 + 0x18, uint32_t(kBuf + kW * kH));  // inR
    t();
    cpu.write32(kSgm0 + 0x20, uint32_t(kBuf + 2 * kW * kH));  // outD
    t();
    cpu.write32(kSgm0, 1);  // ap_start
    t();
    while (!(cpu.read32(kSgm0) & 2)) {  // ap_done (clear on read)
        ++f.polls;
        t();
        cpu.sleep_ps(10'000'000);  // 10 us between polls
    }
    t();
    f.disparity = cv::Mat(kH, kW, CV_8UC1, cpu.ddr() + kBuf + 2 * kW * kH).clone();
    return f;
}

std::string read_text(const fs::path& p) {
    std::ifstream f(p);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

}  // namespace

// The Python client mirrors the mailbox offsets and op codes of remote_port.h.
TEST(RemotePort, PythonClientMirrorsTheMailboxLayout) {
    const std::string py = read_text(fs::path(SVP_SOURCE_DIR) / "python/stereo_vp/pynq/_port.py");
    ASSERT_FALSE(py.empty());
    std::map<std::string, long> v;  // NAME, NAME = 1, 2 lines
    std::regex line(R"(^([A-Z_0-9]+(?:, [A-Z_0-9]+)*) = ([0-9a-fx, ]+?)\s*(?:#.*)?$)", std::regex::multiline);
    for (auto it = std::sregex_iterator(py.begin(), py.end(), line); it != std::sregex_iterator(); ++it) {
        std::vector<std::string> names, values;
        std::stringstream n((*it)[1].str()), x((*it)[2].str());
        for (std::string s; std::getline(n, s, ',');) names.push_back(s.substr(s.find_first_not_of(' ')));
        for (std::string s; std::getline(x, s, ',');) values.push_back(s.substr(s.find_first_not_of(' ')));
        if (names.size() != values.size()) continue;
        for (size_t i = 0; i < names.size(); ++i) v[names[i]] = std::stol(values[i], nullptr, 0);
    }
    using namespace svp::remote_port;
    const std::map<std::string, long> want = {
        {"MAGIC", kMagic},          {"VERSION", kVersion},   {"MAILBOX_BYTES", long(kMailboxBytes)},
        {"OFF_REQ_SEQ", kOffReqSeq}, {"OFF_REP_SEQ", kOffRepSeq}, {"OFF_SERVER_WAITING", kOffServerWaiting},
        {"OFF_CLIENT_WAITING", kOffClientWaiting}, {"OFF_STATE", kOffState}, {"OFF_OP", kOffOp},
        {"OFF_A0", kOffA0},         {"OFF_A1", kOffA1},      {"OFF_A2", kOffA2},
        {"OFF_STATUS", kOffStatus}, {"OFF_R0", kOffR0},      {"OFF_TIME_PS", kOffTimePs},
        {"OFF_TEXT", kOffText},     {"STATE_SERVING", kServing}, {"OP_READ32", kRead32},
        {"OP_WRITE32", kWrite32},   {"OP_SLEEP", kSleep},    {"OP_TIME", kTime},
        {"OP_IRQ_ENABLE", kIrqEnable}, {"OP_WAIT_IRQ", kWaitIrq}, {"OP_QUIT", kQuit},
        {"ST_AXI_ERROR", kAxiError}, {"ST_TIME_LIMIT", kTimeLimit}, {"ST_BAD_REQUEST", kBadRequest}};
    for (const auto& [name, value] : want) {
        ASSERT_TRUE(v.count(name)) << name << " not in _port.py";
        EXPECT_EQ(v[name], value) << name;
    }
}

// Register accesses cost what the firmware's do: ps.gp_read_ns / gp_write_ns
// (set here to 300 / 100 to see the keys act) plus the one FCLK0 cycle (10 ns
// at 100 MHz) of the M_AXI_GP0 decoder's beat; the block's output is the
// golden model's on what the program wrote into the shared DDR.
TEST(RemotePort, OneBlockDrivenFromOutsideIsBitExactAndTimed) {
    const Pair p = scene();
    Client cpu(SVP_EXE, small_platform({"--set", "ps.gp_read_ns=300", "--set", "ps.gp_write_ns=100"}));
    EXPECT_NE(cpu.info().find("SGM_GreyCost_0"), std::string::npos) << cpu.info();
    const Frame f = one_frame(cpu, p);
    ASSERT_GE(f.times.size(), 5u);
    // three argument writes and ap_start: 100 + 10 ns each
    for (int i = 1; i < 4; ++i) EXPECT_EQ(f.times[size_t(i)] - f.times[size_t(i - 1)], 110'000u) << "write " << i;
    // a poll = one read (300 + 10 ns) + the 10 us sleep
    for (size_t i = 5; i + 1 < f.times.size(); ++i) EXPECT_EQ(f.times[i] - f.times[i - 1], 10'310'000u) << "poll " << i;
    EXPECT_GT(f.polls, 10);
    svp::SgmConfig cfg;
    cfg.width = kW;
    cfg.height = kH;
    cfg.disparities = kD;
    cfg.blocks = 1;
    const cv::Mat want = svp::disparity(p.left, p.right, cfg);
    EXPECT_EQ(cv::countNonZero(f.disparity != want), 0);
    EXPECT_GT(cv::countNonZero(want), kW * kH / 2);
    // an address no IP decodes: the AXI error, named, not a value
    try {
        cpu.read32(0x43FF0000);
        ADD_FAILURE() << "an unmapped read returned a value";
    } catch (const RequestError& e) {
        EXPECT_EQ(e.status, svp::remote_port::kAxiError);
        EXPECT_NE(std::string(e.what()).find("0x43ff0000"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("DECERR"), std::string::npos) << e.what();
    }
    EXPECT_EQ(cpu.quit(), 0);
}

// The interrupt path: ap_done through the block's GIER/IP_IER, its IRQ_F2P
// line and the GIC to the CPU's nIRQ; WAIT_IRQ returns when it rises, with
// simulated time at least the frame's, and times out (false) when nothing runs.
TEST(RemotePort, WaitForTheBlocksInterrupt) {
    const Pair p = scene();
    Client cpu(SVP_EXE, small_platform());
    const std::smatch m = [&] {
        std::smatch r;
        static const std::regex id(R"("gic_id":(\d+),"kind":"SGM_GreyCost","name":"SGM_GreyCost_0")");
        EXPECT_TRUE(std::regex_search(cpu.info(), r, id)) << cpu.info();
        return r;
    }();
    ASSERT_EQ(m.size(), 2u);
    const int gic_id = std::stoi(m[1].str());
    EXPECT_GE(gic_id, 61);
    EXPECT_FALSE(cpu.wait_irq(1'000'000'000));  // 1 ms, nothing enabled or running: times out
    EXPECT_EQ(cpu.time_ps(), 1'000'000'000u);
    std::memcpy(cpu.ddr() + kBuf, p.left.data, size_t(kW) * kH);
    std::memcpy(cpu.ddr() + kBuf + kW * kH, p.right.data, size_t(kW) * kH);
    cpu.irq_enable(gic_id);
    cpu.write32(kSgm0 + 0x04, 1);  // GIER
    cpu.write32(kSgm0 + 0x08, 1);  // IP_IER: ap_done
    cpu.write32(kSgm0 + 0x10, uint32_t(kBuf));
    cpu.write32(kSgm0 + 0x18, uint32_t(kBuf + kW * kH));
    cpu.write32(kSgm0 + 0x20, uint32_t(kBuf + 2 * kW * kH));
    const uint64_t start = cpu.time_ps();
    cpu.write32(kSgm0, 1);
    EXPECT_TRUE(cpu.wait_irq());  // no timeout: until nIRQ rises
    EXPECT_GT(cpu.time_ps() - start, 1'000'000'000u);  // a 160x120 frame takes milliseconds
    EXPECT_EQ(cpu.read32(kSgm0 + 0x0C) & 1, 1u);  // IP_ISR: ap_done
    EXPECT_EQ(cpu.read32(kSgm0) & 2, 2u);        // CTRL: ap_done
    svp::SgmConfig cfg;
    cfg.width = kW;
    cfg.height = kH;
    cfg.disparities = kD;
    cfg.blocks = 1;
    const cv::Mat got(kH, kW, CV_8UC1, cpu.ddr() + kBuf + 2 * kW * kH);
    EXPECT_EQ(cv::countNonZero(got != svp::disparity(p.left, p.right, cfg)), 0);
    EXPECT_EQ(cpu.quit(), 0);
}

TEST(RemotePort, TimeLimitRefusesAndSaysWhatWasAwaited) {
    Client cpu(SVP_EXE, small_platform({"--max-sim-s", "0.001"}));
    cpu.sleep_ps(500'000'000);  // 0.5 ms: inside
    try {
        cpu.sleep_ps(1'000'000'000);  // to 1.5 ms: past the limit
        ADD_FAILURE() << "slept past --max-sim-s";
    } catch (const RequestError& e) {
        EXPECT_EQ(e.status, svp::remote_port::kTimeLimit);
        EXPECT_NE(std::string(e.what()).find("sleeping"), std::string::npos) << e.what();
    }
    EXPECT_EQ(cpu.time_ps(), 1'000'000'000u);  // it slept up to the limit, not past it
    try {
        cpu.read32(kSgm0);
        ADD_FAILURE() << "read past --max-sim-s";
    } catch (const RequestError& e) {
        EXPECT_NE(std::string(e.what()).find("reading 0x43c20000"), std::string::npos) << e.what();
    }
    EXPECT_EQ(cpu.quit(), 0);
}

// Two runs of one program: the same register trace, times and output.
TEST(RemotePort, TwoRunsOfOneProgramAreIdentical) {
    const Pair p = scene();
    std::string traces[2];
    std::vector<uint64_t> times[2];
    cv::Mat out[2];
    for (int run = 0; run < 2; ++run) {
        const fs::path dir = fs::temp_directory_path() / ("svp_rport_" + std::to_string(getpid()) + "_" + std::to_string(run));
        fs::remove_all(dir);
        {
            Client cpu(SVP_EXE, small_platform({"--out", dir.string()}));
            const Frame f = one_frame(cpu, p);
            times[run] = f.times;
            out[run] = f.disparity;
            EXPECT_EQ(cpu.quit(), 0);
        }
        traces[run] = read_text(dir / "register_trace.txt");
        fs::remove_all(dir);
    }
    EXPECT_FALSE(traces[0].empty());
    EXPECT_EQ(traces[0], traces[1]);
    EXPECT_EQ(times[0], times[1]);
    EXPECT_EQ(cv::countNonZero(out[0] != out[1]), 0);
}

// The stall rule waits while any kind's block runs, not only the remaps and
// SGM blocks: a program polling the median filter's ap_done (the filter has
// no interrupt: polling is how its driver waits) over more than kStallReads
// reads and kStallPs of simulated time is served to the end of the run, and
// gets the filter's output. Once nothing runs, the same polling of a register
// that cannot change is refused as a stall, in one line that names it.
TEST(RemotePort, PollingARunningMedianFilterIsNotAStall) {
    // 160 x 120 pixels at 100 cycles each, 100 MHz: 19.2 ms, past kStallPs (10 ms)
    Client cpu(SVP_EXE, small_platform({"--set", "median.count=1", "--set", "median.cycles_per_pixel=100"}));
    std::smatch m;
    static const std::regex id(R"re("base":(\d+),"gic_id":-1,"kind":"[a-z_]+","name":"median_filter_0")re");
    const std::string info = cpu.info();
    ASSERT_TRUE(std::regex_search(info, m, id)) << info;
    const uint64_t med = std::stoull(m[1].str());
    cv::Mat in(kH, kW, CV_8UC1);
    cv::randu(in, 0, kD);
    std::memcpy(cpu.ddr() + kBuf, in.data, size_t(kW) * kH);
    cpu.write32(med + 0x10, uint32_t(kBuf));            // pin
    cpu.write32(med + 0x18, uint32_t(kBuf + kW * kH));  // pout
    const uint64_t start = cpu.time_ps();
    cpu.write32(med, 1);  // ap_start
    int polls = 0;
    try {
        while (!(cpu.read32(med) & 2)) {  // ap_done (clear on read)
            ++polls;
            cpu.sleep_ps(2'000'000);  // 2 us between polls
        }
    } catch (const RequestError& e) {
        FAIL() << "polling the running filter was refused after " << polls << " polls: " << e.what();
    }
    EXPECT_GT(polls, 1000);                                  // more reads than kStallReads ...
    EXPECT_GT(cpu.time_ps() - start, 19'200'000'000u);       // ... over more than kStallPs
    cv::Mat want;
    cv::medianBlur(in, want, 3);
    const cv::Mat got(kH, kW, CV_8UC1, cpu.ddr() + kBuf + kW * kH);
    EXPECT_EQ(cv::countNonZero(got != want), 0);
    // nothing runs now: CTRL reads ap_idle for ever, and that is a stall
    try {
        for (int i = 0; i < 100000; ++i) {
            cpu.read32(med);
            cpu.sleep_ps(2'000'000);
        }
        ADD_FAILURE() << "polling an idle filter for 0.2 s of simulated time was not refused";
    } catch (const RequestError& e) {
        EXPECT_EQ(e.status, svp::remote_port::kStalled);
        char addr[24];
        std::snprintf(addr, sizeof addr, "0x%08llx", (unsigned long long)med);
        EXPECT_NE(std::string(e.what()).find(addr), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("while no IP runs"), std::string::npos) << e.what();
    }
    EXPECT_EQ(cpu.quit(), 0);
}
