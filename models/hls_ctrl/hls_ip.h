#pragma once
// What every HLS IP model shares: the ap_ctrl_hs register block, one AXI
// master, and the ap_start -> run -> ap_done loop with its busy statistics.
// A model derives, implements run() (function and timing of one
// invocation) and may add finished() (just before ap_done).
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>
#include <systemc>
#include <tlm_utils/simple_initiator_socket.h>
#include "hls_ctrl/hls_ctrl.h"
#include "svp/vp/clock.h"
#include "svp/vp/hazard.h"
#include "svp/vp/timeline.h"

namespace svp {

class HlsIp : public sc_core::sc_module {
  public:
    HlsCtrl ctrl;
    tlm_utils::simple_initiator_socket<HlsIp> m_axi;
    sc_core::sc_signal<bool> busy;

    // called after each run, just before ap_done (the platform's hook: a filter's frame is out)
    std::function<void()> on_run_end;

    uint64_t runs() const { return runs_; }
    double busy_cycles() const { return busy_cycles_; }

    // What the report and the waveforms show of any kind's block, without
    // naming the kind (issue 22): the rows it processed (its own count: input
    // rows read for the SGM block and the median filter, output rows written
    // for the remap), its kind's further counters in the order the report
    // lists them, and a per-run progress signal for the VCD.
    virtual uint64_t rows_processed() const = 0;
    struct Counter {
        const char* key;  // the report's key: input_races, recomputes
        uint64_t value;
    };
    virtual std::vector<Counter> counters() const { return {}; }
    // The signal to trace as <name>.row (input rows read in this run), started
    // by the call: nullptr when the kind has none.
    virtual sc_core::sc_signal<uint32_t>* trace_row_signal() { return nullptr; }

  protected:
    HlsIp(sc_core::sc_module_name name, const std::vector<std::pair<std::string, uint32_t>>& args, const Clock& clock,
          const char* activity)
        : sc_module(name), ctrl("ctrl", args), m_axi("m_axi"), busy("busy"), clock_(clock), activity_(activity) {
        SC_HAS_PROCESS(HlsIp);
        SC_THREAD(thread);
    }
    virtual void run() = 0;
    virtual void finished() {}

    const Clock& clock_;

  private:
    void thread() {
        for (;;) {
            ctrl.wait_start();
            const sc_core::sc_time t0 = sc_core::sc_time_stamp();
            busy.write(true);
            if (auto* h = HazardTracker::get()) h->run_begin(name());
            run();
            if (auto* h = HazardTracker::get()) h->run_end(name());
            busy.write(false);
            if (auto* t = Timeline::get()) t->span("PL", basename(), activity_, t0, sc_core::sc_time_stamp() - t0);
            busy_cycles_ += clock_.to_cycles(sc_core::sc_time_stamp() - t0);
            ++runs_;
            finished();
            if (on_run_end) on_run_end();
            ctrl.finish();
        }
    }

    const char* activity_;
    uint64_t runs_ = 0;
    double busy_cycles_ = 0;
};

}  // namespace svp
