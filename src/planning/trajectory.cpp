#include "armada/planning/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace armada {
namespace {

// Seconds robot-synchronized motion from a to b takes: the slowest robot's L1 distance.
double segment_time(const std::vector<double>& a, const std::vector<double>& b,
                    const std::vector<int>& robot_of, int robots, double max_velocity) {
  std::vector<double> l1(robots, 0.0);
  for (size_t j = 0; j < a.size(); ++j) l1[robot_of[j]] += std::abs(b[j] - a[j]);
  return *std::max_element(l1.begin(), l1.end()) / max_velocity;
}

}  // namespace

double Trajectory::makespan() const {
  if (points.empty()) return 0;
  const auto& goal = points.back();
  for (size_t k = points.size(); k-- > 0;)
    for (size_t j = 0; j < goal.size(); ++j)
      if (std::abs(points[k][j] - goal[j]) > 1e-12) return static_cast<double>(k + 1) * dt;
  return 0;
}

Trajectory time_parametrize(const std::vector<std::vector<double>>& waypoints, double dt,
                            double max_velocity, const Scene& scene) {
  Trajectory out;
  out.dt = dt;
  if (waypoints.empty()) return out;
  std::vector<int> robot_of(scene.dof());
  for (int r = 0; r < scene.robot_count(); ++r)
    for (int j = 0; j < scene.robots()[r].model->dof(); ++j)
      robot_of[scene.robots()[r].offset + j] = r;
  std::vector<double> ends{0.0};  // time at which each waypoint is reached
  for (size_t i = 0; i + 1 < waypoints.size(); ++i)
    ends.push_back(ends.back() + segment_time(waypoints[i], waypoints[i + 1], robot_of,
                                              scene.robot_count(), max_velocity));
  const int samples = static_cast<int>(std::ceil(ends.back() / dt - 1e-9));
  size_t seg = 0;
  for (int k = 0; k <= samples; ++k) {
    const double t = std::min(k * dt, ends.back());
    while (seg + 2 < ends.size() && ends[seg + 1] < t) ++seg;
    if (waypoints.size() == 1 || k == samples) {
      out.points.push_back(waypoints.back());
      continue;
    }
    const double span = ends[seg + 1] - ends[seg];
    const double f = span > 0 ? std::clamp((t - ends[seg]) / span, 0.0, 1.0) : 1.0;
    std::vector<double> q(waypoints[seg].size());
    for (size_t j = 0; j < q.size(); ++j)
      q[j] = waypoints[seg][j] + f * (waypoints[seg + 1][j] - waypoints[seg][j]);
    out.points.push_back(std::move(q));
  }
  return out;
}

bool trajectory_valid(CollisionChecker& checker, const Trajectory& trajectory) {
  if (trajectory.points.empty()) return false;
  if (!checker.valid(trajectory.points.front())) return false;
  for (size_t k = 0; k + 1 < trajectory.points.size(); ++k)
    if (!checker.motion_valid(trajectory.points[k], trajectory.points[k + 1])) return false;
  return true;
}

std::string trajectory_csv(const Scene& scene, const Trajectory& trajectory) {
  std::ostringstream out;
  out << "t";
  for (const auto& r : scene.robots())
    for (const auto& j : r.model->joints) out << "," << r.name << "_" << j.name;
  out << "\n";
  out.precision(10);
  for (size_t k = 0; k < trajectory.points.size(); ++k) {
    out << k * trajectory.dt;
    for (double v : trajectory.points[k]) out << "," << v;
    out << "\n";
  }
  return out.str();
}

}  // namespace armada
