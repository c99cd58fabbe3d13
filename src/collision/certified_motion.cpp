// The motion checks of CollisionChecker: certified (sweep bounds and inflated states, written
// once here so that every backend runs the same algorithm) or the backend's discrete ones.
#include <algorithm>
#include <cmath>

#include "armada/collision/checker.hpp"
#include "armada/collision/motion.hpp"
#include "armada/common/error.hpp"

namespace armada {
namespace {

// Margins off again however a check leaves: the other queries see exact geometry.
struct Deflate {
  std::function<void()> off;
  ~Deflate() { off(); }
};

}  // namespace

void CollisionChecker::set_sweep_step(double s) {
  if (!(s > 0 && s <= kMaxSweepStep))
    throw Error("checker", "sweep_step",
                "must be in (0, " + std::to_string(kMaxSweepStep) + "] m, got " + std::to_string(s));
  sweep_step_ = s;
}

const SweepRates& CollisionChecker::rates() {
  const SceneVersions& v = scene_.versions();
  if (!rates_ready_ || v.lineage != rates_seen_.lineage ||
      v.attachments != rates_seen_.attachments) {
    rates_ = sweep_rates(scene_);
    rates_seen_ = v;
    rates_ready_ = true;
  }
  return rates_;
}

const double* CollisionChecker::states_at(const double* points, int dof,
                                          const std::vector<SweepPart>& parts) {
  std::vector<double>& out = sweep_.states;
  out.resize(parts.size() * dof);
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const double* a = points + static_cast<std::size_t>(parts[k].line) * dof;
    const double* b = a + dof;
    const double t = parts[k].t;
    double* q = &out[k * dof];
    for (int j = 0; j < dof; ++j) q[j] = t >= 1.0 ? b[j] : a[j] + t * (b[j] - a[j]);
  }
  return out.data();
}

void CollisionChecker::set_ends(const double* a, const double* b, int dof) {
  sweep_.ends.assign(a, a + dof);
  sweep_.ends.insert(sweep_.ends.end(), b, b + dof);
}

bool CollisionChecker::certify(std::size_t lines, const SweepQuery& free) {
  SweepBuffers& w = sweep_;
  const std::size_t batch = static_cast<std::size_t>(std::max(1, sweep_batch()));
  const int lanes = sweep_rake_lanes();
  // Level 0: each line in parts no body travels further than the sweep step along, their
  // middles in rake order, line after line. A single line gets at least a batch of parts:
  // they cost what fewer would, and smaller parts need smaller margins.
  w.level.clear();
  for (std::size_t l = 0; l < lines; ++l) {
    const double top = largest(w.travel[l]);
    if (!(top > 0)) {  // nothing moves: the one state, exactly
      w.level.push_back({static_cast<int>(l), 1.0, 0.0});
      continue;
    }
    int n = static_cast<int>(std::clamp(std::ceil(top / sweep_step_ - 1e-9), 1.0, 1e6));
    if (lines == 1) n = static_cast<int>((n + batch - 1) / batch * batch);
    if (w.rake_n != n || w.rake_lanes != lanes) {
      w.rake = rake_order(n, lanes);
      w.rake_n = n;
      w.rake_lanes = lanes;
    }
    for (const int s : w.rake) w.level.push_back({static_cast<int>(l), (s - 0.5) / n, 0.5 / n});
  }
  bool inflated = false;
  const Deflate deflate{[&] {
    if (inflated) inflate(nullptr);
  }};
  while (!w.level.empty()) {
    w.next.clear();
    for (std::size_t i = 0; i < w.level.size(); i += batch) {
      const auto first = w.level.begin() + static_cast<std::ptrdiff_t>(i);
      w.batch.assign(first,
                     first + static_cast<std::ptrdiff_t>(std::min(batch, w.level.size() - i)));
      // One margin per body for the batch: the largest its parts need.
      zero_margins(w.travel[0], w.margins);
      double widest = 0;  // the batch's largest margin
      for (const SweepPart& p : w.batch) {
        raise_margins(w.travel[p.line], p.h, w.margins);
        widest = std::max(widest, largest(w.travel[p.line]) * p.h);
      }
      inflate(&w.margins);
      inflated = true;
      if (free(w.batch)) continue;
      inflate(nullptr);
      inflated = false;
      if (!free(w.batch)) return false;  // a collision at a checked state
      // Halving the parts halves the margins; below the finest one, give up (refuse). A part
      // that shares a batch with wider ones is halved with them.
      if (widest < 2 * kFinestMargin) return false;
      for (const SweepPart& p : w.batch) {
        w.next.push_back({p.line, p.t - 0.5 * p.h, 0.5 * p.h});
        w.next.push_back({p.line, p.t + 0.5 * p.h, 0.5 * p.h});
      }
    }
    w.level.swap(w.next);
  }
  return true;
}

