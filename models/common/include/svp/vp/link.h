#pragma once
// A shared resource (bus segment, memory controller) that serves one
// transaction at a time. Loosely timed: initiators run ahead of the kernel
// by up to a quantum (or a whole compute step), so requests reach the
// resource out of time order. The resource therefore keeps a calendar of
// booked intervals and fills each request into the free time at and after
// its arrival: a master that is early in simulated time is not penalised
// because another one, later in time, was called first, and a transfer uses
// any gap, however short (arbitration at beat level, as round-robin does).
//
// The calendar is a flat sorted array of disjoint busy intervals [start, end)
// in kernel ticks, adjacent intervals merged (so it is the same set of
// intervals, interval for interval, as a start -> end map would hold).
// Intervals that ended before the kernel's current time are dropped from the
// front. One transaction's pieces are placed against the calendar as it was
// before the transaction (a later piece never starts before an earlier one
// ends, so it cannot collide with it) and merged in with one pass at the end:
// a transaction of k pieces costs one search, a walk over the intervals it
// spans and one array splice, instead of k tree searches and insertions.
#include <algorithm>
#include <cstdint>
#include <vector>
#include <systemc>

namespace svp {

class SharedLink {
  public:
    using ticks = sc_core::sc_time::value_type;

    // Books `occupy` of resource time from `arrival` on, filling free gaps of
    // any size in time order (arbitration at beat level: a transfer is not
    // held back until one gap fits it whole); returns when it completes.
    sc_core::sc_time fill(const sc_core::sc_time& arrival, const sc_core::sc_time& occupy) {
        return fill_at(sc_core::sc_time_stamp(), arrival, occupy);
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
        return book_spread_at(sc_core::sc_time_stamp(), arrival, occupy, span, chunks, catch_up);
    }

    // The same with the kernel's current time given (tests, benchmarks):
    // intervals that ended at or before `now` are forgotten. Arrivals are
    // never before `now` in a simulation (a delay is never negative).
    sc_core::sc_time fill_at(const sc_core::sc_time& now, const sc_core::sc_time& arrival,
                             const sc_core::sc_time& occupy) {
        begin(now.value(), arrival.value());
        busy_ += occupy;
        const ticks end = place(arrival.value(), occupy.value());
        commit();
        return sc_core::sc_time::from_value(end);
    }
    sc_core::sc_time book_spread_at(const sc_core::sc_time& now, const sc_core::sc_time& arrival,
                                    const sc_core::sc_time& occupy, const sc_core::sc_time& span, int chunks,
                                    bool catch_up = false) {
        if (chunks <= 1) return fill_at(now, arrival, occupy) - (arrival + occupy);
        // span <= occupy: back to back pieces, which other masters' pieces may
        // still interleave with (no master holds the resource for a whole
        // long transfer, as with round-robin arbitration of bursts)
        const sc_core::sc_time step = std::max(span, occupy) / double(chunks);
        const ticks piece = (occupy / double(chunks)).value(), a = arrival.value(), st = step.value();
        // step * double(i) rounds an exact product when it is below 2^53 ticks (~2.5 hours)
        const bool exact = st < (ticks(1) << 53) / ticks(chunks);
        begin(now.value(), a);
        // in ticks (exact integer arithmetic, as sc_time's own + and -)
        ticks late = 0, end = a;
        for (int i = 0; i < chunks; ++i) {
            const ticks ideal = a + (exact ? st * ticks(i) : (step * double(i)).value());
            const ticks want = catch_up ? std::max(ideal, end) : ideal + late;
            end = place(want, piece);
            late = catch_up ? std::max<ticks>(0, end - (ideal + piece)) : late + (end - (want + piece));
        }
        commit();
        busy_ += sc_core::sc_time::from_value(piece * ticks(chunks));
        return sc_core::sc_time::from_value(late);
    }
    const sc_core::sc_time& busy() const { return busy_; }
    // Intervals held now (after merging), for tests and benchmarks.
    size_t intervals() const { return cal_.size() - head_; }

  private:
    struct Interval {
        ticks start, end;
    };
    struct Pending {
        ticks start, end;
        size_t gap;  // index of the calendar's first interval after it
    };

