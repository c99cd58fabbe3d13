#include <cstdint>
#include <deque>
#include <functional>
#include <queue>
#include <tuple>
#include <unordered_set>

#include "cbs_internal.hpp"

namespace armada::cbs {
namespace {

// Hop distance of every vertex to `goal`; -1 where it cannot be reached.
std::vector<int> hops_to(const Roadmap& map, int goal) {
  std::vector<int> dist(static_cast<std::size_t>(map.size()), -1);
  std::deque<int> queue{goal};
  dist[goal] = 0;
  while (!queue.empty()) {
    const int v = queue.front();
    queue.pop_front();
    for (int w : map.adjacency[v])
      if (dist[w] < 0) {
        dist[w] = dist[v] + 1;
        queue.push_back(w);
      }
  }
  return dist;
}

}  // namespace

LowLevel::LowLevel(CollisionChecker& checker, const Timeline& timeline, std::vector<int> starts,
                   std::vector<int> goals, PlanStats& stats, Clock::time_point deadline,
                   double time_limit, const std::atomic<bool>* stop, std::vector<char> moving)
    : checker_(checker),
      timeline_(timeline),
      starts_(std::move(starts)),
      goals_(std::move(goals)),
      stats_(stats),
      deadline_(deadline),
      time_limit_(time_limit),
      stop_(stop),
      moving_(std::move(moving)),
      clear_(static_cast<std::size_t>(timeline.robots())) {
  for (int r = 0; r < timeline.robots(); ++r)
    hops_to_goal_.push_back(hops_to(timeline.roadmap(r), goals_[r]));
}

void LowLevel::roadmap_changed(int r) {
  hops_to_goal_[r] = hops_to(timeline_.roadmap(r), goals_[r]);
  clear_[static_cast<std::size_t>(r)].clear();  // its keys count the old vertices
}

bool LowLevel::clear_of_held(int r, int v, int w) {
  if (std::all_of(moving_.begin(), moving_.end(), [](char m) { return m != 0; })) return true;
  const std::uint64_t n = static_cast<std::uint64_t>(timeline_.roadmap(r).size());
  const std::uint64_t key =
      static_cast<std::uint64_t>(std::min(v, w)) * n + static_cast<std::uint64_t>(std::max(v, w));
  auto& cache = clear_[static_cast<std::size_t>(r)];
  const auto hit = cache.find(key);
  if (hit != cache.end()) return hit->second != 0;
  // Every held robot stands at its start, which is where the timeline keeps it.
  std::vector<RobotPair> pairs;
  for (int o = 0; o < timeline_.robots(); ++o)
    if (!moving_[o]) pairs.push_back({std::min(r, o), std::max(r, o)});
  const Roadmap& map = timeline_.roadmap(r);
  std::vector<double> a(timeline_.start()), b(timeline_.start()), qs;
  std::copy(map.vertex(v), map.vertex(v) + timeline_.dof(r), a.begin() + timeline_.offset(r));
  timeline_.unwrap_robot(r, map.vertex(v), map.vertex(w), b.data() + timeline_.offset(r));
  ++stats_.state_checks;
  std::vector<char> hits;
  if (!checker_.discrete()) {
    hits = checker_.colliding_pairs_along(a.data(), b.data(), pairs);
  } else {
    const int samples = std::max(
        1, timeline_.samples(l1_distance(a.data() + timeline_.offset(r),
                                         b.data() + timeline_.offset(r), timeline_.dof(r))));
    Timeline::interpolate(a, b, samples, qs);
    hits = checker_.colliding_pairs(qs.data(), static_cast<std::size_t>(samples), pairs);
  }
  const bool clear = std::none_of(hits.begin(), hits.end(), [](char c) { return c != 0; });
  cache.emplace(key, clear ? 1 : 0);
  return clear;
}

LowLevelStatus LowLevel::search(int r, const std::vector<Constraint>& constraints,
                                std::vector<int>& path) {
  const Roadmap& map = timeline_.roadmap(r);
  const auto& h = hops_to_goal_[r];
  const auto limit =
      std::min(deadline_, Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(time_limit_)));
  int max_t = -1;
  for (const auto& c : constraints) max_t = std::max(max_t, c.time);
  ByTime at(static_cast<std::size_t>(max_t + 2));
  for (const auto& c : constraints) at[c.time].push_back(&c);
  const std::uint64_t nv = static_cast<std::uint64_t>(map.size());
  // Past the last constraint a shortest path needs at most one visit per vertex.
  const int horizon = max_t + 2 + map.size();

