#pragma once
// The structure of the SoC as data, the way a Vivado block design is: which
// PS7 ports are used, the PL interconnects (name, width, latency, the PS7
// port each drives) and each IP group (count, its M_AXI_GP address slots,
// the interconnect(s) its AXI master attaches to, its interrupt lines).
// Keys (all reachable with --set):
//   ps7.m_axi_gp0.enable / ps7.m_axi_gp1.enable      PS7 master ports for the IP registers
//   ps7.s_axi_hp<n>.data_bits                         32 | 64, each HP port's width
//   interconnects.<name>.drives                       S_AXI_HP0..3 | S_AXI_ACP | none
//   interconnects.<name>.data_bits / .latency_cycles  the interconnect's data path and pipeline
//   <prefix>.count / .base / .stride / .master / .spread / .irq  each IP kind's group (its entry's group_keys)
//   pipelines.count                                   whole pipelines (remaps + SGM blocks), frames dealt in turn
#include <cstdint>
#include <map>
#include <string>
#include <vector>
#include "svp/golden/params.h"

namespace svp {

// (the PS7's slave ports, their DDR controller ports and the M_AXI_GP windows:
// ps7/ps7_facts.h)

struct InterconnectSpec {
    std::string name;
    std::string drives = "none";  // PS7 slave port
    int data_bits = 64;
    double latency_cycles = 12;   // request + response pipeline, PL cycles
    static const ParamTable<InterconnectSpec>& params();  // interconnects.<name>.*
};

// One kind of PL IP, replicated.
struct IpGroup {
    int count = 0;                 // per pipeline (SGM blocks: sgm.blocks; remaps: remap.count)
    uint64_t base = 0, stride = 0x10000;
    std::string master = "smartconnect";  // interconnect name, or "a+b+c": instances spread over the list
    std::string spread = "instance";      // instance: instance k -> list[k % n]; pipeline: pipeline p -> list[p % n]
    std::string irq = "auto";             // first IRQ_F2P line (instance k on line + k), auto (next free) or none
    std::vector<std::string> master_list() const;
    // The interconnect of instance `k` (global index) in pipeline `p`.
    const std::string& master_of(int k, int p) const;
};

struct IpKind;
// A group of a registered IP kind (elab/ip_kind.h): its placement and its own keys' values.
struct KindGroup {
    const IpKind* kind = nullptr;
    IpGroup group;  // count per pipeline, base (0: next free slot), master
    std::map<std::string, std::string> values;  // its own keys (<prefix>.*) as text
    // per-instance overrides (<prefix>.<k>.<key>): instance k's values that differ from `values`
    std::map<int, std::map<std::string, std::string>> instance_values;
    // the value of `key` for instance `index` (its override, else the kind's)
    const std::string& value(int index, const std::string& key) const;
};

struct Topology {
    bool gp_enable[2] = {true, false};
    int hp_data_bits[4] = {64, 64, 64, 64};
    std::vector<InterconnectSpec> interconnects;  // declared (drives != none), sorted by name
    int pipelines = 1;
    // every registered kind in registration order (today's design: two remaps
    // at 0x43C00000, the SGM blocks from 0x43C20000, the VGA in the next free
    // slot, all on the one SmartConnect), count 0 when absent
    std::vector<KindGroup> kinds;
    static const ParamTable<Topology>& params();
    const InterconnectSpec* find(const std::string& name) const;
    const KindGroup* group(const IpKind* kind) const;
    // instances per pipeline of the first kind with that role (0: none)
    int count_of(const std::string& role) const;
};

// One IP instance placed in the design: name, registers, master, interrupt.
struct IpInstance {
    std::string kind;      // its kind's ip_name (remap_hls, SGM_GreyCost, ...)
    const IpKind* registered = nullptr;  // that kind's entry (elab/ip_kind.h)
    std::string name;      // remap_hls_3, SGM_GreyCost_7, vga_scanout
    int index = 0;         // within its kind
    int pipeline = 0;
    int local = 0;         // within its kind and pipeline
    uint64_t base = 0;     // M_AXI_GP slot
    std::string master;    // interconnect
    int irq_line = -1;     // IRQ_F2P line, -1: none
};

struct Device;
// Every instance of the design, validated against the device and itself:
// unknown interconnects or PS7 ports, interconnects with no path to DDR, two
// on one port, two IPs on one interrupt line, address overlaps, slots outside
// an enabled M_AXI_GP. Throws svp::Error in one line naming the element.
// `height`: the frame's rows (a kind's count check may need them).
std::vector<IpInstance> place_instances(const Topology& t, int height, bool need_irqs, int irq_lines,
                                        const std::vector<std::string>& device_ports, const std::string& device);

}  // namespace svp
