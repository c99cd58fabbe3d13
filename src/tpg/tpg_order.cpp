// Ordering the colliding pairs of phases into type-2 edges (tpg_internal.hpp): by plan time where
// that works, else from a reference execution found by prioritized coordination.
#include <algorithm>
#include <numeric>
#include <tuple>

#include "tpg_internal.hpp"

namespace armada::tpg {
namespace {

// The two ways to keep a pair apart: i's phases before j's, or j's before i's.
struct Order {
  TpgEdge edge;
  bool possible = false;
};

Order i_first(const Tpg& g, const UnitPair& p) {
  return {{p.i, p.a1 + 1, p.j, p.b0}, p.a1 + 1 < g.node_count(p.i) && p.b0 >= 1};
}
Order j_first(const Tpg& g, const UnitPair& p) {
  return {{p.j, p.b1 + 1, p.i, p.a0}, p.b1 + 1 < g.node_count(p.j) && p.a0 >= 1};
}
bool prefer_i(const UnitPair& p) { return p.a0 + p.a1 <= p.b0 + p.b1; }

// The plan's schedule reaches node c at tick c: an edge it satisfies without waiting.
bool plan_satisfies(const TpgEdge& e) { return e.from_node < e.to_node; }

std::string steps(int a0, int a1) {
  return a0 == a1 ? "step " + std::to_string(a0)
                  : "steps " + std::to_string(a0) + ".." + std::to_string(a1);
}

// Orders one pair in one direction: false when impossible or closing a cycle.
bool apply(Tpg& graph, TpgReach& reach, const UnitPair& p, bool i_goes_first) {
  const int ni = graph.node_count(p.i), nj = graph.node_count(p.j);
  const bool ordered = (p.a1 + 1 < ni && reach.reaches(p.i, p.a1 + 1, p.j, p.b0)) ||
                       (p.b1 + 1 < nj && reach.reaches(p.j, p.b1 + 1, p.i, p.a0));
  if (ordered) return true;
  const Order o = i_goes_first ? i_first(graph, p) : j_first(graph, p);
  if (!o.possible || !reach.add(o.edge)) return false;
  graph.edges.push_back(o.edge);
  return true;
}

std::string describe(const UnitPair& p, const std::vector<std::string>& names) {
  return names[p.i] + " (" + steps(p.a0, p.a1) + ") and " + names[p.j] + " (" +
         steps(p.b0, p.b1) + ")";
}

}  // namespace

// Strategy 1: by plan time, clusters on the diagonal one way each.
OrderResult order_by_plan_time(Tpg& graph, std::vector<UnitPair> pairs,
                               const std::vector<std::string>& names) {
  OrderResult out;
  // Pairs whose order by plan time the plan's own schedule satisfies with time to spare: in any
  // set of them every edge leads to a later plan step, so they cannot close a cycle.
  const auto slack = [&](const UnitPair& p) {
    const Order o = prefer_i(p) ? i_first(graph, p) : j_first(graph, p);
    return o.possible && plan_satisfies(o.edge);
  };
  const auto by_time = [](const UnitPair& x, const UnitPair& y) {
    return std::make_tuple(std::min(x.a0, x.b0), std::max(x.a0, x.b0), x.i, x.j, x.a0, x.b0) <
           std::make_tuple(std::min(y.a0, y.b0), std::max(y.a0, y.b0), y.i, y.j, y.a0, y.b0);
  };
  // Colliding phases of one robot pair at neighbouring steps form a cluster (one region both
  // arms pass through). A cluster that reaches the plan's diagonal, where the arms are there at
  // about the same step, gets one direction for all its pairs: ordered pair by pair, each arm
  // could end up waiting for the other. Clusters off the diagonal, and whole transit nodes (a
  // transit node apart), are ordered by plan time.
  std::vector<UnitPair> loose, phases;
  for (const UnitPair& p : pairs)
    (p.a0 == p.a1 && p.b0 == p.b1 ? phases : loose).push_back(p);
  std::sort(phases.begin(), phases.end(), [](const UnitPair& x, const UnitPair& y) {
    return std::tie(x.i, x.j, x.a0, x.b0) < std::tie(y.i, y.j, y.a0, y.b0);
  });
  std::vector<int> cluster(phases.size());
  for (std::size_t k = 0; k < phases.size(); ++k) cluster[k] = static_cast<int>(k);
  const auto root = [&](int k) {
    while (cluster[k] != k) k = cluster[k] = cluster[cluster[k]];
    return k;
  };
  for (std::size_t x = 0; x < phases.size(); ++x)
    for (std::size_t y = x + 1; y < phases.size(); ++y) {
      const UnitPair &p = phases[x], &q = phases[y];
      if (q.i != p.i || q.j != p.j || q.a0 > p.a0 + 1) break;
      if (q.b0 <= p.b0 + 1 && p.b0 <= q.b0 + 1)
        cluster[root(static_cast<int>(y))] = root(static_cast<int>(x));
    }
  std::vector<std::vector<UnitPair>> clusters;
  {
    std::vector<int> index(phases.size(), -1);
    for (std::size_t k = 0; k < phases.size(); ++k) {
      const int r = root(static_cast<int>(k));
      if (index[r] < 0) {
        index[r] = static_cast<int>(clusters.size());
        clusters.emplace_back();
      }
      clusters[index[r]].push_back(phases[k]);
    }
  }
  {
    std::vector<std::vector<UnitPair>> diagonal;
    for (auto& c : clusters) {
      if (std::all_of(c.begin(), c.end(), slack)) loose.insert(loose.end(), c.begin(), c.end());
      else diagonal.push_back(std::move(c));
    }
    clusters.swap(diagonal);
  }
  std::sort(loose.begin(), loose.end(), by_time);
  TpgReach reach(graph);
  for (const UnitPair& p : loose)
    if (!apply(graph, reach, p, prefer_i(p))) {
      out.message = "cannot order " + describe(p, names);  // unreachable: see above
      return out;
    }
  for (auto& c : clusters) std::sort(c.begin(), c.end(), by_time);
  std::sort(clusters.begin(), clusters.end(),
            [&](const auto& x, const auto& y) { return by_time(x.front(), y.front()); });
  for (const auto& c : clusters) {
    long lead = 0;  // < 0: robot i's phases come earlier in the plan
    for (const UnitPair& p : c) lead += (p.a0 + p.a1) - (p.b0 + p.b1);
    const bool want_i = lead <= 0;
    bool done = false;
    for (const bool i_goes_first : {want_i, !want_i}) {
      const TpgReach saved = reach;
      const std::size_t edges = graph.edges.size();
      bool ok = true;
      for (const UnitPair& p : c)
        if (!(ok = apply(graph, reach, p, i_goes_first))) break;
      if (ok) {
        out.flipped += i_goes_first != want_i ? c.size() : 0;
        done = true;
        break;
      }
      reach = saved;
      graph.edges.resize(edges);
    }
    if (done) continue;
    // Neither direction fits the whole cluster: pair by pair, each its own way.
    for (const UnitPair& p : c) {
      if (apply(graph, reach, p, prefer_i(p))) continue;
      if (apply(graph, reach, p, !prefer_i(p))) {
        ++out.flipped;
        continue;
      }
      const bool any = i_first(graph, p).possible || j_first(graph, p).possible;
      if (!any) {
        out.start_conflict = true;
        out.message = "start conflict: " + describe(p, names) +
                      " may collide and neither can wait for the other (no robot waits before "
                      "its start or after its end); a smaller dt may separate them";
      } else {
        out.message = "cannot order " + describe(p, names) + ": either order closes a cycle";
      }
      return out;
    }
  }
  return out;
}


namespace {

// Which phases of two robots collide: bit a * count_b + b.
struct Collides {
  int count_b = 0;
  std::vector<bool> bits;  // packed: up to 8192 x 8192 phases per robot pair
  bool at(int a, int b) const { return bits[static_cast<std::size_t>(a) * count_b + b]; }
};

// The ticks at which a robot occupies its phases. Phases are closed intervals of ticks: at the
// tick it reaches node a + 1 a robot occupies phase a and phase a + 1, so that two robots whose
// phases collide never change phase at the same tick (that would let an execution pass through
// the corner between them, and would give the orders a cycle).
struct Schedule {
  std::vector<int> reach;  // reach[a]: the tick it reaches node a
  int last() const { return reach.back(); }
  // The phases occupied at tick t: [lo, hi].
  std::pair<int, int> at(int t) const {
    const auto it = std::upper_bound(reach.begin(), reach.end(), t);
    const int lo = static_cast<int>(it - reach.begin()) - 1;  // the last node reached by t
    const int first = lo > 0 && reach[lo] == t ? lo - 1 : lo;
    return {first, lo};
  }
};

class Coordinator {
 public:
  Coordinator(const Tpg& g, const std::vector<UnitPair>& pairs)
      : g_(g), robots_(g.robot_count()), collides_(robots_ * robots_) {
    for (int i = 0; i < robots_; ++i)
      for (int j = 0; j < robots_; ++j) {
        if (i == j) continue;
        Collides& c = collides_[i * robots_ + j];
        c.count_b = g.node_count(j);
        c.bits.assign(static_cast<std::size_t>(g.node_count(i)) * g.node_count(j), false);
      }
    for (const UnitPair& p : pairs)
      for (int a = p.a0; a <= p.a1; ++a)
        for (int b = p.b0; b <= p.b1; ++b) {
          collides_[p.i * robots_ + p.j].bits[static_cast<std::size_t>(a) * g.node_count(p.j) + b] = true;
          collides_[p.j * robots_ + p.i].bits[static_cast<std::size_t>(b) * g.node_count(p.i) + a] = true;
        }
  }

