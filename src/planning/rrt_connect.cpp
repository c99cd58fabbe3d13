#include "armada/planning/rrt_connect.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <utility>

#include "armada/collision/motion.hpp"
#include "halton_sequence.hpp"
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

using Options = RrtConnect::Options;

// The configuration space of the whole scene (robot == kComposite) or of one robot. In the
// composite space, robots whose `moving` entry is 0 are not sampled: they keep the values of
// the configurations the trees start from.
class Space {
 public:
  Space(CollisionChecker& checker, int robot, const std::vector<char>& moving,
        Options::Metric metric)
      : checker_(checker), robot_(robot), metric_(metric) {
    const Scene& scene = checker.scene();
    size_ = robot == kComposite ? scene.dof() : scene.robots()[robot].model->dof();
    joints_.resize(size_);
    for (int r = 0; r < scene.robot_count(); ++r) {
      if (robot != kComposite && r != robot) continue;
      const auto& sr = scene.robots()[r];
      const int first = robot == kComposite ? sr.offset : 0;
      for (int j = 0; j < sr.model->dof(); ++j) joints_[first + j] = &sr.model->joints[j];
      if (robot == kComposite && !moving.empty() && !moving[r]) continue;
      ranges_.emplace_back(first, sr.model->dof());
      for (int j = 0; j < sr.model->dof(); ++j)
        coordinates_.push_back({first + j, sr.model->joints[j].lower, sr.model->joints[j].upper});
    }
  }

  // Coordinate i's step from `from` to `to`: the shortest way round on a continuous joint.
  double difference(int i, double from, double to) const {
    return joints_[i] ? joint_difference(*joints_[i], from, to) : to - from;
  }
  // `to` as the value nearest to `from` that is the same pose (to itself unless continuous).
  double nearest_equivalent(int i, double from, double to) const {
    return joints_[i] && joints_[i]->continuous ? from + difference(i, from, to) : to;
  }
  // Consecutive waypoints made to differ by the shortest way round, as every motion between
  // them was checked: continuous joints then run on past +-pi instead of jumping back.
  void unwrap(std::vector<std::vector<double>>& path) const {
    for (std::size_t k = 1; k < path.size(); ++k)
      for (int i = 0; i < size_; ++i)
        path[k][i] = nearest_equivalent(i, path[k - 1][i], path[k][i]);
  }

  int dof() const { return size_; }  // values in a configuration
  const std::vector<Coordinate>& coordinates() const { return coordinates_; }

  // The largest distance of any one robot.
  double distance(const double* a, const double* b) const {
    double worst = 0;
    for (const auto& [first, n] : ranges_) {
      double sum = 0;
      for (int i = first; i < first + n; ++i) {
        const double d = difference(i, a[i], b[i]);
        sum += metric_ == Options::Metric::kL1 ? std::abs(d) : d * d;
      }
      worst = std::max(worst, metric_ == Options::Metric::kL1 ? sum : std::sqrt(sum));
    }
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
  Options::Metric metric_;
  int size_ = 0;
  std::vector<std::pair<int, int>> ranges_;  // first coordinate and count, per robot
  std::vector<Coordinate> coordinates_;      // in sampling order
  std::vector<const JointInfo*> joints_;     // per configuration index of the space
};

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

// A tree with configurations stored flat, `dof` doubles a node, and each node's dynamic-domain
// radius (unbounded until an extension from it fails).
struct Tree {
  int dof;
  std::vector<double> nodes;
  std::vector<int> parent;
  std::vector<double> radius;
  const double* at(int i) const { return nodes.data() + static_cast<size_t>(i) * dof; }
  int size() const { return static_cast<int>(parent.size()); }
  int add(const double* q, int from) {
    nodes.insert(nodes.end(), q, q + dof);
    parent.push_back(from);
    radius.push_back(kUnbounded);
    return size() - 1;
  }
  // The node nearest to q and its distance.
  std::pair<int, double> nearest(const double* q, const Space& space) const {
    int best = 0;
    double best_d = kUnbounded;
    for (int i = 0; i < size(); ++i) {
      const double d = space.distance(at(i), q);
      if (d < best_d) {
        best_d = d;
        best = i;
      }
    }
    return {best, best_d};
  }
};

enum class Extend { kTrapped, kAdvanced, kReached };

class Search {
 public:
  // Coordinates that are not sampled keep their value in `start`.
  Search(Space& space, const Options& opt, std::uint64_t seed, PlanStats& stats,
         const double* start)
      : space_(space),
        opt_(opt),
        stats_(stats),
        rng_(seed),
        halton_(static_cast<int>(space.coordinates().size()), seed),
        unit_(space.coordinates().size()),
        target_(start, start + space.dof()),
        scratch_(space.dof()) {}

