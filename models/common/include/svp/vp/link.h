#pragma once
// A shared resource (bus segment, memory controller) that serves one
// transaction at a time. Loosely timed: initiators run ahead of the kernel
// by up to a quantum (or a whole compute step), so requests reach the
// resource out of time order. The resource therefore keeps a calendar of
// booked intervals and fills each request into the free time at and after
// its arrival: a master that is early in simulated time is not penalised
// because another one, later in time, was called first, and a transfer uses
// any gap, however short (arbitration at beat level, as round-robin does).
#include <algorithm>
#include <iterator>
#include <map>
#include <systemc>

namespace svp {

class SharedLink {
  public:
    // Books `occupy` of resource time from `arrival` on, filling free gaps of
    // any size in time order (arbitration at beat level: a transfer is not
    // held back until one gap fits it whole); returns when it completes.
    sc_core::sc_time fill(const sc_core::sc_time& arrival, const sc_core::sc_time& occupy) {
        prune(sc_core::sc_time_stamp());
        busy_ += occupy;
        sc_core::sc_time t = arrival, remaining = occupy;
        while (remaining > sc_core::SC_ZERO_TIME) {
            auto it = first_ending_after(t);
            if (it != busy_map_.end() && it->first <= t) {  // t is inside a busy interval
                t = it->second;
                continue;
            }
            const sc_core::sc_time gap_end = it == busy_map_.end() ? t + remaining : std::min(it->first, t + remaining);
            insert(t, gap_end);
            remaining -= gap_end - t;
            t = gap_end;
        }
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
        if (chunks <= 1) return fill(arrival, occupy) - (arrival + occupy);
        // span <= occupy: back to back pieces, which other masters' pieces may
        // still interleave with (no master holds the resource for a whole
        // long transfer, as with round-robin arbitration of bursts)
        const sc_core::sc_time piece = occupy / double(chunks),
                               step = std::max(span, occupy) / double(chunks);
        sc_core::sc_time late = sc_core::SC_ZERO_TIME, end = arrival;
        for (int i = 0; i < chunks; ++i) {
            const sc_core::sc_time ideal = arrival + step * double(i);
            const sc_core::sc_time want = catch_up ? std::max(ideal, end) : ideal + late;
            end = fill(want, piece);
            late = catch_up ? std::max(sc_core::SC_ZERO_TIME, end - (ideal + piece)) : late + (end - (want + piece));
        }
        return late;
    }
    const sc_core::sc_time& busy() const { return busy_; }

  private:
    // The interval containing t or the first one after it.
    std::map<sc_core::sc_time, sc_core::sc_time>::iterator first_ending_after(const sc_core::sc_time& t) {
        auto it = busy_map_.upper_bound(t);
        if (it != busy_map_.begin()) {
            auto prev = std::prev(it);
            if (prev->second > t) return prev;
        }
        return it;
    }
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
