#include "soc.h"

#include <cstring>
#include "resources.h"
#include "signals.h"
#include "svp/golden/error.h"
#include "svp/golden/sgm.h"

namespace svp {

using sc_core::sc_time;
using sc_core::SC_NS;

namespace {

constexpr uint64_t kGp0Base = 0x40000000, kGp0Size = 0x40000000;
constexpr uint64_t kGicBase = 0xF8F01000;
constexpr uint64_t kSlot = 0x10000;


uint64_t vga_base_of(const PlatformConfig& c) {
    const uint64_t b = uint64_t(c.integer("vga.base"));
    return b ? b : uint64_t(c.integer("sgm.base")) + uint64_t(c.integer("sgm.blocks")) * uint64_t(c.integer("sgm.stride"));
}

std::string hex(uint64_t v) {
    char b[24];
    std::snprintf(b, sizeof b, "0x%08llx", (unsigned long long)v);
    return b;
}

}  // namespace

void check_platform(const PlatformConfig& cfg) {
    sgm_config_of(cfg).validate();
    // M_AXI_GP0 address map: every instance's 64 KiB slot inside GP0, none overlapping.
    struct R {
        std::string name;
        uint64_t base;
    };
    std::vector<R> map;
    for (int i = 0; i < cfg.integer("remap.count"); ++i)
        map.push_back({"remap_hls_" + std::to_string(i), uint64_t(cfg.integer("remap.base") + i * cfg.integer("remap.stride"))});
    for (int k = 0; k < cfg.integer("sgm.blocks"); ++k)
        map.push_back({"SGM_GreyCost_" + std::to_string(k), uint64_t(cfg.integer("sgm.base") + k * cfg.integer("sgm.stride"))});
    map.push_back({"vga_scanout", vga_base_of(cfg)});
    for (size_t i = 0; i < map.size(); ++i) {
        if (map[i].base < kGp0Base || map[i].base + kSlot > kGp0Base + kGp0Size)
            throw Error(map[i].name + " at " + hex(map[i].base) + " is outside M_AXI_GP0 [0x40000000, 0x80000000)");
        if (map[i].base % kSlot) throw Error(map[i].name + " at " + hex(map[i].base) + " is not 64 KiB aligned");
        for (size_t j = 0; j < i; ++j)
            if (map[i].base < map[j].base + kSlot && map[j].base < map[i].base + kSlot)
                throw Error("address map: " + map[i].name + " at " + hex(map[i].base) + " overlaps " + map[j].name +
                            " at " + hex(map[j].base));
    }
    if (cfg.text("camera.mode") == "raw" && cfg.integer("remap.count") != 2)
        throw Error("camera.mode = raw needs remap.count = 2 (set camera.mode=rectified to run without remap)");
    const int irqs = int(cfg.integer("remap.count") + cfg.integer("sgm.blocks"));
    if (cfg.text("firmware.wait") == "irq" && irqs > 16)
        throw Error("firmware.wait = irq needs " + std::to_string(irqs) +
                    " PL-to-PS interrupts but the Zynq has 16 (IRQ_F2P); use firmware.wait=poll");
    const Resources res = estimate_resources(cfg);
    if (!res.feasible) throw Error("the design does not fit the device: " + res.reason);
}

Soc::Soc(sc_core::sc_module_name name, const PlatformConfig& cfg, RunInputs in)
    : sc_module(name), pl_clock(cfg.real("pl.clock_mhz")), ps_clock(cfg.real("ps.cpu_mhz")), cfg_(cfg),
      sgm_cfg_(sgm_config_of(cfg)) {
    const int w = sgm_cfg_.width, h = sgm_cfg_.height;
    tlm::tlm_global_quantum::instance().set(sc_time(cfg.real("sim.quantum_ns"), SC_NS));

    // --- PS: DDR controller with the HP0 and PS ports ---
    DdrTiming dt;
    dt.bus_bits = double(cfg.integer("ddr.bus_bits"));
    dt.mt_per_s = cfg.real("ddr.mt_s");
    dt.read_latency_ns = cfg.real("ddr.read_latency_ns");
    dt.write_latency_ns = cfg.real("ddr.write_latency_ns");
    dt.load_latency_ns = cfg.real("ddr.load_latency_ns");
    dt.burst_efficiency = cfg.real("ddr.burst_efficiency");
    dt.single_efficiency = cfg.real("ddr.single_efficiency");
    ddr = std::make_unique<Ddr>("ddr", dt, std::vector<std::string>{"S_AXI_HP0", "PS"});

    // --- SmartConnect: every PL master into S_AXI_HP0 ---
    InterconnectTiming st;
    st.latency_cycles = cfg.real("smartconnect.latency_cycles");
    st.data_bytes = double(cfg.integer("hp0.data_bits")) / 8.0;
    smartconnect = std::make_unique<Interconnect>("smartconnect", pl_clock, st);
    smartconnect->map({"DDR", 0, Ddr::kSize, 0});
    smartconnect->m_axi.bind(*ddr->ports[0]);

    // --- PS interconnect: CPU and capture to DDR, GP0, PS peripherals ---
    InterconnectTiming pt;
    pt.latency_cycles = 0;  // the CPU model charges the published end-to-end figures
    pt.data_bytes = 8;
    ps_bus = std::make_unique<Interconnect>("ps_bus", ps_clock, pt);
    gp0 = std::make_unique<Interconnect>("m_axi_gp0", pl_clock, InterconnectTiming{0, 4});
    gic = std::make_unique<Gic>("gic");
    ps_bus->map({"DDR", 0, Ddr::kSize, 0});
    ps_bus->map({"M_AXI_GP0", kGp0Base, kGp0Size, 1, false});
    ps_bus->map({"camera", uint64_t(cfg.integer("camera.base")), 0x1000, 2});
    ps_bus->map({"gic", kGicBase, 0x1000, 3});
    ps_bus->m_axi.bind(*ddr->ports[1]);
    ps_bus->m_axi.bind(gp0->s_axi);

    // --- camera ---
    camera = std::make_unique<Camera>("camera", std::move(in.source), cfg.real("camera.fps"), &provenance,
                                      cfg.real("camera.usb_mb_s"));
    ps_bus->m_axi.bind(camera->s_axi);
    ps_bus->m_axi.bind(gic->s_axi);
    camera->m_axi.bind(ps_bus->s_axi);
    ps_bus->name_master(0, "camera");
    gic->connect(kIrqUsb0, camera->irq);

    // --- PL: remaps, SGM blocks, VGA, each a GP0 slot and a SmartConnect master ---
    int port = 0, master = 0, irq_line = 0;
    const bool irqs = cfg.text("firmware.wait") == "irq";
    auto attach = [&](const std::string& n, uint64_t base, tlm::tlm_target_socket<>& target,
                      tlm::tlm_initiator_socket<>& initiator, sc_core::sc_signal_in_if<bool>* irq) {
        gp0->map({n, base, kSlot, port++});
        gp0->m_axi.bind(target);
        initiator.bind(smartconnect->s_axi);
        smartconnect->name_master(master++, n);
        int id = -1;
        if (irq && irqs) {
            id = kIrqF2P(irq_line++);
            gic->connect(id, *irq);
        }
        return id;
    };
    RemapTiming rt;
    rt.cycles_per_pixel = cfg.real("remap.cycles_per_pixel");
    for (int i = 0; i < cfg.integer("remap.count"); ++i) {
        const std::string n = "remap_hls_" + std::to_string(i);
        remaps.push_back(std::make_unique<RemapHls>(n.c_str(), w, h, rt, pl_clock, &provenance));
        const uint64_t base = uint64_t(cfg.integer("remap.base") + i * cfg.integer("remap.stride"));
        xpar_.remap_base.push_back(base);
        xpar_.remap_irq.push_back(attach(n, base, remaps.back()->ctrl.s_axi_control, remaps.back()->m_axi,
                                         &remaps.back()->ctrl.interrupt));
    }
    SgmTiming sgt;
    sgt.pipeline_depth = cfg.real("sgm.pipeline_depth");
    sgt.pixel_overhead = cfg.real("sgm.pixel_overhead");
    for (int k = 0; k < sgm_cfg_.blocks; ++k) {
        const std::string n = "SGM_GreyCost_" + std::to_string(k);
        sgms.push_back(std::make_unique<SgmBlock>(n.c_str(), k, sgm_cfg_, sgt, pl_clock, &provenance));
        const uint64_t base = uint64_t(cfg.integer("sgm.base") + k * cfg.integer("sgm.stride"));
        xpar_.sgm_base.push_back(base);
        xpar_.sgm_irq.push_back(attach(n, base, sgms.back()->ctrl.s_axi_control, sgms.back()->m_axi,
                                       &sgms.back()->ctrl.interrupt));
        sgms.back()->on_done = [this](int blk, uint64_t out, uint64_t run) {
            const RowRange rows = section_rows(sgm_cfg_.height, sgm_cfg_.blocks, blk);
            while (frames_.size() <= run) frames_.push_back({sc_core::SC_ZERO_TIME, {}});
            Pending& p = pending_[run];
            if (p.image.empty()) p.image = cv::Mat(sgm_cfg_.height, sgm_cfg_.width, CV_8UC1, cv::Scalar(0));
            DisparityFrame& f = frames_[run];
            const size_t n = size_t(rows.size()) * sgm_cfg_.width;
            if (out + n <= Ddr::kSize) std::memcpy(p.image.ptr<uint8_t>(rows.begin), ddr->data() + out, n);
            f.done = std::max(f.done, sc_core::sc_time_stamp());
            if (blk == 0) f.tag = provenance.lookup(out, n);
            if (++p.blocks_done == sgm_cfg_.blocks) complete(run);
        };
    }
    VgaTiming vt;
    vga_base_ = vga_base_of(cfg);
    vga = std::make_unique<VgaScanout>("vga_scanout", vt, &provenance, cfg.flag("vga.trace_lines"));
    attach("vga_scanout", vga_base_, vga->s_axi_control, vga->m_axi, nullptr);

    // --- CPU and firmware ---
    CpuTiming ct;
    ct.gp_read_ns = cfg.real("ps.gp_read_ns");
    ct.gp_write_ns = cfg.real("ps.gp_write_ns");
    cpu = std::make_unique<ArmCpu>("cpu", ps_clock, ct);
    cpu->irq.bind(gic->nirq);
    cpu->m_axi.bind(ps_bus->s_axi);
    ps_bus->name_master(1, "cpu");

    xpar_.vga_base = vga_base_;
    xpar_.camera_base = uint64_t(cfg.integer("camera.base"));
    xpar_.camera_irq = kIrqUsb0;
    xpar_.width = w;
    xpar_.height = h;
    app_.frames = int(cfg.integer("firmware.frames"));
    app_.double_buffer = cfg.text("firmware.buffering") == "double";
    app_.use_irq = irqs;
    app_.poll_us = unsigned(cfg.integer("firmware.poll_us"));
    app_.rectify = cfg.text("camera.mode") == "raw";
    app_.buffer_base = uint32_t(cfg.integer("firmware.buffer_base"));
    app_.vga_colour = cfg.flag("vga.colour");
    app_.vga_gain = uint32_t(cfg.integer("vga.gain"));
    if (buffer_layout(xpar_, app_).end > Ddr::kSize)
        throw Error("firmware.buffer_base = " + hex(app_.buffer_base) + " leaves too little DDR for the buffers");
    if (app_.rectify) {
        if (!in.have_maps) throw Error("camera.mode = raw needs rectification maps (--calib)");
        auto bytes = [](const FixedMap& m) {
            const std::vector<uint32_t> words = map_to_ddr(m);
            std::vector<uint8_t> b(words.size() * 4);
            std::memcpy(b.data(), words.data(), b.size());
            return b;
        };
        cpu->add_file(app_.left_map_file, bytes(in.left_map));
        cpu->add_file(app_.right_map_file, bytes(in.right_map));
    }
    const XParameters xp = xpar_;
    const AppConfig ac = app_;
    cpu->set_firmware([xp, ac] { return stereo_app(xp, ac); });
}

Soc::~Soc() = default;

void Soc::complete(uint64_t run) {
    // frames complete in order (each block runs its frames in order), so every
    // earlier open frame is flushed first
    while (!pending_.empty() && pending_.begin()->first <= run) {
        auto it = pending_.begin();
        if (on_frame) on_frame(size_t(it->first), it->second.image);
        pending_.erase(it);
    }
}

void Soc::flush_frames() {
    if (!pending_.empty()) complete(pending_.rbegin()->first);
}

void Soc::simulate(const sc_time& limit) {
    sc_core::sc_spawn(
        [this] {
            sc_core::wait(cpu->finished_event());
            // let the scanout start showing the last frame (latency ends there)
            const VgaTiming vt;
            sc_core::wait(sc_time(2.0 * vt.h_total() * vt.v_total() / vt.pixel_mhz, sc_core::SC_US));
            sc_core::sc_stop();
        },
        "stopper");
    // the kernel's own "stopped by user" info would land in --json output
    sc_core::sc_report_handler::set_actions("/OSCI/SystemC", sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
    // In steps of simulated time, so a stop signal (SIGINT/SIGTERM) is seen
    // within ~a millisecond of wall time; stepping changes no event order.
    const sc_time step(1, sc_core::SC_MS);
    while (sc_core::sc_get_status() != sc_core::SC_STOPPED && sc_core::sc_time_stamp() < limit &&
           (sc_core::sc_time_stamp() == sc_core::SC_ZERO_TIME || sc_core::sc_pending_activity())) {
        const sc_time left = limit - sc_core::sc_time_stamp();
        sc_core::sc_start(left < step ? left : step);
        throw_if_stopped();
    }
    flush_frames();
}

}  // namespace svp
