// The VGA scanout's kind entry: everything the platform knows of it. (The
// authors' .hwh has no scanout: the model adds one, so its VLNV is the model's own.)
#include "hls_ctrl/ip_kind.h"
#include "vga/vga_scanout.h"

namespace svp {

const IpKind& vga_kind() {
    static const IpKind k = [] {
        IpKind k;
        k.prefix = "vga";
        k.ip_name = "vga_scanout";
        k.vlnv = "stereo-vp:user:vga_scanout:1.0";
        k.role = "display";
        k.title = "VGA scanout";
        k.single = true;  // one scanout in the design
        k.group_keys = {
            group_key::base("vga", 0, 0, "VGA scanout base (0 = next free 64 KiB slot after the SGM blocks)"),
            group_key::master("vga", "interconnect of the scanout's AXI master"),
        };
        k.auto_base = IpKind::AutoBase::AfterPrevious;
        k.keys = VgaTiming::params().specs();
        k.build = [](const IpContext& c) {
            VgaTiming t;
            VgaTiming::params().apply(t, c.key);
            auto m = std::make_unique<VgaScanout>(c.name.c_str(), t, c.provenance, t.trace_lines);
            IpModel r;
            r.control = &m->s_axi_control;
            r.master = &m->m_axi;
            r.module = std::move(m);
            return r;
        };
        k.memories = [](const IpContext& c) { return vga_memories(c.width); };
        k.activity.continuous = true;  // scans out continuously in its pixel-clock domain
        k.activity.mhz = VgaTiming{}.pixel_mhz;
        k.activity.from = "continuous scanout (pixel clock)";
        k.driver = [](XParameters& x, uint64_t base, int) { x.vga_base = base; };
        return k;
    }();
    return k;
}

}  // namespace svp
