#include "median/median_hls.h"
#include "drivers/xmedian_filter_hw.h"

#include <algorithm>
#include "median/median.h"
#include "svp/vp/axi.h"

namespace svp {

const ParamTable<MedianParams>& MedianParams::params() {
    using T = MedianParams;
    static const ParamTable<T> t{{
        param::integer("median.window", &T::window, 3, 5, "median window: 3 (3x3) or 5 (5x5); the BRAM line buffers are window-1 rows",
                       {"3", "5"}),
        param::real("median.cycles_per_pixel", &T::cycles_per_pixel, 1, 1000, "II of the median pixel loop"),
        param::real("median.row_overhead", &T::row_overhead, 0, 100000, "cycles per row on top of the pixel loop"),
    }};
    return t;
}

MedianHls::MedianHls(sc_core::sc_module_name name, int width, int height, const MedianParams& params, const Clock& clock,
                     Provenance* provenance)
    : HlsIp(name, {{"pin", XMEDIAN_FILTER_CONTROL_ADDR_PIN_DATA}, {"pout", XMEDIAN_FILTER_CONTROL_ADDR_POUT_DATA}}, clock, "median"),
      width_(width), height_(height), params_(params), provenance_(provenance) {
    if (params.window != 3 && params.window != 5) SC_REPORT_ERROR("svp/median", "median.window must be 3 or 5");
}

void MedianHls::run() {
    const int w = width_, h = height_, r = params_.window / 2;
    const uint64_t pin = ctrl.arg("pin"), pout = ctrl.arg("pout");
    if (provenance_) provenance_->propagate(pin, uint64_t(w) * h, pout, uint64_t(w) * h);
    std::vector<uint8_t> in(size_t(w) * size_t(h)), out(static_cast<size_t>(w));
    qk_.reset();
    const sc_core::sc_time loop = clock_.cycles(w * params_.cycles_per_pixel + params_.row_overhead);
    sc_core::sc_time t = qk_.get_local_time();
    // input row y is read in; output row y - r can then be computed (rows below
    // the frame are the last row repeated: the loop runs r more times)
    for (int y = 0; y < h + r; ++y) {
        if (y < h) {
            axi_transport(m_axi, name(), tlm::TLM_READ_COMMAND, pin + uint64_t(y) * w, in.data() + size_t(y) * w, uint32_t(w), t);
            ++rows_;
        }
        t += loop;
        const int oy = y - r;
        if (oy < 0) continue;
        median_rows(in.data(), w, h, params_.window, oy, oy + 1, out.data());
        axi_transport(m_axi, name(), tlm::TLM_WRITE_COMMAND, pout + uint64_t(oy) * w, out.data(), uint32_t(w), t);
        qk_.set(t);
        if (qk_.need_sync()) {
            qk_.sync();
            t = qk_.get_local_time();
        }
    }
    qk_.set(t);
    qk_.sync();
}

}  // namespace svp