  // Grows `tree` one step from node `near`, at distance d from q. On success `added` is the
  // new node.
  Extend extend_from(Tree& tree, int near, double d, const double* q, int& added) {
    const double* from = tree.at(near);
    const bool reaches = d <= opt_.step;
    for (int j = 0; j < space_.dof(); ++j)
      scratch_[j] = reaches ? space_.nearest_equivalent(j, from[j], q[j])
                            : from[j] + space_.difference(j, from[j], q[j]) * (opt_.step / d);
    ++stats_.motion_checks;
    if (!space_.motion_valid(from, scratch_.data())) return Extend::kTrapped;
    added = tree.add(scratch_.data(), near);
    return reaches ? Extend::kReached : Extend::kAdvanced;
  }

  // Extends repeatedly toward q until it is reached or blocked.
  Extend connect(Tree& tree, const double* q, int& added) {
    Extend e;
    do {
      const auto [near, d] = tree.nearest(q, space_);
      e = extend_from(tree, near, d, q, added);
    } while (e == Extend::kAdvanced);
    return e;
  }

  // A configuration within the joint limits from the options' sampler; collision-free when
  // the options check samples.
  const double* sample() {
    const auto& coords = space_.coordinates();
    for (;;) {
      if (opt_.sampler == Options::Sampler::kHalton) {
        halton_.next(unit_.data());
        for (std::size_t k = 0; k < coords.size(); ++k)
          target_[coords[k].index] =
              coords[k].lower + unit_[k] * (coords[k].upper - coords[k].lower);
      } else {
        for (const Coordinate& c : coords)
          target_[c.index] = std::uniform_real_distribution<double>(c.lower, c.upper)(rng_);
      }
      if (!opt_.check_samples) return target_.data();
      ++stats_.state_checks;
      if (space_.valid(target_.data())) return target_.data();
    }
  }

  bool coin(double p) { return std::uniform_real_distribution<double>(0, 1)(rng_) < p; }

 private:
  Space& space_;
  const Options& opt_;
  PlanStats& stats_;
  std::mt19937_64 rng_;
  HaltonSequence halton_;
  std::vector<double> unit_, target_, scratch_;
};

std::vector<std::vector<double>> path_to_root(const Tree& tree, int node) {
  std::vector<std::vector<double>> out;
  for (int i = node; i >= 0; i = tree.parent[i])
    out.emplace_back(tree.at(i), tree.at(i) + tree.dof);
  return out;
}

// After a failed extension from `node`: its domain shrinks (or becomes bounded).
void shrink_domain(Tree& tree, int node, const Options& opt) {
  double& r = tree.radius[node];
  r = r == kUnbounded ? opt.domain_radius : std::max(r * (1 - opt.domain_alpha), opt.domain_min);
}

}  // namespace