  // Schedules for the robots in `order`, each the earliest that keeps clear of those before it;
  // false when one finds none (then `failed` says which).
  bool schedule(const std::vector<int>& order, std::vector<Schedule>& out, int& failed) const {
    out.assign(robots_, {});
    std::vector<int> placed;
    for (const int k : order) {
      if (!earliest(k, placed, out)) {
        failed = k;
        return false;
      }
      placed.push_back(k);
    }
    return true;
  }

 private:
  // Whether phases [lo, hi] of robot k are clear of the placed robots at tick t.
  bool clear(int k, int lo, int hi, int t, const std::vector<int>& placed,
             const std::vector<Schedule>& s) const {
    for (const int r : placed) {
      const auto [rlo, rhi] = s[r].at(t);
      const Collides& c = collides_[k * robots_ + r];
      for (int a = lo; a <= hi; ++a)
        for (int b = rlo; b <= rhi; ++b)
          if (c.at(a, b)) return false;
    }
    return true;
  }

  // Robot k's earliest schedule (a breadth-first search over ticks: wait or move on) that keeps
  // clear of the placed robots, and stays clear after it arrives.
  bool earliest(int k, const std::vector<int>& placed, std::vector<Schedule>& s) const {
    const int n = g_.node_count(k);
    int settled = 0;  // from this tick on the placed robots stand still
    for (const int r : placed) settled = std::max(settled, s[r].last());
    const int horizon = settled + n + 1;
    // reachable[t][a]; how a state was reached: 1 = moved on, 0 = waited.
    std::vector<std::vector<char>> reachable(horizon + 1, std::vector<char>(n, 0)),
        moved(horizon + 1, std::vector<char>(n, 0));
    if (!clear(k, 0, 0, 0, placed, s)) return false;
    reachable[0][0] = 1;
    // stays[t]: the last phase is clear at every tick from t on.
    std::vector<char> stays(horizon + 2, 0);
    // From tick `horizon` (past `settled`) on the placed robots occupy only their last phases.
    stays[horizon + 1] = 1;
    for (int t = horizon; t >= 0; --t) stays[t] = stays[t + 1] && clear(k, n - 1, n - 1, t, placed, s);
    int arrival = -1;
    for (int t = 0; t <= horizon && arrival < 0; ++t) {
      if (reachable[t][n - 1] && stays[t]) {
        arrival = t;
        break;
      }
      if (t == horizon) break;
      for (int a = 0; a < n; ++a) {
        if (!reachable[t][a]) continue;
        if (a + 1 < n && clear(k, a, a + 1, t + 1, placed, s)) {
          reachable[t + 1][a + 1] = 1;
          moved[t + 1][a + 1] = 1;
        }
        if (!reachable[t + 1][a] && clear(k, a, a, t + 1, placed, s)) reachable[t + 1][a] = 1;
      }
    }
    if (arrival < 0) return false;
    std::vector<int> reach(n, 0);
    for (int t = arrival, a = n - 1; t > 0; --t) {
      if (moved[t][a]) reach[a--] = t;
    }
    s[k].reach = std::move(reach);
    return true;
  }

