#include "elab/ip_kind.h"

namespace svp {

// The registration of each kind: its folder's entry function (models/<kind>/<kind>_kind.cpp).
// The order is the placement order: the remaps, the SGM blocks, the VGA (in the
// next slot after the SGM blocks), the median filter after them all; interrupt
// lines are dealt in this order too.
const IpKind& remap_kind();
const IpKind& sgm_kind();
const IpKind& vga_kind();
const IpKind& median_kind();

const std::vector<const IpKind*>& ip_kinds() {
    static const std::vector<const IpKind*> kinds{&remap_kind(), &sgm_kind(), &vga_kind(), &median_kind()};
    return kinds;
}

const IpKind* find_ip_kind(const std::string& n) {
    for (const IpKind* k : ip_kinds())
        if (k->prefix == n || k->ip_name == n) return k;
    return nullptr;
}

const IpKind* find_ip_kind_by_vlnv(const std::string& vlnv) {
    for (const IpKind* k : ip_kinds())
        if (k->vlnv == vlnv) return k;
    return nullptr;
}

const IpKind* find_ip_kind_by_role(const std::string& role) {
    for (const IpKind* k : ip_kinds())
        if (k->role == role) return k;
    return nullptr;
}

std::string count_key(const IpKind& k) { return k.single ? "" : k.count_key.empty() ? k.prefix + ".count" : k.count_key; }

std::vector<KeySpec> ip_group_keys(const IpKind& k) {
    if (!k.group_keys.empty()) return k.group_keys;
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
