#pragma once
// The AXI-Lite control block Vivado HLS generates for `ap_ctrl_hs`, shared
// by every HLS IP (remap_hls, SGM_GreyCost); offsets and bits in
// sw/drivers/xhls_ctrl_hw.h, which the drivers include too:
//   0x00 CTRL   bit0 ap_start (W1S, cleared at ap_done unless auto_restart),
//               bit1 ap_done (COR), bit2 ap_idle (RO), bit3 ap_ready (COR),
//               bit7 auto_restart (RW)
//   0x04 GIER   bit0 global interrupt enable (RW)
//   0x08 IP_IER bit0 ap_done, bit1 ap_ready interrupt enable (RW)
//   0x0C IP_ISR bit0 ap_done, bit1 ap_ready status (TOW: write 1 toggles)
//   0x10..      32-bit scalar arguments (RW, one word each, next word reserved)
// `interrupt` = GIER & (IP_ISR != 0), as the generated RTL drives it.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>
#include "drivers/xhls_ctrl_hw.h"
#include "svp/vp/regbank.h"

namespace svp {

class HlsCtrl : public sc_core::sc_module {
  public:
    RegisterBank::Socket s_axi_control;  // answered by bank_ (RegisterBank::serve)
    sc_core::sc_signal<bool, sc_core::SC_MANY_WRITERS> interrupt, ap_start, ap_done, ap_idle, ap_ready;

    static constexpr uint32_t CTRL = xhls_hw::ADDR_AP_CTRL, GIER = xhls_hw::ADDR_GIE, IP_IER = xhls_hw::ADDR_IER,
                              IP_ISR = xhls_hw::ADDR_ISR;
    static constexpr uint32_t kSpan = xhls_hw::SPAN;

    HlsCtrl(sc_core::sc_module_name name, const std::vector<std::pair<std::string, uint32_t>>& args);

    // Core side (the IP's SC_THREAD): block until ap_start, then run; finish() ends the run.
    void wait_start();
    void finish();
    uint32_t arg(const std::string& name) const;
    bool idle() const { return ctrl_.bit(2); }
    const RegisterBank& registers() const { return bank_; }

  private:
    void update_irq();

    RegisterBank bank_;
    Register ctrl_, gier_, ier_, isr_;
    std::vector<std::unique_ptr<Register>> args_;
    sc_core::sc_event start_event_;
};

}  // namespace svp
