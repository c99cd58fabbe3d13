#include "support/tpg_checks.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace armada {
namespace {

// A ball around every sphere of robot r along its segment a..a+1: the sphere set at both ends
// and the middle, grown by a bound on how far any sphere strays between them (the chord's
// sagitta is below a quarter of the segment's travel).
struct Ball {
  Eigen::Vector3d c;
  double r;
};

Ball segment_ball(test::ReferenceChecker& ref, const Tpg& g, int robot, int a) {
  const auto& p = g.nodes[robot][a];
  const auto& q = g.nodes[robot][std::min(a + 1, g.node_count(robot) - 1)];
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  double largest = 0;
  std::vector<double> x(p.size());
  for (double f : {0.0, 0.5, 1.0}) {
    for (std::size_t j = 0; j < p.size(); ++j) x[j] = p[j] + f * (q[j] - p[j]);
    for (const auto& s : ref.robot_spheres(robot, x.data())) {
      lo = lo.cwiseMin(s.head<3>());
      hi = hi.cwiseMax(s.head<3>());
      largest = std::max(largest, s[3]);
    }
  }
  double step = 0;
  for (std::size_t j = 0; j < p.size(); ++j) step += std::abs(q[j] - p[j]);
  // Points of a 2 m arm move at most 2 m per radian of joint travel (L1).
  const double stray = 2.0 * step;
  return {(lo + hi) / 2, (hi - lo).norm() / 2 + largest + stray};
}

}  // namespace

std::vector<double> composite_of(const Scene& scene, const Tpg& graph,
                                 const std::vector<int>& nodes) {
  std::vector<double> q(scene.dof());
  for (int r = 0; r < scene.robot_count(); ++r) {
    const auto& n = graph.nodes[r][std::min(nodes[r], graph.node_count(r) - 1)];
    std::copy(n.begin(), n.end(), q.begin() + scene.robots()[r].offset);
  }
  return q;
}

std::size_t expect_invariant(test::ReferenceChecker& ref, const Tpg& graph,
                             int samples) {
  const Scene& scene = ref.scene();
  const TpgReach reach(graph);
  std::vector<std::vector<Ball>> balls(graph.robot_count());
  const bool attachments = !scene.attachments().empty();
  for (int r = 0; r < graph.robot_count(); ++r)
    for (int a = 0; a < graph.node_count(r); ++a) balls[r].push_back(segment_ball(ref, graph, r, a));
  std::size_t sampled = 0, failures = 0;
  std::vector<double> q(scene.dof());
  for (int i = 0; i < graph.robot_count(); ++i)
    for (int j = i + 1; j < graph.robot_count(); ++j) {
      if (!scene.robot_pair_enabled(i, j)) continue;
      const int oi = scene.robots()[i].offset, oj = scene.robots()[j].offset;
      for (int a = 0; a < graph.node_count(i); ++a)
        for (int b = 0; b < graph.node_count(j); ++b) {
          if (!reach.can_co_occur(i, a, j, b)) continue;
          const Ball &x = balls[i][a], &y = balls[j][b];
          // Attached objects are not in the spheres: no culling then.
          if (!attachments && (x.c - y.c).norm() > x.r + y.r) continue;
          ++sampled;
          const auto& pa = graph.nodes[i][a];
          const auto& qa = graph.nodes[i][std::min(a + 1, graph.node_count(i) - 1)];
          const auto& pb = graph.nodes[j][b];
          const auto& qb = graph.nodes[j][std::min(b + 1, graph.node_count(j) - 1)];
          double worst = INFINITY;
          for (int s = 0; s < samples; ++s)
            for (int t = 0; t < samples; ++t) {
              const double fs = samples > 1 ? static_cast<double>(s) / (samples - 1) : 0;
              const double ft = samples > 1 ? static_cast<double>(t) / (samples - 1) : 0;
              for (std::size_t k = 0; k < pa.size(); ++k) q[oi + k] = pa[k] + fs * (qa[k] - pa[k]);
              for (std::size_t k = 0; k < pb.size(); ++k) q[oj + k] = pb[k] + ft * (qb[k] - pb[k]);
              worst = std::min(worst, ref.query_clearance(q.data(), {}, {{i, j}}));
            }
          if (worst < -kTpgRounding && ++failures <= 5)
            ADD_FAILURE() << "phases (" << scene.robots()[i].name << ", " << a << ") and ("
                          << scene.robots()[j].name << ", " << b
                          << ") can co-occur but their segments collide (clearance " << worst
                          << " m)";
        }
    }
  EXPECT_EQ(failures, 0u) << "co-occurring phase pairs in collision";
  return sampled;
}

double random_execution_clearance(test::ReferenceChecker& ref, const Tpg& graph,
                                  std::uint64_t seed, std::size_t* ticks) {
  const Scene& scene = ref.scene();
  const int robots = graph.robot_count();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  // Sources of each node.
  std::vector<std::vector<std::vector<std::pair<int, int>>>> sources(robots);
  for (int r = 0; r < robots; ++r) sources[r].resize(graph.node_count(r));
  for (const TpgEdge& e : graph.edges)
    sources[e.to_robot][e.to_node].push_back({e.from_robot, e.from_node});
  std::vector<int> reached(robots, 0);
  std::vector<double> progress(robots, 0), speed(robots), pause(robots);
  for (int r = 0; r < robots; ++r) {
    speed[r] = 0.05 + 0.45 * unit(rng);  // nodes per tick
    pause[r] = 0.5 * unit(rng);          // chance of standing still for a tick
  }
  std::vector<RobotPair> pairs;
  for (int i = 0; i < robots; ++i)
    for (int j = i + 1; j < robots; ++j) pairs.push_back({i, j});
  double worst = INFINITY;
  std::size_t count = 0;
  std::vector<double> q(scene.dof());
  const auto done = [&] {
    for (int r = 0; r < robots; ++r)
      if (reached[r] + 1 < graph.node_count(r)) return false;
    return true;
  };
  while (!done() && count < 1000000) {
    ++count;
    for (int r = 0; r < robots; ++r) {
      const int c = reached[r];
      if (c + 1 >= graph.node_count(r) || unit(rng) < pause[r]) continue;
      if (progress[r] == 0) {
        bool free = true;
        for (const auto& [s, n] : sources[r][c + 1]) free = free && reached[s] >= n;
        if (!free) continue;
      }
      progress[r] += speed[r] * (0.5 + unit(rng));
      if (progress[r] >= 1) {
        reached[r] = c + 1;
        progress[r] = 0;
      }
    }
    for (int r = 0; r < robots; ++r) {
      const auto& p = graph.nodes[r][reached[r]];
      const auto& n = graph.nodes[r][std::min(reached[r] + 1, graph.node_count(r) - 1)];
      const int o = scene.robots()[r].offset;
      for (std::size_t k = 0; k < p.size(); ++k) q[o + k] = p[k] + progress[r] * (n[k] - p[k]);
    }
    worst = std::min(worst, ref.query_clearance(q.data(), {}, pairs));
  }
  if (ticks) *ticks = count;
  return worst;
}

}  // namespace armada
