#pragma once
// An IP kind as data (issue 22): what the platform needs to place, build,
// estimate and power a kind of HLS IP it does not name anywhere else. A kind's
// folder (models/<kind>/) defines its entry; platform/src/elab/ip_kind.cpp
// lists the registered ones. The platform gives every registered kind the
// group keys <prefix>.count / .base / .master (topology) on top of its own
// parameter table, places its instances after the fixed design's, binds each
// model's s_axi_control and m_axi, estimates its memories and terms
// (resource_model.yml, section <prefix>) and powers it by its busy time.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>
#include "hls_ctrl/hls_ip.h"
#include "svp/golden/params.h"
#include "svp/vp/bram.h"
#include "svp/vp/clock.h"
#include "svp/vp/provenance.h"

namespace svp {

// What a kind's functions see of the platform.
struct IpContext {
    int width = 0, height = 0;                                 // the frame (image.width x image.height)
    std::function<const std::string&(const std::string&)> key;  // the value of one of the kind's keys
    const Clock* clock = nullptr;
    Provenance* provenance = nullptr;
    std::string name;  // the instance (build only)
};

struct IpKind {
    std::string prefix;   // key prefix and resource-model section: median
    std::string ip_name;  // Vivado IP name, instance names <ip_name>_<k>: median_filter
    std::string vlnv;     // as the .hwh has it: xilinx.com:hls:median_filter:1.0
    std::string role;     // "disparity_filter": reads the disparity frame, writes the one the run shows
    int max_per_pipeline = 1;
    std::vector<KeySpec> keys;  // the kind's own parameter table (prefix.*)
    // role disparity_filter: the kind's function on one width x height disparity
    // frame (what the quality scores of a design with it see)
    std::function<void(const IpContext&, const uint8_t* in, uint8_t* out)> golden;
    std::function<std::unique_ptr<HlsIp>(const IpContext&)> build;
    std::function<std::vector<OnChipMemory>(const IpContext&)> memories;
    // the kind's scales for its resource_model.yml terms (besides one, addr_bits, masters, ...)
    std::function<std::map<std::string, double>(const IpContext&)> scales;
};

}  // namespace svp
