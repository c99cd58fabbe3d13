// CBS-MP's constraint-tree queue: best-first on (makespan, conflicts) at suboptimality 1; above
// it, focal choices (fewest conflicts among nodes within w times the least makespan) alternating
// with best-first ones, the first pop a focal one.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "planning/cbs_internal.hpp"

namespace armada::cbs {
namespace {

std::vector<std::size_t> drain(FocalQueue& q) {
  std::vector<std::size_t> out;
  while (!q.empty()) out.push_back(q.pop());
  return out;
}

void push_sample(FocalQueue& q) {
  q.push(10, 5, 0);  // least makespan, many conflicts
  q.push(12, 1, 1);
  q.push(15, 0, 2);  // conflict-free but 1.5 times the least makespan
  q.push(10, 3, 3);
  q.push(30, 0, 4);
}

TEST(CbsFocalQueue, AtOneItIsBestFirstOnMakespanThenConflicts) {
  FocalQueue q(1.0);
  push_sample(q);
  EXPECT_EQ(drain(q), (std::vector<std::size_t>{3, 0, 1, 2, 4}));
}

TEST(CbsFocalQueue, AboveOneFocalAndBestFirstChoicesAlternate) {
  FocalQueue q(1.5);
  push_sample(q);
  // Bound 15: of nodes 0-3, the fewest conflicts is node 2; node 4 (makespan 30) is outside.
  EXPECT_EQ(q.pop(), 2u);
  EXPECT_EQ(q.pop(), 3u);  // best-first: makespan 10, 3 conflicts
  q.push(14, 0, 5);        // within the bound already: joins the focal list at once
  EXPECT_EQ(q.pop(), 5u);
  EXPECT_EQ(q.pop(), 0u);  // best-first
  EXPECT_EQ(q.pop(), 1u);  // focal, bound 18 now that the least open makespan is 12
  EXPECT_EQ(q.pop(), 4u);
  EXPECT_TRUE(q.empty());
}

TEST(CbsFocalQueue, TheBoundFollowsTheLeastOpenMakespan) {
  FocalQueue q(1.2);
  q.push(10, 4, 0);
  q.push(13, 0, 1);  // outside 1.2 * 10
  q.push(10, 9, 3);
  EXPECT_EQ(q.pop(), 0u);  // focal within 12: node 0 has fewer conflicts than node 3
  EXPECT_EQ(q.pop(), 3u);  // best-first
  q.push(11, 2, 2);
  EXPECT_EQ(q.pop(), 1u);  // least is now 11: bound 13 takes node 1 in, conflict-free
  EXPECT_EQ(q.pop(), 2u);
}

TEST(CbsFocalQueue, OutOfRangeSuboptimalityIsClamped) {
  for (double w : {0.5, -3.0, std::numeric_limits<double>::quiet_NaN()}) {
    FocalQueue q(w);  // as 1: never an empty focal list
    push_sample(q);
    EXPECT_EQ(drain(q), (std::vector<std::size_t>{3, 0, 1, 2, 4})) << w;
  }
  FocalQueue wide(std::numeric_limits<double>::infinity());  // as 100
  push_sample(wide);
  EXPECT_EQ(drain(wide), (std::vector<std::size_t>{2, 3, 4, 0, 1}));
}

}  // namespace
}  // namespace armada::cbs
