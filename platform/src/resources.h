#pragma once
// Resource estimate of a platform configuration: BRAM from the memories each
// PL block declares (SPEC 11 mapping), against the device's capacity.
#include <string>
#include <vector>
#include "platform_config.h"
#include "svp/vp/bram.h"

namespace svp {

struct Device {
    std::string name;
    double lut = 0, ff = 0, bram36 = 0, dsp = 0, lutram = 0;
};

// platform/devices/NAME.yml; throws svp::Error when unknown.
Device load_device(const std::string& name);

struct ModuleResources {
    std::string name;
    std::vector<OnChipMemory> memories;
    uint64_t bram18 = 0;
    double lut = 0, ff = 0, dsp = 0;
};

struct Resources {
    Device device;
    std::vector<ModuleResources> modules;
    uint64_t bram18 = 0;
    double bram36 = 0, bram_pct = 0;
    double lut = 0, ff = 0, dsp = 0;
    bool feasible = true;
    std::string reason;  // why not, when infeasible
};

Resources estimate_resources(const PlatformConfig& cfg);

}  // namespace svp
