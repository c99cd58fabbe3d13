// Trapezoidal timing of a polyline's straight runs (see timed_segment.hpp).
#include "armada/execution/timed_segment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "armada/common/error.hpp"

namespace armada {
namespace {

const char* kSource = "time parametrization";
// Consecutive segments whose unit directions differ by less than this (per joint) are one
// straight line: the samples of one planned segment are collinear up to rounding.
constexpr double kStraight = 1e-9;
// Points closer than this (Euclidean, rad or m) are the same point.
constexpr double kSamePoint = 1e-12;

double distance(const double* a, const double* b, int dof) {
  double s = 0;
  for (int j = 0; j < dof; ++j) s += (a[j] - b[j]) * (a[j] - b[j]);
  return std::sqrt(s);
}

// One straight run from `from` to `to`, timed by a trapezoid: accelerate at `accel` to
// `cruise`, hold it, decelerate to rest.
struct Run {
  const double* from = nullptr;
  const double* to = nullptr;
  double length = 0, planned = 0;
  double accel = 0, cruise = 0;
  double start = 0;                          // time the run begins
  double ramp() const { return cruise / accel; }
  double hold() const { return std::max(0.0, length - cruise * cruise / accel) / cruise; }
  double duration() const { return 2 * ramp() + hold(); }

