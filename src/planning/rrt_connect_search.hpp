#pragma once
// The RRT-Connect search itself, shared by the composite planner (RrtConnect) and by CBS-MP,
// which joins one arm's start and goal with it when that arm's roadmap does not.
#include <cstdint>
#include <functional>
#include <vector>

#include "armada/planning/planner.hpp"
#include "armada/planning/rrt_connect.hpp"

namespace armada::rrt {

// The space the trees grow in. kComposite: composite configurations, the full check
// (valid / motion_valid), distance = the largest per-robot L1. A robot index >= 0: that robot's
// own configurations alone, self + environment (robot_valid / robot_motion_valid), distance = L1.
constexpr int kComposite = -1;

// A path from start to goal (both ends included, both assumed valid), or an empty one when
// `out_of_time` (polled once an iteration) turned true first. Tries the straight motion first;
// samples with std::mt19937_64(seed), so a seed fixes the result. Adds to stats.iterations,
// state_checks and motion_checks and sets stats.tree_nodes. `moving` (composite only; empty:
// all): per robot, 0 keeps it at its start (and goal) value throughout.
std::vector<std::vector<double>> connect(CollisionChecker& checker, int robot, const double* start,
                                         const double* goal, const RrtConnect::Options& options,
                                         std::uint64_t seed,
                                         const std::function<bool()>& out_of_time, PlanStats& stats,
                                         const std::vector<char>& moving = {});

}  // namespace armada::rrt
