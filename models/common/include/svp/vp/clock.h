#pragma once
// A clock as a period, so models count cycles instead of hard-coding ns.
#include <systemc>

namespace svp {

class Clock {
  public:
    explicit Clock(double mhz = 100.0) { set_mhz(mhz); }
    void set_mhz(double mhz) {
        mhz_ = mhz;
        period_ = sc_core::sc_time(1e3 / mhz, sc_core::SC_NS);
    }
    double mhz() const { return mhz_; }
    const sc_core::sc_time& period() const { return period_; }
    sc_core::sc_time cycles(double n) const { return period_ * n; }
    double to_cycles(const sc_core::sc_time& t) const { return t / period_; }

  private:
    double mhz_ = 100.0;
    sc_core::sc_time period_;
};

}  // namespace svp
