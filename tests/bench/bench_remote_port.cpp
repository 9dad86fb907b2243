// The remote CPU port's cost in wall time (issue 20: <= 5 us a register
// access round trip): the C++ client (models/cpu/remote_port_client.h)
// against a real `stereo-vp run --remote-port` child, a small platform (the
// round trip does not depend on the image size). `make bench` runs it; the
// Python client and a whole PYNQ script are timed by bench_pynq.py.
#include <benchmark/benchmark.h>

#include "cpu/remote_port_client.h"

namespace {

// SGM_GreyCost_0 runs for ever (auto-restart, on a zero frame) while the
// benchmarks access registers, as a PYNQ poll loop does while blocks compute
// (and an idle SoC read over and over would be refused as a stall).
svp::remote_port::Client& client() {
    static svp::remote_port::Client c(SVP_EXE, {"--quiet", "--set", "image.width=160", "--set", "image.height=120",
                                                "--set", "sgm.disparities=32", "--set", "sgm.blocks=1"});
    static const bool started = [] {
        c.write32(0x43C20010, 0x18000000);
        c.write32(0x43C20018, 0x18000000);
        c.write32(0x43C20020, 0x18100000);
        c.write32(0x43C20000, 0x81);  // ap_start + auto_restart
        return true;
    }();
    (void)started;
    return c;
}

// a register read of SGM_GreyCost_0's inL over M_AXI_GP0 (210 ns of simulated time each)
void BM_RemotePortRead32(benchmark::State& state) {
    auto& c = client();
    for (auto _ : state) benchmark::DoNotOptimize(c.read32(0x43C20010));
}
BENCHMARK(BM_RemotePortRead32);

void BM_RemotePortWrite32(benchmark::State& state) {
    auto& c = client();
    uint32_t v = 0;
    for (auto _ : state) c.write32(0x43C20030, v += 64);  // (an unused offset: the block's inL stays)
}
BENCHMARK(BM_RemotePortWrite32);

}  // namespace

BENCHMARK_MAIN();
