#pragma once
// Controller-ready motion: a joint-space polyline timed so that no joint exceeds its velocity or
// acceleration limit, and sampled with positions, velocities and accelerations the way a
// follow-joint-trajectory goal carries them.
//
// The path is never changed. A TPG certifies the straight segments between its nodes, so a
// controller must follow exactly those lines: blending corners (as time-optimal
// parametrizations do) would leave them. Each maximal straight run of the polyline gets a
// trapezoidal speed profile along the line, starting and ending at rest; every joint moves in
// proportion, so the arm stays on the line. A run lasts as long as the plan gave it (its
// samples times the planned dt) whenever the limits allow that, and no less.
#include <cstddef>
#include <string>
#include <vector>

#include "armada/scene/scene.hpp"

namespace armada {

// Per joint; a velocity of 0 means none is given (the planned speed alone then bounds it).
struct JointLimits {
  std::vector<double> max_velocity, max_acceleration;
  int dof() const { return static_cast<int>(max_velocity.size()); }
};
JointLimits robot_joint_limits(const RobotModel& model);
JointLimits composite_joint_limits(const Scene& scene);  // every robot's joints in scene order

// Samples of a timed motion from its start (times[0] = 0), `dof` joints each.
struct TimedSegment {
  int dof = 0;
  std::vector<double> times;
  std::vector<double> positions, velocities, accelerations;  // times.size() * dof, row-major
  // Non-empty: the segment is a skill (its name), which a controller runs as one unit at its
  // own pace (a simulated one for a random duration: DelayModel::skill_min..max); the times
  // are its reference.
  std::string skill;

  std::size_t size() const { return times.size(); }
  double duration() const { return times.empty() ? 0 : times.back(); }
  const double* position(std::size_t k) const { return positions.data() + k * dof; }
  const double* velocity(std::size_t k) const { return velocities.data() + k * dof; }
  const double* acceleration(std::size_t k) const { return accelerations.data() + k * dof; }
  // Position (and velocity when v is given) at time t, clamped to [0, duration()]: cubic
  // Hermite between samples, as trajectory controllers interpolate positions and velocities.
  // Exact on the segments time_polyline writes, whose samples include every switch of the
  // acceleration. (Accelerations are the profile's right-hand values, 0 at corners and at the
  // end, so a quintic interpolation keeps to the lines too, though not to the exact timing.)
  void sample(double t, double* q, double* v = nullptr) const;
  // The joints [first, first + dof) of every sample (one robot's share of a composite motion).
  TimedSegment joints(int first, int count) const;
};

// Times the polyline of `count` points (`limits.dof()` joints each, row-major) whose
// consecutive points the plan spaced `planned_dt` apart, and samples it every `sample_period`
// plus at every switch of the speed profile. Repeated points are passed over (their planned
// time dropped); a single point or a still polyline gives one sample. Throws armada::Error
// (source "time parametrization") on a non-finite point, a non-positive dt or period, or a
// joint without a positive acceleration limit.
TimedSegment time_polyline(const double* points, std::size_t count, const JointLimits& limits,
                           double planned_dt, double sample_period);

}  // namespace armada
