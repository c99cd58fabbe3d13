#include "cbs_roadmap_ends.hpp"

#include <algorithm>
#include <utility>
#include <vector>

#include "rrt_connect_search.hpp"

namespace armada::cbs {
namespace {

int add_vertex(Roadmap& map, const double* q) {
  map.vertices.insert(map.vertices.end(), q, q + map.dof);
  map.adjacency.emplace_back();
  return map.size() - 1;
}

// Keeps both adjacency lists ascending, as built roadmaps have them.
void add_edge(Roadmap& map, int a, int b) {
  for (auto [from, to] : {std::pair{a, b}, std::pair{b, a}}) {
    auto& adj = map.adjacency[from];
    const auto at = std::lower_bound(adj.begin(), adj.end(), to);
    if (at == adj.end() || *at != to) adj.insert(at, to);
  }
}

}  // namespace

bool join_roadmap_ends(Roadmap& map, CollisionChecker& checker, const double* start,
                       const double* goal, const RrtConnect::Options& rrt, std::uint64_t seed,
                       const std::function<bool()>& out_of_time, PlanStats& stats,
                       RoadmapEnds& ends) {
  ends = RoadmapEnds{};
  ends.start = connect_vertex(map, checker, start);
  ends.goal = connect_vertex(map, checker, goal);
  if (ends.start >= 0 && ends.goal >= 0 && connected(map, ends.start, ends.goal)) return true;

  PlanStats rrt_stats;
  const auto path =
      rrt::connect(checker, map.robot, start, goal, rrt, seed, out_of_time, rrt_stats);
  stats.state_checks += rrt_stats.state_checks;
  stats.motion_checks += rrt_stats.motion_checks;
  if (path.empty()) return false;
  // path runs from start to goal, ends included; the ends reuse their vertices when they have one.
  if (ends.start < 0) ends.start = add_vertex(map, start);
  int previous = ends.start;
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    const int v = add_vertex(map, path[i].data());
    add_edge(map, previous, v);
    previous = v;
  }
  if (ends.goal < 0) ends.goal = add_vertex(map, goal);
  add_edge(map, previous, ends.goal);
  ends.by_rrt = true;
  return true;
}

bool join_around_held(Roadmap& map, CollisionChecker& checker, const PlanRequest& request,
                      int robot, const RoadmapEnds& ends, const RrtConnect::Options& rrt,
                      std::uint64_t seed, const std::function<bool()>& out_of_time,
                      PlanStats& stats) {
  const Scene& scene = checker.scene();
  const int offset = scene.robots()[robot].offset;
  std::vector<double> goal = request.start;
  std::copy(request.goal.begin() + offset, request.goal.begin() + offset + map.dof,
            goal.begin() + offset);
  std::vector<char> alone(static_cast<std::size_t>(scene.robot_count()), 0);
  alone[robot] = 1;
  PlanStats rrt_stats;
  const auto path = rrt::connect(checker, rrt::kComposite, request.start.data(), goal.data(), rrt,
                                 seed, out_of_time, rrt_stats, alone);
  stats.state_checks += rrt_stats.state_checks;
  stats.motion_checks += rrt_stats.motion_checks;
  if (path.empty()) return false;
  int previous = ends.start;
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    const int v = add_vertex(map, path[i].data() + offset);
    add_edge(map, previous, v);
    previous = v;
  }
  add_edge(map, previous, ends.goal);
  return true;
}

Roadmap held_roadmap(int robot, int dof, const double* start, RoadmapEnds& ends) {
  Roadmap map;
  map.robot = robot;
  map.dof = dof;
  ends = RoadmapEnds{};
  ends.start = ends.goal = add_vertex(map, start);
  return map;
}

}  // namespace armada::cbs
