#include "support/plan_checks.hpp"

#include <gtest/gtest.h>

#include "armada/planning/trajectory.hpp"

namespace armada {

void expect_solved_with_exact_ends(const PlanOutcome& r, const std::vector<double>& start,
                                   const std::vector<double>& goal, CollisionChecker& planned_with,
                                   CollisionChecker& other) {
  ASSERT_EQ(r.status, PlanStatus::kSuccess) << plan_status_name(r.status) << ": " << r.message;
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_EQ(r.path.front(), start);
  EXPECT_EQ(r.path.back(), goal);
  ASSERT_FALSE(r.trajectory.points.empty());
  EXPECT_EQ(r.trajectory.points.front(), start);
  EXPECT_EQ(r.trajectory.points.back(), goal);
  for (const auto& q : r.trajectory.points) ASSERT_EQ(q.size(), start.size());
  EXPECT_TRUE(trajectory_valid(planned_with, r.trajectory));
  EXPECT_TRUE(trajectory_valid(other, r.trajectory))
      << "the other backend rejects the trajectory (near-contact disagreement?)";
}

void expect_parts_within_planning_time(const PlanOutcome& r, bool prepares_roadmaps) {
  ASSERT_EQ(r.status, PlanStatus::kSuccess) << r.message;
  const PlanTimes& t = r.stats.times;
  EXPECT_GT(t.validation, 0.0);
  EXPECT_GT(t.search, 0.0);
  EXPECT_GT(t.parametrization, 0.0);
  EXPECT_GT(t.recheck, 0.0);
  if (prepares_roadmaps)
    EXPECT_GT(t.preparation, 0.0);
  else
    EXPECT_EQ(t.preparation, 0.0);
  const double sum = t.validation + t.preparation + t.search + t.parametrization + t.recheck;
  EXPECT_LE(sum, r.planning_time + 1e-9);
}

}  // namespace armada
