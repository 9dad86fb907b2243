#pragma once
// An IP kind as data (issue 22): what the platform needs to place, build,
// estimate, power and drive a kind of PL IP it does not name anywhere else. A
// kind's folder (models/<kind>/) defines its entry; platform/src/elab/ip_kind.cpp
// lists the registered ones, in placement order (remap, sgm, vga, median). The
// platform gives every kind its group keys (count, base, master, ...; `group_keys`,
// or <prefix>.count / .base / .master when it declares none) on top of its own
// parameter table, places its instances, builds and binds each model's
// s_axi_control and m_axi (and interrupt), estimates its memories and terms
// (resource_model.yml, section <prefix>), powers it by its activity and hands
// its base address and interrupt to the firmware through `driver`.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>
#include <systemc>
#include <tlm>
#include "app/stereo_app.h"
#include "hls_ctrl/hls_ip.h"
#include "svp/golden/params.h"
#include "svp/vp/bram.h"
#include "svp/vp/clock.h"
#include "svp/vp/provenance.h"

namespace svp {

// What a kind's functions see of the platform (of one instance, where it says so).
struct IpContext {
    int width = 0, height = 0;                                 // the frame (image.width x image.height)
    // the value of one of the kind's keys (of this instance: its per-instance
    // override <prefix>.<k>.<key> when it has one, else the kind's)
    std::function<const std::string&(const std::string&)> key;
    const Clock* clock = nullptr;
    Provenance* provenance = nullptr;
    std::string name;  // the instance (build only)
    int index = 0;     // within its kind (instance k of <ip_name>_k)
    int local = 0;     // within its kind and pipeline
    int count = 0;     // instances of the kind per pipeline
    bool overridden = false;  // the instance has keys of its own (the kind's values are checked with the platform's)
};

// A built model and the points the platform binds (control by address range on
// M_AXI_GP, master on its interconnect, interrupt on an IRQ_F2P line).
struct IpModel {
    std::unique_ptr<sc_core::sc_module> module;
    tlm::tlm_target_socket<32>* control = nullptr;
    tlm::tlm_initiator_socket<32>* master = nullptr;
    sc_core::sc_signal_in_if<bool>* interrupt = nullptr;  // nullptr: no interrupt output
    HlsIp* hls = nullptr;                                 // when the model is an ap_ctrl_hs HLS IP
};
// An HLS IP's binding points (its interrupt when `irq`).
inline IpModel hls_model(std::unique_ptr<HlsIp> m, bool irq) {
    IpModel r;
    r.hls = m.get();
    r.control = &m->ctrl.s_axi_control;
    r.master = &m->m_axi;
    if (irq) r.interrupt = &m->ctrl.interrupt;
    r.module = std::move(m);
    return r;
}

struct IpKind {
    std::string prefix;   // key prefix and resource-model section: median
    std::string ip_name;  // Vivado IP name, instance names <ip_name>_<k>: median_filter
    std::string vlnv;     // as the .hwh has it: xilinx.com:hls:median_filter:1.0
    // What the firmware and the SoC do with it: "rectifier" (raw camera frame ->
    // rectified band), "matcher" (rectified pair -> a disparity section),
    // "display" (scans the disparity frame out), "disparity_filter" (reads the
    // disparity frame, writes the one the run shows).
    std::string role;
    // What the reports call one instance ("SGM block", "remap IP", "median filter"):
    // the throughput table's stage kind (elab/throughput.cpp).
    std::string title = "IP block";
    int max_per_pipeline = 1;
    // The key giving its instances per pipeline (default <prefix>.count) ...
    std::string count_key;
    bool single = false;  // ... or one instance in the whole design, named <ip_name>
    // Its placement keys (<prefix>.count/.base/.stride/.master/.spread/.irq, those
    // it has); empty: <prefix>.count, .base (0 = next free slot) and .master.
    std::vector<KeySpec> group_keys;
    // base 0: the next free 64 KiB slot after the kind placed before it
    // (AfterPrevious: its base + its instances x stride) or after every IP placed so far.
    enum class AutoBase { AfterPrevious, AfterAll } auto_base = AutoBase::AfterAll;
    bool irq = false;  // has an ap_done interrupt output (IRQ_F2P, remaps' lines first)
    // refuses a count per pipeline (c.count; "" = fine): "remap.count = 3 must be even (...)"
    std::function<std::string(const IpContext&)> check_count;
    std::vector<KeySpec> keys;  // the kind's own parameter table (prefix.*; the golden model's for sgm)
    // role disparity_filter: the kind's function on one width x height disparity
    // frame (what the quality scores of a design with it see)
    std::function<void(const IpContext&, const uint8_t* in, uint8_t* out)> golden;
    std::function<IpModel(const IpContext&)> build;
    std::function<std::vector<OnChipMemory>(const IpContext&)> memories;
    // the kind's scales for its resource_model.yml terms (besides one, addr_bits, masters, ...)
    std::function<std::map<std::string, double>(const IpContext&)> scales;
    // Its activity for power: busy cycles per run x runs per second (the default),
    // or continuous at its own clock (`mhz`, 0 = the PL clock).
    struct Activity {
        bool continuous = false;
        double mhz = 0;
        std::string from = "busy cycles per run x runs per second";
    } activity;
    // Its driver's parameters (xparameters.h): the firmware's table of this
    // instance's base address and interrupt id (-1: polled).
    std::function<void(XParameters&, uint64_t base, int irq_id)> driver;
};

// The placement keys a kind may declare (group_keys), with their usual ranges.
namespace group_key {
inline KeySpec count(const std::string& key, int def, int max, const std::string& help) {
    return {key, KeySpec::Int, std::to_string(def), 0, double(max), {}, help, {}};
}
inline KeySpec base(const std::string& prefix, uint64_t def, double min, const std::string& help) {
    return {prefix + ".base", KeySpec::Int, param::hex(def), min, double(0xBFFF0000), {}, help, {}};
}
inline KeySpec stride(const std::string& prefix, const std::string& help) {
    return {prefix + ".stride", KeySpec::Int, param::hex(0x10000), double(0x10000), double(0x1000000), {}, help, {}};
}
inline KeySpec master(const std::string& prefix, const std::string& help) {
    return {prefix + ".master", KeySpec::Text, "smartconnect", 0, 0, {}, help, {}};
}
constexpr const char* kMasterHelp = "interconnect its AXI master attaches to; a+b spreads the instances over several";
inline KeySpec spread(const std::string& prefix) {
    return {prefix + ".spread", KeySpec::Text, "instance", 0, 0, {"instance", "pipeline"},
            "how a master list is dealt: instance k -> list[k % n], or pipeline p -> list[p % n]", {}};
}
inline KeySpec irq(const std::string& prefix) {
    return {prefix + ".irq", KeySpec::Text, "auto", 0, 0, {}, "first IRQ_F2P line (instance k on line + k), auto (next free) or none", {}};
}
}  // namespace group_key

}  // namespace svp
