#pragma once
// Facts of the Zynq-7000 PS7 (UG585) that the PS model, the elaboration, the
// estimates and the CPU model share, written once (issue 22 item 6: they were
// written in two or three places each).
#include <cstdint>
#include <string_view>

namespace svp::ps7 {

// The AXI slave ports a PL master reaches DDR through (UG585 ch. 5), in the PS
// module's order: s_axi_hp[0..3], then s_axi_acp.
inline constexpr const char* kSlavePorts[5] = {"S_AXI_HP0", "S_AXI_HP1", "S_AXI_HP2", "S_AXI_HP3", "S_AXI_ACP"};
// Their DDR controller ports (UG585 ch. 10): HP0/HP1 share DDRC port 1 through
// the memory switch, HP2/HP3 port 2; ACP goes with the L2 and the CPUs on port 0.
inline constexpr int kDdrcPortOfSlave[5] = {1, 1, 2, 2, 0};
// Port 3: the central interconnect's (S_AXI_GP*, PS masters such as USB).
inline constexpr int kCentralDdrcPort = 3;

// M_AXI_GP0 and GP1, the PL's register windows (UG585 ch. 4, the address map):
// 1 GiB each from 0x4000_0000 and 0x8000_0000.
inline constexpr uint64_t kGpBase[2] = {0x40000000, 0x80000000};
inline constexpr uint64_t kGpSize = 0x40000000;

// The index of a slave port in kSlavePorts; -1 for any other name.
inline int slave_index(std::string_view port) {
    for (int i = 0; i < 5; ++i)
        if (port == kSlavePorts[i]) return i;
    return -1;
}
// The DDR controller port a slave port's traffic enters by.
inline int ddrc_port(std::string_view port) {
    const int i = slave_index(port);
    return i < 0 ? kCentralDdrcPort : kDdrcPortOfSlave[i];
}
// The M_AXI_GP window (0, 1) an address is in; -1 outside both.
inline int gp_of(uint64_t addr) {
    for (int g = 0; g < 2; ++g)
        if (addr >= kGpBase[g] && addr - kGpBase[g] < kGpSize) return g;
    return -1;
}

}  // namespace svp::ps7
