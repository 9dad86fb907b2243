// The median filter's IP-kind entry: everything the platform knows of it.
#include "hls_ctrl/ip_kind.h"
#include "median/median.h"
#include "median/median_hls.h"

namespace svp {

namespace {
MedianParams params_of(const IpContext& c) {
    MedianParams m;
    MedianParams::params().apply(m, c.key);
    return m;
}
}  // namespace

const IpKind& median_kind() {
    static const IpKind k = [] {
        IpKind k;
        k.prefix = "median";
        k.ip_name = "median_filter";
        k.vlnv = "xilinx.com:hls:median_filter:1.0";
        k.role = "disparity_filter";
        k.title = "median filter";
        k.keys = MedianParams::params().specs();
        k.build = [](const IpContext& c) {
            // (no interrupt line: the firmware polls its ap_done)
            return hls_model(std::make_unique<MedianHls>(c.name.c_str(), c.width, c.height, params_of(c), *c.clock, c.provenance), false);
        };
        k.driver = [](XParameters& x, uint64_t base, int) { x.median_base.push_back(base); };
        k.golden = [](const IpContext& c, const uint8_t* in, uint8_t* out) {
            median_frame(in, c.width, c.height, params_of(c).window, out);
        };
        k.scales = [](const IpContext& c) {
            // compare-exchange units of the pixel's sorting network (II=1): the
            // median-of-9 network has 19 (Paeth / Smith 1996), the median-of-25 99
            return std::map<std::string, double>{{"compare_exchanges", params_of(c).window == 3 ? 19.0 : 99.0},
                                                 {"window_pixels", double(params_of(c).window * params_of(c).window)}};
        };
        k.memories = [](const IpContext& c) { return median_memories(c.width, params_of(c).window); };
        return k;
    }();
    return k;
}

}  // namespace svp
