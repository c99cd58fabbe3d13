#pragma once
// Trajectories the planning and shortcutting tests share: planned ones to start from, and the
// checks every returned trajectory must pass.
#include <string>
#include <vector>

#include "armada/collision/checker.hpp"
#include "armada/planning/trajectory.hpp"

namespace armada {

// Largest per-robot L1 step between consecutive samples.
double largest_step(const Scene& scene, const Trajectory& t);

// A composite RRT-Connect trajectory between two named poses of the scene's pose file (a fatal
// test failure when planning fails).
Trajectory planned_trajectory(CollisionChecker& checker, const std::string& start_pose,
                              const std::string& goal_pose, std::uint64_t seed);

// A request between two named poses of a shipped scene (its pose file).
struct ShippedRequest {
  const char* scene;
  const char* start;
  const char* goal;
};
// The trajectories the TPG and execution suites run on: RRT-Connect or CBS-MP (600-sample
// roadmaps, cached in `cache_dir`), 20 s budget, seed 3, then 0.2 s of DTS. Failures are test
// failures (the caller checks HasFailure()).
Trajectory planned_and_shortcut(CollisionChecker& checker, const ShippedRequest& request,
                                bool cbs, const std::string& cache_dir);

// Same start and goal as `before`, no longer, within the velocity bound, and valid on dense
// re-validation by both checkers.
void expect_valid_shortcut(const Trajectory& before, const Trajectory& after,
                           CollisionChecker& used, CollisionChecker& other);

}  // namespace armada
