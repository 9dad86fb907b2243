#pragma once
// SGM_GreyCost: one SGM block (census 7x7 + single-storage four-path MGM) as
// an HLS IP with ap_ctrl_hs registers (inL 0x10, inR 0x18, outD 0x20) and
// an AXI master. Block k of N computes output rows [kH/N, (k+1)H/N) (SPEC 6);
// inL/inR/outD point at the section's first output row.
//
// Function: the golden model (svp::sgm_block), run on a worker thread
// outside the SystemC kernel so the blocks compute in parallel.
// Timing (sgm_timing.h): the HLS loop nest of the paper, row by row.
#include <cstdint>
#include <functional>
#include <future>
#include <string>
#include <vector>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/tlm_quantumkeeper.h>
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
    uint64_t rows_processed() const { return rows_; }
    const std::vector<sc_core::sc_time>& done_times() const { return done_times_; }
    uint64_t input_races() const { return races_; }
    // Golden computations of all blocks that may run at once (sim.threads; 0 = all cores).
    static void set_worker_limit(int threads);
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
    uint64_t rows_ = 0, races_ = 0;
    std::vector<sc_core::sc_time> done_times_;
};

}  // namespace svp
