#pragma once
// `--platform design.hwh`: the platform read from a Vivado hardware handoff
// (the XML Vivado exports with the bitstream). What it says (clocks, DDR,
// device, which accelerators, their addresses on M_AXI_GP0, interrupts)
// becomes platform keys with origin = the .hwh path; every other key keeps
// its built-in default and is listed by PlatformConfig::defaulted().
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>
#include "elab/platform_config.h"

namespace svp {

struct HwhIp {
    std::string instance, modtype, vlnv;
    uint64_t base = 0, high = 0;  // its MEMRANGE on the PS7's M_AXI_GP0 (0/0: none)
    bool irq_connected = false;   // its `interrupt` output drives something
};

struct HwhDesign {
    std::string path;
    std::string board, device, part;   // "tul.com.tw:pynq-z2:part0:1.0", "xc7z020", "xc7z020clg400-1"
    std::string ps7_instance;
    // the cells of each registered IP kind (matched by its VLNV), by key prefix, sorted by base address
    std::map<std::string, std::vector<HwhIp>> ips;
    std::vector<HwhIp> remaps, sgms;   // (those of the rectifier and the matcher kinds)
    // The master side: which interconnect each IP's m_axi reaches and which
    // PS7 slave port that interconnect drives (from the BUSINTERFACE nets).
    struct Path {
        std::string interconnect, ps7_port;
        int data_bits = 64;
    };
    std::map<std::string, Path> master_path;  // by IP instance
    // The platform keys the file determines, in the order they are applied.
    std::vector<std::pair<std::string, std::string>> keys;
};

// True when `path` names a hardware handoff (extension .hwh, any case).
bool is_hwh_path(const std::string& path);

// Reads and interprets the file; throws svp::Error (one line) when it cannot
// be read, is not XML, is not a Zynq-7000 design or its address map does not
// fit the model (accelerators of one kind not evenly spaced, ...).
HwhDesign read_hwh(const std::string& path);

// Defaults, then the file's keys (origin = path), then the --set overrides.
PlatformConfig load_hwh(const std::string& path, const std::vector<std::string>& sets);

}  // namespace svp
