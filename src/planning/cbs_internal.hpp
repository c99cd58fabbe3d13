#pragma once
// CBS-MP's parts (see armada/planning/cbs.hpp for the algorithm), shared by the files that make
// it up: cbs_timeline.cpp (paths as composite timesteps), cbs_low_level.cpp (space-time A*),
// cbs_conflicts.cpp (conflict detection and splitting), cbs_roadmap_ends.cpp (start and goal on
// the roadmaps) and cbs.cpp (the constraint tree).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <set>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include "armada/collision/motion.hpp"
#include "armada/planning/planner.hpp"
#include "armada/planning/roadmap.hpp"

namespace armada::cbs {

using Clock = std::chrono::steady_clock;

// A constraint on one robot. Vertex constraints hold at `time`; edge constraints on the action
// (move or wait) from `time` to `time + 1`.
struct Constraint {
  int time = 0;
  bool edge = false;
  bool avoid = false;      // true: stay clear of robot `other` at its from/to; false: forbidden
  int from = -1, to = -1;  // forbidden: own vertices; avoid: `other`'s vertices
  int other = -1;
  int samples = 1;  // avoid edge: interpolation samples of the composite timestep it came from
};

struct Conflict {
  int time = 0;  // vertex: at time; edge: from time to time + 1
  bool edge = false;
  int a = -1, b = -1;  // robots, a < b; a == b for a solo conflict
  int samples = 1;
  // Solo: robot b's edge hits itself or the scene at this timestep's samples, which need not be
  // the states its roadmap edge was checked at (the timestep is stretched to its slowest robot).
  bool solo = false;
};

// A constraint-tree node.
struct CtNode {
  std::vector<std::vector<int>> paths;               // vertex per timestep, per robot
  std::vector<std::vector<Constraint>> constraints;  // per robot
  int makespan = 0;
  int conflicts = 0;
  Conflict first;
};

// A robot's vertex at timestep t; after its path ends it stays at the last one (its goal).
inline int vertex_at(const std::vector<int>& path, int t) {
  return path[std::min<std::size_t>(static_cast<std::size_t>(t), path.size() - 1)];
}

// The robots' vertex paths as composite configurations, one a timestep, and the samples of a
// timestep as time_parametrize places them (stretched to its slowest robot at max_velocity,
// sampled at dt), so conflicts are found where the trajectory will be.
class Timeline {
 public:
  Timeline(const Scene& scene, const PlanRequest& request, const std::vector<Roadmap>& roadmaps);

  int robots() const { return static_cast<int>(offset_.size()); }
  int offset(int r) const { return offset_[r]; }
  int dof(int r) const { return dof_[r]; }
  const Roadmap& roadmap(int r) const { return roadmaps_[r]; }
  const std::vector<double>& start() const { return request_.start; }

  // The composite configuration at timestep t, as its vertices hold it.
  void composite(const std::vector<std::vector<int>>& paths, int t, std::vector<double>& q) const;
  // `to` (composite) moved by whole turns on continuous joints to within half a turn of `from`:
  // the timestep from -> to then takes the shortest way round, as its roadmap edges were checked.
  void unwrap_step(const std::vector<double>& from, std::vector<double>& to) const;
  // Robot r's vertex `to` the same way, seen from its configuration `from` (dof(r) values).
  void unwrap_robot(int r, const double* from, const double* to, double* out) const;
  // Every timestep's composite configuration, each unwrapped toward the one before, so that the
  // trajectory runs on through +-pi.
  std::vector<std::vector<double>> waypoints(const std::vector<std::vector<int>>& paths) const;
  // Samples of a timestep whose slowest robot moves an L1 distance `worst` (0 when none moves).
  int samples(double worst) const;
  // Samples of the composite timestep a -> b.
  int samples(const std::vector<double>& a, const std::vector<double>& b) const;
  // Samples k / n, k = 1..n, of a -> b (b exactly at k = n), into qs (n rows).
  static void interpolate(const std::vector<double>& a, const std::vector<double>& b, int n,
                          std::vector<double>& qs);

 private:
  const PlanRequest& request_;
  const std::vector<Roadmap>& roadmaps_;
  std::vector<int> offset_, dof_;
  std::vector<const std::vector<JointInfo>*> joints_;
};

enum class LowLevelStatus { kFound, kNoPath, kTimedOut };

// Space-time A* for one robot on its roadmap, under that robot's constraints. Robots whose
// `moving` entry is 0 hold their start: they are static obstacles to the others, whose roadmap
// vertices and edges that hit them are skipped (checked once, on first use).
class LowLevel {
 public:
  // `time_limit` seconds per search, never past `deadline` or a raised `stop`.
  LowLevel(CollisionChecker& checker, const Timeline& timeline, std::vector<int> starts,
           std::vector<int> goals, PlanStats& stats, Clock::time_point deadline, double time_limit,
           const std::atomic<bool>* stop, std::vector<char> moving);

