#pragma once
// median_filter: the disparity median filter as an HLS IP (ap_ctrl_hs; pin
// 0x10, pout 0x18) with an AXI master. It streams the disparity frame in row
// bursts through window-1 BRAM line buffers, one output pixel per `II`
// cycles, and writes each filtered row in a burst once the row `window/2`
// below it is in (the first rows wait for the window to fill).
// Function: median_rows (median.h), the pixels as the timed reads returned them.
#include <cstdint>
#include <functional>
#include <vector>
#include <systemc>
#include <tlm_utils/tlm_quantumkeeper.h>
#include "hls_ctrl/hls_ip.h"
#include "svp/golden/params.h"
#include "svp/vp/bram.h"
#include "svp/vp/clock.h"
#include "svp/vp/provenance.h"

namespace svp {

struct MedianParams {
    int window = 3;                 // 3 (3x3) or 5 (5x5)
    double cycles_per_pixel = 1;    // II of the pixel loop (HLS PIPELINE II=1: a sorting network per pixel)
    double row_overhead = 12;       // loop entry/exit and the burst set-up per row, cycles
    static const ParamTable<MedianParams>& params();  // median.window, median.cycles_per_pixel, median.row_overhead
};

// window-1 line buffers of one disparity row each (8 bits), and the HLS
// m_axi read/write buffers (depth 512), as remap_hls's.
inline std::vector<OnChipMemory> median_memories(int width, int window) {
    return {
        {"line_buffer", uint64_t(width), 8, uint32_t(window - 1), "window-1 previous disparity rows (array_partition dim 1)"},
        {"m_axi_read_fifo", 512, 32, 1, "HLS m_axi read data buffer (depth 512)"},
        {"m_axi_write_fifo", 512, 32, 1, "HLS m_axi write data buffer (depth 512)"},
    };
}

class MedianHls : public HlsIp {
  public:
    MedianHls(sc_core::sc_module_name name, int width, int height, const MedianParams& params, const Clock& clock,
              Provenance* provenance);
    std::vector<OnChipMemory> memories() const { return median_memories(width_, params_.window); }
    uint64_t rows_processed() const override { return rows_; }  // input rows read

  private:
    void run() override;

    int width_, height_;
    MedianParams params_;
    Provenance* provenance_;
    tlm_utils::tlm_quantumkeeper qk_;
    uint64_t rows_ = 0;
};

}  // namespace svp
