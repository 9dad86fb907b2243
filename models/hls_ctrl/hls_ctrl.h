#pragma once
// The AXI-Lite control block Vivado HLS generates for `ap_ctrl_hs`, shared
// by every HLS IP (remap_hls, SGM_GreyCost):
//   0x00 CTRL   bit0 ap_start (R/W/COH), bit1 ap_done (R/COR), bit2 ap_idle (R),
//               bit3 ap_ready (R/COR), bit7 auto_restart (R/W)
//   0x04 GIER   bit0 global interrupt enable
//   0x08 IP_IER bit0 ap_done, bit1 ap_ready interrupt enable
//   0x0C IP_ISR bit0 ap_done, bit1 ap_ready status (R/TOW: write 1 toggles)
//   0x10..      32-bit scalar arguments (one word each, next word reserved)
// `interrupt` = GIER & (IP_ISR != 0), as the generated RTL drives it.
#include <cstdint>
#include <string>
#include <vector>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

namespace svp {

struct Reg32 {
    std::string name;
    uint32_t offset;
    uint32_t reset;
    uint32_t value;
};

class HlsCtrl : public sc_core::sc_module {
  public:
    tlm_utils::simple_target_socket<HlsCtrl> s_axi_control;
    sc_core::sc_signal<bool, sc_core::SC_MANY_WRITERS> interrupt, ap_start, ap_done, ap_idle, ap_ready;

    static constexpr uint32_t CTRL = 0x00, GIER = 0x04, IP_IER = 0x08, IP_ISR = 0x0C;
    static constexpr uint32_t kSpan = 0x10000;  // 64 KiB slot on M_AXI_GP0

    HlsCtrl(sc_core::sc_module_name name, const std::vector<std::pair<std::string, uint32_t>>& args);

    // Core side (the IP's SC_THREAD): block until ap_start, then run; finish() ends the run.
    void wait_start();
    void finish();
    uint32_t arg(const std::string& name) const;
    bool idle() const { return idle_; }

  private:
    void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    unsigned transport_dbg(tlm::tlm_generic_payload& gp);
    bool access(tlm::tlm_generic_payload& gp, bool side_effects);
    uint32_t read_ctrl(bool side_effects);
    void write_ctrl(uint32_t v);
    void write_isr(uint32_t v);
    void update_irq();
    Reg32* find(uint32_t offset);

    Reg32 gier_{"GIER", GIER, 0, 0}, ier_{"IP_IER", IP_IER, 0, 0}, isr_{"IP_ISR", IP_ISR, 0, 0};
    std::vector<Reg32> args_;
    bool start_ = false, done_ = false, idle_ = true, ready_ = false, auto_restart_ = false;
    sc_core::sc_event start_event_;
};

}  // namespace svp
