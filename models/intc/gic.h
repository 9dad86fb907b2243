#pragma once
// Interrupt controller: the part of the Zynq GIC (PL390) the firmware uses.
// Level-sensitive inputs by interrupt ID (IRQ_F2P[0..7] = IDs 61..68,
// IRQ_F2P[8..15] = 84..91; USB0 = 53). Distributor registers (word per 32 IDs):
//   0x100 ICDISER set-enable, 0x180 ICDICER clear-enable, 0x200 ICDISPR pending (RO)
// `irq_event` fires when an enabled input is high (the CPU's nIRQ / WFI wake).
#include <cstdint>
#include <vector>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

namespace svp {

constexpr int kIrqF2P(int n) { return n < 8 ? 61 + n : 84 + (n - 8); }
constexpr int kIrqUsb0 = 53;

class Gic : public sc_core::sc_module {
  public:
    static constexpr int kIds = 96;
    tlm_utils::simple_target_socket<Gic> s_axi;
    sc_core::sc_event irq_event;

    explicit Gic(sc_core::sc_module_name name);
    // Connects a level interrupt line to an ID (before simulation).
    void connect(int id, sc_core::sc_signal_in_if<bool>& line);
    bool pending_enabled() const;
    const sc_core::sc_event& wake() const { return irq_event; }

  private:
    void update();
    void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    unsigned transport_dbg(tlm::tlm_generic_payload& gp);
    bool access(tlm::tlm_generic_payload& gp, bool side_effects);

    std::vector<std::pair<int, sc_core::sc_signal_in_if<bool>*>> lines_;
    uint32_t enable_[3] = {0, 0, 0};
    uint32_t pending_[3] = {0, 0, 0};
    sc_core::sc_event changed_;
};

}  // namespace svp
