#pragma once
// The part of the Zynq GIC (PL390) distributor the firmware uses, with the
// Xilinx standalone driver's names (xscugic_hw.h). Driver and model share it.
#include <cstdint>

namespace xscugic_hw {
constexpr uint32_t DIST_BASEADDR = 0xF8F01000;
constexpr uint32_t ENABLE_SET_OFFSET = 0x100;   // ICDISER: one bit per ID, write 1 to enable
constexpr uint32_t DISABLE_OFFSET = 0x180;      // ICDICER: write 1 to disable
constexpr uint32_t PENDING_SET_OFFSET = 0x200;  // ICDISPR: pending (RO in the model)
constexpr int MAX_IDS = 96;                     // IDs 0..95 (IRQ_F2P up to 91)
constexpr uint32_t SPAN = 0x1000;
// IRQ_F2P[0..7] = IDs 61..68, IRQ_F2P[8..15] = 84..91 (UG585 table 7-4); USB0 = 53.
constexpr int irq_f2p(int n) { return n < 8 ? 61 + n : 84 + (n - 8); }
constexpr int USB0_INTR = 53;
}  // namespace xscugic_hw
