// The shared-resource calendar: gap filling, out-of-order arrivals, spreading.
#include <gtest/gtest.h>
#include "svp/vp/link.h"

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