  struct Node {
    int v, t, parent;
  };
  std::vector<Node> nodes;
  using Entry = std::tuple<int, int, int>;  // f, -t, node id
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  std::unordered_set<std::uint64_t> closed;
  auto key = [&](int v, int t) {
    return static_cast<std::uint64_t>(t) * nv + static_cast<std::uint64_t>(v);
  };
  if (!allowed_vertex(r, starts_[r], 0, at)) return LowLevelStatus::kNoPath;
  nodes.push_back({starts_[r], 0, -1});
  open.emplace(h[starts_[r]], 0, 0);
  std::uint64_t count = 0;
  while (!open.empty()) {
    const int id = std::get<2>(open.top());
    open.pop();
    const Node n = nodes[id];
    if (!closed.insert(key(n.v, n.t)).second) continue;
    ++stats_.low_level_expansions;
    if ((++count & 255) == 0 && (Clock::now() > limit || (stop_ && stop_->load())))
      return LowLevelStatus::kTimedOut;
    // Parked at the goal only after the last constraint, which could otherwise still hit it.
    if (n.v == goals_[r] && n.t > max_t) {
      path.clear();
      for (int i = id; i >= 0; i = nodes[i].parent) path.push_back(nodes[i].v);
      std::reverse(path.begin(), path.end());
      return LowLevelStatus::kFound;
    }
    if (n.t >= horizon) continue;
    auto consider = [&](int w) {
      if (h[w] < 0 || closed.count(key(w, n.t + 1))) return;
      if (!clear_of_held(r, n.v, w)) return;
      if (!allowed_edge(r, n.v, w, n.t, at) || !allowed_vertex(r, w, n.t + 1, at)) return;
      nodes.push_back({w, n.t + 1, id});
      open.emplace(n.t + 1 + h[w], -(n.t + 1), static_cast<int>(nodes.size()) - 1);
    };
    consider(n.v);  // wait
    for (int w : map.adjacency[n.v]) consider(w);
  }
  return LowLevelStatus::kNoPath;
}

bool LowLevel::allowed_vertex(int r, int w, int t, const ByTime& at) {
  if (t >= static_cast<int>(at.size())) return true;
  const double* qw = timeline_.roadmap(r).vertex(w);
  for (const Constraint* c : at[t]) {
    if (c->edge) continue;
    if (!c->avoid) {
      if (c->to == w) return false;
      continue;
    }
    const double* qo = timeline_.roadmap(c->other).vertex(c->to);
    if (collides(r, qw, qw, c->other, qo, qo, 1)) return false;
  }
  return true;
}

bool LowLevel::allowed_edge(int r, int v, int w, int t, const ByTime& at) {
  if (t >= static_cast<int>(at.size())) return true;
  if (at[t].empty()) return true;
  const double* qv = timeline_.roadmap(r).vertex(v);
  qw_short_.resize(static_cast<std::size_t>(timeline_.dof(r)));
  timeline_.unwrap_robot(r, qv, timeline_.roadmap(r).vertex(w), qw_short_.data());
  const double* qw = qw_short_.data();  // the edge's motion, the short way round
  for (const Constraint* c : at[t]) {
    if (!c->edge) continue;
    if (!c->avoid) {
      if (c->from == v && c->to == w) return false;
      continue;
    }
    const Roadmap& om = timeline_.roadmap(c->other);
    const double* oa = om.vertex(c->from);
    ob_short_.resize(static_cast<std::size_t>(timeline_.dof(c->other)));
    timeline_.unwrap_robot(c->other, oa, om.vertex(c->to), ob_short_.data());
    const double* ob = ob_short_.data();
    // The samples of the pair's own timestep, and those of the composite one it came from.
    const double worst = std::max(l1_distance(qv, qw, timeline_.dof(r)),
                                  l1_distance(oa, ob, timeline_.dof(c->other)));
    const int own = std::max(1, timeline_.samples(worst));
    if (collides(r, qv, qw, c->other, oa, ob, own)) return false;
    if (checker_.discrete() && c->samples != own &&
        collides(r, qv, qw, c->other, oa, ob, c->samples))
      return false;
  }
  return true;
}

// Does robot r moving ra -> rb collide with robot o moving oa -> ob: anywhere (certified) or
// sampled at k / n (discrete)?
bool LowLevel::collides(int r, const double* ra, const double* rb, int o, const double* oa,
                        const double* ob, int n) {
  std::vector<double> a(timeline_.start()), b(timeline_.start()), qs;
  std::copy(ra, ra + timeline_.dof(r), a.begin() + timeline_.offset(r));
  std::copy(rb, rb + timeline_.dof(r), b.begin() + timeline_.offset(r));
  std::copy(oa, oa + timeline_.dof(o), a.begin() + timeline_.offset(o));
  std::copy(ob, ob + timeline_.dof(o), b.begin() + timeline_.offset(o));
  const RobotPair pair{std::min(r, o), std::max(r, o)};
  if (!checker_.discrete()) {
    ++stats_.state_checks;
    return checker_.colliding_pairs_along(a.data(), b.data(), {pair})[0] != 0;
  }
  Timeline::interpolate(a, b, n, qs);
  ++stats_.state_checks;
  const auto hits = checker_.colliding_pairs(qs.data(), static_cast<std::size_t>(n), {pair});
  return std::any_of(hits.begin(), hits.end(), [](char c) { return c != 0; });
}

}  // namespace armada::cbs
