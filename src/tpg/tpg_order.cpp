// Ordering the colliding pairs of phases into type-2 edges (tpg_internal.hpp).
#include <algorithm>
#include <tuple>

#include "tpg_internal.hpp"

namespace armada::tpg {
namespace {

// The two ways to keep a pair apart: i's phases before j's, or j's before i's.
struct Order {
  TpgEdge edge;
  bool possible = false;
};

Order i_first(const TemporalPlanGraph& g, const UnitPair& p) {
  return {{p.i, p.a1 + 1, p.j, p.b0}, p.a1 + 1 < g.node_count(p.i) && p.b0 >= 1};
}
Order j_first(const TemporalPlanGraph& g, const UnitPair& p) {
  return {{p.j, p.b1 + 1, p.i, p.a0}, p.b1 + 1 < g.node_count(p.j) && p.a0 >= 1};
}
bool prefer_i(const UnitPair& p) { return p.a0 + p.a1 <= p.b0 + p.b1; }

// The plan's schedule reaches node c at tick c: an edge it satisfies without waiting.
bool plan_satisfies(const TpgEdge& e) { return e.from_node < e.to_node; }

std::string steps(int a0, int a1) {
  return a0 == a1 ? "step " + std::to_string(a0)
                  : "steps " + std::to_string(a0) + ".." + std::to_string(a1);
}

}  // namespace

OrderResult order_pairs(TemporalPlanGraph& graph, std::vector<UnitPair> pairs,
                        const std::vector<std::string>& names) {
  OrderResult out;
  const auto key = [&](const UnitPair& p) {
    const Order o = prefer_i(p) ? i_first(graph, p) : j_first(graph, p);
    const bool free = o.possible && plan_satisfies(o.edge);
    return std::make_tuple(!free, std::min(p.a0, p.b0), std::max(p.a0, p.b0), p.i, p.j, p.a1,
                           p.b1);
  };
  std::sort(pairs.begin(), pairs.end(),
            [&](const UnitPair& x, const UnitPair& y) { return key(x) < key(y); });
  TpgReach reach(graph);
  for (const UnitPair& p : pairs) {
    const int ni = graph.node_count(p.i), nj = graph.node_count(p.j);
    const bool ordered = (p.a1 + 1 < ni && reach.reaches(p.i, p.a1 + 1, p.j, p.b0)) ||
                         (p.b1 + 1 < nj && reach.reaches(p.j, p.b1 + 1, p.i, p.a0));
    if (ordered) continue;
    const bool want_i = prefer_i(p);
    const Order first = want_i ? i_first(graph, p) : j_first(graph, p);
    const Order second = want_i ? j_first(graph, p) : i_first(graph, p);
    if (first.possible && reach.add(first.edge)) {
      graph.edges.push_back(first.edge);
    } else if (second.possible && reach.add(second.edge)) {
      graph.edges.push_back(second.edge);
      ++out.flipped;
    } else {
      const std::string what = names[p.i] + " (" + steps(p.a0, p.a1) + ") and " + names[p.j] +
                               " (" + steps(p.b0, p.b1) + ")";
      if (!first.possible && !second.possible) {
        out.start_conflict = true;
        out.message = "start conflict: " + what +
                      " may collide and neither can wait for the other (no robot waits before "
                      "its start or after its end); a smaller dt may separate them";
      } else {
        out.message = "cannot order " + what + ": either order closes a cycle";
      }
      return out;
    }
  }
  return out;
}

}  // namespace armada::tpg
