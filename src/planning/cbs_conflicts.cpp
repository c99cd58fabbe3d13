#include "cbs_internal.hpp"

namespace armada::cbs {

ConflictDetector::ConflictDetector(CollisionChecker& checker, const Timeline& timeline,
                                   PlanStats& stats)
    : checker_(checker), timeline_(timeline), stats_(stats) {
  for (int a = 0; a < timeline.robots(); ++a)
    for (int b = a + 1; b < timeline.robots(); ++b) all_pairs_.push_back({a, b});
}

bool ConflictDetector::robot_free(int r, const std::vector<double>& a, const std::vector<double>& b,
                                  const std::vector<double>& qs, int n) {
  const int offset = timeline_.offset(r), dof = timeline_.dof(r);
  if (!checker_.discrete())
    return checker_.robot_motion_valid(r, a.data() + offset, b.data() + offset);
  robot_qs_.resize(static_cast<std::size_t>(n) * dof);
  for (int k = 0; k < n; ++k)
    std::copy_n(qs.data() + static_cast<std::size_t>(k) * a.size() + offset, dof,
                robot_qs_.data() + static_cast<std::size_t>(k) * dof);
  return checker_.robot_valid_batch(r, robot_qs_.data(), static_cast<std::size_t>(n));
}

void ConflictDetector::evaluate(CtNode& node) {
  int length = 0;
  for (const auto& p : node.paths) length = std::max(length, static_cast<int>(p.size()));
  node.makespan = length - 1;
  node.conflicts = 0;
  bool found = false;
  std::vector<double> a, b, qs;
  for (int t = 0; t + 1 < length; ++t) {
    timeline_.composite(node.paths, t, a);
    timeline_.composite(node.paths, t + 1, b);
    timeline_.unwrap_step(a, b);
    const int n = timeline_.samples(a, b);
    if (n == 0) continue;
    // The samples only for discrete checks: certified ones take the timestep's line.
    if (checker_.discrete()) Timeline::interpolate(a, b, n, qs);
    // Solo: each moving robot's own motion against itself and the scene.
    for (int r = 0; r < timeline_.robots(); ++r) {
      const int offset = timeline_.offset(r), dof = timeline_.dof(r);
      if (l1_distance(a.data() + offset, b.data() + offset, dof) == 0) continue;
      ++stats_.state_checks;
      if (robot_free(r, a, b, qs, n)) continue;
      ++node.conflicts;
      if (!found) {
        found = true;
        node.first = Conflict{t, true, r, r, n, true};
      }
    }
    // Robot-robot: every pair, counted once a timestep; a hit on the last sample is a vertex
    // conflict at t + 1, earlier ones an edge conflict.
    ++stats_.state_checks;
    std::vector<char> pair_hit(all_pairs_.size(), 0);
    if (!checker_.discrete()) {
      // Certified: anywhere on the timestep's motion, its end included, is an edge conflict
      // (an avoid-edge constraint checks the whole edge the same way).
      pair_hit = checker_.colliding_pairs_along(a.data(), b.data(), all_pairs_);
      for (std::size_t p = 0; p < all_pairs_.size(); ++p) {
        if (!pair_hit[p]) continue;
        ++node.conflicts;
        if (!found) {
          found = true;
          node.first = Conflict{t, true, all_pairs_[p].a, all_pairs_[p].b, n, false};
        }
      }
      continue;
    }
    const auto hits = checker_.colliding_pairs(qs.data(), static_cast<std::size_t>(n), all_pairs_);
    for (int k = 0; k < n; ++k)
      for (std::size_t p = 0; p < all_pairs_.size(); ++p) {
        if (!hits[static_cast<std::size_t>(k) * all_pairs_.size() + p]) continue;
        pair_hit[p] = 1;
        if (!found) {
          found = true;
          const bool edge = k + 1 < n;
          node.first = Conflict{edge ? t : t + 1, edge, all_pairs_[p].a, all_pairs_[p].b, n, false};
        }
      }
    for (char c : pair_hit) node.conflicts += c;
  }
}

std::vector<std::pair<int, Constraint>> split(const CtNode& node, const std::vector<char>& moving) {
  const Conflict& c = node.first;
  // The avoidance constraint on robot `r`: stay clear of robot `other` where it is then.
  auto avoid = [&](int other) {
    const auto& path = node.paths[other];
    Constraint k;
    k.time = c.time;
    k.edge = c.edge;
    k.avoid = true;
    k.other = other;
    k.samples = c.samples;
    k.from = vertex_at(path, c.time);
    k.to = vertex_at(path, c.edge ? c.time + 1 : c.time);
    return k;
  };
  Constraint forbid = avoid(c.b);
  forbid.avoid = false;
  forbid.other = -1;
  forbid.samples = 1;
  if (c.solo) return {{c.b, forbid}};
  // A robot that holds its start is never constrained: the one that moves steers clear of it.
  if (!moving[c.b]) return {{c.a, avoid(c.b)}};
  if (!moving[c.a]) return {{c.b, avoid(c.a)}};
  return {{c.a, avoid(c.b)}, {c.b, forbid}};
}

}  // namespace armada::cbs
