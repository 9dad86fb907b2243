// The SGM block's kind entry (SGM_GreyCost, SPEC 1-6): everything the platform knows of it.
#include <cmath>
#include "hls_ctrl/ip_kind.h"
#include "sgm/sgm_block.h"
#include "sgm/sgm_timing.h"

namespace svp {

namespace {
SgmConfig config_of(const IpContext& c) {
    SgmConfig s;
    SgmConfig::params().apply(s, c.key);
    // (the kind's values are checked with the platform's; an instance's own ones here)
    if (c.overridden) try {
        s.validate();
    } catch (const Error& e) {
        throw Error((c.name.empty() ? std::string() : c.name + ": ") + e.what());
    }
    return s;
}
double clog2(double v) { return v > 1 ? std::ceil(std::log2(v)) : 1; }
}  // namespace

const IpKind& sgm_kind() {
    static const IpKind k = [] {
        IpKind k;
        k.prefix = "sgm";
        k.ip_name = "SGM_GreyCost";
        k.vlnv = "xilinx.com:hls:SGM_GreyCost:1.0";  // as reference/board/pynq-z1-5sections.hwh has it
        k.role = "matcher";
        k.title = "SGM block";
        k.max_per_pipeline = 64;
        k.count_key = "sgm.blocks";  // (the golden model's key: its sections)
        k.group_keys = {
            group_key::base("sgm", 0x43C20000, double(0x40000000), "SGM_GreyCost_0 base"),
            group_key::stride("sgm", "address step between blocks"),
            group_key::master("sgm", group_key::kMasterHelp),
            group_key::spread("sgm"),
            group_key::irq("sgm"),
        };
        k.auto_base = IpKind::AutoBase::AfterAll;
        k.irq = true;
        // the golden model's keys (image.*, sgm.*: its function) and the block's timing
        for (const auto& v : {SgmConfig::params().specs(), SgmTiming::params().specs()}) k.keys.insert(k.keys.end(), v.begin(), v.end());
        k.build = [](const IpContext& c) {
            SgmTiming t;
            SgmTiming::params().apply(t, c.key);
            return hls_model(std::make_unique<SgmBlock>(c.name.c_str(), c.local, config_of(c), t, *c.clock, c.provenance), true);
        };
        k.memories = [](const IpContext& c) { return sgm_memories(config_of(c)); };
        k.scales = [](const IpContext& c) {
            const SgmConfig s = config_of(c);
            const double w = s.window, d = s.disparities, b = s.cost_bits;
            return std::map<std::string, double>{
                {"census_comparators", 2 * (w * w - 1)},
                {"census_bits", w * w - 1},
                {"window_bits", 2 * w * w * 8},
                {"cost_vector_bits", d * b},
                {"disp_bits", clog2(d)},
                // The d-loop (II=1) computes one d per cycle: per selected path one
                // transition unit (SPEC 4: L(q,d), L(q,d+-1)+P1, M(q)+P2, 3 mins, - M(q)),
                // B bits wide; the sum, clamp and running argmin once, B bits wide.
                {"path_transition_bits", double(s.path_count()) * b},
                {"cost_bits", b},
            };
        };
        k.driver = [](XParameters& x, uint64_t base, int irq) {
            x.sgm_base.push_back(base);
            x.sgm_irq.push_back(irq);
        };
        return k;
    }();
    return k;
}

}  // namespace svp
