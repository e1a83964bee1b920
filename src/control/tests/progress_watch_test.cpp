// The progress count (control/progress_watch.hpp): periods since an AGV last came closer to its
// goal than before, whether it moved or not; a new goal starts it afresh.
#include <gtest/gtest.h>

#include "control/progress_watch.hpp"

using namespace agvroute;

TEST(ProgressWatch, CountsPeriodsWithoutANewBestDistance) {
  ProgressWatch watch;
  EXPECT_EQ(watch.update(7, 10), 0);  // a new goal
  EXPECT_EQ(watch.update(7, 8), 0);   // closer
  EXPECT_EQ(watch.update(7, 9), 1);   // back, moving
  EXPECT_EQ(watch.update(7, 8), 2);   // forth again: no closer than before
  EXPECT_EQ(watch.update(7, 8), 3);   // standing
  EXPECT_EQ(watch.update(7, 7), 0);   // closer than ever
  EXPECT_EQ(watch.update(7, 7), 1);
  EXPECT_EQ(watch.update(3, 20), 0);  // the next goal: afresh, however far
  EXPECT_EQ(watch.update(3, 21), 1);
  EXPECT_EQ(watch.update(-1, 0), 0);  // idle
  EXPECT_EQ(watch.update(3, 21), 0);  // the same node as goal again is a new goal
  EXPECT_EQ(watch.periods(), 0);
}
