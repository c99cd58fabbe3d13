// The motion checks of CollisionChecker: certified (sweep bounds and inflated states, written
// once here so that every backend runs the same algorithm) or the backend's discrete ones.
#include <algorithm>
#include <cmath>
#include <functional>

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
      v.attachments != rates_seen_.attachments || v.filters != rates_seen_.filters) {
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

namespace {

// Level 0 of certify(): each line's parts in rake order (lane k takes the k-th of `lanes` equal
// stretches, each pass steps every lane back by one part), line after line, a part at a time.
struct RakeCursor {
  std::size_t lines;
  const std::vector<int>* parts;  // per line; 0: the line does not move
  int lanes;
  std::size_t line = 0;
  int pass = 0, lane = 0;

  bool next(CollisionChecker::SweepPart& out) {
    while (line < lines) {
      const int n = (*parts)[line];
      if (n == 0) {  // a still line: its one state, exactly
        out = {static_cast<int>(line++), 1.0, 0.0};
        pass = lane = 0;
        return true;
      }
      const int m = (n + lanes - 1) / lanes;
      while (pass < m) {
        const int s = lane * m + m - pass;
        if (++lane == lanes) {
          lane = 0;
          ++pass;
        }
        if (s <= n) {
          out = {static_cast<int>(line), (s - 0.5) / n, 0.5 / n};
          return true;
        }
      }
      ++line;
      pass = lane = 0;
    }
    return false;
  }
};

}  // namespace

template <class Free>
bool CollisionChecker::certify(std::size_t lines, Free&& free) {
  SweepBuffers& w = sweep_;
  const std::size_t batch = static_cast<std::size_t>(std::max(1, sweep_batch()));
  // Parts per line: none travels further than the sweep step. A single line gets at least a
  // batch of parts: they cost what fewer would, and smaller parts need smaller margins.
  w.top.resize(lines);
  w.parts.resize(lines);
  for (std::size_t l = 0; l < lines; ++l) {
    w.top[l] = largest(w.travel[l]);
    int n = 0;
    if (w.top[l] > 0) {
      n = static_cast<int>(std::clamp(std::ceil(w.top[l] / sweep_step_ - 1e-9), 1.0, 1e6));
      if (lines == 1) n = static_cast<int>((n + batch - 1) / batch * batch);
    }
    w.parts[l] = n;
  }
  bool inflated = false;
  const Deflate deflate{[&] {
    if (inflated) inflate(nullptr);
  }};
  // One batch: inflated, then (when that fails) exactly; a batch free only exactly is halved
  // into w.next, which halves its margins, down to the finest one.
  auto check = [&]() {
    // One margin per body for the batch: the largest its parts need.
    zero_margins(w.travel[0], w.margins);
    double widest = 0;  // the batch's largest margin
    int last_line = -1;
    double last_h = -1;
    for (const SweepPart& p : w.batch) {
      if (p.line == last_line && p.h == last_h) continue;
      last_line = p.line;
      last_h = p.h;
      raise_margins(w.travel[p.line], p.h, w.margins);
      widest = std::max(widest, w.top[p.line] * p.h);
    }
    inflate(&w.margins);
    inflated = true;
    if (free(w.batch)) return true;
    inflate(nullptr);
    inflated = false;
    if (!free(w.batch)) return false;  // a collision at a checked state
    // A part that shares a batch with wider ones is halved with them; a still line's one state
    // has just passed exactly, so it is done.
    if (widest < 2 * kFinestMargin) return false;
    for (const SweepPart& p : w.batch) {
      if (p.h == 0) continue;
      w.next.push_back({p.line, p.t - 0.5 * p.h, 0.5 * p.h});
      w.next.push_back({p.line, p.t + 0.5 * p.h, 0.5 * p.h});
    }
    return true;
  };
  // Level 0 a batch at a time: most colliding motions end in their first batch.
  w.next.clear();
  RakeCursor cursor{lines, &w.parts, sweep_rake_lanes()};
  for (;;) {
    w.batch.clear();
    SweepPart part;
    while (w.batch.size() < batch && cursor.next(part)) w.batch.push_back(part);
    if (w.batch.empty()) break;
    if (!check()) return false;
  }
  while (!w.next.empty()) {
    w.level.swap(w.next);
    w.next.clear();
    for (std::size_t i = 0; i < w.level.size(); i += batch) {
      const auto first = w.level.begin() + static_cast<std::ptrdiff_t>(i);
      w.batch.assign(first,
                     first + static_cast<std::ptrdiff_t>(std::min(batch, w.level.size() - i)));
      if (!check()) return false;
    }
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
