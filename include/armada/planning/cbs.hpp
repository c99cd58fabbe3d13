#pragma once
// CBS-MP (conflict-based search for multiple arms) on one PRM roadmap per arm.
//
// Low level: space-time A* per arm over (vertex, timestep) with a wait action, one timestep per
// move or wait, heuristic = hop distance to the goal (BFS); a robot may stop at its goal only
// after the last constraint on it. High level: best-first on makespan (timesteps), ties by the
// number of conflicting (timestep, pair)s; or focal search (Options::suboptimality). Conflicts are
// robot-robot only and are found on the same samples the time-parametrized trajectory uses (each
// timestep stretched to its slowest robot at max_velocity, sampled at dt), so a conflict-free node
// re-validates densely. Asymmetric split of a conflict between robots i < j at timestep t: child 1
// makes i avoid j's volume at j's configuration (or motion) at t, checked with real collision
// checks; child 2 forbids j that vertex (or that edge) at t.
//
// Roadmaps come from load_or_build (disk cache) and are kept in memory by the planner object;
// their load/build time goes to PlanStats::roadmap_time, not planning_time (0 when every arm's
// roadmap is already in memory). Start and goal join a per-request copy with connect_vertex,
// whose making is planning time; when an arm's start and goal end up unconnected or in
// different components, a single-arm RRT-Connect path between them (self + environment, seeded
// from the request seed, within the time budget) is added to that copy.
#include <map>
#include <string>

#include "armada/planning/planner.hpp"
#include "armada/planning/roadmap.hpp"
#include "armada/planning/rrt_connect.hpp"

namespace armada {

class Cbs final : public Planner {
 public:
  struct Options {
    RoadmapOptions roadmap;        // per arm; samples = 5000 as in the paper's benchmark
    std::string cache_dir;         // roadmap cache; empty = default_roadmap_cache_dir()
    double low_level_time = 10.0;  // seconds per space-time A* search (and the budget's rest)
    RrtConnect::Options fallback;  // single-arm RRT-Connect joining a start and goal (L1 step)
    // 1: the constraint tree best-first on makespan (the least makespan on these roadmaps); w > 1:
    // focal search, a plan within w times the least makespan, found where ties would stall.
    // Default 2: every benchmark instance solved (README, "Planning").
    double suboptimality = 2.0;
  };
  Cbs() = default;
  explicit Cbs(Options options) : options_(std::move(options)) {}
  const char* name() const override { return "cbs"; }
  const Options& options() const { return options_; }
  PlanOutcome plan(CollisionChecker& checker, const PlanRequest& request,
                   const std::atomic<bool>* stop = nullptr) override;

 private:
  Options options_;
  std::map<std::string, Roadmap> roadmaps_;  // by roadmap_cache_key
  // Per key, the roadmap with the last request's start, goal and joining paths added, reset and
  // reused by the next request (cheaper than a copy per request).
  std::map<std::string, Roadmap> working_;
};

}  // namespace armada