std::vector<std::vector<double>> connect(CollisionChecker& checker, int robot, const double* start,
                                         const double* goal, const RrtConnect::Options& options,
                                         std::uint64_t seed,
                                         const std::function<bool()>& out_of_time, PlanStats& stats,
                                         const std::vector<char>& moving) {
  Space space(checker, robot, moving, options.metric);
  const int dof = space.dof();
  Tree from_start{dof, {}, {}, {}}, from_goal{dof, {}, {}, {}};
  from_start.add(start, -1);
  from_goal.add(goal, -1);
  Search search(space, options, seed, stats, start);
  // `a` grows this iteration; the swap at the top of the loop makes the start tree grow first.
  Tree* a = &from_goal;
  Tree* b = &from_start;
  int meet_a = -1, meet_b = -1;
  // The straight motion first: many requests need nothing more.
  std::vector<double> goal_near(goal, goal + dof);  // the goal the shortest way round
  for (int j = 0; j < dof; ++j) goal_near[j] = space.nearest_equivalent(j, start[j], goal[j]);
  ++stats.motion_checks;
  if (space.motion_valid(start, goal_near.data())) {
    a = &from_start;
    b = &from_goal;
    meet_a = 0;
    meet_b = from_goal.add(start, 0);
  }
  while (meet_a < 0 && !out_of_time()) {
    ++stats.iterations;
    // Balanced: the tree that just grew grows again only while the other is over (1 + ratio)
    // times its size.
    const double grew = a->size(), other = b->size();
    if (!options.balance || std::abs(grew - other) / grew < options.tree_ratio) std::swap(a, b);
    const bool toward_root = search.coin(options.goal_bias);
    const double* target = toward_root ? b->at(0) : search.sample();
    const auto [near, d] = a->nearest(target, space);
    if (options.dynamic_domain && !toward_root && d > a->radius[near]) continue;
    int added = -1;
    if (search.extend_from(*a, near, d, target, added) == Extend::kTrapped) {
      if (options.dynamic_domain) shrink_domain(*a, near, options);
      continue;
    }
    if (options.dynamic_domain && a->radius[near] != kUnbounded)
      a->radius[near] *= 1 + options.domain_alpha;
    int reached = -1;
    if (search.connect(*b, a->at(added), reached) == Extend::kReached) {
      meet_a = added;
      meet_b = reached;
      break;
    }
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
  space.unwrap(path);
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
  stages.enter(nullptr);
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
  const auto moving = moving_robots(request, checker.scene().robot_count());
  // Certified checks refuse a motion that passes within kFinestMargin of contact, and where a
  // motion is split decides which: the trajectory's samples split the path's edges anew, and a
  // path that grazes an obstacle can fail the re-check although every edge passed. Both verdicts
  // are sound; the trajectory must pass the re-check (the shortcutter and the TPG re-check it
  // too), so such a path is dropped and the search runs again with the next seed.
  for (std::uint64_t attempt = 0;; ++attempt) {
    stages.enter(&times.search);
    result.path = rrt::connect(checker, rrt::kComposite, request.start.data(), request.goal.data(),
                               options_, request.seed + attempt * 0x9e3779b97f4a7c15ULL,
                               out_of_time, result.stats, moving);
    stages.enter(&times.parametrization);
    if (result.path.empty()) {
      result.status = PlanStatus::kTimedOut;
      result.message = "no path within " + std::to_string(request.time_budget) + " s";
      if (attempt > 0)
        result.message += " (" + std::to_string(attempt) +
                          " path(s) found grazed an obstacle and failed the re-check)";
      break;
    }
    result.trajectory =
        time_parametrize(result.path, request.dt, request.max_velocity, checker.scene());
    stages.enter(&times.recheck);
    if (trajectory_valid(checker, result.trajectory)) {
      result.status = PlanStatus::kSuccess;
      result.message = "path of " + std::to_string(result.path.size()) + " waypoints";
      break;
    }
    ++result.stats.refused_paths;
    result.trajectory = Trajectory{};
  }
  stages.enter(nullptr);
  result.planning_time = elapsed();
  return result;
}

}  // namespace armada
