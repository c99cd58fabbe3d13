#pragma once
// Numerical inverse kinematics for any loaded chain: joint values within the limits that put a
// link at a pose, by damped least squares from a seed and then from random restarts. Knows
// nothing of collisions: a caller's `accept` rejects candidates (planning/pose_goal.hpp uses it
// for collision-free goals).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "armada/common/pose.hpp"
#include "armada/model/robot_model.hpp"

namespace armada {

struct IkOptions {
  double position_tolerance = 1e-4;     // m
  double orientation_tolerance = 1e-3;  // rad; pi or more: position only
  int attempts = 64;                    // the seed first, then uniform random restarts
  int iterations = 200;                 // damped least-squares steps per attempt
  std::uint64_t seed = 1;               // of the restarts' states
};

struct IkSolution {
  bool found = false;
  std::vector<double> joints;  // the robot's joints, when found
  // Of the solution, else of the closest candidate any attempt reached.
  double position_error = 0, orientation_error = 0;
  int attempts = 0;  // attempts made
  int rejected = 0;  // converged candidates that `accept` turned down
};

// The largest distance from the base at which any joint values can put `link`'s origin (an
// upper bound: the chain's offsets and prismatic travel laid end to end).
double reach_bound(const RobotModel& model, int link);

// Joint values that put link `link` at `target` (in the robot's base frame) within the
// tolerances. `seed` (dof values, may be null) is tried first, clamped into the limits.
// `accept` (may be empty) sees every candidate within tolerance and may turn it down.
IkSolution solve_ik(const RobotModel& model, int link, const Pose& target, const double* seed,
                    const IkOptions& options,
                    const std::function<bool(const double* joints)>& accept = {});

}  // namespace armada
