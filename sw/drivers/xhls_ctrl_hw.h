#pragma once
// The ap_ctrl_hs AXI-Lite block every Vivado HLS IP has (the part each
// generated x<ip>_hw.h repeats): offsets and bits, shared by the firmware
// drivers and the register models (models/hls_ctrl). No SystemC here.
#include <cstdint>

namespace xhls_hw {
constexpr uint32_t ADDR_AP_CTRL = 0x00;  // ap_start W1S/COH, ap_done COR, ap_idle RO, ap_ready COR, auto_restart RW
constexpr uint32_t ADDR_GIE = 0x04;      // bit0 global interrupt enable
constexpr uint32_t ADDR_IER = 0x08;      // bit0 ap_done, bit1 ap_ready
constexpr uint32_t ADDR_ISR = 0x0C;      // bit0 ap_done, bit1 ap_ready: toggle on write
constexpr uint32_t ADDR_ARGS = 0x10;     // first scalar argument; each takes 8 bytes (upper word reserved)
constexpr uint32_t AP_START = 1u << 0, AP_DONE = 1u << 1, AP_IDLE = 1u << 2, AP_READY = 1u << 3,
                   AUTO_RESTART = 1u << 7;
constexpr uint32_t IRQ_DONE = 1u << 0, IRQ_READY = 1u << 1;
constexpr uint32_t SPAN = 0x10000;       // one 64 KiB slot on M_AXI_GP0
}  // namespace xhls_hw
