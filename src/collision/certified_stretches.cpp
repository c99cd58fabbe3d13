// CollisionChecker::stretches_collide: whether any state on one robot's polyline may touch any
// state on another's. The certified search extends the motion check's (certified_motion.cpp) to
// pairs of states: a part of each polyline is checked at its middle with its bodies inflated by
// half their travel over it, which covers every pair of states of the two parts.
#include <algorithm>
#include <cmath>
#include <functional>

#include "armada/collision/checker.hpp"

namespace armada {
namespace {

// One robot's polyline: its vertices and, per line between consecutive ones, how far each body
// travels along it.
struct Stretch {
  int robot = 0;
  int dof = 0;
  int offset = 0;  // in the composite configuration
  const double* q = nullptr;
  std::size_t n = 0;
  std::vector<BodyMargins> travel;  // per line
};

// A part of a polyline: line `line`, middle t, half width h (parameters along the line). A
// polyline of one vertex has the single part {0, 0, 0}.
struct Part {
  int line = 0;
  double t = 0, h = 0;
};

struct PartPair {
  Part a, b;
};

void state_at(const Stretch& s, const Part& p, double* out) {
  const double* x = s.q + static_cast<std::size_t>(p.line) * s.dof;
  if (s.n == 1 || p.t <= 0) {
    std::copy(x, x + s.dof, out);
    return;
  }
  const double* y = x + s.dof;
  for (int j = 0; j < s.dof; ++j) out[j] = p.t >= 1 ? y[j] : x[j] + p.t * (y[j] - x[j]);
}

void level_zero(const Stretch& s, double step, std::vector<Part>& parts) {
  parts.clear();
  if (s.n == 1) {
    parts.push_back({0, 0, 0});
    return;
  }
  for (std::size_t l = 0; l + 1 < s.n; ++l) {
    const double top = largest(s.travel[l]);
    if (top <= 0) {  // a still line: its one state
      parts.push_back({static_cast<int>(l), 0.0, 0.0});
      continue;
    }
    const int m = static_cast<int>(std::clamp(std::ceil(top / step - 1e-9), 1.0, 1e6));
    for (int k = 0; k < m; ++k) parts.push_back({static_cast<int>(l), (k + 0.5) / m, 0.5 / m});
  }
}

void raise_for(const Stretch& s, const Part& p, BodyMargins& out) {
  if (s.n > 1 && p.h > 0) raise_margins(s.travel[p.line], p.h, out);
}

// How far the part's furthest-travelling body strays from its middle state.
double reach_of(const Stretch& s, const Part& p) {
  return s.n > 1 && p.h > 0 ? largest(s.travel[p.line]) * p.h : 0.0;
}

void halves(const Part& p, std::vector<Part>& out) {
  out.clear();
  if (p.h <= 0) {
    out.push_back(p);
    return;
  }
  out.push_back({p.line, p.t - p.h / 2, p.h / 2});
  out.push_back({p.line, p.t + p.h / 2, p.h / 2});
}

// Margins off again however the search leaves.
template <class Off>
struct Deflate {
  Off off;
  bool on = false;
  ~Deflate() {
    if (on) off();
  }
};

}  // namespace

bool CollisionChecker::stretches_collide(int a, const double* qa, std::size_t na, int b,
                                         const double* qb, std::size_t nb) {
  const int robots = scene_.robot_count();
  if (a == b || a < 0 || b < 0 || a >= robots || b >= robots || na == 0 || nb == 0 ||
      !scene_.robot_pair_enabled(a, b))
    return false;
  if (discrete_) return groups_collide(a, qa, na, b, qb, nb);
  return certified_stretches_collide(a, qa, na, b, qb, nb);
}

bool CollisionChecker::certified_stretches_collide(int a, const double* qa, std::size_t na,
                                                   int b, const double* qb, std::size_t nb) {
  const SweepRates& r = rates();
  thread_local Stretch s[2];
  const int robot[2] = {a, b};
  const double* q[2] = {qa, qb};
  const std::size_t n[2] = {na, nb};
  for (int k = 0; k < 2; ++k) {
    s[k].robot = robot[k];
    s[k].dof = scene_.robots()[robot[k]].model->dof();
    s[k].offset = scene_.robots()[robot[k]].offset;
    s[k].q = q[k];
    s[k].n = n[k];
    s[k].travel.resize(n[k] > 1 ? n[k] - 1 : 0);
    for (std::size_t l = 0; l + 1 < n[k]; ++l)
      sweep_travel(scene_, r, q[k] + l * s[k].dof, q[k] + (l + 1) * s[k].dof, robot[k],
                   s[k].travel[l]);
  }
  thread_local BodyMargins margins, zero;
  sweep_travel(scene_, r, qa, qa, a, zero);  // shaped for the scene, all zero
  margins = zero;
  Deflate<std::function<void()>> deflate{[this] { inflate(nullptr); }};

  // Level 0, every part of one against every part of the other in one grouped query: most
  // pairs of stretches are far apart and end here.
  thread_local std::vector<Part> parts_a, parts_b;
  level_zero(s[0], sweep_step_, parts_a);
  level_zero(s[1], sweep_step_, parts_b);
  {
    thread_local std::vector<double> sa, sb;
    sa.resize(parts_a.size() * s[0].dof);
    sb.resize(parts_b.size() * s[1].dof);
    for (std::size_t i = 0; i < parts_a.size(); ++i) {
      state_at(s[0], parts_a[i], &sa[i * s[0].dof]);
      raise_for(s[0], parts_a[i], margins);
    }
    for (std::size_t i = 0; i < parts_b.size(); ++i) {
      state_at(s[1], parts_b[i], &sb[i * s[1].dof]);
      raise_for(s[1], parts_b[i], margins);
    }
    inflate(&margins);
    deflate.on = true;
    const bool near = groups_collide(a, sa.data(), parts_a.size(), b, sb.data(), parts_b.size());
    inflate(nullptr);
    deflate.on = false;
    if (!near) return false;
  }
  // The vertices exactly: stretches that do collide mostly collide there.
  if (groups_collide(a, qa, na, b, qb, nb)) return true;

  // Pairs of parts: those that fail inflated and pass exactly are halved, the side that
  // travels further first.
  thread_local std::vector<PartPair> pairs;
  pairs.clear();
  for (const Part& pa : parts_a)
    for (const Part& pb : parts_b) pairs.push_back({pa, pb});
  const std::vector<RobotPair> which = {{a, b}};
  const int dof = scene_.dof();
  // Kept between calls (one checker per thread): the search runs thousands of times per graph.
  thread_local std::vector<double> states, exact;
  thread_local std::vector<PartPair> failing, next;
  thread_local std::vector<Part> half;
  // Beyond the first level, a search that needs more pairs at once than kMaxStretchPairs (or
  // the first level's count) gives up: the stretches then count as colliding.
  const std::size_t cap = std::max(kMaxStretchPairs, pairs.size());
  while (!pairs.empty()) {
    if (pairs.size() > cap) return true;
    margins = zero;
    for (const PartPair& p : pairs) {
      raise_for(s[0], p.a, margins);
      raise_for(s[1], p.b, margins);
    }
    const double widest = largest(margins);
    if (widest > 0 && widest < kFinestMargin) return true;
    states.assign(pairs.size() * dof, 0.0);
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      state_at(s[0], pairs[k].a, &states[k * dof + s[0].offset]);
      state_at(s[1], pairs[k].b, &states[k * dof + s[1].offset]);
    }
    inflate(&margins);
    deflate.on = true;
    const std::vector<char> hit = colliding_pairs(states.data(), pairs.size(), which);
    inflate(nullptr);
    deflate.on = false;
    failing.clear();
    exact.clear();
    for (std::size_t k = 0; k < pairs.size(); ++k)
      if (hit[k]) {
        failing.push_back(pairs[k]);
        exact.insert(exact.end(), states.begin() + k * dof, states.begin() + (k + 1) * dof);
      }
    if (failing.empty()) return false;
    const std::vector<char> touch = colliding_pairs(exact.data(), failing.size(), which);
    if (std::find(touch.begin(), touch.end(), 1) != touch.end()) return true;
    // Failing inflated with no margin left would mean an exact collision, found above.
    if (widest <= 0) return false;
    // Halve the side whose bodies travel further over the part: the pairs double per level
    // rather than quadruple.
    next.clear();
    for (const PartPair& p : failing) {
      // Two single states, exactly free (checked above): nothing left to cover.
      if (reach_of(s[0], p.a) <= 0 && reach_of(s[1], p.b) <= 0) continue;
      const bool split_a = reach_of(s[0], p.a) >= reach_of(s[1], p.b);
      halves(split_a ? p.a : p.b, half);
      for (const Part& x : half) next.push_back(split_a ? PartPair{x, p.b} : PartPair{p.a, x});
    }
    pairs.swap(next);
  }
  return false;
}

}  // namespace armada
