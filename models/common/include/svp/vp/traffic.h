#pragma once
// Optional observer of the bytes each AXI port moves and when: `stereo-vp run
// --vcd / --timeline` samples per-port MB/s from it, each transaction's bytes
// spread over its time (issue to response), not all at the instant it was
// issued (a camera frame written as one transaction would read as 100+ GB/s).
// Off unless installed; models test the global pointer, so it costs one
// branch when off:
//
//   if (auto* p = TrafficProbe::get()) p->moved(this, port, start, dur, bytes);
#include <cstdint>
#include <systemc>

namespace svp {

class TrafficProbe {
  public:
    virtual ~TrafficProbe() = default;
    // `bytes` went through port `port` of `component` (a Ddr interface, an
    // Interconnect's master) from `start` during `dur` (zero: at `start`).
    virtual void moved(const void* component, int port, const sc_core::sc_time& start, const sc_core::sc_time& dur,
                       uint64_t bytes) = 0;

    static TrafficProbe* get() { return instance_; }
    static void install(TrafficProbe* p) { instance_ = p; }

  private:
    static inline TrafficProbe* instance_ = nullptr;
};

}  // namespace svp
