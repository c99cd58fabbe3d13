#include "armada/planning/rrt_connect.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <utility>

#include "armada/collision/motion.hpp"
#include "rrt_connect_search.hpp"
#include "stage_timer.hpp"

namespace armada {
namespace rrt {
namespace {

// One coordinate of the search space: where it sits in a configuration and its joint limits.
struct Coordinate {
  int index;
  double lower, upper;
};

// The configuration space of the whole scene (robot == kComposite) or of one robot. In the
// composite space, robots whose `moving` entry is 0 are not sampled: they keep the values of
// the configurations the trees start from.
class Space {
 public:
  Space(CollisionChecker& checker, int robot, const std::vector<char>& moving)
      : checker_(checker), robot_(robot) {
    const Scene& scene = checker.scene();
    size_ = robot == kComposite ? scene.dof() : scene.robots()[robot].model->dof();
    for (int r = 0; r < scene.robot_count(); ++r) {
      if (robot != kComposite && r != robot) continue;
      if (robot == kComposite && !moving.empty() && !moving[r]) continue;
      const auto& sr = scene.robots()[r];
      const int first = robot == kComposite ? sr.offset : 0;
      ranges_.emplace_back(first, sr.model->dof());
      for (int j = 0; j < sr.model->dof(); ++j)
        coordinates_.push_back({first + j, sr.model->joints[j].lower, sr.model->joints[j].upper});
    }
  }

  int dof() const { return size_; }  // values in a configuration
  const std::vector<Coordinate>& coordinates() const { return coordinates_; }

  // The largest L1 distance of any one robot.
  double distance(const double* a, const double* b) const {
    double worst = 0;
    for (const auto& [first, n] : ranges_)
      worst = std::max(worst, l1_distance(a + first, b + first, n));
    return worst;
  }
  bool valid(const double* q) {
    return robot_ == kComposite ? checker_.valid(q) : checker_.robot_valid(robot_, q);
  }
  bool motion_valid(const double* a, const double* b) {
    return robot_ == kComposite ? checker_.motion_valid(a, b)
                                : checker_.robot_motion_valid(robot_, a, b);
  }

 private:
  CollisionChecker& checker_;
  int robot_;
  int size_ = 0;
  std::vector<std::pair<int, int>> ranges_;  // first coordinate and count, per robot
  std::vector<Coordinate> coordinates_;      // in sampling order
};

// A tree with configurations stored flat, `dof` doubles a node.
struct Tree {
  int dof;
  std::vector<double> nodes;
  std::vector<int> parent;
  const double* at(int i) const { return nodes.data() + static_cast<size_t>(i) * dof; }
  int size() const { return static_cast<int>(parent.size()); }
  int add(const double* q, int from) {
    nodes.insert(nodes.end(), q, q + dof);
    parent.push_back(from);
    return size() - 1;
  }
  int nearest(const double* q, const Space& space) const {
    int best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (int i = 0; i < size(); ++i) {
      const double d = space.distance(at(i), q);
      if (d < best_d) {
        best_d = d;
        best = i;
      }
    }
    return best;
  }
};

enum class Extend { kTrapped, kAdvanced, kReached };

class Search {
 public:
  // Coordinates that are not sampled keep their value in `start`.
  Search(Space& space, const RrtConnect::Options& opt, std::uint64_t seed, PlanStats& stats,
         const double* start)
      : space_(space),
        opt_(opt),
        stats_(stats),
        rng_(seed),
        target_(start, start + space.dof()),
        scratch_(space.dof()) {}

  // Grows `tree` one step from its node nearest to q. On success `added` is the new node.
  Extend extend(Tree& tree, const double* q, int& added) {
    const int near = tree.nearest(q, space_);
    const double* from = tree.at(near);
    const double d = space_.distance(from, q);
    const bool reaches = d <= opt_.step;
    for (int j = 0; j < space_.dof(); ++j)
      scratch_[j] = reaches ? q[j] : from[j] + (q[j] - from[j]) * (opt_.step / d);
    ++stats_.motion_checks;
    if (!space_.motion_valid(from, scratch_.data())) return Extend::kTrapped;
    added = tree.add(scratch_.data(), near);
    return reaches ? Extend::kReached : Extend::kAdvanced;
  }

  // Extends repeatedly toward q until it is reached or blocked.
  Extend connect(Tree& tree, const double* q, int& added) {
    Extend e;
    do {
      e = extend(tree, q, added);
    } while (e == Extend::kAdvanced);
    return e;
  }

  // A valid configuration uniform in the joint limits.
  const double* sample() {
    do {
      for (const Coordinate& c : space_.coordinates())
        target_[c.index] = std::uniform_real_distribution<double>(c.lower, c.upper)(rng_);
      ++stats_.state_checks;
    } while (!space_.valid(target_.data()));
    return target_.data();
  }

