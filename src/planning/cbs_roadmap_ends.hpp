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

// When arm `robot`'s roadmap has no path around the arms that hold their start: a composite
// RRT-Connect path of that arm alone, every other arm at its start (conservative for the arms
// that move: CBS then resolves their conflicts), added to `map` from ends.start to ends.goal.
// False when `out_of_time` turns true first.
bool join_around_held(Roadmap& map, CollisionChecker& checker, const PlanRequest& request,
                      int robot, const RoadmapEnds& ends, const RrtConnect::Options& rrt,
                      std::uint64_t seed, const std::function<bool()>& out_of_time,
                      PlanStats& stats);

// The roadmap of an arm that holds its start (PlanRequest::robots): that one vertex, no edges,
// so the arm can only wait there. No roadmap needs loading for it.
Roadmap held_roadmap(int robot, int dof, const double* start, RoadmapEnds& ends);

}  // namespace armada::cbs
