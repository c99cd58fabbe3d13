#pragma once
// A synchronized composite trajectory sampled on a uniform time grid.
#include <string>
#include <vector>

#include "armada/collision/checker.hpp"

namespace armada {

struct Trajectory {
  double dt = 0.1;
  std::vector<std::vector<double>> points;  // composite configurations at t = k * dt
  // Time until the last robot reaches its goal: the time of the first sample after which no
  // robot moves any more.
  double makespan() const;
};

// Every robot moves along the waypoints together; each segment lasts as long as its slowest robot
// needs at max_velocity (L1 distance per robot / max_velocity), rounded up to whole steps of dt,
// so that every waypoint is a sample. Sampled at dt, start and goal included.
Trajectory time_parametrize(const std::vector<std::vector<double>>& waypoints, double dt,
                            double max_velocity, const Scene& scene);

// Dense re-validation: every sample (full check) and every motion between consecutive samples.
bool trajectory_valid(CollisionChecker& checker, const Trajectory& trajectory);

// CSV with a header row: t, then one column per joint named robot_joint.
std::string trajectory_csv(const Scene& scene, const Trajectory& trajectory);
// Reads that CSV back: the header must name the scene's joints in order and the times must be a
// uniform grid from 0. Throws armada::Error naming `source`, the line and the field.
Trajectory trajectory_from_csv(const Scene& scene, const std::string& text,
                               const std::string& source);

}  // namespace armada
