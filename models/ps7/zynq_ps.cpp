#include "ps7/zynq_ps.h"
#include "ps7/ps7_facts.h"

#include <algorithm>
#include "drivers/camera_hw.h"
#include "drivers/xscugic_hw.h"

namespace svp {

namespace {
using ps7::kSlavePorts;
using ps7::kDdrcPortOfSlave;
}  // namespace

ZynqPs::ZynqPs(sc_core::sc_module_name name, const Ps7Config& cfg, std::unique_ptr<FrameSource> frames,
               Provenance* provenance)
    : sc_module(name),
      m_axi_gp("m_axi_gp", 2),
      s_axi_hp("s_axi_hp", 4),
      s_axi_acp("s_axi_acp"),
      irq_f2p("irq_f2p", kIrqF2P),
      ps_clock(cfg.cpu.cpu_mhz),
      slave_ports_(cfg.slave_ports) {
    // --- DDR controller: one interface per used S_AXI port, the L2 path, the central interconnect ---
    std::vector<std::string> names;
    std::vector<int> ddrc;
    for (int i = 0; i < 5; ++i)
        if (ddr_interface(kSlavePorts[i]) >= 0) {
            names.push_back(kSlavePorts[i]);
            ddrc.push_back(kDdrcPortOfSlave[i]);
        }
    names.push_back("L2");
    ddrc.push_back(0);
    names.push_back("central");
    ddrc.push_back(3);
    ddr = std::make_unique<Ddr>("ddr", cfg.ddr, names, 0, ddrc, cfg.ddr_backing);

    for (int i = 0; i < 4; ++i) {
        s_axi_hp[size_t(i)].register_b_transport(this, &ZynqPs::hp_b_transport, i);
        s_axi_hp[size_t(i)].register_transport_dbg(this, &ZynqPs::hp_transport_dbg, i);
    }
    s_axi_acp.register_b_transport(this, &ZynqPs::hp_b_transport, 4);
    s_axi_acp.register_transport_dbg(this, &ZynqPs::hp_transport_dbg, 4);
    for (int i = 0; i < 5; ++i) {
        const int k = ddr_interface(kSlavePorts[i]);
        if (k < 0) continue;
        to_ddr_[size_t(i)] = std::make_unique<tlm_utils::simple_initiator_socket_tagged<ZynqPs>>(
            (std::string("to_ddr_") + kSlavePorts[i]).c_str());
        to_ddr_[size_t(i)]->bind(*ddr->ports[size_t(k)]);
    }

    // --- L2 path and central interconnect (PS clock; the CPU model charges the
    // published end-to-end register figures, so no latency here) ---
    const InterconnectTiming pt{0, 8};
    l2 = std::make_unique<Interconnect>("l2", ps_clock, pt);
    central = std::make_unique<Interconnect>("central", ps_clock, pt);
    l2->bind(*ddr->ports[names.size() - 2], {"DDR", 0, Ddr::kSize});
    l2->bind(central->s_axi, {"central", 0x40000000, 0xC0000000, 0, false});

    gic = std::make_unique<Gic>("gic");
    camera = std::make_unique<Camera>("camera", std::move(frames), cfg.camera.fps, provenance, cfg.camera.usb_mb_s);
    central->bind(*ddr->ports[names.size() - 1], {"DDR", 0, Ddr::kSize});
    for (int g = 0; g < 2; ++g) {
        if (!cfg.gp_enable[g]) continue;
        gp_in_[size_t(g)] = std::make_unique<tlm_utils::simple_target_socket_tagged<ZynqPs>>(
            (std::string("gp_in") + char('0' + g)).c_str());
        gp_in_[size_t(g)]->register_b_transport(this, &ZynqPs::gp_b_transport, g);
        gp_in_[size_t(g)]->register_transport_dbg(this, &ZynqPs::gp_transport_dbg, g);
        central->bind(*gp_in_[size_t(g)], {g ? "M_AXI_GP1" : "M_AXI_GP0", ps7::kGpBase[g], ps7::kGpSize, 0, false});
    }
    central->bind(camera->s_axi, {"camera", cfg.camera.base, camera_hw::SPAN});
    central->bind(gic->s_axi, {"gic", xscugic_hw::DIST_BASEADDR, xscugic_hw::SPAN});
    central->attach(camera->m_axi, "camera");
    gic->connect(kIrqUsb0, camera->irq);
    for (int n = 0; n < kIrqF2P; ++n) gic->connect(xscugic_hw::irq_f2p(n), irq_f2p[size_t(n)]);

    cpu = std::make_unique<ArmCpu>("cpu", ps_clock, cfg.cpu);
    cpu->irq.bind(gic->nirq);
    l2->attach(cpu->m_axi, "cpu");
}

ZynqPs::~ZynqPs() = default;

int ZynqPs::ddr_interface(const std::string& p) const {
    int k = 0;
    for (int i = 0; i < 5; ++i) {
        const bool used = std::find(slave_ports_.begin(), slave_ports_.end(), kSlavePorts[i]) != slave_ports_.end();
        if (used && p == kSlavePorts[i]) return k;
        k += used;
    }
    return -1;
}

void ZynqPs::hp_b_transport(int port, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
    if (!to_ddr_[size_t(port)]) {  // a port the design does not enable
        gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
        return;
    }
    fw_b_transport(*to_ddr_[size_t(port)], gp, delay);
}

unsigned ZynqPs::hp_transport_dbg(int port, tlm::tlm_generic_payload& gp) {
    if (!to_ddr_[size_t(port)]) return 0;
    return fw_transport_dbg(*to_ddr_[size_t(port)], gp);
}

void ZynqPs::gp_b_transport(int port, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
    if (m_axi_gp[size_t(port)].size() == 0) {  // nothing on the PL side of this port
        gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
        return;
    }
    fw_b_transport(m_axi_gp[size_t(port)], gp, delay);
}

unsigned ZynqPs::gp_transport_dbg(int port, tlm::tlm_generic_payload& gp) {
    if (m_axi_gp[size_t(port)].size() == 0) return 0;
    return fw_transport_dbg(m_axi_gp[size_t(port)], gp);
}

}  // namespace svp
