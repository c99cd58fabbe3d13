#include "armada/planning/roadmap.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <random>
#include <utility>

#include "armada/collision/motion.hpp"
#include "armada/common/error.hpp"

namespace armada {
namespace {

void check_robot(const CollisionChecker& checker, int robot) {
  const int n = checker.scene().robot_count();
  if (robot < 0 || robot >= n)
    throw Error("roadmap", "robot",
                "index " + std::to_string(robot) + " is not in [0, " + std::to_string(n) + ")");
}

void check_options(const RoadmapOptions& o) {
  if (o.samples < 0) throw Error("roadmap", "samples", "must be >= 0");
  if (!(std::isfinite(o.radius) && o.radius > 0))
    throw Error("roadmap", "radius", "must be finite and > 0");
  if (o.max_neighbors < 0) throw Error("roadmap", "max_neighbors", "must be >= 0");
}

// Vertices within `radius` of q (excluding `self`), nearest first, ties by index; the shortest
// way round on continuous joints (an edge's motion, see roadmap.hpp).
std::vector<std::pair<double, int>> within_radius(const Roadmap& rm, const RobotModel& model,
                                                  const double* q, int self, double radius) {
  std::vector<std::pair<double, int>> out;
  for (int j = 0; j < rm.size(); ++j) {
    if (j == self) continue;
    const double d = wrapped_l1_distance(model.joints, rm.vertex(j), q);
    if (d <= radius) out.emplace_back(d, j);
  }
  return out;
}

}  // namespace

std::size_t Roadmap::edge_count() const {
  std::size_t twice = 0;
  for (const auto& a : adjacency) twice += a.size();
  return twice / 2;
}

Roadmap build_roadmap(CollisionChecker& checker, int robot, const RoadmapOptions& options,
                      const std::atomic<bool>* stop) {
  auto poll = [stop](long long i) {
    if (stop && (i & 63) == 0 && stop->load(std::memory_order_relaxed)) throw RoadmapInterrupted();
  };
  const auto started = std::chrono::steady_clock::now();
  check_robot(checker, robot);
  check_options(options);
  const RobotModel& model = *checker.scene().robots()[robot].model;
  Roadmap rm;
  rm.robot = robot;
  rm.dof = model.dof();
  rm.options = options;
  rm.key = roadmap_cache_key(checker, robot, options);
  const int dof = rm.dof;

  // Vertices: uniform in the limits, kept when valid alone (self + environment).
  std::mt19937_64 rng(options.seed);
  std::vector<double> q(dof);
  const long long max_draws = 100LL * options.samples;
  int count = 0;
  for (long long draw = 0; count < options.samples && draw < max_draws; ++draw) {
    poll(draw);
    for (int j = 0; j < dof; ++j)
      q[j] =
          std::uniform_real_distribution<double>(model.joints[j].lower, model.joints[j].upper)(rng);
    if (!checker.robot_valid(robot, q.data())) continue;
    rm.vertices.insert(rm.vertices.end(), q.begin(), q.end());
    ++count;
  }
  rm.adjacency.assign(count, {});

  // Candidate edges: each vertex's own choice of its nearest neighbours within the radius.
  std::vector<std::pair<int, int>> candidates;
  const auto closer = [](const std::pair<double, int>& a, const std::pair<double, int>& b) {
    return a < b;
  };
  for (int i = 0; i < count; ++i) {
    auto near = within_radius(rm, model, rm.vertex(i), i, options.radius);
    const std::size_t k = std::min<std::size_t>(near.size(), options.max_neighbors);
    std::partial_sort(near.begin(), near.begin() + k, near.end(), closer);
    for (std::size_t c = 0; c < k; ++c)
      candidates.emplace_back(std::min(i, near[c].second), std::max(i, near[c].second));
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());

  // Edges: kept when the motion is valid (checked from the lower index to the higher).
  std::vector<double> toward(dof);
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    poll(static_cast<long long>(c));
    const auto [a, b] = candidates[c];
    unwrap_toward(model.joints, rm.vertex(a), rm.vertex(b), toward.data());
    if (checker.robot_motion_valid(robot, rm.vertex(a), toward.data())) {
      rm.adjacency[a].push_back(b);
      rm.adjacency[b].push_back(a);
    }
  }
  for (auto& adj : rm.adjacency) std::sort(adj.begin(), adj.end());
  rm.build_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return rm;
}

bool connected(const Roadmap& rm, int a, int b) {
  std::vector<char> seen(static_cast<std::size_t>(rm.size()), 0);
  std::deque<int> queue{a};
  seen[a] = 1;
  while (!queue.empty()) {
    const int v = queue.front();
    queue.pop_front();
    if (v == b) return true;
    for (int w : rm.adjacency[v])
      if (!seen[w]) {
        seen[w] = 1;
        queue.push_back(w);
      }
  }
  return false;
}

int connect_vertex(Roadmap& rm, CollisionChecker& checker, const double* q) {
  check_robot(checker, rm.robot);
  const RobotModel& model = *checker.scene().robots()[rm.robot].model;
  if (model.dof() != rm.dof)
    throw Error("roadmap", "dof",
                "roadmap has " + std::to_string(rm.dof) + " joints, the robot " +
                    std::to_string(model.dof()));
  for (int j = 0; j < rm.dof; ++j)
    if (!std::isfinite(q[j]))
      throw Error("roadmap", "q[" + std::to_string(j) + "]", "is not finite");
  if (!checker.robot_valid(rm.robot, q)) return -1;
  auto near = within_radius(rm, model, q, -1, rm.options.radius);
  std::sort(near.begin(), near.end());
  std::vector<int> neighbours;
  std::vector<double> toward(rm.dof);
  for (const auto& [d, j] : near) {
    if (static_cast<int>(neighbours.size()) >= rm.options.max_neighbors) break;
    unwrap_toward(model.joints, q, rm.vertex(j), toward.data());
    if (checker.robot_motion_valid(rm.robot, q, toward.data())) neighbours.push_back(j);
  }
  if (neighbours.empty()) return -1;
  const int index = rm.size();
  rm.vertices.insert(rm.vertices.end(), q, q + rm.dof);
  std::sort(neighbours.begin(), neighbours.end());
  for (int j : neighbours) rm.adjacency[j].push_back(index);
  rm.adjacency.push_back(std::move(neighbours));
  return index;
}

}  // namespace armada
