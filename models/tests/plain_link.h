#pragma once
// The contention calendar of svp/vp/link.h written as plainly as possible: a
// start -> end std::map of disjoint busy intervals, each piece searched and
// inserted on its own, touching intervals joined (the model's calendar up to
// the flat array). The judge of the flat calendar in models/common/test_link.cpp
// and its baseline in the benchmark (tests/bench/bench_vp.cpp).
#include <algorithm>
#include <iterator>
#include <map>
#include <systemc>

namespace svp::test {

using sc_core::sc_time;

class PlainLink {
  public:
    sc_time fill(const sc_time& now, const sc_time& arrival, const sc_time& occupy) {
        while (!m_.empty() && m_.begin()->second <= now) m_.erase(m_.begin());  // forget what ended
        busy_ += occupy;
        sc_time t = arrival, remaining = occupy;
        while (remaining > sc_core::SC_ZERO_TIME) {
            // the interval containing t, or the first one after it
            auto it = m_.upper_bound(t);
            if (it != m_.begin() && std::prev(it)->second > t) --it;
            if (it != m_.end() && it->first <= t) {
                t = it->second;
                continue;
            }
            const sc_time gap_end = it == m_.end() ? t + remaining : std::min(it->first, t + remaining);
            join(m_.emplace(t, gap_end).first);
            remaining -= gap_end - t;
            t = gap_end;
        }
        return t;
    }
    sc_time book_spread(const sc_time& now, const sc_time& arrival, const sc_time& occupy, const sc_time& span,
                        int chunks, bool catch_up) {
        if (chunks <= 1) return fill(now, arrival, occupy) - (arrival + occupy);
        const sc_time piece = occupy / double(chunks), step = std::max(span, occupy) / double(chunks);
        sc_time late = sc_core::SC_ZERO_TIME, end = arrival;
        for (int i = 0; i < chunks; ++i) {
            const sc_time ideal = arrival + step * double(i);
            const sc_time want = catch_up ? std::max(ideal, end) : ideal + late;
            end = fill(now, want, piece);
            late = catch_up ? std::max(sc_core::SC_ZERO_TIME, end - (ideal + piece)) : late + (end - (want + piece));
        }
        return late;
    }
    const sc_time& busy() const { return busy_; }
    size_t intervals() const { return m_.size(); }

  public:
    void join(std::map<sc_time, sc_time>::iterator it) {  // with the intervals touching it
        auto next = std::next(it);
        if (next != m_.end() && next->first == it->second) {
            it->second = next->second;
            m_.erase(next);
        }
        if (it != m_.begin() && std::prev(it)->second == it->first) {
            std::prev(it)->second = it->second;
            m_.erase(it);
        }
    }
    std::map<sc_time, sc_time> m_;
    sc_time busy_ = sc_core::SC_ZERO_TIME;
};

}  // namespace svp::test
