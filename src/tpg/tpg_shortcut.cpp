#include "armada/tpg/tpg_shortcut.hpp"

#include <chrono>
#include <cmath>
#include <random>

#include "tpg_internal.hpp"

namespace armada {
namespace tpg {

Tpg splice(const Tpg& g, int i, int ni, int nj, int steps, InnerEdges policy,
           const std::vector<double>* turns) {
  Tpg out;
  out.dt = g.dt;
  out.nodes = g.nodes;
  const auto& old = g.nodes[i];
  std::vector<std::vector<double>> robot(old.begin(), old.begin() + ni + 1);
  std::vector<std::vector<double>> tail(old.begin() + nj, old.end());
  if (turns)
    for (auto& q : tail)
      for (std::size_t j = 0; j < q.size(); ++j) q[j] += (*turns)[j];
  for (int s = 1; s < steps; ++s) {
    std::vector<double> q(old[ni].size());
    const double t = static_cast<double>(s) / steps;
    for (std::size_t j = 0; j < q.size(); ++j) q[j] = old[ni][j] + t * (tail[0][j] - old[ni][j]);
    robot.push_back(std::move(q));
  }
  robot.insert(robot.end(), tail.begin(), tail.end());
  out.nodes[i] = std::move(robot);
  const auto inner = [&](int node) { return node > ni && node < nj; };
  for (TpgEdge e : g.edges) {
    if (e.from_robot == i)
      e.from_node = policy == InnerEdges::kOutToStart && inner(e.from_node)
                        ? ni
                        : spliced_node(e.from_node, ni, nj, steps);
    if (e.to_robot == i) e.to_node = spliced_node(e.to_node, ni, nj, steps);
    out.edges.push_back(e);
  }
  if (policy == InnerEdges::kOutToStart)
    for (const TpgEdge& in : g.edges) {
      if (in.to_robot != i || !inner(in.to_node)) continue;
      for (const TpgEdge& o : g.edges)
        if (o.from_robot == i && inner(o.from_node) && o.from_node >= in.to_node &&
            o.to_robot != in.from_robot)
          out.edges.push_back({in.from_robot, in.from_node, o.to_robot, o.to_node});
    }
  return out;
}

double l1_distance(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (std::size_t j = 0; j < a.size(); ++j) d += std::abs(b[j] - a[j]);
  return d;
}

}  // namespace tpg

TpgShortcutStats shortcut_tpg(CollisionChecker& checker, Tpg& graph,
                              const TpgShortcutOptions& options, const std::atomic<bool>* stop) {
  const auto started = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  };
  TpgShortcutStats stats;
  double makespan = tpg_makespan(graph);
  stats.makespan_before = makespan;
  std::mt19937_64 rng(options.seed);
  const double step_length = options.max_velocity * graph.dt;
  std::vector<double> qb, turns;
  while (!(stop && *stop) && elapsed() < options.time_budget &&
         (options.max_attempts == 0 || stats.attempts < options.max_attempts)) {
    std::vector<int> movable;
    for (int r = 0; r < graph.robot_count(); ++r)
      if (graph.node_count(r) >= 3) movable.push_back(r);
    if (movable.empty() || !(step_length > 0)) break;
    ++stats.attempts;
    const int i = movable[std::uniform_int_distribution<std::size_t>(0, movable.size() - 1)(rng)];
    const int n = graph.node_count(i);
    int ni = std::uniform_int_distribution<int>(0, n - 1)(rng);
    int nj = std::uniform_int_distribution<int>(0, n - 1)(rng);
    if (ni > nj) std::swap(ni, nj);
    if (nj - ni < 2) continue;
    const auto& qa = graph.nodes[i][ni];
    // The short way round on continuous joints: to node nj moved by whole turns.
    qb.resize(qa.size());
    turns.resize(qa.size());
    const bool turned =
        turns_toward(checker.scene().robots()[i].model->joints.data(), static_cast<int>(qa.size()),
                     qa.data(), graph.nodes[i][nj].data(), qb.data(), turns.data());
    const int steps = std::max(
        1, static_cast<int>(std::ceil(tpg::l1_distance(qa, qb) / step_length - 1e-9)));
    if (steps >= nj - ni) continue;
    ++stats.checks;
    if (!checker.robot_motion_valid(i, qa.data(), qb.data())) continue;
    Tpg candidate =
        tpg::splice(graph, i, ni, nj, steps, tpg::InnerEdges::kToEnd, turned ? &turns : nullptr);
    if (!tpg_acyclic(candidate)) continue;
    const TpgReach reach(candidate);
    const int end = ni + steps;
    // The new nodes themselves: a discrete checker sees only the states it is given.
    const tpg::Polylines others(candidate);
    bool free = true;
    for (int k = 0; k < candidate.robot_count() && free; ++k) {
      if (k == i) continue;
      const int nk = candidate.node_count(k);
      // Phases of k that end before the stretch starts, and those that start after it ends.
      int lo = 0;
      while (lo + 1 < nk && reach.reaches(k, lo + 1, i, ni)) ++lo;
      const int hi = reach.first(i, end, k);
      if (lo >= hi) continue;
      const int last = std::min(hi, nk - 1);
      ++stats.checks;
      free = !checker.stretches_collide(i, others.at(i, ni), static_cast<std::size_t>(steps + 1),
                                        k, others.at(k, lo),
                                        static_cast<std::size_t>(last - lo + 1));
    }
    if (!free) continue;
    const double m = tpg_makespan(candidate);
    if (m > makespan + 1e-9) continue;
    reduce_transitively(candidate);
    graph = std::move(candidate);
    makespan = m;
    ++stats.accepted;
  }
  stats.makespan_after = makespan;
  stats.seconds = elapsed();
  return stats;
}

}  // namespace armada
