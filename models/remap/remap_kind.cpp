// The remap IP's kind entry (remap_hls, SPEC 7): everything the platform knows of it.
#include "hls_ctrl/ip_kind.h"
#include "remap/remap_hls.h"

namespace svp {

const IpKind& remap_kind() {
    static const IpKind k = [] {
        IpKind k;
        k.prefix = "remap";
        k.ip_name = "remap_hls";
        k.vlnv = "xilinx.com:hls:remap_hls:1.0";  // as reference/board/pynq-z1-5sections.hwh has it
        k.role = "rectifier";
        k.title = "remap IP";
        k.max_per_pipeline = 32;
        k.count_key = "remap.count";
        k.group_keys = {
            group_key::count("remap.count", 2, 32,
                             "remap_hls instances per pipeline: 2 per image band (left, right), or 0 for a rectified camera"),
            group_key::base("remap", 0x43C00000, double(0x40000000), "remap_hls_0 base on M_AXI_GP"),
            group_key::stride("remap", "address step between instances"),
            group_key::master("remap", group_key::kMasterHelp),
            group_key::spread("remap"),
            group_key::irq("remap"),
        };
        k.irq = true;
        k.check_count = [](const IpContext& c) -> std::string {
            if (c.count % 2)
                return "remap.count = " + std::to_string(c.count) + " must be even (a left and a right remap per image band)";
            if (c.count > 2 && c.count / 2 > c.height)
                return "remap.count = " + std::to_string(c.count) + ": more image bands than rows";
            return "";
        };
        for (const auto& v : {RemapFunction::params().specs(), RemapTiming::params().specs()})
            k.keys.insert(k.keys.end(), v.begin(), v.end());
        k.build = [](const IpContext& c) {
            RemapFunction f;
            RemapFunction::params().apply(f, c.key);
            RemapTiming t;
            RemapTiming::params().apply(t, c.key);
            // a pair per image band: each instance rectifies its band's rows
            const int bands = c.count / 2, band = c.local / 2;
            const int rows = int((int64_t(band + 1) * c.height) / bands) - int((int64_t(band) * c.height) / bands);
            return hls_model(std::make_unique<RemapHls>(c.name.c_str(), c.width, c.height, f, t, *c.clock, c.provenance, rows), true);
        };
        k.memories = [](const IpContext& c) { return remap_memories(c.width); };
        k.driver = [](XParameters& x, uint64_t base, int irq) {
            x.remap_base.push_back(base);
            x.remap_irq.push_back(irq);
        };
        return k;
    }();
    return k;
}

}  // namespace svp