  // Arc length, speed and acceleration at time t within the run (right limit at switches).
  void at(double t, double& s, double& sd, double& sdd) const {
    const double tau = std::clamp(t - start, 0.0, duration());
    const double ta = ramp(), tc = hold();
    if (tau < ta) {
      s = 0.5 * accel * tau * tau, sd = accel * tau, sdd = accel;
    } else if (tau < ta + tc) {
      s = 0.5 * accel * ta * ta + cruise * (tau - ta), sd = cruise, sdd = 0;
    } else {
      const double rest = duration() - tau;
      s = length - 0.5 * accel * rest * rest, sd = accel * rest, sdd = -accel;
    }
    s = std::clamp(s, 0.0, length);
  }
};

// The fastest trapezoid that lasts no less than `planned` within the line's limits.
void time_run(Run& run, const JointLimits& limits) {
  const int dof = limits.dof();
  double accel = std::numeric_limits<double>::infinity();
  double top = std::numeric_limits<double>::infinity();
  for (int j = 0; j < dof; ++j) {
    const double share = std::abs(run.to[j] - run.from[j]) / run.length;
    if (share < 1e-15) continue;
    accel = std::min(accel, limits.max_acceleration[j] / share);
    if (limits.max_velocity[j] > 0) top = std::min(top, limits.max_velocity[j] / share);
  }
  const double l = run.length, t = run.planned;
  // Lasting exactly `planned`: l = v (t - v / a), the smaller root; else the triangle.
  const double slack = t * t - 4 * l / accel;
  double v = slack >= 0 ? 2 * l / (t + std::sqrt(slack)) : std::sqrt(l * accel);
  run.accel = accel;
  run.cruise = std::min(v, top);
}

}  // namespace

JointLimits robot_joint_limits(const RobotModel& model) {
  JointLimits limits;
  for (const JointInfo& j : model.joints) {
    limits.max_velocity.push_back(j.max_velocity);
    limits.max_acceleration.push_back(j.max_acceleration);
  }
  return limits;
}

JointLimits composite_joint_limits(const Scene& scene) {
  JointLimits limits;
  for (const SceneRobot& r : scene.robots()) {
    const JointLimits l = robot_joint_limits(*r.model);
    limits.max_velocity.insert(limits.max_velocity.end(), l.max_velocity.begin(),
                               l.max_velocity.end());
    limits.max_acceleration.insert(limits.max_acceleration.end(), l.max_acceleration.begin(),
                                   l.max_acceleration.end());
  }
  return limits;
}

void TimedSegment::sample(double t, double* q, double* v) const {
  if (times.empty()) return;
  if (!(t > 0) || times.size() == 1) {
    std::copy(position(0), position(0) + dof, q);
    if (v) std::copy(velocity(0), velocity(0) + dof, v);
    return;
  }
  if (t >= times.back()) {
    std::copy(position(size() - 1), position(size() - 1) + dof, q);
    if (v) std::copy(velocity(size() - 1), velocity(size() - 1) + dof, v);
    return;
  }
  const std::size_t k = std::upper_bound(times.begin(), times.end(), t) - times.begin() - 1;
  const double h = times[k + 1] - times[k];
  const double u = (t - times[k]) / h;
  const double h00 = (1 + 2 * u) * (1 - u) * (1 - u), h10 = u * (1 - u) * (1 - u);
  const double h01 = u * u * (3 - 2 * u), h11 = u * u * (u - 1);
  const double d00 = 6 * u * u - 6 * u, d10 = 3 * u * u - 4 * u + 1;
  const double d01 = 6 * u - 6 * u * u, d11 = 3 * u * u - 2 * u;
  const double *p0 = position(k), *p1 = position(k + 1), *v0 = velocity(k), *v1 = velocity(k + 1);
  for (int j = 0; j < dof; ++j) {
    q[j] = h00 * p0[j] + h10 * h * v0[j] + h01 * p1[j] + h11 * h * v1[j];
    if (v) v[j] = (d00 * p0[j] + d01 * p1[j]) / h + d10 * v0[j] + d11 * v1[j];
  }
}

TimedSegment TimedSegment::joints(int first, int count) const {
  TimedSegment out;
  out.dof = count;
  out.times = times;
  for (std::size_t k = 0; k < size(); ++k) {
    out.positions.insert(out.positions.end(), position(k) + first, position(k) + first + count);
    out.velocities.insert(out.velocities.end(), velocity(k) + first,
                          velocity(k) + first + count);
    out.accelerations.insert(out.accelerations.end(), acceleration(k) + first,
                             acceleration(k) + first + count);
  }
  return out;
}

TimedSegment time_polyline(const double* points, std::size_t count, const JointLimits& limits,
                           double planned_dt, double sample_period) {
  const int dof = limits.dof();
  if (dof <= 0 || static_cast<int>(limits.max_acceleration.size()) != dof)
    throw Error(kSource, "limits", "one velocity and one acceleration limit per joint");
  for (int j = 0; j < dof; ++j) {
    if (!(limits.max_acceleration[j] > 0) || !std::isfinite(limits.max_acceleration[j]))
      throw Error(kSource, "max_acceleration", "must be positive and finite for every joint");
    if (!(limits.max_velocity[j] >= 0) || !std::isfinite(limits.max_velocity[j]))
      throw Error(kSource, "max_velocity", "must be finite and not negative");
  }
  if (!(planned_dt > 0) || !std::isfinite(planned_dt))
    throw Error(kSource, "dt", "must be positive");
  if (!(sample_period > 0) || !std::isfinite(sample_period))
    throw Error(kSource, "sample_period", "must be positive");
  if (count == 0) throw Error(kSource, "points", "the polyline has no point");
  // Joint values beyond 1e6 (rad or m) are no arm's; refusing them keeps every norm finite.
  for (std::size_t i = 0; i < count * dof; ++i)
    if (!(std::abs(points[i]) <= 1e6)) throw Error(kSource, "points", "not finite or beyond 1e6");

  // Distinct points, then maximal straight runs between them.
  std::vector<const double*> distinct = {points};
  for (std::size_t i = 1; i < count; ++i)
    if (distance(points + i * dof, distinct.back(), dof) > kSamePoint)
      distinct.push_back(points + i * dof);
  std::vector<Run> runs;
  std::vector<double> direction(dof), previous(dof);
  for (std::size_t i = 0; i + 1 < distinct.size(); ++i) {
    const double length = distance(distinct[i], distinct[i + 1], dof);
    bool straight = !runs.empty();
    for (int j = 0; j < dof; ++j) {
      direction[j] = (distinct[i + 1][j] - distinct[i][j]) / length;
      straight = straight && std::abs(direction[j] - previous[j]) <= kStraight;
    }
    if (straight) {
      runs.back().to = distinct[i + 1];
      runs.back().planned += planned_dt;
    } else {
      Run run;
      run.from = distinct[i];
      run.to = distinct[i + 1];
      run.planned = planned_dt;
      runs.push_back(run);
    }
    previous.swap(direction);
  }
  double clock = 0;
  for (Run& run : runs) {
    run.length = distance(run.from, run.to, dof);
    time_run(run, limits);
    run.start = clock;
    clock += run.duration();
  }

  // Refused cheaply: a period so fine against the motion that the samples would not fit.
  if (clock / sample_period > 1e6)
    throw Error(kSource, "sample_period", "more than a million samples for this motion");
  TimedSegment out;
  out.dof = dof;
  auto add = [&](double t, const Run* run, bool corner) {
    std::vector<double> q(dof), v(dof, 0.0), a(dof, 0.0);
    if (!run) {
      std::copy(distinct.back(), distinct.back() + dof, q.begin());
    } else {
      double s = 0, sd = 0, sdd = 0;
      run->at(t, s, sd, sdd);
      const double f = s / run->length;
      for (int j = 0; j < dof; ++j) {
        const double share = (run->to[j] - run->from[j]) / run->length;
        q[j] = run->from[j] + f * (run->to[j] - run->from[j]);
        v[j] = sd * share;
        a[j] = corner ? 0.0 : sdd * share;
      }
    }
    out.times.push_back(t);
    out.positions.insert(out.positions.end(), q.begin(), q.end());
    out.velocities.insert(out.velocities.end(), v.begin(), v.end());
    out.accelerations.insert(out.accelerations.end(), a.begin(), a.end());
  };
  for (const Run& run : runs) {
    // The switches of the profile, and the sampling grid between them.
    std::vector<double> ts = {run.start, run.start + run.ramp(),
                              run.start + run.ramp() + run.hold()};
    const double end = run.start + run.duration();
    for (double m = std::ceil(run.start / sample_period); m * sample_period < end; ++m)
      ts.push_back(m * sample_period);
    std::sort(ts.begin(), ts.end());
    // At a corner the acceleration turns from one line to the next: its sample carries 0, so
    // that a controller interpolating accelerations too (quintic) keeps every interval on its
    // own line (positions, velocities and accelerations of both ends along it).
    const bool turns = &run != &runs.front();
    for (double t : ts)
      if (t < end - 1e-12 && (out.times.empty() || t > out.times.back() + 1e-12))
        add(t, &run, turns && t <= run.start + 1e-12);
  }
  add(clock, nullptr, true);
  return out;
}

}  // namespace armada
