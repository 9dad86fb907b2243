// The shared-resource calendar: gap filling, out-of-order arrivals, spreading.
#include <gtest/gtest.h>
#include <random>
#include "svp/vp/link.h"
#include "tests/plain_link.h"

using sc_core::sc_time;
using sc_core::SC_NS;

static sc_time ns(double v) { return sc_time(v, SC_NS); }

TEST(SharedLink, ServesBackToBackWhenBusy) {
    svp::SharedLink l;
    EXPECT_EQ(l.fill(ns(0), ns(100)), ns(100));
    EXPECT_EQ(l.fill(ns(50), ns(100)), ns(200));  // waits for the first
    EXPECT_EQ(l.busy(), ns(200));
}

TEST(SharedLink, EarlierArrivalUsesTheGapBeforeALaterBooking) {
    svp::SharedLink l;
    EXPECT_EQ(l.fill(ns(1000), ns(100)), ns(1100));  // booked first, later in time
    EXPECT_EQ(l.fill(ns(0), ns(100)), ns(100));      // not held back by it
}

TEST(SharedLink, FillsShortGapsPiecewise) {
    svp::SharedLink l;
    l.fill(ns(10), ns(10));  // busy [10,20)
    l.fill(ns(30), ns(10));  // busy [30,40)
    // 25 ns from 0: [0,10) + [20,30) + [40,45)
    EXPECT_EQ(l.fill(ns(0), ns(25)), ns(45));
    EXPECT_EQ(l.fill(ns(0), ns(5)), ns(50));  // everything up to 45 is taken now
}

TEST(SharedLink, SpreadPiecesLeaveRoomForOthers) {
    svp::SharedLink l;
    // 100 ns of work spread over 1000 ns in 10 pieces: no lateness when alone
    EXPECT_EQ(l.book_spread(ns(0), ns(100), ns(1000), 10), sc_core::SC_ZERO_TIME);
    // another master in the same window still gets through almost at once
    EXPECT_LE(l.fill(ns(0), ns(50)), ns(70));
}

TEST(SharedLink, CatchUpVersusDependentLateness) {
    svp::SharedLink a, b;
    a.fill(ns(0), ns(50));
    b.fill(ns(0), ns(50));
    // 4 pieces of 10 ns every 100 ns, the first held up by 50 ns
    EXPECT_EQ(a.book_spread(ns(0), ns(40), ns(400), 4, true), sc_core::SC_ZERO_TIME);  // outstanding: recovers
    EXPECT_EQ(b.book_spread(ns(0), ns(40), ns(400), 4, false), ns(50));                // dependent: carries it
}

// ---------------------------------------------------------------------------
// The flat calendar against the deliberately plain one of tests/plain_link.h
// (a std::map, each piece searched and inserted on its own). Every result,
// the busy time and the number of intervals held must be identical on random
// workloads that mix what the SoC's masters do.
namespace {

using svp::test::PlainLink;

sc_time ps(uint64_t v) { return sc_time::from_value(v); }

}  // namespace

TEST(SharedLink, SameAsAPlainMapCalendarOnRandomTraffic) {
    std::mt19937_64 rng(20240611);
    for (int trial = 0; trial < 40; ++trial) {
        svp::SharedLink flat;
        PlainLink plain;
        uint64_t now = 0;
        const int masters = 1 + int(rng() % 6);
        std::vector<uint64_t> local(masters, 0);  // each master's own time, ahead of the kernel
        for (int op = 0; op < 400; ++op) {
            const int m = int(rng() % masters);
            // the kernel advances now and then; a master runs ahead of it by up to ~1 ms
            if (rng() % 8 == 0) now += rng() % 20000;
            local[m] = std::max(local[m], now) + rng() % 3000;
            const uint64_t arrival = local[m] + (rng() % 4 == 0 ? rng() % 1000000 : 0);
            const uint64_t occupy = rng() % 7 == 0 ? 0 : 1 + rng() % (rng() % 2 ? 200 : 20000);
            const uint64_t span = rng() % 3 == 0 ? 0 : rng() % 2000000;
            const int chunks = int(rng() % 3 == 0 ? 1 + rng() % 3 : 1 + rng() % 64);
            const bool catch_up = rng() % 2;
            const sc_time a = flat.book_spread_at(ps(now), ps(arrival), ps(occupy), ps(span), chunks, catch_up);
            const sc_time b = plain.book_spread(ps(now), ps(arrival), ps(occupy), ps(span), chunks, catch_up);
            ASSERT_EQ(a, b) << "trial " << trial << " op " << op;
            ASSERT_EQ(flat.busy(), plain.busy()) << "trial " << trial << " op " << op;
            ASSERT_EQ(flat.intervals(), plain.intervals()) << "trial " << trial << " op " << op;
            if (rng() % 5 == 0) {  // a plain fill too
                const uint64_t t = std::max(local[m], now) + rng() % 5000, o = rng() % 500;
                ASSERT_EQ(flat.fill_at(ps(now), ps(t), ps(o)), plain.fill(ps(now), ps(t), ps(o)));
            }
        }
    }
}

TEST(SharedLink, AdjacentPiecesAreHeldAsOneInterval) {
    svp::SharedLink l;
    // 8 back-to-back pieces of 10 ns (span <= occupy): one busy interval [0, 80)
    EXPECT_EQ(l.book_spread_at(ns(0), ns(0), ns(80), ns(0), 8, true), sc_core::SC_ZERO_TIME);
    EXPECT_EQ(l.intervals(), 1u);
    EXPECT_EQ(l.fill_at(ns(0), ns(0), ns(5)), ns(85));  // the gap after it, not one inside
    EXPECT_EQ(l.intervals(), 1u);
    // intervals that ended are forgotten
    l.fill_at(ns(0), ns(200), ns(10));
    EXPECT_EQ(l.intervals(), 2u);
    l.fill_at(ns(100), ns(300), ns(10));
    EXPECT_EQ(l.intervals(), 2u);  // [0,85) dropped, [300,310) added
}
