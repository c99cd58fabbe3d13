#pragma once
// What every planner test asks of a solved request: success, exact ends, and a trajectory that
// both the planning checker and the other backend accept on dense re-validation.
#include <string>
#include <vector>

#include "armada/planning/planner.hpp"

namespace armada {

// Fatal failures return early: callers check ::testing::Test::HasFatalFailure().
void expect_solved_with_exact_ends(const PlanOutcome& r, const std::vector<double>& start,
                                   const std::vector<double>& goal, CollisionChecker& planned_with,
                                   CollisionChecker& other);

// The parts of a solved request's planning time (PlanTimes): each stage a planner runs took
// time, `preparation` only for CBS, and together they fit in planning_time, which excludes
// roadmap loads and builds.
void expect_parts_within_planning_time(const PlanOutcome& r, bool prepares_roadmaps);

}  // namespace armada
