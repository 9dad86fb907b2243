#pragma once
// Timing and on-chip memories of one SGM block, apart from its function.
//
// The HLS structure (paper, "HLS Implementation"): for every input row and
// column the block reads one left and one right pixel over AXI (scalar reads
// on two ports, issued together, each waiting the full DDR round trip), shifts
// the census windows, then runs the disparity loop pipelined at II=1, so
//     cycles/pixel = read round trip + D + pipeline_depth + pixel_overhead
// (D = the disparities the loop searches: sgm.d_first .. D-1-sgm.d_skip_top)
// and a frame takes rows x columns x that (the paper's T ~ rows x cols x
// (search range + pipeline depth)). The read round trip is not a constant
// here: it is what the interconnect and DDR models return, so it grows with
// DDR latency and contention.
#include <string>
#include <vector>
#include "svp/golden/config.h"
#include "svp/golden/params.h"
#include "svp/vp/bram.h"

namespace svp {

struct SgmTiming {
    // Pipeline depth of the II=1 disparity loop (census XOR + popcount tree,
    // four transition mins, sum, clamp, argmin): estimate from the operator
    // chain at 100 MHz, not from a synthesis report.
    double pipeline_depth = 20;
    // Loop entry/exit, window shift and the output write issue per pixel.
    // The one calibrated timing parameter, the same for every configuration:
    // chosen so the paper's 2.1 fps (1 block) and 10.5 fps (5 blocks) are
    // missed by about the same margin (~3 %). Those figures imply 155 and
    // 146 cycles/pixel; the model's sections read 2r extra rows each (SPEC 6:
    // 102 input rows for 96 output rows), so one per-pixel cost cannot hit
    // both exactly. With the DDR/SmartConnect defaults the read round trip is
    // ~33 cycles, giving 92 + 20 + 5 + 33 = 150 cycles/pixel.
    double pixel_overhead = 5;
    // Per row: loop-carried reset of cost_left, pointer arithmetic.
    double row_overhead = 4;
    static const ParamTable<SgmTiming>& params();  // keys sgm.pipeline_depth, sgm.pixel_overhead (sgm_block.cpp)
};

// Memories of the HLS design for a configuration (SPEC 11 mapping rules).
//
// sgm.cost_bits = B sets the width of every stored L entry and of the stored
// minima: cost_row is W words of D x B bits, min_row W words of B bits,
// cost_left D x B bits (SPEC 8-bit: D x 8).
//
// sgm.paths: the paper sizes the row array as "(Image Width)*(Disparity
// Range)*(No of Path Groups)" and groups all its paths into ONE group (the
// single storage: one L per pixel, whatever paths feed it), and notes that
// "costs along the left path are not stored for the row above the pixel". So
// with any of the top paths (tl, t, tr) the design still needs the whole row
// above, one D x B word per column (as many top paths as are selected read
// the same word: fewer top paths save no storage, only transition units, see
// resource_scales); with the left path alone (a 1-D scanline aggregation) no
// row above is read and cost_row and min_row disappear; cost_left (the left
// neighbour's vector, which the paper also uses to stage the write-back into
// cost_row) stays in every case.
inline std::vector<OnChipMemory> sgm_memories(const SgmConfig& c) {
    const uint32_t code_bits = uint32_t(c.window * c.window - 1);
    const uint32_t b = uint32_t(c.cost_bits);
    std::vector<OnChipMemory> m;
    if (c.uses_row_above()) {
        m.push_back({"cost_row", uint64_t(c.width), uint32_t(c.disparities) * b, 1,
                     "L(q,.) of the row above, one D x " + std::to_string(b) +
                         "-bit vector per column (single storage)"});
        m.push_back({"min_row", uint64_t(c.width), b, 1, "min_d L(q,d) per column of the row above"});
    }
    m.push_back({"line_buf_left", uint64_t(c.width), uint32_t(c.window - 1) * 8, 1, "w-1 image rows for the left census window"});
    m.push_back({"line_buf_right", uint64_t(c.width), uint32_t(c.window - 1) * 8, 1, "w-1 image rows for the right census window"});
    m.push_back({"census_right_ring", uint64_t(c.disparities), code_bits, 1, "right census codes x-d, d < D"});
    m.push_back({"cost_left", uint64_t(c.disparities), b, 1, "L of the left neighbour (registers)"});
    return m;
}

}  // namespace svp
