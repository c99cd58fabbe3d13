#pragma once
// Internal to the tpg layer: the graph's nodes as flat polylines, the phase check, and the
// ordering of colliding pairs.
#include <cstdint>
#include <string>
#include <vector>

#include "armada/collision/checker.hpp"
#include "armada/tpg/graph.hpp"

namespace armada::tpg {

// Each robot's nodes back to back, so that a run of nodes is one polyline for the checker.
struct Polylines {
  explicit Polylines(const TemporalPlanGraph& g);
  std::vector<std::vector<double>> flat;
  std::vector<int> dof, count;
  const double* at(int robot, int node) const {
    return flat[robot].data() + static_cast<std::size_t>(node) * dof[robot];
  }
};

// Whether any state of robot i in phases a0..a1 may collide with any state of robot j in phases
// b0..b1 (a phase's segment runs to the next node; the last phase is its node).
bool phases_collide(CollisionChecker& checker, const Polylines& p, int i, int a0, int a1, int j,
                    int b0, int b1);

// Phases a0..a1 of robot i and b0..b1 of robot j (i < j) may collide: they must not co-occur.
struct UnitPair {
  int i = 0, a0 = 0, a1 = 0, j = 0, b0 = 0, b1 = 0;
};

struct OrderResult {
  std::uint64_t flipped = 0;
  std::string message;  // empty on success
  bool start_conflict = false;
};

// Adds to graph.edges an order for every pair: the earlier in the plan first (same step: lower
// robot first), flipped where that would close a cycle. Pairs the plan's own timing already
// satisfies go first (they cannot close a cycle), then the rest by time. A pair that neither
// order can separate (one would lead into a start node or out of a last one, the other closes a
// cycle or is equally impossible) fails with a message naming the robots (`names`).
OrderResult order_pairs(TemporalPlanGraph& graph, std::vector<UnitPair> pairs,
                        const std::vector<std::string>& names);

}  // namespace armada::tpg
