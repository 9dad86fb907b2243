#pragma once
// SGM_GreyCost: one SGM block (census 7x7 + single-storage four-path MGM) as
// an HLS IP with ap_ctrl_hs registers (inL 0x10, inR 0x18, outD 0x20) and
// an AXI master. Block k of N computes the rows svp::block_rows(cfg, k) gives
// (SPEC 6: [kH/N, (k+1)H/N); sgm.sections = driver: the authors' driver's
// 94-row sections); inL/inR/outD point at its first_row.
//
// Function: the golden model (svp::disparity_block), run on a worker thread
// outside the SystemC kernel so the blocks compute in parallel, from the input
// rows as the block's AXI reads returned them (recomputed when a row read
// differs from the rows taken at ap_start).
// Timing (sgm_timing.h): the HLS loop nest of the paper, row by row.
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <functional>
#include <future>
#include <string>
#include <vector>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/tlm_quantumkeeper.h>
#include <opencv2/core.hpp>
#include "hls_ctrl/hls_ip.h"
#include "sgm/sgm_timing.h"
#include "svp/golden/config.h"
#include "svp/vp/bram.h"
#include "svp/vp/clock.h"
#include "svp/vp/provenance.h"

namespace svp {

class SgmBlock : public HlsIp {
  public:

    SgmBlock(sc_core::sc_module_name name, int index, const SgmConfig& cfg, const SgmTiming& timing,
             const Clock& clock, Provenance* provenance);

    std::vector<OnChipMemory> memories() const { return sgm_memories(cfg_); }

    // statistics for the report
    uint64_t rows_processed() const override { return rows_; }  // input rows read
    const std::vector<sc_core::sc_time>& done_times() const { return done_times_; }
    // Row reads that returned other bytes than the block's input copy (a
    // writer changed the rows after ap_start), and the recomputations they caused.
    uint64_t input_races() const { return races_; }
    uint64_t recomputes() const { return recomputes_; }
    std::vector<Counter> counters() const override { return {{"input_races", races_}, {"recomputes", recomputes_}}; }
    // Input rows read in the current run (a bus value for waveforms; written
    // only after trace_rows(true), so an untraced run has no such events).
    sc_core::sc_signal<uint32_t> row;
    void trace_rows(bool on) { trace_rows_ = on; }
    sc_core::sc_signal<uint32_t>* trace_row_signal() override {
        trace_rows(true);
        return &row;
    }
    // Golden computations of all blocks that may run at once (sim.threads; 0 = all cores).
    static void set_worker_limit(int threads);
    // Runs whose input rows were those of the run before: its output reused, not computed.
    uint64_t outputs_reused() const { return reused_; }
    // Called in the block's thread when a run ends: (block, outD, run index).
    std::function<void(int, uint64_t, uint64_t)> on_done;

  private:
    void run() override;
    void finished() override;

    int index_;
    SgmConfig cfg_;
    SgmTiming timing_;
    Provenance* provenance_;
    tlm_utils::tlm_quantumkeeper qk_;
    uint64_t rows_ = 0, races_ = 0, recomputes_ = 0;
    bool trace_rows_ = false;
    std::vector<sc_core::sc_time> done_times_;
    struct Free {
        void operator()(uint8_t* p) const { std::free(p); }
    };
    std::unique_ptr<uint8_t[], Free> snap_mem_l_, snap_mem_r_;
    // the input frames (the section's rows) as at ap_start, each row replaced by the
    // bytes its read returned when they differ (and the rows below it re-taken), on snap_mem_*
    cv::Mat snap_l_, snap_r_;
    // the last computed run: its input rows and output, reused while the input is the same
    std::vector<uint8_t> last_in_l_, last_in_r_, last_out_;
    uint64_t reused_ = 0;
};

}  // namespace svp
