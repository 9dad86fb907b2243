#include "xhls_ctrl.h"

#include "bsp/bsp.h"

namespace xhls {
void start(uintptr_t b) { Xil_Out32(b + CTRL, (Xil_In32(b + CTRL) & 0x80) | 0x01); }
bool is_done(uintptr_t b) { return (Xil_In32(b + CTRL) >> 1) & 1; }
bool is_idle(uintptr_t b) { return (Xil_In32(b + CTRL) >> 2) & 1; }
bool is_ready(uintptr_t b) { return !(Xil_In32(b + CTRL) & 1); }
void enable_auto_restart(uintptr_t b, bool on) { Xil_Out32(b + CTRL, on ? 0x80 : 0); }
void interrupt_global_enable(uintptr_t b, bool on) { Xil_Out32(b + GIE, on ? 1 : 0); }
void interrupt_enable(uintptr_t b, uint32_t mask) { Xil_Out32(b + IER, Xil_In32(b + IER) | mask); }
void interrupt_clear(uintptr_t b, uint32_t mask) { Xil_Out32(b + ISR, mask); }
uint32_t interrupt_status(uintptr_t b) { return Xil_In32(b + ISR); }
}  // namespace xhls
