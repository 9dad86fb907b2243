#include "xhls_ctrl.h"

#include "bsp/bsp.h"

namespace xhls {
using namespace xhls_hw;
void start(uintptr_t b) { Xil_Out32(b + CTRL, (Xil_In32(b + CTRL) & AUTO_RESTART) | AP_START); }
bool is_done(uintptr_t b) { return Xil_In32(b + CTRL) & AP_DONE; }
bool is_idle(uintptr_t b) { return Xil_In32(b + CTRL) & AP_IDLE; }
bool is_ready(uintptr_t b) { return !(Xil_In32(b + CTRL) & AP_START); }
void enable_auto_restart(uintptr_t b, bool on) { Xil_Out32(b + CTRL, on ? AUTO_RESTART : 0); }
void interrupt_global_enable(uintptr_t b, bool on) { Xil_Out32(b + GIE, on ? 1 : 0); }
void interrupt_enable(uintptr_t b, uint32_t mask) { Xil_Out32(b + IER, Xil_In32(b + IER) | mask); }
void interrupt_clear(uintptr_t b, uint32_t mask) { Xil_Out32(b + ISR, mask); }
uint32_t interrupt_status(uintptr_t b) { return Xil_In32(b + ISR); }
}  // namespace xhls