bool CollisionChecker::motion_valid(const double* a, const double* b) {
  if (discrete_) return discrete_motion_valid(a, b);
  const int dof = scene_.dof();
  set_ends(a, b, dof);
  sweep_.travel.resize(1);
  sweep_travel(scene_, rates(), a, b, -1, sweep_.travel[0]);
  const double* ends = sweep_.ends.data();
  return certify(1, [&](const std::vector<SweepPart>& parts) {
    return valid_batch(states_at(ends, dof, parts), parts.size());
  });
}

bool CollisionChecker::path_valid(const double* points, std::size_t count) {
  if (count == 0) return false;
  const int dof = scene_.dof();
  if (discrete_) {
    if (!valid_batch(points, count)) return false;
    for (std::size_t k = 0; k + 1 < count; ++k) {
      const double *a = points + k * dof, *b = a + dof;
      if (motion_state_count(scene_, a, b, resolution_) > 1 && !discrete_motion_valid(a, b))
        return false;
    }
    return true;
  }
  if (count == 1) return valid_batch(points, 1);
  sweep_.travel.resize(count - 1);
  for (std::size_t k = 0; k + 1 < count; ++k)
    sweep_travel(scene_, rates(), points + k * dof, points + (k + 1) * dof, -1, sweep_.travel[k]);
  return certify(count - 1, [&](const std::vector<SweepPart>& parts) {
    return valid_batch(states_at(points, dof, parts), parts.size());
  });
}

bool CollisionChecker::robot_motion_valid(int robot, const double* a, const double* b) {
  if (robot < 0 || robot >= scene_.robot_count()) return false;
  if (discrete_) return discrete_robot_motion_valid(robot, a, b);
  const int dof = scene_.robots()[robot].model->dof();
  set_ends(a, b, dof);
  sweep_.travel.resize(1);
  sweep_travel(scene_, rates(), a, b, robot, sweep_.travel[0]);
  const double* ends = sweep_.ends.data();
  return certify(1, [&](const std::vector<SweepPart>& parts) {
    return robot_valid_batch(robot, states_at(ends, dof, parts), parts.size());
  });
}

std::vector<char> CollisionChecker::colliding_pairs_along(const double* a, const double* b,
                                                          const std::vector<RobotPair>& pairs) {
  const int dof = scene_.dof();
  std::vector<char> out(pairs.size(), 0);
  set_ends(a, b, dof);
  const double* ends = sweep_.ends.data();
  if (discrete_) {
    const int n = motion_state_count(scene_, a, b, resolution_);
    std::vector<SweepPart> parts;
    for (int k = 1; k <= n; ++k) parts.push_back({0, static_cast<double>(k) / n, 0.0});
    const auto hits = colliding_pairs(states_at(ends, dof, parts), parts.size(), pairs);
    for (int k = 0; k < n; ++k)
      for (std::size_t p = 0; p < pairs.size(); ++p)
        out[p] |= hits[static_cast<std::size_t>(k) * pairs.size() + p];
    return out;
  }
  BodyMargins all;
  sweep_travel(scene_, rates(), a, b, -1, all);
  sweep_.travel.resize(1);
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    // Only the pair's two robots are checked, so only their travel sets the parts.
    BodyMargins& own = sweep_.travel[0];
    own = all;
    const auto other = [&](int r) { return r != pairs[p].a && r != pairs[p].b; };
    for (int r = 0; r < scene_.robot_count(); ++r)
      if (other(r)) std::fill(own.link[r].begin(), own.link[r].end(), 0.0);
    for (std::size_t i = 0; i < own.attachment.size(); ++i)
      if (other(scene_.attachments()[i].robot)) own.attachment[i] = 0;
    const std::vector<RobotPair> one{pairs[p]};
    out[p] = !certify(1, [&](const std::vector<SweepPart>& parts) {
      const auto hits = colliding_pairs(states_at(ends, dof, parts), parts.size(), one);
      return std::none_of(hits.begin(), hits.end(), [](char c) { return c != 0; });
    });
  }
  return out;
}

}  // namespace armada
