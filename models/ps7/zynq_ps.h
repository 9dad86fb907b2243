#pragma once
// The Zynq-7000 processing system as one module whose ports are the PS7's
// (the names of libsystemctlm-soc's xilinx_zynq): M_AXI_GP0/1 towards the
// PL's register slaves, S_AXI_HP0..3 and S_AXI_ACP from the PL's masters,
// IRQ_F2P[16] from the PL's interrupts. Inside: the Cortex-A9 running the
// firmware, its L2 path, the GIC, the DDR controller and memory, the central
// interconnect and the capture device (USB0).
//
//   cpu --> l2 --(DDR)--> ddrc port 0 (L2)
//           l2 --(rest)--> central --(DDR)--> ddrc port 3 (central)
//   camera ------------> central --> camera regs, GIC, M_AXI_GP0/1
//   s_axi_hp0/1 --> ddrc port 1, s_axi_hp2/3 --> port 2, s_axi_acp --> port 0
#include <array>
#include <memory>
#include <string>
#include <vector>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>
#include "camera/camera.h"
#include "cpu/arm_cpu.h"
#include "ddr/ddr.h"
#include "intc/gic.h"
#include "interconnect/interconnect.h"
#include "svp/vp/clock.h"
#include "svp/vp/tlm_check.h"

namespace svp {

struct Ps7Config {
    CpuTiming cpu;
    DdrTiming ddr;
    CameraParams camera;
    std::vector<std::string> slave_ports;  // the S_AXI_* ports the design uses (each gets a DDR interface)
    bool gp_enable[2] = {true, false};
    std::string ddr_backing;  // host file the DDR storage is shared from (the remote CPU port); empty = private
};

class ZynqPs : public sc_core::sc_module {
  public:
    static constexpr int kIrqF2P = 16;
    // (the M_AXI_GP windows: ps7::kGpBase, ps7::kGpSize in ps7/ps7_facts.h)

    // --- the PS7's ports ---
    sc_core::sc_vector<tlm_utils::simple_initiator_socket_tagged_optional<ZynqPs>> m_axi_gp;
    sc_core::sc_vector<tlm_utils::simple_target_socket_tagged_optional<ZynqPs>> s_axi_hp;
    tlm_utils::simple_target_socket_tagged_optional<ZynqPs> s_axi_acp;
    sc_core::sc_vector<sc_core::sc_in<bool>> irq_f2p;

    ZynqPs(sc_core::sc_module_name name, const Ps7Config& cfg, std::unique_ptr<FrameSource> frames,
           Provenance* provenance);
    ~ZynqPs() override;

    Clock ps_clock;
    std::unique_ptr<Ddr> ddr;
    std::unique_ptr<Interconnect> l2, central;
    std::unique_ptr<Gic> gic;
    std::unique_ptr<ArmCpu> cpu;
    std::unique_ptr<Camera> camera;

    // DDR interface index of a slave port (-1: not in use)
    int ddr_interface(const std::string& slave_port) const;

  private:
    // the PS7 ports are forwarders: a transaction crosses them unchanged
    void hp_b_transport(int port, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    unsigned hp_transport_dbg(int port, tlm::tlm_generic_payload& gp);
    void gp_b_transport(int port, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    unsigned gp_transport_dbg(int port, tlm::tlm_generic_payload& gp);

    std::vector<std::string> slave_ports_;
    // S_AXI_HP0..3, ACP (index 4) -> DDR interface sockets
    std::array<std::unique_ptr<tlm_utils::simple_initiator_socket_tagged<ZynqPs>>, 5> to_ddr_;
    // central interconnect -> M_AXI_GP0/1
    std::array<std::unique_ptr<tlm_utils::simple_target_socket_tagged<ZynqPs>>, 2> gp_in_;
};

}  // namespace svp
