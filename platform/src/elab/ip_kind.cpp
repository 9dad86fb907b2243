#include "elab/ip_kind.h"

namespace svp {

// The registration of each kind: its folder's entry function (models/<kind>/<kind>_kind.cpp).
const IpKind& median_kind();

const std::vector<const IpKind*>& ip_kinds() {
    static const std::vector<const IpKind*> kinds{&median_kind()};
    return kinds;
}

const IpKind* find_ip_kind(const std::string& n) {
    for (const IpKind* k : ip_kinds())
        if (k->prefix == n || k->ip_name == n) return k;
    return nullptr;
}

std::vector<KeySpec> ip_group_keys(const IpKind& k) {
    const std::string p = k.prefix + ".";
    return {
        {p + "count", KeySpec::Int, "0", 0, double(k.max_per_pipeline), {},
         k.ip_name + " instances per pipeline (0: the design has none)", {}},
        {p + "base", KeySpec::Int, "0", 0, double(0xBFFF0000), {},
         k.ip_name + "_0 base on M_AXI_GP (0 = the next free 64 KiB slot after the fixed design's IPs)", {}},
        {p + "master", KeySpec::Text, "smartconnect", 0, 0, {}, "interconnect of the " + k.ip_name + "'s AXI master", {}},
    };
}

}  // namespace svp
