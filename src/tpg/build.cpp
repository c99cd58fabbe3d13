// build_tpg: find the colliding pairs of phases (pointwise or grouped in transit nodes, over
// threads), then order them (tpg_order.cpp) and reduce the graph.
#include "armada/tpg/build.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>
#include <thread>

#include "tpg_internal.hpp"

namespace armada {

const char* tpg_method_name(TpgMethod m) {
  return m == TpgMethod::kTransit ? "transit" : "pointwise";
}

bool parse_tpg_method(const std::string& name, TpgMethod& out) {
  if (name == "transit") out = TpgMethod::kTransit;
  else if (name == "pointwise") out = TpgMethod::kPointwise;
  else return false;
  return true;
}

const char* tpg_build_status_name(TpgBuildStatus s) {
  switch (s) {
    case TpgBuildStatus::kSuccess: return "success";
    case TpgBuildStatus::kInvalidTrajectory: return "invalid_trajectory";
    case TpgBuildStatus::kCollision: return "collision";
    case TpgBuildStatus::kTargetConflict: return "target_conflict";
    case TpgBuildStatus::kStartConflict: return "start_conflict";
    case TpgBuildStatus::kUnorderable: return "unorderable";
    case TpgBuildStatus::kCancelled: return "cancelled";
  }
  return "unknown";
}

std::vector<std::vector<std::vector<double>>> tpg_nodes(const Scene& scene,
                                                        const Trajectory& trajectory) {
  std::vector<std::vector<std::vector<double>>> out(scene.robot_count());
  for (int r = 0; r < scene.robot_count(); ++r) {
    const int offset = scene.robots()[r].offset, dof = scene.robots()[r].model->dof();
    const auto joints = [&](std::size_t k) {
      const auto& p = trajectory.points[k];
      return std::vector<double>(p.begin() + offset, p.begin() + offset + dof);
    };
    std::size_t last = 0;
    for (std::size_t k = 1; k < trajectory.points.size(); ++k)
      if (joints(k) != joints(k - 1)) last = k;
    for (std::size_t k = 0; k <= last && k < trajectory.points.size(); ++k)
      out[r].push_back(joints(k));
  }
  return out;
}

namespace tpg {

Polylines::Polylines(const Tpg& g) {
  for (const auto& robot : g.nodes) {
    flat.emplace_back();
    dof.push_back(robot.empty() ? 0 : static_cast<int>(robot[0].size()));
    count.push_back(static_cast<int>(robot.size()));
    for (const auto& q : robot) flat.back().insert(flat.back().end(), q.begin(), q.end());
  }
}

bool phases_collide(CollisionChecker& checker, const Polylines& p, int i, int a0, int a1, int j,
                    int b0, int b1) {
  const int ea = std::min(a1 + 1, p.count[i] - 1), eb = std::min(b1 + 1, p.count[j] - 1);
  return checker.stretches_collide(i, p.at(i, a0), static_cast<std::size_t>(ea - a0 + 1), j,
                                   p.at(j, b0), static_cast<std::size_t>(eb - b0 + 1));
}

}  // namespace tpg

namespace {

using tpg::UnitPair;

// One unit of work: robot pair (i, j), one of i's phases (pointwise) or transit nodes.
struct Task {
  int i = 0, j = 0, row = 0;
};

struct TaskResult {
  std::vector<UnitPair> pairs;
  std::uint64_t checks = 0, colliding = 0, refined = 0;
};

// The colliding phase pairs of a colliding pair of phase ranges: halve both ranges and check
// each quarter as a group, down to single phases (free quarters end their branch).
template <class Check>
void refine(int a0, int a1, int b0, int b1, Check& check, const Task& t, TaskResult& out) {
  if (a0 == a1 && b0 == b1) {
    out.pairs.push_back({t.i, a0, a0, t.j, b0, b0});
    return;
  }
  const int am = (a0 + a1) / 2, bm = (b0 + b1) / 2;
  const int ra[2][2] = {{a0, am}, {am + 1, a1}}, rb[2][2] = {{b0, bm}, {bm + 1, b1}};
  for (int x = 0; x < (a0 == a1 ? 1 : 2); ++x)
    for (int y = 0; y < (b0 == b1 ? 1 : 2); ++y)
      if (check(ra[x][0], ra[x][1], rb[y][0], rb[y][1]))
        refine(ra[x][0], ra[x][1], rb[y][0], rb[y][1], check, t, out);
}

void run_task(CollisionChecker& checker, const tpg::Polylines& p, const TpgBuildOptions& o,
              const Task& t, TaskResult& out) {
  const int ni = p.count[t.i], nj = p.count[t.j];
  const auto check = [&](int a0, int a1, int b0, int b1) {
    ++out.checks;
    const bool hit = tpg::phases_collide(checker, p, t.i, a0, a1, t.j, b0, b1);
    out.colliding += hit;
    return hit;
  };
  if (o.method == TpgMethod::kPointwise) {
    for (int b = 0; b < nj; ++b)
      if (check(t.row, t.row, b, b)) out.pairs.push_back({t.i, t.row, t.row, t.j, b, b});
    return;
  }
  const int k = o.group;
  const int g = t.row, a0 = g * k, a1 = std::min(a0 + k, ni) - 1;
  for (int h = 0; h * k < nj; ++h) {
    const int b0 = h * k, b1 = std::min(b0 + k, nj) - 1;
    if (!check(a0, a1, b0, b1)) continue;
    // Ordered whole only when a transit node lies between them: the plan's own timing then
    // satisfies the order with k steps to spare, so it delays nobody in the plan and cannot
    // close a cycle with another. Nearer pairs are refined to their phases.
    const bool whole = (g + 1 < h && a1 + 1 < ni) || (h + 1 < g && b1 + 1 < nj);
    if (whole) {
      out.pairs.push_back({t.i, a0, a1, t.j, b0, b1});
      continue;
    }
    ++out.refined;
    refine(a0, a1, b0, b1, check, t, out);
  }
}

// Where the trajectory first collides, for the refusal message.
std::string first_collision(CollisionChecker& checker, const Trajectory& t) {
  std::ostringstream s;
  for (std::size_t k = 0; k < t.points.size(); ++k)
    if (!checker.valid(t.points[k])) {
      s << "sample " << k << " (t = " << k * t.dt << " s) is in collision";
      const auto c = checker.contacts(t.points[k].data(), false);
      if (!c.empty()) s << ": " << c[0].first << " - " << c[0].second;
      return s.str();
    }
  for (std::size_t k = 0; k + 1 < t.points.size(); ++k)
    if (!checker.motion_valid(t.points[k], t.points[k + 1])) {
      s << "the motion from sample " << k << " to " << k + 1 << " (t = " << k * t.dt
        << " s) is not collision-free";
      return s.str();
    }
  return "it is not collision-free";
}

}  // namespace

Trajectory subdivided_trajectory(const Trajectory& t) {
  Trajectory out;
  out.dt = t.dt / 2;
  for (std::size_t k = 0; k < t.points.size(); ++k) {
    if (k > 0) {
      std::vector<double> mid(t.points[k].size());
      for (std::size_t j = 0; j < mid.size(); ++j)
        mid[j] = (t.points[k - 1][j] + t.points[k][j]) / 2;
      out.points.push_back(std::move(mid));
    }
    out.points.push_back(t.points[k]);
  }
  return out;
}

namespace {

// The colliding pairs of phases of graph's nodes (over the checkers' threads), ordered into its
// edges.
tpg::OrderResult order_on_grid(const std::vector<CollisionChecker*>& checkers,
                               Tpg& graph, const TpgBuildOptions& options,
                               const std::vector<std::string>& names, TpgBuildStats& stats,
                               const std::atomic<bool>* stop) {
  const tpg::Polylines lines(graph);
  const int robots = graph.robot_count();
  std::vector<Task> tasks;
  const int k = options.group;
  for (int i = 0; i < robots; ++i)
    for (int j = i + 1; j < robots; ++j) {
      const int rows = options.method == TpgMethod::kPointwise ? lines.count[i]
                                                               : (lines.count[i] + k - 1) / k;
      for (int row = 0; row < rows; ++row) tasks.push_back({i, j, row});
    }
  std::vector<TaskResult> results(tasks.size());
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::atomic<bool> failed{false};
  const auto worker = [&](CollisionChecker* c) {
    try {
      for (std::size_t t; !failed && !(stop && *stop) && (t = next++) < tasks.size();)
        run_task(*c, lines, options, tasks[t], results[t]);
    } catch (...) {
      if (!failed.exchange(true)) failure = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t w = 1; w < checkers.size(); ++w) pool.emplace_back(worker, checkers[w]);
  worker(checkers[0]);
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  if (stop && *stop) return {};
  std::vector<UnitPair> pairs;
  for (const TaskResult& r : results) {
    pairs.insert(pairs.end(), r.pairs.begin(), r.pairs.end());
    stats.checks += r.checks;
    stats.colliding += r.colliding;
    stats.refined += r.refined;
  }
  tpg::OrderResult order = tpg::order_pairs(graph, pairs, names, stop);
  const auto whole = [](const UnitPair& p) { return p.a0 != p.a1 || p.b0 != p.b1; };
  if (order.message.empty() || (stop && *stop) ||
      std::none_of(pairs.begin(), pairs.end(), whole))
    return order;
  // Transit nodes ordered whole can leave no order that fits them all: refine them to their
  // phases too and order again.
  std::vector<UnitPair> phases;
  TaskResult extra;
  for (const UnitPair& p : pairs) {
    if (!whole(p)) {
      phases.push_back(p);
      continue;
    }
    const Task t{p.i, p.j, 0};
    const auto check = [&](int a0, int a1, int b0, int b1) {
      ++extra.checks;
      const bool hit = tpg::phases_collide(*checkers[0], lines, p.i, a0, a1, p.j, b0, b1);
      extra.colliding += hit;
      return hit;
    };
    ++extra.refined;
    refine(p.a0, p.a1, p.b0, p.b1, check, t, extra);
  }
  phases.insert(phases.end(), extra.pairs.begin(), extra.pairs.end());
  stats.checks += extra.checks;
  stats.colliding += extra.colliding;
  stats.refined += extra.refined;
  return tpg::order_pairs(graph, phases, names, stop);
}

}  // namespace

TpgBuildOutcome build_tpg(const std::vector<CollisionChecker*>& checkers,
                          const Trajectory& trajectory, const TpgBuildOptions& options,
                          const std::atomic<bool>* stop) {
  const auto started = std::chrono::steady_clock::now();
  TpgBuildOutcome out;
  const auto refuse = [&](TpgBuildStatus s, const std::string& m) {
    out.status = s;
    out.message = m;
    return out;
  };
  if (checkers.empty() || !checkers[0]) return refuse(TpgBuildStatus::kInvalidTrajectory, "no checker");
  CollisionChecker& checker = *checkers[0];
  const Scene& scene = checker.scene();
  if (options.group < 1 || options.group > 4096)
    return refuse(TpgBuildStatus::kInvalidTrajectory,
                  "group size must be in [1, 4096], got " + std::to_string(options.group));
  if (trajectory.points.empty())
    return refuse(TpgBuildStatus::kInvalidTrajectory, "the trajectory has no samples");
  if (trajectory.points.size() > kMaxTpgSamples)
    return refuse(TpgBuildStatus::kInvalidTrajectory,
                  "the trajectory has " + std::to_string(trajectory.points.size()) +
                      " samples; at most " + std::to_string(kMaxTpgSamples) + " are accepted");
  if (!(trajectory.dt > 0 && std::isfinite(trajectory.dt)))
    return refuse(TpgBuildStatus::kInvalidTrajectory, "dt must be a positive number");
  for (std::size_t k = 0; k < trajectory.points.size(); ++k) {
    const auto& q = trajectory.points[k];
    if (static_cast<int>(q.size()) != scene.dof())
      return refuse(TpgBuildStatus::kInvalidTrajectory,
                    "sample " + std::to_string(k) + " has " + std::to_string(q.size()) +
                        " values, the scene has " + std::to_string(scene.dof()) + " joints");
    for (double v : q)
      if (!std::isfinite(v))
        return refuse(TpgBuildStatus::kInvalidTrajectory,
                      "sample " + std::to_string(k) + " is not finite");
  }
  const int robots = scene.robot_count();
  {
    Tpg ends;
    ends.nodes = tpg_nodes(scene, trajectory);
    const tpg::Polylines lines(ends);
    // Arms that end touching each other: whichever arrives second meets the other there.
    for (int i = 0; i < robots; ++i)
      for (int j = i + 1; j < robots; ++j)
        if (checker.groups_collide(i, lines.at(i, lines.count[i] - 1), 1, j,
                                   lines.at(j, lines.count[j] - 1), 1))
          return refuse(TpgBuildStatus::kTargetConflict,
                        "target conflict: " + scene.robots()[i].name + " and " +
                            scene.robots()[j].name +
                            " collide at their final poses; no order of execution is safe");
  }
  if (!trajectory_valid(checker, trajectory))
    return refuse(TpgBuildStatus::kCollision,
                  "the trajectory collides: " + first_collision(checker, trajectory));
  std::vector<std::string> names;
  for (const SceneRobot& r : scene.robots()) names.push_back(r.name);

  // Where no order is safe on the trajectory's grid (two arms pass one region too closely for
  // whole steps to be kept apart), the same motion on a grid twice as fine may have one.
  Trajectory grid = trajectory;
  tpg::OrderResult order;
  for (int level = 0;; ++level) {
    out.graph = Tpg{};
    out.graph.dt = grid.dt;
    out.graph.nodes = tpg_nodes(scene, grid);
    out.stats.subdivisions = level;
    order = order_on_grid(checkers, out.graph, options, names, out.stats, stop);
    if (stop && *stop) return refuse(TpgBuildStatus::kCancelled, "cancelled while building");
    if (order.message.empty() || level == kMaxSubdivisions ||
        grid.points.size() > kMaxTpgSamples)
      break;
    grid = subdivided_trajectory(grid);
  }
  if (!order.message.empty())
    return refuse(order.start_conflict ? TpgBuildStatus::kStartConflict
                                       : TpgBuildStatus::kUnorderable,
                  order.message + " (also on a grid " + std::to_string(1 << kMaxSubdivisions) +
                      " times as fine)");
  out.stats.flipped = order.flipped;
  out.stats.edges_before = out.graph.edges.size();
  reduce_transitively(out.graph);
  out.stats.edges_after = out.graph.edges.size();
  for (const auto& r : out.graph.nodes) out.stats.nodes.push_back(static_cast<int>(r.size()));
  out.stats.trajectory_makespan = trajectory.makespan();
  out.stats.makespan = tpg_makespan(out.graph);
  out.stats.threads = static_cast<int>(checkers.size());
  out.stats.build_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  out.status = TpgBuildStatus::kSuccess;
  out.message = "built";
  return out;
}

}  // namespace armada
