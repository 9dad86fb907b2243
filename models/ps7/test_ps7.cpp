// Two PL masters streaming from DDR through two HP ports, against bandwidths
// worked out by hand (latencies set to 0 so only the data paths count):
//   DDR bus:   32 bit x 1066 MT/s x 0.9 burst efficiency = 3837.6 MB/s
//   HP path:   64 bit x 250 MHz (each interconnect -> its S_AXI_HP port) = 2000 MB/s
//   DDRC port: 64 bit x 355.556 MHz = 2844.4 MB/s, shared by HP0 and HP1 (UG585 memory switch)
// HP0 + HP2 (two DDRC ports): demand 4000 > 3837.6, so the DDR bus is the
//   limit: 3837.6 MB/s in total, 1918.8 each.
// HP0 + HP1 (one DDRC port): the shared port is the limit: 2844.4 in total, 1422.2 each.
// HP0 alone: its own 64-bit path: 2000.
#include <gtest/gtest.h>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/tlm_quantumkeeper.h>
#include "ps7/zynq_ps.h"
#include "svp/vp/axi.h"
#include "tests/sim_harness.h"

namespace {

using sc_core::sc_time;

struct NoFrames : svp::FrameSource {
    std::pair<cv::Mat, cv::Mat> frame(int) override { return {cv::Mat(8, 8, CV_8UC1, 0.0), cv::Mat(8, 8, CV_8UC1, 0.0)}; }
    cv::Size size() const override { return {8, 8}; }
    std::string describe() const override { return "none"; }
};

// Reads 4 KiB bursts back to back, running ahead of the kernel by a quantum.
struct Streamer : sc_core::sc_module {
    tlm_utils::simple_initiator_socket<Streamer> m_axi{"m_axi"};
    uint64_t base, bytes = 0;
    sc_time until;
    SC_HAS_PROCESS(Streamer);
    Streamer(sc_core::sc_module_name n, uint64_t b, sc_time u) : sc_module(n), base(b), until(u) { SC_THREAD(run); }
    void run() {
        tlm_utils::tlm_quantumkeeper qk;
        qk.reset();
        std::vector<uint8_t> buf(4096);
        uint64_t off = 0;
        while (qk.get_current_time() < until) {
            sc_time d = qk.get_local_time();
            svp::axi_transport(m_axi, name(), tlm::TLM_READ_COMMAND, base + off, buf.data(), 4096, d);
            qk.set(d);
            bytes += 4096;
            off = (off + 4096) % (1 << 20);
            if (qk.need_sync()) qk.sync();
        }
        qk.sync();
    }
};

struct Bench : sc_core::sc_module {
    svp::Clock pl{250};
    std::unique_ptr<svp::ZynqPs> ps;
    std::unique_ptr<svp::Interconnect> ic[2];
    std::unique_ptr<Streamer> m[2];
    sc_core::sc_signal<bool> low{"low"};
    Bench(sc_core::sc_module_name n, const std::vector<std::string>& ports, int masters) : sc_module(n) {
        svp::Ps7Config c;
        c.ddr.read_latency_ns = 0;
        c.slave_ports = ports;
        ps = std::make_unique<svp::ZynqPs>("ps7", c, std::make_unique<NoFrames>(), nullptr);
        for (int n2 = 0; n2 < svp::ZynqPs::kIrqF2P; ++n2) ps->irq_f2p[size_t(n2)].bind(low);
        for (int i = 0; i < masters; ++i) {
            const std::string name = "ic" + std::to_string(i);
            ic[i] = std::make_unique<svp::Interconnect>(name.c_str(), pl, svp::InterconnectTiming{0, 8});
            const int hp = ports[size_t(i)].back() - '0';
            ic[i]->bind(ps->s_axi_hp[size_t(hp)], {"DDR", 0, svp::Ddr::kSize});
            m[i] = std::make_unique<Streamer>(("m" + std::to_string(i)).c_str(), uint64_t(i) << 24, sc_time(2, sc_core::SC_MS));
            ic[i]->attach(m[i]->m_axi, name);
        }
    }
};

Bench* bench = nullptr;
std::vector<std::string> g_ports;
int g_masters = 2;

std::shared_ptr<void> build() {
    tlm::tlm_global_quantum::instance().set(sc_time(1, sc_core::SC_US));
    auto b = std::make_shared<Bench>("bench", g_ports, g_masters);
    bench = b.get();
    return b;
}

// MB/s of each master over the 2 ms, checked within 2 % of the hand figures
std::string run_case(const std::vector<std::string>& ports, int masters, double each, double total) {
    g_ports = ports;
    g_masters = masters;
    return svp::test::in_sim(build, [=](svp::test::Checks& c) {
        sc_core::wait(sc_time(2.2, sc_core::SC_MS));  // both streamers done
        double sum = 0;
        for (int i = 0; i < masters; ++i) {
            const double mb_s = bench->m[i]->bytes / 2e-3 / 1e6;
            sum += mb_s;
            c.check(std::abs(mb_s / each - 1) < 0.02, "master " + std::to_string(i) + ": " + std::to_string(mb_s) +
                                                         " MB/s, want " + std::to_string(each));
        }
        c.check(std::abs(sum / total - 1) < 0.02, "total " + std::to_string(sum) + " MB/s, want " + std::to_string(total));
    });
}

}  // namespace

TEST(Ps7Ddrc, OneHpPortAloneGetsItsDataPath) { EXPECT_EQ(run_case({"S_AXI_HP0"}, 1, 2000, 2000), ""); }

TEST(Ps7Ddrc, Hp0AndHp2ShareOnlyTheDdrBus) {
    const double bus = 4264.0 * 0.9;
    EXPECT_EQ(run_case({"S_AXI_HP0", "S_AXI_HP2"}, 2, bus / 2, bus), "");
}

TEST(Ps7Ddrc, Hp0AndHp1ShareTheirDdrcPort) {
    const double port = 8 * 355.556;
    EXPECT_EQ(run_case({"S_AXI_HP0", "S_AXI_HP1"}, 2, port / 2, port), "");
}
