#pragma once
// A shared resource (bus segment, memory controller) that serves one
// transaction at a time. Loosely timed: initiators run ahead of the kernel
// by up to a quantum (or a whole compute step), so requests reach the
// resource out of time order. The resource therefore keeps a calendar of
// booked intervals and puts each request into the first free gap at or
// after its arrival time: a master that is early in simulated time is not
// penalised because another one, later in time, was called first.
// Requests that overlap in time are served first-come first-served.
#include <algorithm>
#include <iterator>
#include <map>
#include <systemc>

namespace svp {

class SharedLink {
  public:
    // Books `occupy` from no earlier than `arrival`; returns the start time.
    sc_core::sc_time book(const sc_core::sc_time& arrival, const sc_core::sc_time& occupy) {
        prune(sc_core::sc_time_stamp());
        busy_ += occupy;
        if (occupy == sc_core::SC_ZERO_TIME) return arrival;
        sc_core::sc_time t = arrival;
        // first interval that ends after t
        auto it = busy_map_.upper_bound(t);
        if (it != busy_map_.begin()) {
            auto prev = std::prev(it);
            if (prev->second > t) it = prev;
        }
        for (; it != busy_map_.end(); ++it) {
            if (it->first >= t + occupy) break;  // the gap before this interval fits
            t = std::max(t, it->second);
        }
        insert(t, t + occupy);
        return t;
    }
    // A transaction whose beats are spread over `span` (single beats issued
    // one per round trip, or pipelined behind a compute loop): booked as
    // `chunks` pieces at even intervals. Returns the delay it accumulated.
    // Pieces of kSpreadBeats beats keep the collisions between masters close
    // to what beat-level arbitration gives without booking every beat.
    static constexpr int kSpreadBeats = 16;
    // `catch_up`: the master keeps several requests outstanding (pipelined
    // reads, DMA), so a piece that was held up does not delay the pieces
    // after it beyond the end of the one before; without it (dependent
    // single beats) every hold-up adds to all that follow.
    sc_core::sc_time book_spread(const sc_core::sc_time& arrival, const sc_core::sc_time& occupy,
                                 const sc_core::sc_time& span, int chunks, bool catch_up = false) {
        if (chunks <= 1) return book(arrival, occupy) - arrival;
        // span <= occupy: back to back pieces, which other masters' pieces may
        // still interleave with (no master holds the resource for a whole
        // long transfer, as with round-robin arbitration of bursts)
        const sc_core::sc_time piece = occupy / double(chunks),
                               step = std::max(span, occupy) / double(chunks);
        sc_core::sc_time late = sc_core::SC_ZERO_TIME, end = arrival;
        for (int i = 0; i < chunks; ++i) {
            const sc_core::sc_time ideal = arrival + step * double(i);
            const sc_core::sc_time want = catch_up ? std::max(ideal, end) : ideal + late;
            const sc_core::sc_time start = book(want, piece);
            end = start + piece;
            late = catch_up ? std::max(sc_core::SC_ZERO_TIME, end - (ideal + piece)) : late + (start - want);
        }
        return late;
    }
    const sc_core::sc_time& busy() const { return busy_; }

  private:
    void insert(sc_core::sc_time s, sc_core::sc_time e) {
        auto next = busy_map_.lower_bound(s);
        if (next != busy_map_.begin()) {  // merge with an interval ending at s
            auto prev = std::prev(next);
            if (prev->second == s) {
                s = prev->first;
                busy_map_.erase(prev);
            }
        }
        next = busy_map_.find(e);
        if (next != busy_map_.end()) {  // merge with one starting at e
            e = next->second;
            busy_map_.erase(next);
        }
        busy_map_[s] = e;
    }
    void prune(const sc_core::sc_time& now) {
        while (!busy_map_.empty() && busy_map_.begin()->second <= now) busy_map_.erase(busy_map_.begin());
    }

    std::map<sc_core::sc_time, sc_core::sc_time> busy_map_;  // start -> end, disjoint
    sc_core::sc_time busy_ = sc_core::SC_ZERO_TIME;
};

}  // namespace svp
