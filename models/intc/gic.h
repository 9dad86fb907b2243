#pragma once
// Interrupt controller: the part of the Zynq GIC (PL390) the firmware uses.
// Level-sensitive inputs by interrupt ID (IRQ_F2P[0..7] = IDs 61..68,
// IRQ_F2P[8..15] = 84..91; USB0 = 53). Distributor registers (word per 32
// IDs; offsets in sw/drivers/xscugic_hw.h, shared with the BSP):
//   0x100 ICDISER set-enable (W1S), 0x180 ICDICER clear-enable (reads the
//   enables, write 1 clears), 0x200 ICDISPR pending (RO)
// `nirq` is the CPU's interrupt line: high while an enabled input is high.
#include <cstdint>
#include <memory>
#include <vector>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>
#include "drivers/xscugic_hw.h"
#include "svp/vp/regbank.h"

namespace svp {

constexpr int kIrqF2P(int n) { return xscugic_hw::irq_f2p(n); }
constexpr int kIrqUsb0 = xscugic_hw::USB0_INTR;

class Gic : public sc_core::sc_module {
  public:
    static constexpr int kIds = xscugic_hw::MAX_IDS;
    RegisterBank::Socket s_axi;  // answered by bank_ (RegisterBank::serve)
    sc_core::sc_signal<bool> nirq;  // to the CPU

    explicit Gic(sc_core::sc_module_name name);
    // Connects a level interrupt line to an ID (before simulation): a signal,
    // or a port (the PS7's IRQ_F2P inputs, bound by the PL).
    void connect(int id, sc_core::sc_signal_in_if<bool>& line);
    void connect(int id, sc_core::sc_in<bool>& port);
    bool pending_enabled() const;

  private:
    void update();

    std::vector<std::pair<int, sc_core::sc_signal_in_if<bool>*>> lines_;
    std::vector<std::pair<int, sc_core::sc_in<bool>*>> ports_;
    uint32_t pending_[kIds / 32] = {0, 0, 0};
    RegisterBank bank_;
    std::vector<std::unique_ptr<Register>> set_enable_, clear_enable_, pending_reg_;
    sc_core::sc_event changed_;
};

}  // namespace svp
