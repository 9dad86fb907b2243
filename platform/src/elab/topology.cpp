#include "elab/topology.h"
#include "elab/ip_kind.h"
#include "hls_ctrl/ip_kind.h"
#include "svp/golden/params.h"  // param::hex
#include "ps7/ps7_facts.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

namespace svp {

const ParamTable<InterconnectSpec>& InterconnectSpec::params() {
    using T = InterconnectSpec;
    static const ParamTable<T> t{{
        param::text("interconnects.<name>.drives", &T::drives,
                    {"none", ps7::kSlavePorts[0], ps7::kSlavePorts[1], ps7::kSlavePorts[2], ps7::kSlavePorts[3], ps7::kSlavePorts[4]},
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
    }};
    return t;
}

const KindGroup* Topology::group(const IpKind* kind) const {
    for (const KindGroup& g : kinds)
        if (g.kind == kind) return &g;
    return nullptr;
}

int Topology::count_of(const std::string& role) const {
    for (const KindGroup& g : kinds)
        if (g.kind->role == role) return g.group.count;
    return 0;
}

const std::string& KindGroup::value(int index, const std::string& key) const {
    const auto i = instance_values.find(index);
    if (i != instance_values.end()) {
        const auto v = i->second.find(key);
        if (v != i->second.end()) return v->second;
    }
    return values.at(key);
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


constexpr uint64_t kSlot = 0x10000;
using ps7::kGpBase;
using ps7::kGpSize;

}  // namespace

std::vector<IpInstance> place_instances(const Topology& t, int height, bool need_irqs, int irq_lines,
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
    for (const KindGroup& kg : t.kinds)
        if (kg.kind->check_count) {
            IpContext c;
            c.height = height;
            c.count = kg.group.count;
            const std::string why = kg.kind->check_count(c);
            if (!why.empty()) throw Error(why);
        }

    std::vector<IpInstance> out;
    auto check_master = [&](const IpGroup& g, const std::string& prefix) {
        const auto list = g.master_list();
        for (const std::string& m : list) {
            const InterconnectSpec* ic = t.find(m);
            if (!ic) {
                std::string all;
                for (const auto& i : t.interconnects) all += (all.empty() ? "" : ", ") + i.name;
                throw Error(prefix + ".master: no interconnect '" + m + "' (declared: " + (all.empty() ? "none" : all) + ")");
            }
            if (ic->drives == "none")
                throw Error(prefix + ".master: interconnect '" + m + "' has no path to DDR (interconnects." + m +
                            ".drives = none)");
        }
    };
    // every kind in registration order; a base of 0 is the next free slot
    uint64_t after_previous = 0;
    for (const KindGroup& kg : t.kinds) {
        const IpKind& k = *kg.kind;
        const IpGroup& g = kg.group;
        const int per_pipeline = g.count, pipelines = k.single ? 1 : t.pipelines;
        uint64_t next = 0;
        for (const IpInstance& ip : out) next = std::max(next, ip.base + kSlot);
        const uint64_t base = g.base ? g.base : k.auto_base == IpKind::AutoBase::AfterPrevious ? after_previous : next;
        after_previous = base + uint64_t(pipelines) * uint64_t(per_pipeline) * g.stride;
        if (per_pipeline == 0) continue;
        if (k.role == "disparity_filter" && t.pipelines > 1)
            throw Error(k.prefix + ".count = " + std::to_string(per_pipeline) + " with pipelines.count = " +
                        std::to_string(t.pipelines) + ": the firmware filters the disparity of one pipeline only");
        check_master(g, k.prefix);
        const auto list = g.master_list();
        for (int p = 0; p < pipelines; ++p)
            for (int i = 0; i < per_pipeline; ++i) {
                IpInstance ip;
                ip.kind = k.ip_name;
                ip.registered = &k;
                ip.index = p * per_pipeline + i;
                ip.pipeline = p;
                ip.local = i;
                ip.name = k.single ? k.ip_name : k.ip_name + "_" + std::to_string(ip.index);
                ip.base = base + uint64_t(ip.index) * g.stride;
                ip.master = list[size_t(g.spread == "pipeline" ? p : ip.index) % list.size()];
                out.push_back(ip);
            }
    }

    // per-instance overrides name an instance the design has
    for (const KindGroup& kg : t.kinds) {
        const IpKind& k = *kg.kind;
        const int total = k.single ? 1 : kg.group.count * t.pipelines;
        for (const auto& [index, keys] : kg.instance_values) {
            if (index < total) continue;
            const std::string key = k.prefix + "." + std::to_string(index) + keys.begin()->first.substr(k.prefix.size());
            const std::string ck = count_key(k);
            throw Error(key + ": the design has no " + k.ip_name + "_" + std::to_string(index) + " (" + ck + " = " +
                        std::to_string(kg.group.count) + (t.pipelines > 1 ? " x pipelines.count = " + std::to_string(t.pipelines) : "") +
                        (total ? ": instances 0.." + std::to_string(total - 1) : ": none") + ")");
        }
    }

    // interrupt lines (kinds with an interrupt output): explicit first lines,
    // then auto in instance order
    std::map<int, std::string> line_owner;
    auto take = [&](IpInstance& ip, int line, const std::string& prefix) {
        if (line >= irq_lines)
            throw Error(prefix + ".irq: " + ip.name + " on IRQ_F2P[" + std::to_string(line) + "] but the Zynq has " +
                        std::to_string(irq_lines) + " PL-to-PS interrupts (IRQ_F2P); use firmware.wait=poll");
        auto [it, fresh] = line_owner.insert({line, ip.name});
        if (!fresh)
            throw Error(prefix + ".irq: " + ip.name + " and " + it->second + " on one interrupt line IRQ_F2P[" +
                        std::to_string(line) + "]");
        ip.irq_line = line;
    };
    for (const KindGroup& kg : t.kinds) {
        const IpGroup& g = kg.group;
        if (!kg.kind->irq || g.irq == "auto" || g.irq == "none") continue;
        int first = -1;
        try {
            const double v = param::to_number(g.irq);
            if (v < 0 || v > 15 || v != int(v) || g.irq.find_first_not_of("0123456789") != std::string::npos) throw 0;
            first = int(v);
        } catch (...) {
            throw Error(kg.kind->prefix + ".irq = '" + g.irq + "' is not an IRQ_F2P line 0..15, auto or none");
        }
        for (IpInstance& ip : out)
            if (ip.registered == kg.kind) take(ip, first + ip.index, kg.kind->prefix);
    }
    if (need_irqs) {
        int total = 0;
        for (const IpInstance& ip : out) total += ip.registered->irq;
        int next = 0;
        for (const KindGroup& kg : t.kinds) {
            if (!kg.kind->irq) continue;
            const std::string& prefix = kg.kind->prefix;
            for (IpInstance& ip : out) {
                if (ip.registered != kg.kind || ip.irq_line >= 0) continue;
                if (kg.group.irq == "none")
                    throw Error(prefix + ".irq = none but firmware.wait = irq: " + ip.name +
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
            throw Error(a.name + " at " + param::hex(a.base, 8) + " is outside " + (ports.empty() ? "every M_AXI_GP port (none enabled)" : ports) +
                        (gp >= 0 ? " (ps7.m_axi_gp" + std::to_string(gp) + ".enable is false)" : ""));
        }
        if (a.base % kSlot) throw Error(a.name + " at " + param::hex(a.base, 8) + " is not 64 KiB aligned");
        for (size_t j = 0; j < i; ++j)
            if (a.base < out[j].base + kSlot && out[j].base < a.base + kSlot)
                throw Error("address map: " + a.name + " at " + param::hex(a.base, 8) + " overlaps " + out[j].name + " at " + param::hex(out[j].base, 8));
    }
    return out;
}

}  // namespace svp
