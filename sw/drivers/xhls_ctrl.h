#pragma once
// The ap_ctrl_hs part every Vivado HLS driver repeats (xremap_hls.c,
// xsgm_greycost.c): one implementation over the control base address.
#include <cstdint>
#include "xhls_ctrl_hw.h"

namespace xhls {
constexpr uint32_t CTRL = xhls_hw::ADDR_AP_CTRL, GIE = xhls_hw::ADDR_GIE, IER = xhls_hw::ADDR_IER, ISR = xhls_hw::ADDR_ISR;
void start(uintptr_t base);
bool is_done(uintptr_t base);   // reads CTRL: clears ap_done
bool is_idle(uintptr_t base);
bool is_ready(uintptr_t base);
void enable_auto_restart(uintptr_t base, bool on);
void interrupt_global_enable(uintptr_t base, bool on);
void interrupt_enable(uintptr_t base, uint32_t mask);
void interrupt_clear(uintptr_t base, uint32_t mask);  // IP_ISR is toggle-on-write
uint32_t interrupt_status(uintptr_t base);
}  // namespace xhls