    // Drops what ended at or before `now` and finds where `t` falls.
    void begin(ticks now, ticks t) {
        const size_t n = cal_.size();
        while (head_ < n && cal_[head_].end <= now) ++head_;
        if (head_ >= 256 && 2 * head_ >= n) {  // compact now and then: amortised O(1)
            cal_.erase(cal_.begin(), cal_.begin() + ptrdiff_t(head_));
            head_ = 0;
        }
        cursor_ = size_t(std::partition_point(cal_.begin() + ptrdiff_t(head_), cal_.end(),
                                              [t](const Interval& iv) { return iv.end <= t; }) -
                         cal_.begin());
        placed_end_ = 0;
    }

    // Moves the cursor to the first interval ending after t (t not before the
    // previous piece's end, so forward: a few steps, then a binary search).
    void seek(ticks t) {
        const size_t n = cal_.size();
        for (int k = 0; k < 8; ++k) {
            if (cursor_ == n || cal_[cursor_].end > t) return;
            ++cursor_;
        }
        cursor_ = size_t(std::partition_point(cal_.begin() + ptrdiff_t(cursor_), cal_.end(),
                                              [t](const Interval& iv) { return iv.end <= t; }) -
                         cal_.begin());
    }

    // One piece: `remaining` ticks from t on, in the gaps of the calendar.
    ticks place(ticks t, ticks remaining) {
        if (remaining == 0) return t;
        if (t < placed_end_) {  // would overlap this transaction's own pieces (not expected): merge them first
            commit();
            begin(0, t);
        }
        seek(t);
        const size_t n = cal_.size();
        while (remaining > 0) {
            if (cursor_ < n && cal_[cursor_].start <= t) {  // t is inside a busy interval
                t = cal_[cursor_].end;
                ++cursor_;
                continue;
            }
            const ticks gap_end = cursor_ == n ? t + remaining : std::min(cal_[cursor_].start, t + remaining);
            if (!pending_.empty() && pending_.back().end == t) pending_.back().end = gap_end;  // same gap
            else pending_.push_back({t, gap_end, cursor_});
            remaining -= gap_end - t;
            t = gap_end;
        }
        placed_end_ = t;
        return t;
    }

    // Merges the transaction's pieces into the calendar (touching intervals
    // join): the calendar's intervals between two pieces are copied as blocks.
    void commit() {
        if (pending_.empty()) return;
        const size_t n = cal_.size();
        size_t lo = pending_.front().gap, hi = pending_.back().gap;
        if (lo > head_ && cal_[lo - 1].end == pending_.front().start) --lo;  // joins the one before
        if (hi < n && cal_[hi].start == pending_.back().end) ++hi;          // joins the one after
        merged_.clear();
        size_t src = lo;
        auto copy_to = [&](size_t until) {  // cal_[src, until); only its first may touch what is before
            if (src == until) return;
            if (!merged_.empty() && merged_.back().end == cal_[src].start) merged_.back().end = cal_[src++].end;
            merged_.insert(merged_.end(), cal_.begin() + ptrdiff_t(src), cal_.begin() + ptrdiff_t(until));
            src = until;
        };
        for (const Pending& p : pending_) {
            copy_to(p.gap);
            if (!merged_.empty() && merged_.back().end == p.start) merged_.back().end = p.end;
            else merged_.push_back({p.start, p.end});
        }
        copy_to(hi);
        const size_t old_n = hi - lo, new_n = merged_.size();
        if (new_n > old_n) {
            cal_.resize(n + new_n - old_n);
            std::move_backward(cal_.begin() + ptrdiff_t(hi), cal_.begin() + ptrdiff_t(n), cal_.end());
        } else if (new_n < old_n) {
            std::move(cal_.begin() + ptrdiff_t(hi), cal_.end(), cal_.begin() + ptrdiff_t(lo + new_n));
            cal_.resize(n - (old_n - new_n));
        }
        std::copy(merged_.begin(), merged_.end(), cal_.begin() + ptrdiff_t(lo));
        pending_.clear();
    }

    std::vector<Interval> cal_;  // disjoint, sorted, adjacent ones merged; [head_, size) live
    size_t head_ = 0;
    size_t cursor_ = 0;                      // first interval ending after the piece being placed
    ticks placed_end_ = 0;                   // end of this transaction's last piece
    std::vector<Pending> pending_;           // this transaction's pieces, in time order
    std::vector<Interval> merged_;           // scratch for the merge
    sc_core::sc_time busy_ = sc_core::SC_ZERO_TIME;
};

}  // namespace svp
