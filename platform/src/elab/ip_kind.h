#pragma once
// The registered IP kinds (models/hls_ctrl/ip_kind.h): each kind's folder
// defines its entry, ip_kind.cpp lists them. A registered kind gets the group
// keys <prefix>.count / .base / .master besides its own table.
#include <string>
#include <vector>
#include "hls_ctrl/ip_kind.h"

namespace svp {

const std::vector<const IpKind*>& ip_kinds();
// by key prefix (median) or by Vivado IP name (median_filter); nullptr: not a registered kind
const IpKind* find_ip_kind(const std::string& prefix_or_ip_name);
const IpKind* find_ip_kind_by_vlnv(const std::string& vlnv);  // xilinx.com:hls:SGM_GreyCost:1.0
const IpKind* find_ip_kind_by_role(const std::string& role);  // the first kind of that role
// its placement keys: its group_keys, or <prefix>.count, <prefix>.base, <prefix>.master
std::vector<KeySpec> ip_group_keys(const IpKind& k);
// the key of its instances per pipeline ("": one instance in the design)
std::string count_key(const IpKind& k);

}  // namespace svp
