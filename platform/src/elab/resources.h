#pragma once
// Resource estimate of a platform configuration: BRAM from the memories each
// PL block declares (SPEC 11 mapping); LUT/FF/DSP from the documented term
// table in platform/devices/resource_model.yml (each term scales with the
// parameter it depends on); all against the device's capacity.
#include <map>
#include <string>
#include <vector>
#include "elab/platform_config.h"
#include "svp/vp/bram.h"

namespace svp {

struct Device {
    std::string name;
    double lut = 0, ff = 0, bram36 = 0, dsp = 0, lutram = 0;
    double static_w = 0;  // PL static power (typical, 25 C)
    std::vector<std::string> ps7_ports;  // PS7 slave ports PL masters may use
    int irq_f2p = 16;                    // PL-to-PS interrupt lines
};

// platform/devices/NAME.yml; throws svp::Error when unknown.
Device load_device(const std::string& name);

// platform/devices/resource_model.yml (the LUT/FF/DSP terms and the power coefficients).
std::string resource_model_file();

struct ModuleResources {
    std::string name;
    std::vector<OnChipMemory> memories;
    uint64_t bram18 = 0;
    double lut = 0, ff = 0, dsp = 0;
    std::string kind;  // sgm, remap, vga, smartconnect, gp0_interconnect, ps7_glue, reset_irq
    int index = 0;     // instance number within its kind
};

struct Resources {
    Device device;
    std::vector<ModuleResources> modules;
    uint64_t bram18 = 0;
    double bram36 = 0, bram_pct = 0;
    double lut = 0, ff = 0, dsp = 0;
    bool feasible = true;
    std::string reason;  // why not, when infeasible (names every resource over capacity)
};

Resources estimate_resources(const PlatformConfig& cfg);
// The same from a design already placed (elab/soc.h elaborate()): the
// platform, its device and its instances.
struct IpInstance;
Resources estimate_resources(const Platform& p, const Device& device, const std::vector<IpInstance>& instances);

// The quantities the model's terms scale with, for one module kind of a configuration.
struct Platform;
// The design quantities a module kind's terms scale with (resource_model.yml).
std::map<std::string, double> resource_scales(const Platform& p, const std::string& kind, double masters, double slaves,
                                              double irq_sources);

}  // namespace svp
