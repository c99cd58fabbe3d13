#pragma once
// Internal to the tpg layer: the graph's nodes as flat polylines, the phase check, and the
// ordering of colliding pairs.
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "armada/collision/checker.hpp"
#include "armada/tpg/graph.hpp"

namespace armada::tpg {

// Each robot's nodes back to back, so that a run of nodes is one polyline for the checker.
struct Polylines {
  explicit Polylines(const Tpg& g);
  std::vector<std::vector<double>> flat;
  std::vector<int> dof, count;
  const double* at(int robot, int node) const {
    return flat[robot].data() + static_cast<std::size_t>(node) * dof[robot];
  }
};

// TPG shortcutting's replacement: robot i's nodes ni..nj replaced by `steps` equal steps of the
// straight line between them (steps < nj - ni). Edges into the removed inner nodes move to the
// line's end; edges out of them to its end too (kToEnd), or to its start (kOutToStart: the
// others wait only for the line to begin, so more of their phases co-occur with it; a path that
// went into an inner node and out of a later one becomes a direct edge between the two other
// robots). Either way every path between nodes that remain survives. spliced_node says where a
// node of robot i lands (an inner node: the end).
// With `turns` (robot i's dof values, whole turns on continuous joints), the line ends at node
// nj moved by them, and so do all of i's later nodes: the short way round (robot_model.hpp,
// unwrap_toward), the same poses.
enum class InnerEdges { kToEnd, kOutToStart };
Tpg splice(const Tpg& g, int i, int ni, int nj, int steps,
           InnerEdges policy = InnerEdges::kToEnd, const std::vector<double>* turns = nullptr);
inline int spliced_node(int node, int ni, int nj, int steps) {
  return node <= ni ? node : node >= nj ? node - (nj - ni - steps) : ni + steps;
}
// The L1 distance of two configurations.
double l1_distance(const std::vector<double>& a, const std::vector<double>& b);

// Whether any state of robot i in phases a0..a1 may collide with any state of robot j in phases
// b0..b1 (a phase's segment runs to the next node; the last phase is its node).
bool phases_collide(CollisionChecker& checker, const Polylines& p, int i, int a0, int a1, int j,
                    int b0, int b1);

// Phases a0..a1 of robot i and b0..b1 of robot j (i < j) may collide: they must not co-occur.
struct UnitPair {
  int i = 0, a0 = 0, a1 = 0, j = 0, b0 = 0, b1 = 0;
};

struct OrderResult {
  std::uint64_t flipped = 0;  // pairs ordered against the plan's timing
  std::string message;        // empty on success
  bool start_conflict = false;
};

// Adds to graph.edges an order for every pair, read off a reference execution in which no two
// colliding phases overlap in time: robots in a priority order, each on the earliest schedule
// (waiting where needed) that keeps clear of those before it; every priority order is tried (up
// to five robots) and the execution that ends first wins. Each pair is ordered the way that
// execution passes it, so the orders are consistent with one execution and cannot close a
// cycle. Fails, with a message naming a robot (`names`), when no priority order finds a way: a
// phase that collides with another robot's start or end, which cannot wait.
// `stop` set: returns soon with a message (the caller reports the cancellation).
OrderResult order_pairs(Tpg& graph, std::vector<UnitPair> pairs,
                        const std::vector<std::string>& names,
                        const std::atomic<bool>* stop = nullptr);

}  // namespace armada::tpg