  const Tpg& g_;
  int robots_;
  std::vector<Collides> collides_;
};


}  // namespace

// Strategy 2: prioritized coordination.
OrderResult order_by_coordination(Tpg& graph, const std::vector<UnitPair>& pairs,
                                  const std::vector<std::string>& names,
                                  const std::atomic<bool>* stop) {
  OrderResult out;
  const int robots = graph.robot_count();
  const Coordinator coordinator(graph, pairs);
  // Priority orders to try: every permutation for up to five robots, else the rotations of the
  // index order. The reference execution with the earliest end wins (ties: the first).
  std::vector<std::vector<int>> orders;
  std::vector<int> order(robots);
  std::iota(order.begin(), order.end(), 0);
  if (robots <= 5) {
    do orders.push_back(order);
    while (std::next_permutation(order.begin(), order.end()));
  } else {
    for (int r = 0; r < robots; ++r) {
      orders.push_back(order);
      std::rotate(order.begin(), order.begin() + 1, order.end());
    }
  }
  std::vector<Schedule> best, trial;
  int best_end = -1, failed = 0;
  for (const auto& o : orders) {
    if (stop && *stop) {
      out.message = "cancelled";
      return out;
    }
    if (!coordinator.schedule(o, trial, failed)) continue;
    int end = 0;
    for (const Schedule& s : trial) end = std::max(end, s.last());
    if (best_end < 0 || end < best_end) {
      best_end = end;
      best = trial;
    }
  }
  if (best_end < 0) {
    // No priority order finds a way: some pair can be kept apart neither way round.
    out.start_conflict = true;
    out.message = "no order of execution keeps " + names[failed] +
                  " clear of the other robots (a phase of it collides with another robot's "
                  "start or end, which cannot wait); a smaller dt may separate them";
    return out;
  }
  // Every colliding pair is apart in the reference execution: the earlier one first.
  for (const UnitPair& p : pairs) {
    const Schedule &si = best[p.i], &sj = best[p.j];
    const int ni = graph.node_count(p.i), nj = graph.node_count(p.j);
    const bool plan_i_first = p.a0 + p.a1 <= p.b0 + p.b1;
    if (p.a1 + 1 < ni && si.reach[p.a1 + 1] < sj.reach[p.b0]) {
      graph.edges.push_back({p.i, p.a1 + 1, p.j, p.b0});
      out.flipped += !plan_i_first;
    } else if (p.b1 + 1 < nj && sj.reach[p.b1 + 1] < si.reach[p.a0]) {
      graph.edges.push_back({p.j, p.b1 + 1, p.i, p.a0});
      out.flipped += plan_i_first;
    } else {
      out.message = "internal: " + names[p.i] + " (" + steps(p.a0, p.a1) + ") and " +
                    names[p.j] + " (" + steps(p.b0, p.b1) + ") overlap in the reference execution";
      return out;
    }
  }
  return out;
}

OrderResult order_pairs(Tpg& graph, std::vector<UnitPair> pairs,
                        const std::vector<std::string>& names, const std::atomic<bool>* stop) {
  const std::vector<TpgEdge> before = graph.edges;
  OrderResult r = order_by_plan_time(graph, pairs, names);
  if (r.message.empty()) return r;
  graph.edges = before;
  OrderResult c = order_by_coordination(graph, pairs, names, stop);
  if (c.message.empty()) return c;
  graph.edges = before;
  return c;
}

}  // namespace armada::tpg
