#include "resources.h"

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
    return d;
}

Resources estimate_resources(const PlatformConfig& cfg) {
    Resources r;
    r.device = load_device(cfg.text("platform.device"));
    SgmConfig sc;
    sc.width = int(cfg.integer("image.width"));
    sc.height = int(cfg.integer("image.height"));
    sc.disparities = int(cfg.integer("sgm.disparities"));
    sc.window = int(cfg.integer("sgm.window"));
    sc.blocks = int(cfg.integer("sgm.blocks"));
    auto add = [&](const std::string& name, std::vector<OnChipMemory> mems) {
        ModuleResources m{name, std::move(mems)};
        m.bram18 = bram18_total(m.memories);
        r.bram18 += m.bram18;
        r.modules.push_back(std::move(m));
    };
    for (int i = 0; i < cfg.integer("remap.count"); ++i) add("remap_hls_" + std::to_string(i), remap_memories(sc.width));
    for (int k = 0; k < sc.blocks; ++k) add("SGM_GreyCost_" + std::to_string(k), sgm_memories(sc));
    add("vga_scanout", vga_memories(sc.width));
    r.bram36 = r.bram18 / 2.0;
    r.bram_pct = 100.0 * r.bram36 / r.device.bram36;
    if (r.bram36 > r.device.bram36) {
        r.feasible = false;
        char b[200];
        std::snprintf(b, sizeof b, "BRAM %.1f of %.0f BRAM36 on %s", r.bram36, r.device.bram36, r.device.name.c_str());
        r.reason = b;
    }
    return r;
}

}  // namespace svp
