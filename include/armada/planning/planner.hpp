#pragma once
// The planner interface: a scene (through its checker), a start and a goal composite
// configuration, a time budget and a seed in; a status, a time-parametrized trajectory and
// statistics out. The checker is a parameter, so the same planner runs on the SIMD checker or on
// the FCL baseline.
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "armada/collision/checker.hpp"
#include "armada/planning/trajectory.hpp"

namespace armada {

enum class PlanStatus {
  kSuccess,
  kTimedOut,
  kInvalidStart,
  kInvalidGoal,
  kInvalidRequest,
  kFailed
};
const char* plan_status_name(PlanStatus s);  // "success", "timed_out", "invalid_start", ...

// Where a request's planning time went, in seconds; the parts add up to planning_time but for
// bookkeeping between them. CBS's roadmap loads and builds are roadmap_time, not a part.
struct PlanTimes {
  double validation = 0;       // the request: sizes, limits, start and goal collision-free
  double preparation = 0;      // CBS: the request's copy of each roadmap, start and goal joined
  double search = 0;           // RRT-Connect's trees; CBS's constraint tree and low-level search
  double parametrization = 0;  // the path sampled at dt under the velocity limit
  double recheck = 0;          // the sampled trajectory checked densely once more
};

struct PlanStats {
  std::uint64_t iterations = 0;
  std::uint64_t tree_nodes = 0;
  std::uint64_t state_checks = 0, motion_checks = 0;
  std::uint64_t ct_expansions = 0;         // CBS: constraint-tree nodes expanded
  std::uint64_t low_level_expansions = 0;  // CBS: space-time A* states expanded
  // RRT-Connect: paths dropped because their sampled trajectory failed the re-check
  std::uint64_t refused_paths = 0;
  double roadmap_time = 0;  // seconds loading/building roadmaps (not planning time; 0 on a hit)
  PlanTimes times;
};

struct PlanRequest {
  std::vector<double> start, goal;  // composite configurations, scene order
  double time_budget = 10.0;        // seconds of planning
  std::uint64_t seed = 1;
  double dt = 0.1;            // trajectory sampling
  double max_velocity = 1.0;  // rad/s (m/s for prismatic joints), every joint
  // The robots that move (scene indices); empty: all of them. The others hold their start state
  // through the whole trajectory (their part of `goal` must equal it) and are obstacles to the
  // ones that move.
  std::vector<int> robots;
  // Called from the planning thread about every progress_interval seconds with the seconds
  // spent planning and the statistics so far (the ROS actions turn it into feedback).
  std::function<void(double elapsed, const PlanStats& stats)> progress;
  double progress_interval = 0.1;
};

struct PlanOutcome {
  PlanStatus status = PlanStatus::kFailed;
  std::string message;
  std::vector<std::vector<double>> path;  // waypoints, start first, goal last
  Trajectory trajectory;                  // the path sampled at dt
  double planning_time = 0;               // seconds, excluding scene loading
  PlanStats stats;
};

// Throttles PlanRequest::progress; cheap enough to poll in every iteration.
class ProgressTicker {
 public:
  explicit ProgressTicker(const PlanRequest& request) : request_(request) {}
  void poll(double elapsed, const PlanStats& stats) {
    if (!request_.progress || elapsed < next_) return;
    next_ = elapsed + request_.progress_interval;
    request_.progress(elapsed, stats);
  }

 private:
  const PlanRequest& request_;
  double next_ = 0;
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual const char* name() const = 0;
  // `stop`, when given, is polled often: setting it ends planning with kTimedOut.
  virtual PlanOutcome plan(CollisionChecker& checker, const PlanRequest& request,
                           const std::atomic<bool>* stop = nullptr) = 0;
};

// Per robot of the scene: 1 if the request lets it move (see PlanRequest::robots).
std::vector<char> moving_robots(const PlanRequest& request, int robot_count);
// Sets the goal of every robot the request holds (not in `robots`) to its start: a named or
// composite goal's part for a held robot is not used. Start and goal must have scene.dof()
// values.
void hold_unlisted_at_start(PlanRequest& request, const Scene& scene);

// Checks a request before planning: sizes, finite values, limits, start and goal collision-free.
// Returns kSuccess or the failure status with a message naming the field or the colliding pair.
PlanStatus validate_request(CollisionChecker& checker, const PlanRequest& request,
                            std::string& message);

}  // namespace armada
