#include "armada/planning/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "armada/collision/motion.hpp"
#include "armada/common/error.hpp"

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
  const auto& points = trajectory.points;
  if (points.empty()) return false;
  const std::size_t dof = static_cast<std::size_t>(checker.scene().dof());
  std::vector<double> flat;
  flat.reserve(points.size() * dof);
  for (const auto& q : points) {
    if (q.size() != dof) return false;
    flat.insert(flat.end(), q.begin(), q.end());
  }
  // The samples and the motions between them, certified or at the checker's resolution
  // (path_valid checks the samples themselves too).
  return checker.path_valid(flat.data(), points.size());
}

namespace {

std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',')
      out.emplace_back();
    else if (c != '\r' && c != ' ')
      out.back() += c;
  }
  return out;
}

}  // namespace

Trajectory trajectory_from_csv(const Scene& scene, const std::string& text,
                               const std::string& source) {
  std::vector<std::string> expected = {"t"};
  for (const auto& r : scene.robots())
    for (const auto& j : r.model->joints) expected.push_back(r.name + "_" + j.name);
  std::istringstream in(text);
  std::string line;
  int number = 0;
  auto where = [&] { return "line " + std::to_string(number); };
  Trajectory out;
  std::vector<double> times;
  std::vector<int> lines;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \r") == std::string::npos) continue;
    const auto fields = csv_fields(line);
    if (number == 1) {
      if (fields != expected)
        throw Error(source, "header",
                    "expected t and the " + std::to_string(scene.dof()) + " joints of scene '" +
                        scene.name() + "' in scene order (" + expected[1] + ", ...)");
      continue;
    }
    if (fields.size() != expected.size())
      throw Error(source, where(),
                  "has " + std::to_string(fields.size()) + " values, expected " +
                      std::to_string(expected.size()));
    std::vector<double> values;
    for (const auto& f : fields) {
      char* end = nullptr;
      const double v = std::strtod(f.c_str(), &end);
      if (f.empty() || *end != '\0' || !std::isfinite(v))
        throw Error(source, where(), "'" + f + "' is not a finite number");
      values.push_back(v);
    }
    times.push_back(values.front());
    lines.push_back(number);
    out.points.emplace_back(values.begin() + 1, values.end());
  }
  if (number == 0) throw Error(source, "", "is empty");
  if (out.points.empty()) throw Error(source, "", "has a header but no samples");
  auto line_of = [&](std::size_t k) { return "line " + std::to_string(lines[k]); };
  if (std::abs(times.front()) > 1e-9) throw Error(source, line_of(0), "t must start at 0");
  if (times.size() > 1) {
    out.dt = times[1] - times[0];
    if (!(out.dt > 0)) throw Error(source, line_of(1), "t must increase");
    for (std::size_t k = 1; k < times.size(); ++k)
      if (std::abs(times[k] - k * out.dt) > 1e-6 * std::max(1.0, k * out.dt))
        throw Error(source, line_of(k),
                    "t is not on the uniform grid of step " + std::to_string(out.dt));
  }
  return out;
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
