#pragma once
// remap_hls: rectification as an HLS IP (ap_ctrl_hs; map_data 0x10, pin 0x18,
// pout 0x20) with an AXI master. Per output pixel it reads one 32-bit map
// word (streamed in row bursts), fetches the four source pixels (two
// scattered single reads of two pixels each, pipelined) and writes the
// rectified row in a burst.
// Function: the golden fixed-point remap on the map decoded from the DDR words.
#include <cstdint>
#include <vector>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/tlm_quantumkeeper.h>
#include "hls_ctrl/hls_ip.h"
#include "svp/golden/params.h"
#include "svp/golden/remap.h"
#include "svp/vp/bram.h"
#include "svp/vp/clock.h"
#include "svp/vp/provenance.h"

namespace svp {

struct RemapTiming {
    // Initiation interval of the pixel loop. The paper gives no remap
    // throughput; 8 is an estimate (map word + two source beats per pixel on
    // one m_axi port, outstanding reads limited), hidden behind the SGM
    // blocks when the firmware double-buffers.
    double cycles_per_pixel = 8;
    double row_overhead = 8;
    static const ParamTable<RemapTiming>& params();  // key remap.cycles_per_pixel (remap_hls.cpp)
};

// What the IP computes (SPEC 7): the board's separable, truncating bilinear
// by default; remap.arithmetic=opencv for cv::remap's rounded one.
struct RemapFunction {
    RemapArithmetic arithmetic = RemapArithmetic::board;
    static const ParamTable<RemapFunction>& params();  // key remap.arithmetic (remap_hls.cpp)
};

inline std::vector<OnChipMemory> remap_memories(int width) {
    return {
        {"map_row", uint64_t(width), 32, 1, "one row of map words from the burst read"},
        {"out_row", uint64_t(width), 8, 1, "rectified row before its burst write"},
        {"m_axi_read_fifo", 512, 32, 1, "HLS m_axi read data buffer (depth 512)"},
        {"m_axi_write_fifo", 512, 32, 1, "HLS m_axi write data buffer (depth 512)"},
    };
}

class RemapHls : public HlsIp {
  public:

    // width x height: the raw frame it samples; rows: the output rows it is
    // built for (its band of the image: the whole frame, or 1/B of it when B
    // remap pairs share a frame; map_data and pout then point at the band).
    RemapHls(sc_core::sc_module_name name, int width, int height, const RemapFunction& function, const RemapTiming& timing,
             const Clock& clock, Provenance* provenance, int rows = 0);

    std::vector<OnChipMemory> memories() const { return remap_memories(width_); }
    uint64_t rows_processed() const override { return rows_; }  // output rows written
    // Source-row reads that returned other bytes than the raw frame taken at
    // ap_start (something wrote the frame during the run): the frame is taken again.
    uint64_t input_races() const { return races_; }
    std::vector<Counter> counters() const override { return {{"input_races", races_}}; }

  private:
    void run() override;

    int width_, height_, rows_out_;
    RemapFunction function_;
    RemapTiming timing_;
    Provenance* provenance_;
    tlm_utils::tlm_quantumkeeper qk_;
    uint64_t rows_ = 0, races_ = 0;
    // the raw frame of the last run, and per output row the map words and output computed from it
    std::vector<uint8_t> last_raw_, last_out_;
    std::vector<uint32_t> last_words_;
    std::vector<bool> row_known_;
};

}  // namespace svp
