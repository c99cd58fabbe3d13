#pragma once
// CBS-MP's per-request roadmap preparation: an arm's start and goal joined to its roadmap.
#include <cstdint>
#include <functional>
#include <string>

#include "armada/planning/planner.hpp"
#include "armada/planning/roadmap.hpp"
#include "armada/planning/rrt_connect.hpp"

namespace armada::cbs {

struct RoadmapEnds {
  int start = -1, goal = -1;  // vertices of the request's start and goal
  bool by_rrt = false;        // joined by a single-arm RRT-Connect path
};

// Adds the arm's start and goal to `map` (a per-request copy; never the cached roadmap), each
// connected to its nearest valid vertices (connect_vertex). When that leaves one of them
// unconnected or the two in different components, a single-arm RRT-Connect path from start to
// goal (self + environment only, seeded with `seed`) is added as vertices and edges, so the
// low-level search can take it. Returns false, with `ends` incomplete, when `out_of_time` turns
// true before that path is found. Counts the checks into `stats`.
bool join_roadmap_ends(Roadmap& map, CollisionChecker& checker, const double* start,
                       const double* goal, const RrtConnect::Options& rrt, std::uint64_t seed,
                       const std::function<bool()>& out_of_time, PlanStats& stats,
                       RoadmapEnds& ends);

}  // namespace armada::cbs
