#include "elab/soc.h"

#include <algorithm>
#include <cstring>
#include "elab/ip_kind.h"
#include "elab/resources.h"
#include "util/signals.h"
#include "svp/golden/error.h"
#include "svp/golden/disparity.h"
#include "svp/golden/params.h"  // param::hex
#include "ps7/ps7_facts.h"

namespace svp {

using sc_core::sc_time;
using sc_core::SC_NS;

namespace {

constexpr uint64_t kSlot = 0x10000;


// The PS7 ports and interrupt lines a device has (platform/devices/*.yml).
std::vector<std::string> device_ports(const Device& d) {
    if (!d.ps7_ports.empty()) return d.ps7_ports;
    return {std::begin(ps7::kSlavePorts), std::end(ps7::kSlavePorts)};
}

}  // namespace

namespace {
std::vector<IpInstance> place(const Platform& p, const Device& dev) {
    return place_instances(p.topo, p.sgm.height, p.firmware.use_irq, dev.irq_f2p ? dev.irq_f2p : 16, device_ports(dev),
                           p.board.device);
}
}  // namespace

std::vector<IpInstance> instances_of(const Platform& p) { return place(p, load_device(p.board.device)); }

Design elaborate_unchecked(const PlatformConfig& cfg) {
    Design d;
    d.cfg = cfg;
    d.platform = cfg.platform();  // (the one Platform of the run: PlatformConfig::platforms_made())
    const Platform& p = d.platform;
    d.device = load_device(p.board.device);
    try {
        p.sgm.validate();
        if (p.camera.raw && p.topo.count_of("rectifier") == 0) {
            const IpKind* r = find_ip_kind_by_role("rectifier");
            throw Error("camera.mode = raw needs " + count_key(*r) + " >= 2 (set camera.mode=rectified to run without " + r->prefix + ")");
        }
        d.instances = place(p, d.device);
    } catch (const Error& e) {
        d.error = e.what();
    }
    // The estimate counts instances, not interrupt lines: when the checks
    // refused the design, it is made from the placement without the interrupt
    // check (a design may be estimated before it is known whether its firmware
    // polls); a design that cannot be placed at all has none (its first refusal).
    std::vector<IpInstance> placed = d.instances;
    if (!d.error.empty()) {
        Platform unchecked = p;
        unchecked.firmware.use_irq = false;
        try {
            placed = place(unchecked, d.device);
        } catch (const Error&) {
            throw Error(d.error);
        }
    }
    d.resources = estimate_resources(p, d.device, placed);
    return d;
}

Design elaborate(const PlatformConfig& cfg) {
    Design d = elaborate_unchecked(cfg);
    if (!d.error.empty()) throw Error(d.error);
    return d;
}

void check_capacity(const Design& d) {
    if (!d.resources.feasible) throw Error("the design does not fit the device: " + d.resources.reason);
}

void check_platform(const PlatformConfig& cfg) { check_capacity(elaborate(cfg)); }

const Interconnect* Soc::interconnect(const std::string& name) const {
    for (const auto& ic : interconnects)
        if (ic->basename() == name) return ic.get();
    return nullptr;
}

Soc::Soc(sc_core::sc_module_name name, const PlatformConfig& cfg, RunInputs in) : Soc(name, elaborate(cfg), std::move(in)) {}

Soc::Soc(sc_core::sc_module_name name, const Design& d, RunInputs in)
    : sc_module(name), pl_clock(d.platform.board.pl_clock_mhz), cfg_(d.cfg), p_(d.platform), irq_tie_low_("irq_tie_low") {
    const int w = p_.sgm.width, h = p_.sgm.height;
    instances_ = d.instances;
    tlm::tlm_global_quantum::instance().set(sc_time(p_.sim.quantum_ns, SC_NS));
    SgmBlock::set_worker_limit(p_.sim.threads);

    // --- PS: the PS7 with the slave ports the PL's interconnects drive ---
    std::vector<std::string> used_ports;
    for (const IpInstance& ip : instances_)
        if (const InterconnectSpec* ic = p_.topo.find(ip.master))
            if (std::find(used_ports.begin(), used_ports.end(), ic->drives) == used_ports.end()) used_ports.push_back(ic->drives);
    Ps7Config pc;
    pc.cpu = p_.cpu;
    pc.ddr = p_.ddr;
    pc.camera = p_.camera;
    pc.slave_ports = used_ports;
    pc.gp_enable[0] = p_.topo.gp_enable[0];
    pc.gp_enable[1] = p_.topo.gp_enable[1];
    pc.ddr_backing = in.ddr_backing;
    ps = std::make_unique<ZynqPs>("ps7", pc, std::move(in.source), &provenance);
    ddr = ps->ddr.get();
    gic = ps->gic.get();
    cpu = ps->cpu.get();
    camera = ps->camera.get();

    // --- PL: register decoders on M_AXI_GP0/1 (AXI-Lite, one beat per access) ---
    for (int g = 0; g < 2; ++g) {
        if (!p_.topo.gp_enable[g]) continue;
        gp_periph[g] = std::make_unique<Interconnect>(g ? "m_axi_gp1" : "m_axi_gp0", pl_clock, InterconnectTiming{0, 4});
        ps->m_axi_gp[size_t(g)].bind(gp_periph[g]->s_axi);
    }
    // --- PL interconnects into the PS7's slave ports, in the order their first master attaches ---
    for (const IpInstance& ip : instances_) {
        if (interconnect(ip.master)) continue;
        const InterconnectSpec& spec = *p_.topo.find(ip.master);
        const int port = spec.drives == "S_AXI_ACP" ? 4 : spec.drives.back() - '0';
        InterconnectTiming it;
        it.latency_cycles = spec.latency_cycles;
        // the data path is the narrower of the interconnect and the port it drives
        it.data_bytes = std::min(spec.data_bits, port < 4 ? p_.topo.hp_data_bits[port] : 64) / 8.0;
        interconnects.push_back(std::make_unique<Interconnect>(spec.name.c_str(), pl_clock, it));
        Interconnect& ic = *interconnects.back();
        if (port < 4) ic.bind(ps->s_axi_hp[size_t(port)], {"DDR", 0, Ddr::kSize});
        else ic.bind(ps->s_axi_acp, {"DDR", 0, Ddr::kSize});
    }
    auto gp_of = [&](uint64_t base) -> Interconnect& {
        return *gp_periph[base >= ps7::kGpBase[1] ? 1 : 0];
    };
    auto irq_id = [](const IpInstance& ip) { return ip.irq_line >= 0 ? kIrqF2P(ip.irq_line) : -1; };
    std::vector<bool> line_used(ZynqPs::kIrqF2P, false);
    const bool irqs = p_.firmware.use_irq;
    // every instance built by its kind's factory, bound, and handed to the
    // firmware by its kind's driver; what the SoC does with it is its role's
    for (const IpInstance& ip : instances_) {
        const IpKind& k = *ip.registered;
        const KindGroup& kg = *p_.topo.group(&k);
        const int index = ip.index;
        IpContext c;
        c.width = w;
        c.height = h;
        c.key = [&kg, index](const std::string& key) -> const std::string& { return kg.value(index, key); };
        c.clock = &pl_clock;
        c.provenance = &provenance;
        c.name = ip.name;
        c.index = ip.index;
        c.local = ip.local;
        c.count = kg.group.count;
        c.overridden = kg.instance_values.count(index) > 0;
        IpModel m = k.build(c);
        gp_of(ip.base).bind(*m.control, {ip.name, ip.base, kSlot});
        const_cast<Interconnect*>(interconnect(ip.master))->attach(*m.master, ip.name);
        if (m.interrupt && ip.irq_line >= 0) {
            ps->irq_f2p[size_t(ip.irq_line)].bind(*m.interrupt);
            line_used[size_t(ip.irq_line)] = true;
        }
        if (k.driver) k.driver(xpar_, ip.base, irqs ? irq_id(ip) : -1);
        sc_core::sc_module* mod = m.module.get();
        models_.push_back(std::move(m.module));
        if (m.hls) hls_blocks.push_back({&ip, m.hls});
        if (k.role == "matcher") {
            SgmBlock* b = dynamic_cast<SgmBlock*>(mod);
            const int pipeline = ip.pipeline, pipelines = p_.topo.pipelines;
            b->on_done = [this, pipeline, pipelines](int blk, uint64_t out, uint64_t run) {
                // pipeline p matches frames p, p + N, p + 2N, ...
                const uint64_t frame = run * uint64_t(pipelines) + uint64_t(pipeline);
                // the rows this block writes (the driver's geometry: sections overlap, outD at its first row)
                const BlockRows br = block_rows(p_.sgm, blk);
                const RowRange rows = br.written;
                out = uint64_t(int64_t(out) + int64_t(rows.begin - br.first_row) * p_.sgm.width);
                while (frames_.size() <= frame) frames_.push_back({sc_core::SC_ZERO_TIME, {}, false});
                Pending& pf = pending_[frame];
                if (pf.image.empty()) pf.image = cv::Mat(p_.sgm.height, p_.sgm.width, CV_8UC1, cv::Scalar(0));
                DisparityFrame& f = frames_[frame];
                const size_t n = size_t(rows.size()) * p_.sgm.width;
                if (out + n <= Ddr::kSize) std::memcpy(pf.image.ptr<uint8_t>(rows.begin), ddr->data() + out, n);
                f.done = std::max(f.done, sc_core::sc_time_stamp());
                if (blk == 0) f.tag = provenance.lookup(out, n);
                if (++pf.blocks_done == p_.sgm.blocks && !filter_) {
                    f.complete = true;
                    ++completed_;
                    complete(frame);
                }
            };
        } else if (k.role == "display") {
            vga = dynamic_cast<VgaScanout*>(mod);
            vga_base_ = ip.base;
        } else if (m.hls) {
            HlsIp& hm = *m.hls;
            if (k.role == "disparity_filter") {
                filter_ = &hm;
                // the filter's output is the run's disparity frame (one pipeline: its n-th run is frame n)
                hm.on_run_end = [this, &hm] {
                    const uint64_t frame = filter_runs_++;
                    auto it = pending_.find(frame);
                    if (it == pending_.end()) return;
                    const uint64_t out = hm.ctrl.arg("pout"), n = uint64_t(p_.sgm.width) * p_.sgm.height;
                    if (out + n <= Ddr::kSize) std::memcpy(it->second.image.data, ddr->data() + out, n);
                    DisparityFrame& f = frames_[frame];
                    f.done = sc_core::sc_time_stamp();
                    f.complete = true;
                    ++completed_;
                    complete(frame);
                };
            }
        }
    }
    for (int n = 0; n < ZynqPs::kIrqF2P; ++n)
        if (!line_used[size_t(n)]) ps->irq_f2p[size_t(n)].bind(irq_tie_low_);

    // --- firmware ---
    xpar_.camera_base = p_.camera.base;
    xpar_.camera_irq = kIrqUsb0;
    xpar_.width = w;
    xpar_.height = h;
    xpar_.pipelines = p_.topo.pipelines;
    app_ = p_.firmware;
    if (p_.sgm.sections == SgmConfig::Sections::Driver) app_.sgm_section_rows = driver_section_rows(p_.sgm);
    const BufferLayout layout = buffer_layout(xpar_, app_);
    if (layout.end > Ddr::kSize)
        throw Error("firmware.buffer_base = " + param::hex(app_.buffer_base, 8) + " leaves too little DDR for the buffers");
    {
        const uint64_t frame = uint64_t(w) * h;
        for (size_t i = 0; i < layout.raw_left.size(); ++i) {
            hazards.name_buffer("raw_left[" + std::to_string(i) + "]", layout.raw_left[i], frame, w);
            hazards.name_buffer("raw_right[" + std::to_string(i) + "]", layout.raw_right[i], frame, w);
        }
        hazards.name_buffer("map_left", layout.map_left, 4 * frame, 4 * uint64_t(w));
        hazards.name_buffer("map_right", layout.map_right, 4 * frame, 4 * uint64_t(w));
        for (size_t p = 0; p < layout.pipe.size(); ++p) {
            const std::string pp = layout.pipe.size() > 1 ? "pipe" + std::to_string(p) + "." : "";
            for (int i = 0; i < 2; ++i) {
                const std::string n = "[" + std::to_string(i) + "]";
                hazards.name_buffer(pp + "rect_left" + n, layout.pipe[p].rect_left[i], frame, w);
                hazards.name_buffer(pp + "rect_right" + n, layout.pipe[p].rect_right[i], frame, w);
                hazards.name_buffer(pp + "disparity" + n, layout.pipe[p].disparity[i], frame, w);
            }
        }
        // a run of pipeline p's block is frame run * pipelines + p
        std::map<std::string, int> pipeline;
        for (const IpInstance& ip : instances_) pipeline[ip.name] = ip.pipeline;
        const uint64_t pipelines = uint64_t(std::max(1, p_.topo.pipelines));
        hazards.frame_of = [pipeline, pipelines](const std::string& reader, uint64_t run) {
            const auto it = pipeline.find(reader.substr(reader.rfind('.') + 1));
            return it == pipeline.end() ? run : run * pipelines + uint64_t(it->second);
        };
    }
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
    HazardTracker::install(&hazards);  // (last: a constructor that throws leaves none installed)
}

Soc::~Soc() {
    if (HazardTracker::get() == &hazards) HazardTracker::install(nullptr);
}

void Soc::warn_hazards() const {
    for (auto [reader, line] : hazards.summaries()) {
        for (const HlsBlock& b : hls_blocks) {
            if (reader != b.hls->name()) continue;
            for (const HlsIp::Counter& c : b.hls->counters())
                if (std::string(c.key) == "recomputes" && c.value)
                    line += "; " + std::to_string(c.value) + " recompute" + (c.value == 1 ? "" : "s") + " from the rows as read";
        }
        SC_REPORT_WARNING("svp/hazard", line.c_str());
    }
}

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
            const VgaTiming vt = vga ? vga->timing() : VgaTiming{};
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
    warn_hazards();
}

}  // namespace svp