  LowLevelStatus search(int r, const std::vector<Constraint>& constraints, std::vector<int>& path);
  // After robot r's roadmap grew (cbs::join_around_held).
  void roadmap_changed(int r);

 private:
  using ByTime = std::vector<std::vector<const Constraint*>>;
  bool allowed_vertex(int r, int w, int t, const ByTime& at);
  bool allowed_edge(int r, int v, int w, int t, const ByTime& at);
  bool collides(int r, const double* ra, const double* rb, int o, const double* oa,
                const double* ob, int n);
  bool clear_of_held(int r, int v, int w);  // robot r's step v -> w (v == w: a wait)

  CollisionChecker& checker_;
  const Timeline& timeline_;
  std::vector<int> starts_, goals_;
  PlanStats& stats_;
  Clock::time_point deadline_;
  double time_limit_;
  const std::atomic<bool>* stop_;
  std::vector<std::vector<int>> hops_to_goal_;  // per robot and vertex; -1: cannot reach it
  std::vector<char> moving_;
  std::vector<std::unordered_map<std::uint64_t, char>> clear_;  // per robot: step key -> clear?
  std::vector<double> qw_short_, ob_short_;  // allowed_edge's edge ends, the short way round
};

// Robot-robot conflicts of a node's paths, and solo ones (see Conflict).
class ConflictDetector {
 public:
  ConflictDetector(CollisionChecker& checker, const Timeline& timeline, PlanStats& stats);
  // Sets the node's makespan, conflict count and first conflict.
  void evaluate(CtNode& node);

 private:
  CollisionChecker& checker_;
  const Timeline& timeline_;
  PlanStats& stats_;
  std::vector<RobotPair> all_pairs_;
  std::vector<double> robot_qs_;
  // Robot r alone from a to b (composite; qs: the timestep's n samples, discrete checks only).
  bool robot_free(int r, const std::vector<double>& a, const std::vector<double>& b,
                  const std::vector<double>& qs, int n);
};

// The constraint tree's open nodes. With suboptimality w = 1, best-first on (makespan,
// conflicts): the first conflict-free node has the least makespan on these roadmaps. With w > 1,
// expansions alternate between that best-first choice and a focal one (Barer et al. 2014): of
// the open nodes whose makespan is at most w times the least open makespan, the one with the
// fewest conflicts (then the least makespan). Focal choices find a plan sooner where many nodes
// tie on makespan; the best-first ones keep the search from following few-conflict nodes deep
// into a subtree without a plan (on panda_two's twist_left -> twist_right, focal choices alone
// took over twice best-first's expansions). Any plan found is within w times the least makespan.
class FocalQueue {
 public:
  // w outside [1, 100] (or NaN) is taken as the nearest end (1 for NaN).
  explicit FocalQueue(double suboptimality) : w_(std::min(100.0, std::max(1.0, suboptimality))) {}
  bool empty() const { return open_.empty(); }
  void push(int makespan, int conflicts, std::size_t id) {
    open_.emplace(makespan, conflicts, id);
    if (makespan <= bound_) focal_.emplace(conflicts, makespan, id);
  }
  // The node to expand next (the queue must not be empty).
  std::size_t pop() {
    focal_turn_ = !focal_turn_;
    if (w_ == 1.0 || !focal_turn_) {
      const auto [makespan, conflicts, id] = *open_.begin();
      open_.erase(open_.begin());
      focal_.erase({conflicts, makespan, id});
      return id;
    }
    // The bound follows the least open makespan, which never falls: children are planned under
    // more constraints than their parent.
    const int least = std::get<0>(*open_.begin());
    const int bound = static_cast<int>(std::floor(w_ * least + 1e-9));
    if (bound > bound_ || focal_.empty()) {
      for (auto it = open_.lower_bound({bound_ + 1, INT_MIN, 0});
           it != open_.end() && std::get<0>(*it) <= bound; ++it)
        focal_.emplace(std::get<1>(*it), std::get<0>(*it), std::get<2>(*it));
      bound_ = std::max(bound_, bound);
    }
    const auto [conflicts, makespan, id] = *focal_.begin();
    focal_.erase(focal_.begin());
    open_.erase({makespan, conflicts, id});
    return id;
  }

 private:
  double w_;
  int bound_ = INT_MIN;
  std::set<std::tuple<int, int, std::size_t>> open_;   // makespan, conflicts, id
  std::set<std::tuple<int, int, std::size_t>> focal_;  // conflicts, makespan, id: within bound_
  bool focal_turn_ = false;  // flips at every pop: the first pop is a focal one
};

// The children's new constraints for node's first conflict, {robot, constraint} each: an
// avoidance constraint on a and a prohibition on b, or the prohibition alone when solo. A robot
// whose `moving` entry is 0 holds its start and gets no constraint: the other one avoids it.
std::vector<std::pair<int, Constraint>> split(const CtNode& node, const std::vector<char>& moving);

}  // namespace armada::cbs
