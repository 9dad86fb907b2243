#include "elab/topology.h"
#include "elab/ip_kind.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

namespace svp {

int ps7_ddrc_port(const std::string& p) {
    if (p == "S_AXI_HP0" || p == "S_AXI_HP1") return 1;
    if (p == "S_AXI_HP2" || p == "S_AXI_HP3") return 2;
    if (p == "S_AXI_ACP") return 0;
    return 3;  // the central interconnect (S_AXI_GP*, PS masters such as USB)
}

const ParamTable<InterconnectSpec>& InterconnectSpec::params() {
    using T = InterconnectSpec;
    static const ParamTable<T> t{{
        param::text("interconnects.<name>.drives", &T::drives,
                    {"none", "S_AXI_HP0", "S_AXI_HP1", "S_AXI_HP2", "S_AXI_HP3", "S_AXI_ACP"},
                    "the PS7 slave port this PL interconnect drives (declares the interconnect)"),
        param::integer("interconnects.<name>.data_bits", &T::data_bits, 32, 1024, "data path width (the HP port's width caps it)",
                       {"32", "64", "128", "256", "512", "1024"}),
        param::real("interconnects.<name>.latency_cycles", &T::latency_cycles, 0, 1000,
                    "request + response pipeline, PL cycles (SmartConnect estimate 12)"),
    }};
    return t;
}

const ParamTable<Topology>& Topology::params() {
    using T = Topology;
    using param::via;
    static const char* kMaster = "interconnect its AXI master attaches to; a+b spreads the instances over several";
    static const char* kSpread = "how a master list is dealt: instance k -> list[k % n], or pipeline p -> list[p % n]";
    static const char* kIrq = "first IRQ_F2P line (instance k on line + k), auto (next free) or none";
    static const ParamTable<T> t{{
        via<T>("ps7.m_axi_gp0.enable", [](T& t) -> bool& { return t.gp_enable[0]; }, 0, 0,
               "M_AXI_GP0 [0x40000000, 0x80000000) carries IP registers"),
        via<T>("ps7.m_axi_gp1.enable", [](T& t) -> bool& { return t.gp_enable[1]; }, 0, 0,
               "M_AXI_GP1 [0x80000000, 0xC0000000) carries IP registers"),
        via<T>("ps7.s_axi_hp0.data_bits", [](T& t) -> int& { return t.hp_data_bits[0]; }, 32, 64, "S_AXI_HP0 width (UG585 ch. 5)", {"32", "64"}),
        via<T>("ps7.s_axi_hp1.data_bits", [](T& t) -> int& { return t.hp_data_bits[1]; }, 32, 64, "S_AXI_HP1 width", {"32", "64"}),
        via<T>("ps7.s_axi_hp2.data_bits", [](T& t) -> int& { return t.hp_data_bits[2]; }, 32, 64, "S_AXI_HP2 width", {"32", "64"}),
        via<T>("ps7.s_axi_hp3.data_bits", [](T& t) -> int& { return t.hp_data_bits[3]; }, 32, 64, "S_AXI_HP3 width", {"32", "64"}),
        via<T>("pipelines.count", [](T& t) -> int& { return t.pipelines; }, 1, 16,
               "whole pipelines (remaps + SGM blocks, each its own sections), the firmware deals frames to them in turn"),
        via<T>("remap.count", [](T& t) -> int& { return t.remap.count; }, 0, 32,
               "remap_hls instances per pipeline: 2 per image band (left, right), or 0 for a rectified camera"),
        via<T>("remap.base", [](T& t) -> uint64_t& { return t.remap.base; }, 0x40000000, 0xBFFF0000, "remap_hls_0 base on M_AXI_GP", {}, true),
        via<T>("remap.stride", [](T& t) -> uint64_t& { return t.remap.stride; }, 0x10000, 0x1000000, "address step between instances", {}, true),
        via<T>("remap.master", [](T& t) -> std::string& { return t.remap.master; }, 0, 0, kMaster),
        via<T>("remap.spread", [](T& t) -> std::string& { return t.remap.spread; }, 0, 0, kSpread, {"instance", "pipeline"}),
        via<T>("remap.irq", [](T& t) -> std::string& { return t.remap.irq; }, 0, 0, kIrq),
        via<T>("sgm.base", [](T& t) -> uint64_t& { return t.sgm.base; }, 0x40000000, 0xBFFF0000, "SGM_GreyCost_0 base", {}, true),
        via<T>("sgm.stride", [](T& t) -> uint64_t& { return t.sgm.stride; }, 0x10000, 0x1000000, "address step between blocks", {}, true),
        via<T>("sgm.master", [](T& t) -> std::string& { return t.sgm.master; }, 0, 0, kMaster),
        via<T>("sgm.spread", [](T& t) -> std::string& { return t.sgm.spread; }, 0, 0, kSpread, {"instance", "pipeline"}),
        via<T>("sgm.irq", [](T& t) -> std::string& { return t.sgm.irq; }, 0, 0, kIrq),
        via<T>("vga.base", [](T& t) -> uint64_t& { return t.vga.base; }, 0, 0xBFFF0000,
               "VGA scanout base (0 = next free 64 KiB slot after the SGM blocks)", {}, true),
        via<T>("vga.master", [](T& t) -> std::string& { return t.vga.master; }, 0, 0, "interconnect of the scanout's AXI master"),
    }};
    return t;
}

const InterconnectSpec* Topology::find(const std::string& n) const {
    for (const auto& i : interconnects)
        if (i.name == n) return &i;
    return nullptr;
}

std::vector<std::string> IpGroup::master_list() const {
    std::vector<std::string> out;
    size_t s = 0;
    for (size_t i = 0; i <= master.size(); ++i)
        if (i == master.size() || master[i] == '+') {
            out.push_back(master.substr(s, i - s));
            s = i + 1;
        }
    return out;
}

namespace {

std::string hex(uint64_t v) {
    char b[24];
    std::snprintf(b, sizeof b, "0x%08llx", (unsigned long long)v);
    return b;
}

constexpr uint64_t kSlot = 0x10000;
constexpr uint64_t kGpBase[2] = {0x40000000, 0x80000000}, kGpSize = 0x40000000;

}  // namespace

std::vector<IpInstance> place_instances(const Topology& t, int remaps, int sgms, bool need_irqs, int irq_lines,
                                        const std::vector<std::string>& device_ports, const std::string& device) {
    // interconnects: a known PS7 port each, one interconnect per port
    std::map<std::string, std::string> port_owner;
    for (const InterconnectSpec& ic : t.interconnects) {
        if (ic.drives == "none") continue;
        if (std::find(device_ports.begin(), device_ports.end(), ic.drives) == device_ports.end())
            throw Error("interconnects." + ic.name + ".drives = " + ic.drives + ": the " + device + " PS7 has no such port");
        auto [it, fresh] = port_owner.insert({ic.drives, ic.name});
        if (!fresh)
            throw Error("interconnects." + ic.name + ".drives = " + ic.drives + ": " + ic.drives + " is already driven by " +
                        it->second + " (an AXI slave port takes one master)");
    }
    if (t.remap.count % 2)
        throw Error("remap.count = " + std::to_string(t.remap.count) + " must be even (a left and a right remap per image band)");

    std::vector<IpInstance> out;
    auto check_master = [&](const IpGroup& g, const char* prefix) {
        const auto list = g.master_list();
        for (const std::string& m : list) {
            const InterconnectSpec* ic = t.find(m);
            if (!ic) {
                std::string all;
                for (const auto& i : t.interconnects) all += (all.empty() ? "" : ", ") + i.name;
                throw Error(std::string(prefix) + ".master: no interconnect '" + m + "' (declared: " + (all.empty() ? "none" : all) + ")");
            }
            if (ic->drives == "none")
                throw Error(std::string(prefix) + ".master: interconnect '" + m + "' has no path to DDR (interconnects." + m +
                            ".drives = none)");
        }
    };
    auto add = [&](const IpGroup& g, const char* prefix, const char* kind, int per_pipeline) {
        if (per_pipeline == 0) return;
        check_master(g, prefix);
        const auto list = g.master_list();
        for (int p = 0; p < t.pipelines; ++p)
            for (int i = 0; i < per_pipeline; ++i) {
                IpInstance ip;
                ip.kind = kind;
                ip.index = p * per_pipeline + i;
                ip.pipeline = p;
                ip.local = i;
                ip.name = std::string(kind) + "_" + std::to_string(ip.index);
                ip.base = g.base + uint64_t(ip.index) * g.stride;
                ip.master = list[size_t(g.spread == "pipeline" ? p : ip.index) % list.size()];
                out.push_back(ip);
            }
    };
    add(t.remap, "remap", "remap_hls", remaps);
    add(t.sgm, "sgm", "SGM_GreyCost", sgms);
    {
        check_master(t.vga, "vga");
        IpInstance v;
        v.kind = v.name = "vga_scanout";
        v.base = t.vga.base ? t.vga.base : t.sgm.base + uint64_t(t.pipelines) * uint64_t(sgms) * t.sgm.stride;
        v.master = t.vga.master_list()[0];
        out.push_back(v);
    }

    // the registered kinds, after the fixed design (their base 0: the next free slot)
    for (const KindGroup& kg : t.kinds) {
        if (kg.group.count == 0) continue;
        const std::string& prefix = kg.kind->prefix;
        if (kg.kind->role == "disparity_filter" && t.pipelines > 1)
            throw Error(prefix + ".count = " + std::to_string(kg.group.count) + " with pipelines.count = " +
                        std::to_string(t.pipelines) + ": the firmware filters the disparity of one pipeline only");
        check_master(kg.group, prefix.c_str());
        uint64_t next = 0;
        for (const IpInstance& ip : out) next = std::max(next, ip.base + kSlot);
        const uint64_t base = kg.group.base ? kg.group.base : next;
        for (int p = 0; p < t.pipelines; ++p)
            for (int i = 0; i < kg.group.count; ++i) {
                IpInstance ip;
                ip.kind = kg.kind->ip_name;
                ip.registered = kg.kind;
                ip.index = p * kg.group.count + i;
                ip.pipeline = p;
                ip.local = i;
                ip.name = ip.kind + "_" + std::to_string(ip.index);
                ip.base = base + uint64_t(ip.index) * kSlot;
                ip.master = kg.group.master_list()[0];
                out.push_back(ip);  // (no interrupt line: the firmware polls it)
            }
    }

    // interrupt lines: explicit first lines, then auto in instance order
    std::map<int, std::string> line_owner;
    auto take = [&](IpInstance& ip, int line, const char* prefix) {
        if (line >= irq_lines)
            throw Error(std::string(prefix) + ".irq: " + ip.name + " on IRQ_F2P[" + std::to_string(line) + "] but the Zynq has " +
                        std::to_string(irq_lines) + " PL-to-PS interrupts (IRQ_F2P); use firmware.wait=poll");
        auto [it, fresh] = line_owner.insert({line, ip.name});
        if (!fresh)
            throw Error(std::string(prefix) + ".irq: " + ip.name + " and " + it->second + " on one interrupt line IRQ_F2P[" +
                        std::to_string(line) + "]");
        ip.irq_line = line;
    };
    auto explicit_irq = [&](const IpGroup& g, const char* prefix, const char* kind) {
        if (g.irq == "auto" || g.irq == "none") return;
        int first = -1;
        try {
            const double v = param::to_number(g.irq);
            if (v < 0 || v > 15 || v != int(v) || g.irq.find_first_not_of("0123456789") != std::string::npos) throw 0;
            first = int(v);
        } catch (...) {
            throw Error(std::string(prefix) + ".irq = '" + g.irq + "' is not an IRQ_F2P line 0..15, auto or none");
        }
        for (IpInstance& ip : out)
            if (ip.kind == kind) take(ip, first + ip.index, prefix);
    };
    explicit_irq(t.remap, "remap", "remap_hls");
    explicit_irq(t.sgm, "sgm", "SGM_GreyCost");
    if (need_irqs) {
        int total = 0;
        for (const IpInstance& ip : out) total += ip.kind != "vga_scanout" && !ip.registered;
        int next = 0;
        for (const char* k : {"remap_hls", "SGM_GreyCost"}) {
            const IpGroup& g = std::string(k) == "remap_hls" ? t.remap : t.sgm;
            const char* prefix = std::string(k) == "remap_hls" ? "remap" : "sgm";
            for (IpInstance& ip : out) {
                if (ip.kind != k || ip.irq_line >= 0) continue;
                if (g.irq == "none")
                    throw Error(std::string(prefix) + ".irq = none but firmware.wait = irq: " + ip.name +
                                " has no interrupt line (use firmware.wait=poll)");
                while (line_owner.count(next)) ++next;
                if (next >= irq_lines)
                    throw Error("firmware.wait = irq needs " + std::to_string(total) + " PL-to-PS interrupts but the Zynq has " +
                                std::to_string(irq_lines) + " (IRQ_F2P); use firmware.wait=poll");
                take(ip, next, prefix);
            }
        }
    }

    // M_AXI_GP address map: every 64 KiB slot inside an enabled GP port, none overlapping
    for (size_t i = 0; i < out.size(); ++i) {
        const IpInstance& a = out[i];
        int gp = -1;
        for (int g = 0; g < 2; ++g)
            if (a.base >= kGpBase[g] && a.base + kSlot <= kGpBase[g] + kGpSize) gp = g;
        if (gp < 0 || !t.gp_enable[gp]) {
            std::string ports;
            for (int g = 0; g < 2; ++g)
                if (t.gp_enable[g]) {
                    char b[80];
                    std::snprintf(b, sizeof b, "%sM_AXI_GP%d [0x%08llx, 0x%08llx)", ports.empty() ? "" : " or ", g,
                                  (unsigned long long)kGpBase[g], (unsigned long long)(kGpBase[g] + kGpSize));
                    ports += b;
                }
            throw Error(a.name + " at " + hex(a.base) + " is outside " + (ports.empty() ? "every M_AXI_GP port (none enabled)" : ports) +
                        (gp >= 0 ? " (ps7.m_axi_gp" + std::to_string(gp) + ".enable is false)" : ""));
        }
        if (a.base % kSlot) throw Error(a.name + " at " + hex(a.base) + " is not 64 KiB aligned");
        for (size_t j = 0; j < i; ++j)
            if (a.base < out[j].base + kSlot && out[j].base < a.base + kSlot)
                throw Error("address map: " + a.name + " at " + hex(a.base) + " overlaps " + out[j].name + " at " + hex(out[j].base));
    }
    return out;
}

}  // namespace svp
