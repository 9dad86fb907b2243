#include "elab/resources.h"

#include <cmath>
#include "ps7/ps7_facts.h"  // the M_AXI_GP windows
#include <cstdio>
#include <filesystem>
#include <yaml-cpp/yaml.h>
#include "svp/golden/error.h"
#include "elab/ip_kind.h"
#include "elab/soc.h"
#include "util/install_paths.h"

namespace svp {

// PREFIX/share/stereo-vp/devices installed, platform/devices in the sources (util/install_paths.h)
static std::string devices_dir() { return platform_data_dir() + "/devices"; }

std::string resource_model_file() { return devices_dir() + "/resource_model.yml"; }

Device load_device(const std::string& name) {
    const std::string path = devices_dir() + "/" + name + ".yml";
    if (!std::filesystem::is_regular_file(path)) throw Error("unknown device '" + name + "' (no " + path + ")");
    YAML::Node n = load_yaml_file(path, "device file");
    Device d;
    d.name = name;
    d.lut = n["lut"].as<double>();
    d.ff = n["ff"].as<double>();
    d.bram36 = n["bram36"].as<double>();
    d.dsp = n["dsp"].as<double>();
    d.lutram = n["lutram"] ? n["lutram"].as<double>() : 0;
    d.static_w = n["static_w"] ? n["static_w"].as<double>() : 0;
    if (n["ps7_ports"])
        for (const auto& v : n["ps7_ports"]) d.ps7_ports.push_back(v.as<std::string>());
    d.irq_f2p = n["irq_f2p"] ? n["irq_f2p"].as<int>() : 16;
    return d;
}

static double clog2(double v) { return v > 1 ? std::ceil(std::log2(v)) : 1; }

std::map<std::string, double> resource_scales(const Platform& p, const std::string&, double masters, double slaves,
                                              double irq_sources) {
    // (a kind's own scales come from its entry: IpKind::scales)
    std::map<std::string, double> s{{"one", 1}, {"addr_bits", clog2(p.sgm.width)}};
    s["masters"] = masters;
    s["slaves"] = slaves;
    s["irq_sources"] = irq_sources;
    return s;
}

namespace {

struct Term {
    std::string name, per;
    double lut = 0, ff = 0, dsp = 0;
};

const std::map<std::string, std::vector<Term>>& model() {
    static const std::map<std::string, std::vector<Term>> m = [] {
        const std::string path = resource_model_file();
        if (!std::filesystem::is_regular_file(path)) throw Error("no resource model " + path);
        std::map<std::string, std::vector<Term>> out;
        const YAML::Node root = load_yaml_file(path, "resource model")["resources"];
        if (!root || !root.IsMap()) throw Error(path + ": no 'resources' section");
        for (const auto& kv : root) {
            std::vector<Term>& terms = out[kv.first.as<std::string>()];
            for (const auto& t : kv.second) {
                Term x;
                x.name = t["term"].as<std::string>();
                x.per = t["per"].as<std::string>();
                x.lut = t["lut"] ? t["lut"].as<double>() : 0;
                x.ff = t["ff"] ? t["ff"].as<double>() : 0;
                x.dsp = t["dsp"] ? t["dsp"].as<double>() : 0;
                terms.push_back(x);
            }
        }
        return out;
    }();
    return m;
}

}  // namespace

Resources estimate_resources(const PlatformConfig& cfg) {
    // the design as elaborated (elab/soc.h): the estimate of the instances as
    // placed, made whether or not the firmware's interrupts fit
    return elaborate_unchecked(cfg).resources;
}

Resources estimate_resources(const Platform& p, const Device& device, const std::vector<IpInstance>& ips) {
    Resources r;
    r.device = device;
    const SgmConfig& sc = p.sgm;
    auto add = [&](const std::string& name, const std::string& kind, int index, std::vector<OnChipMemory> mems,
                   double masters, double slaves, double irqs, const std::map<std::string, double>& extra = {}) {
        ModuleResources m;
        m.name = name;
        m.memories = std::move(mems);
        m.kind = kind;
        m.index = index;
        m.bram18 = bram18_total(m.memories);
        r.bram18 += m.bram18;
        auto it = model().find(kind);
        if (it == model().end()) throw Error(resource_model_file() + ": no terms for module kind '" + kind + "'");
        auto scales = resource_scales(p, kind, masters, slaves, irqs);
        scales.insert(extra.begin(), extra.end());
        for (const Term& t : it->second) {
            auto s = scales.find(t.per);
            if (s == scales.end())
                throw Error(resource_model_file() + ": " + kind + "." + t.name + ": unknown scale '" + t.per + "'");
            m.lut += t.lut * s->second;
            m.ff += t.ff * s->second;
            m.dsp += t.dsp * s->second;
        }
        r.lut += m.lut;
        r.ff += m.ff;
        r.dsp += m.dsp;
        r.modules.push_back(std::move(m));
    };
    double irq_sources = 0;
    std::vector<std::string> ics;
    std::map<std::string, double> masters_of;
    double slaves[2] = {0, 0};
    for (const IpInstance& ip : ips) {
        if (ip.registered->irq) ++irq_sources;
        if (!masters_of.count(ip.master)) ics.push_back(ip.master);
        masters_of[ip.master] += 1;
        slaves[ip.base >= ps7::kGpBase[1] ? 1 : 0] += 1;
    }
    // every instance: its kind's memories and terms, with its own keys' values
    for (const IpInstance& ip : ips) {
        const IpKind& k = *ip.registered;
        const KindGroup* kg = p.topo.group(&k);
        const int index = ip.index;
        IpContext c;
        c.width = sc.width;
        c.height = sc.height;
        c.key = [kg, index](const std::string& key) -> const std::string& { return kg->value(index, key); };
        c.name = ip.name;
        c.index = ip.index;
        c.local = ip.local;
        c.count = kg->group.count;
        c.overridden = kg->instance_values.count(index) > 0;
        add(ip.name, k.prefix, ip.index, k.memories ? k.memories(c) : std::vector<OnChipMemory>{}, 0, 0, 0,
            k.scales ? k.scales(c) : std::map<std::string, double>{});
    }
    // infrastructure (no BRAM: SmartConnect FIFOs are in registers at these depths)
    for (size_t i = 0; i < ics.size(); ++i) add(ics[i], "smartconnect", int(i), {}, masters_of[ics[i]], 0, 0);
    for (int g = 0; g < 2; ++g)
        if (slaves[g] > 0) add(g ? "ps7_1_axi_periph" : "ps7_0_axi_periph", "gp0_interconnect", g, {}, 0, slaves[g], 0);
    add("processing_system7_0", "ps7_glue", 0, {}, 0, 0, 0);
    add("rst_irq_concat", "reset_irq", 0, {}, 0, 0, irq_sources);
    r.bram36 = r.bram18 / 2.0;
    r.bram_pct = 100.0 * r.bram36 / r.device.bram36;
    char b[200];
    auto over = [&](const char* what, double used, double cap, const char* fmt) {
        if (used <= cap) return;
        r.feasible = false;
        std::snprintf(b, sizeof b, fmt, what, used, cap, r.device.name.c_str());
        r.reason += (r.reason.empty() ? "" : "; ") + std::string(b);
    };
    over("BRAM", r.bram36, r.device.bram36, "%s %.1f of %.0f BRAM36 on %s");
    over("LUT", r.lut, r.device.lut, "%s %.0f of %.0f on %s");
    over("FF", r.ff, r.device.ff, "%s %.0f of %.0f on %s");
    over("DSP", r.dsp, r.device.dsp, "%s %.0f of %.0f on %s");
    return r;
}

}  // namespace svp
