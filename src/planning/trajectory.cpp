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
  out.points.push_back(waypoints.front());
  for (size_t i = 0; i + 1 < waypoints.size(); ++i) {
    const auto &a = waypoints[i], &b = waypoints[i + 1];
    // Whole steps per segment: every waypoint lands on the grid, and with the checker's
    // resolution at max_velocity * dt the samples are exactly the states motion validation
    // checked on that edge.
    const double steps =
        std::ceil(segment_time(a, b, robot_of, scene.robot_count(), max_velocity) / dt - 1e-9);
    // A segment too short for a step still ends on its waypoint.
    const bool moves = a != b;
    const int n = std::max(static_cast<int>(steps), moves ? 1 : 0);
    for (int k = 1; k <= n; ++k) {
      std::vector<double> q(a.size());
      const double f = static_cast<double>(k) / n;
      for (size_t j = 0; j < q.size(); ++j) q[j] = k == n ? b[j] : a[j] + f * (b[j] - a[j]);
      out.points.push_back(std::move(q));
    }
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