  bool coin(double p) { return std::uniform_real_distribution<double>(0, 1)(rng_) < p; }

 private:
  Space& space_;
  const RrtConnect::Options& opt_;
  PlanStats& stats_;
  std::mt19937_64 rng_;
  std::vector<double> target_, scratch_;
};

std::vector<std::vector<double>> path_to_root(const Tree& tree, int node) {
  std::vector<std::vector<double>> out;
  for (int i = node; i >= 0; i = tree.parent[i])
    out.emplace_back(tree.at(i), tree.at(i) + tree.dof);
  return out;
}

}  // namespace

std::vector<std::vector<double>> connect(CollisionChecker& checker, int robot, const double* start,
                                         const double* goal, const RrtConnect::Options& options,
                                         std::uint64_t seed,
                                         const std::function<bool()>& out_of_time, PlanStats& stats,
                                         const std::vector<char>& moving) {
  Space space(checker, robot, moving);
  const int dof = space.dof();
  Tree from_start{dof, {}, {}}, from_goal{dof, {}, {}};
  from_start.add(start, -1);
  from_goal.add(goal, -1);
  Search search(space, options, seed, stats, start);
  Tree* a = &from_start;
  Tree* b = &from_goal;
  int meet_a = -1, meet_b = -1;
  // The straight motion first: many requests need nothing more.
  ++stats.motion_checks;
  if (space.motion_valid(start, goal)) {
    meet_a = 0;
    meet_b = from_goal.add(start, 0);
  }
  while (meet_a < 0 && !out_of_time()) {
    ++stats.iterations;
    const double* target = search.coin(options.goal_bias) ? b->at(0) : search.sample();
    int added = -1;
    if (search.extend(*a, target, added) != Extend::kTrapped) {
      int reached = -1;
      if (search.connect(*b, a->at(added), reached) == Extend::kReached) {
        meet_a = added;
        meet_b = reached;
        break;
      }
    }
    std::swap(a, b);
  }
  stats.tree_nodes = static_cast<std::uint64_t>(from_start.size() + from_goal.size());
  if (meet_a < 0) return {};
  // meet_a / meet_b index into *a / *b, the trees as they were when they met.
  const Tree& start_tree = a == &from_start ? *a : *b;
  const Tree& goal_tree = a == &from_start ? *b : *a;
  const int start_node = a == &from_start ? meet_a : meet_b;
  const int goal_node = a == &from_start ? meet_b : meet_a;
  auto path = path_to_root(start_tree, start_node);
  std::reverse(path.begin(), path.end());
  const auto rest = path_to_root(goal_tree, goal_node);
  path.insert(path.end(), rest.begin() + 1, rest.end());  // the meeting node once
  return path;
}

}  // namespace rrt

PlanOutcome RrtConnect::plan(CollisionChecker& checker, const PlanRequest& request,
                             const std::atomic<bool>* stop) {
  const auto started = std::chrono::steady_clock::now();
  PlanOutcome result;
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  };
  PlanTimes& times = result.stats.times;
  StageTimer stages(started, &times.validation);
  result.status = validate_request(checker, request, result.message);
  stages.enter(&times.search);
  if (result.status != PlanStatus::kSuccess) {
    result.planning_time = elapsed();
    return result;
  }
  ProgressTicker ticker(request);
  auto out_of_time = [&] {
    const double t = elapsed();
    ticker.poll(t, result.stats);
    return t > request.time_budget || (stop && stop->load());
  };
  result.path = rrt::connect(checker, rrt::kComposite, request.start.data(), request.goal.data(),
                             options_, request.seed, out_of_time, result.stats,
                             moving_robots(request, checker.scene().robot_count()));
  stages.enter(&times.parametrization);
  if (result.path.empty()) {
    result.status = PlanStatus::kTimedOut;
    result.message = "no path within " + std::to_string(request.time_budget) + " s";
    result.planning_time = elapsed();
    return result;
  }
  result.trajectory =
      time_parametrize(result.path, request.dt, request.max_velocity, checker.scene());
  stages.enter(&times.recheck);
  const bool dense_ok = trajectory_valid(checker, result.trajectory);
  stages.enter(nullptr);
  if (!dense_ok) {
    result.status = PlanStatus::kFailed;
    result.message = "internal error: the trajectory failed dense re-validation";
  } else {
    result.status = PlanStatus::kSuccess;
    result.message = "path of " + std::to_string(result.path.size()) + " waypoints";
  }
  result.planning_time = elapsed();
  return result;
}

}  // namespace armada
