#include "armada/planning/rrt_connect.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>

namespace armada {
namespace {

using Clock = std::chrono::steady_clock;

// The composite metric: the largest L1 distance of any one robot.
class Metric {
 public:
  explicit Metric(const Scene& scene) {
    for (const auto& r : scene.robots()) ranges_.emplace_back(r.offset, r.model->dof());
  }
  double operator()(const double* a, const double* b) const {
    double worst = 0;
    for (const auto& [first, n] : ranges_) {
      double l1 = 0;
      for (int j = first; j < first + n; ++j) l1 += std::abs(a[j] - b[j]);
      worst = std::max(worst, l1);
    }
    return worst;
  }

 private:
  std::vector<std::pair<int, int>> ranges_;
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
  int nearest(const double* q, const Metric& metric) const {
    int best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (int i = 0; i < size(); ++i) {
      const double d = metric(at(i), q);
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
  Search(CollisionChecker& checker, const PlanRequest& request, const RrtConnect::Options& opt,
         PlanStats& stats)
      : checker_(checker),
        opt_(opt),
        stats_(stats),
        metric_(checker.scene()),
        rng_(request.seed),
        dof_(checker.scene().dof()),
        target_(dof_),
        scratch_(dof_) {}

  // Grows `tree` one step from its node nearest to q. On success `added` is the new node.
  Extend extend(Tree& tree, const double* q, int& added) {
    const int near = tree.nearest(q, metric_);
    const double* from = tree.at(near);
    const double d = metric_(from, q);
    const bool reaches = d <= opt_.step;
    for (int j = 0; j < dof_; ++j)
      scratch_[j] = reaches ? q[j] : from[j] + (q[j] - from[j]) * (opt_.step / d);
    ++stats_.motion_checks;
    if (!checker_.motion_valid(from, scratch_.data())) return Extend::kTrapped;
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

  // A collision-free configuration uniform in the joint limits.
  const double* sample() {
    const Scene& scene = checker_.scene();
    do {
      for (const auto& r : scene.robots())
        for (int j = 0; j < r.model->dof(); ++j) {
          const auto& info = r.model->joints[j];
          target_[r.offset + j] = std::uniform_real_distribution<double>(info.lower, info.upper)(rng_);
        }
      ++stats_.state_checks;
    } while (!checker_.valid(target_.data()));
    return target_.data();
  }

  bool coin(double p) { return std::uniform_real_distribution<double>(0, 1)(rng_) < p; }

 private:
  CollisionChecker& checker_;
  const RrtConnect::Options& opt_;
  PlanStats& stats_;
  Metric metric_;
  std::mt19937_64 rng_;
  int dof_;
  std::vector<double> target_, scratch_;
};

std::vector<std::vector<double>> path_to_root(const Tree& tree, int node) {
  std::vector<std::vector<double>> out;
  for (int i = node; i >= 0; i = tree.parent[i]) out.emplace_back(tree.at(i), tree.at(i) + tree.dof);
  return out;
}

}  // namespace

PlanResult RrtConnect::plan(CollisionChecker& checker, const PlanRequest& request,
                            const std::atomic<bool>* stop) {
  const auto started = Clock::now();
  PlanResult result;
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - started).count(); };
  result.status = validate_request(checker, request, result.message);
  if (result.status != PlanStatus::kSuccess) {
    result.planning_time = elapsed();
    return result;
  }
  const int dof = checker.scene().dof();
  Tree from_start{dof, {}, {}}, from_goal{dof, {}, {}};
  from_start.add(request.start.data(), -1);
  from_goal.add(request.goal.data(), -1);
  Search search(checker, request, options_, result.stats);
  Tree* a = &from_start;
  Tree* b = &from_goal;
  int meet_a = -1, meet_b = -1;
  // The straight motion first: many requests need nothing more.
  ++result.stats.motion_checks;
  if (checker.motion_valid(request.start.data(), request.goal.data())) {
    meet_a = 0;
    meet_b = from_goal.add(request.start.data(), 0);
  }
  while (meet_a < 0) {
    if (elapsed() > request.time_budget || (stop && stop->load())) {
      result.status = PlanStatus::kTimedOut;
      result.message = "no path within " + std::to_string(request.time_budget) + " s";
      break;
    }
    ++result.stats.iterations;
    const double* target = search.coin(options_.goal_bias) ? b->at(0) : search.sample();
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
  result.stats.tree_nodes = static_cast<std::uint64_t>(from_start.size() + from_goal.size());
  if (meet_a < 0) {
    result.planning_time = elapsed();
    return result;
  }
  // meet_a / meet_b index into *a / *b, the trees as they were when they met.
  const Tree& start_tree = a == &from_start ? *a : *b;
  const Tree& goal_tree = a == &from_start ? *b : *a;
  const int start_node = a == &from_start ? meet_a : meet_b;
  const int goal_node = a == &from_start ? meet_b : meet_a;
  auto half = path_to_root(start_tree, start_node);
  std::reverse(half.begin(), half.end());
  const auto rest = path_to_root(goal_tree, goal_node);
  half.insert(half.end(), rest.begin() + 1, rest.end());  // the meeting node once
  result.path = std::move(half);
  result.trajectory =
      time_parametrize(result.path, request.dt, request.max_velocity, checker.scene());
  if (!trajectory_valid(checker, result.trajectory)) {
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
