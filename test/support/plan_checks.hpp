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

}  // namespace armada
