#include "resources.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <yaml-cpp/yaml.h>
#include "remap/remap_hls.h"
#include "sgm/sgm_timing.h"
#include "svp/golden/error.h"
#include "vga/vga_scanout.h"

namespace svp {

static std::string devices_dir() {
    // next to the sources (build tree), or installed beside the executable
    for (const char* d : {SVP_PLATFORM_DIR "/devices", "platform/devices"})
        if (std::filesystem::is_directory(d)) return d;
    return SVP_PLATFORM_DIR "/devices";
}

std::string resource_model_file() { return devices_dir() + "/resource_model.yml"; }

Device load_device(const std::string& name) {
    const std::string path = devices_dir() + "/" + name + ".yml";
    if (!std::filesystem::is_regular_file(path)) throw Error("unknown device '" + name + "' (no " + path + ")");
    YAML::Node n = YAML::LoadFile(path);
    Device d;
    d.name = name;
    d.lut = n["lut"].as<double>();
    d.ff = n["ff"].as<double>();
    d.bram36 = n["bram36"].as<double>();
    d.dsp = n["dsp"].as<double>();
    d.lutram = n["lutram"] ? n["lutram"].as<double>() : 0;
    d.static_w = n["static_w"] ? n["static_w"].as<double>() : 0;
    return d;
}

static double clog2(double v) { return v > 1 ? std::ceil(std::log2(v)) : 1; }

std::map<std::string, double> resource_scales(const PlatformConfig& cfg, const std::string& kind) {
    const double w = double(cfg.integer("sgm.window")), d = double(cfg.integer("sgm.disparities"));
    const double width = double(cfg.integer("image.width"));
    const double pl_masters = double(cfg.integer("remap.count") + cfg.integer("sgm.blocks") + 1);  // + VGA
    std::map<std::string, double> s{{"one", 1}, {"addr_bits", clog2(width)}};
    if (kind == "sgm") {
        s["census_comparators"] = 2 * (w * w - 1);
        s["census_bits"] = w * w - 1;
        s["window_bits"] = 2 * w * w * 8;
        s["cost_vector_bits"] = d * 8;
        s["disp_bits"] = clog2(d);
    }
    s["masters"] = pl_masters;
    s["slaves"] = pl_masters;
    s["irq_sources"] = double(cfg.integer("remap.count") + cfg.integer("sgm.blocks"));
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
        const YAML::Node root = YAML::LoadFile(path)["resources"];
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
    Resources r;
    r.device = load_device(cfg.text("platform.device"));
    const SgmConfig sc = sgm_config_of(cfg);
    auto add = [&](const std::string& name, const std::string& kind, int index, std::vector<OnChipMemory> mems) {
        ModuleResources m{name, std::move(mems)};
        m.kind = kind;
        m.index = index;
        m.bram18 = bram18_total(m.memories);
        r.bram18 += m.bram18;
        auto it = model().find(kind);
        if (it == model().end()) throw Error(resource_model_file() + ": no terms for module kind '" + kind + "'");
        const auto scales = resource_scales(cfg, kind);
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
    for (int i = 0; i < cfg.integer("remap.count"); ++i)
        add("remap_hls_" + std::to_string(i), "remap", i, remap_memories(sc.width));
    for (int k = 0; k < sc.blocks; ++k) add("SGM_GreyCost_" + std::to_string(k), "sgm", k, sgm_memories(sc));
    add("vga_scanout", "vga", 0, vga_memories(sc.width));
    // fixed infrastructure (no BRAM: SmartConnect FIFOs are in registers at these depths)
    add("smartconnect_hp0", "smartconnect", 0, {});
    add("ps7_0_axi_periph", "gp0_interconnect", 0, {});
    add("processing_system7_0", "ps7_glue", 0, {});
    add("rst_irq_concat", "reset_irq", 0, {});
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
