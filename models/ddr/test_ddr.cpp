// DDR pricing by access pattern, the load latency, and out-of-range errors.
#include <gtest/gtest.h>
#include <tlm_utils/simple_initiator_socket.h>
#include "ddr/ddr.h"
#include "svp/vp/axi.h"
#include "tests/sim_harness.h"

namespace {

struct Bench : sc_core::sc_module {
    svp::Ddr ddr;
    tlm_utils::simple_initiator_socket<Bench> m{"m"};
    Bench(sc_core::sc_module_name n, const svp::DdrTiming& t) : sc_module(n), ddr("ddr", t, {"port"}) {
        m.bind(*ddr.ports[0]);
    }
};
Bench* bench = nullptr;
svp::DdrTiming timing;

std::shared_ptr<void> build() {
    auto b = std::make_shared<Bench>("bench", timing);
    bench = b.get();
    return b;
}

double us(const sc_core::sc_time& t) { return t.to_seconds() * 1e6; }

}  // namespace

TEST(Ddr, BurstAndSingleBeatPricing) {
    timing = svp::DdrTiming{};  // 32 bit, 1066 MT/s: 4264 MB/s; 0.9 / 0.75; 200 ns
    const std::string f = svp::test::in_sim(build, [](svp::test::Checks& c) {
        std::vector<uint8_t> buf(65536);
        sc_core::sc_time d = sc_core::SC_ZERO_TIME;
        svp::axi_transport(bench->m, "t", tlm::TLM_READ_COMMAND, 0x100000, buf.data(), 65536, d);
        const double burst = 0.2 + 65536 / (4264e6 * 0.9) * 1e6;  // latency + data at 90 %
        c.check(std::abs(us(d) - burst) < 0.01, "64 KiB burst: " + std::to_string(us(d)) + " us, want " + std::to_string(burst));
        sc_core::wait(d);
        d = sc_core::SC_ZERO_TIME;
        svp::axi_transport(bench->m, "t", tlm::TLM_READ_COMMAND, 0x200000, buf.data(), 100, d, svp::AxiPattern::dependent, 100, 1);
        const double one = 32 / (4264e6 * 0.75) * 1e6;  // each single access costs a BL8 burst
        c.check(std::abs(us(d) - 100 * (0.2 + one)) < 0.01, "100 dependent beats: " + std::to_string(us(d)) + " us");
        sc_core::wait(d);
        d = sc_core::SC_ZERO_TIME;
        svp::axi_transport(bench->m, "t", tlm::TLM_WRITE_COMMAND, 0x300000, buf.data(), 100, d, svp::AxiPattern::posted, 100, 1);
        c.check(d == sc_core::SC_ZERO_TIME, "posted writes on an idle bus cost the master nothing");
    });
    EXPECT_EQ(f, "");
}

TEST(Ddr, LoadLatencyAndDataRoundTrip) {
    timing = svp::DdrTiming{};
    timing.load_latency_ns = 650;
    const std::string f = svp::test::in_sim(build, [](svp::test::Checks& c) {
        uint32_t w = 0xCAFEF00D, r = 0;
        sc_core::sc_time d = sc_core::SC_ZERO_TIME;
        svp::axi_transport(bench->m, "t", tlm::TLM_WRITE_COMMAND, 0x1000, &w, 4, d);
        d = sc_core::SC_ZERO_TIME;
        svp::axi_transport(bench->m, "t", tlm::TLM_READ_COMMAND, 0x1000, &r, 4, d);
        c.check(r == w, "data written is read back");
        c.check(us(d) > 0.85, "read latency includes the CPU-load term: " + std::to_string(us(d)));
    });
    EXPECT_EQ(f, "");
}

TEST(Ddr, OutOfRangeIsAnErrorNamingInitiatorAndAddress) {
    timing = svp::DdrTiming{};
    const std::string f = svp::test::in_sim(build, [](svp::test::Checks& c) {
        uint32_t v = 0;
        sc_core::sc_time d = sc_core::SC_ZERO_TIME;
        try {
            svp::axi_transport(bench->m, "initiator_x", tlm::TLM_READ_COMMAND, svp::Ddr::kSize - 2, &v, 4, d);
            c.check(false, "no error raised");
        } catch (const sc_core::sc_report& e) {
            const std::string m = e.get_msg();
            c.check(m.find("initiator_x") != std::string::npos && m.find("0x1ffffffe") != std::string::npos &&
                        m.find("DECERR") != std::string::npos,
                    "message names initiator, address and response: " + m);
        }
    });
    EXPECT_EQ(f, "");
}
