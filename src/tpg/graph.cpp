#include "armada/tpg/graph.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

#include "armada/common/error.hpp"

namespace armada {
namespace {

// Nodes numbered robot after robot; successors of each node (type-1 first, then type-2).
struct Flat {
  std::vector<int> base, robot_of, node_of;
  // Successors in compressed rows: node v's are succ[first[v] .. first[v + 1]).
  std::vector<int> first, succ;
  int total = 0;

  explicit Flat(const Tpg& g) {
    const int robots = g.robot_count();
    base.resize(robots + 1, 0);
    for (int r = 0; r < robots; ++r) base[r + 1] = base[r] + g.node_count(r);
    total = base[robots];
    robot_of.resize(total);
    node_of.resize(total);
    std::vector<int> degree(total + 1, 0);
    for (int r = 0; r < robots; ++r)
      for (int c = 0; c < g.node_count(r); ++c) {
        robot_of[base[r] + c] = r;
        node_of[base[r] + c] = c;
        if (c + 1 < g.node_count(r)) ++degree[base[r] + c];
      }
    for (const TpgEdge& e : g.edges) ++degree[base[e.from_robot] + e.from_node];
    first.assign(total + 1, 0);
    for (int v = 0; v < total; ++v) first[v + 1] = first[v] + degree[v];
    succ.resize(first[total]);
    std::vector<int> fill(first.begin(), first.end() - 1);
    for (int r = 0; r < robots; ++r)
      for (int c = 0; c + 1 < g.node_count(r); ++c) succ[fill[base[r] + c]++] = base[r] + c + 1;
    for (const TpgEdge& e : g.edges)
      succ[fill[base[e.from_robot] + e.from_node]++] = base[e.to_robot] + e.to_node;
  }
  const int* begin(int v) const { return succ.data() + first[v]; }
  const int* end(int v) const { return succ.data() + first[v + 1]; }

  // Kahn's order; shorter than `total` when there is a cycle.
  std::vector<int> topological() const {
    std::vector<int> indegree(total, 0), order;
    order.reserve(total);
    for (int w : succ) ++indegree[w];
    for (int v = 0; v < total; ++v)
      if (indegree[v] == 0) order.push_back(v);
    for (std::size_t k = 0; k < order.size(); ++k)
      for (const int* w = begin(order[k]); w != end(order[k]); ++w)
        if (--indegree[*w] == 0) order.push_back(*w);
    return order;
  }
};

}  // namespace

bool TpgEdge::operator<(const TpgEdge& o) const {
  return std::tie(from_robot, from_node, to_robot, to_node) <
         std::tie(o.from_robot, o.from_node, o.to_robot, o.to_node);
}

std::size_t Tpg::total_nodes() const {
  std::size_t n = 0;
  for (const auto& r : nodes) n += r.size();
  return n;
}

TpgReach::TpgReach(const Tpg& graph) : robots_(graph.robot_count()) {
  const Flat flat(graph);
  const std::vector<int> order = flat.topological();
  if (static_cast<int>(order.size()) != flat.total)
    throw Error("tpg", "edges", "the graph has a cycle");
  counts_.resize(robots_);
  for (int r = 0; r < robots_; ++r) counts_[r] = graph.node_count(r);
  base_.assign(flat.base.begin(), flat.base.end() - 1);
  first_.resize(static_cast<std::size_t>(flat.total) * robots_);
  for (int v = 0; v < flat.total; ++v)
    for (int r = 0; r < robots_; ++r)
      first_[v * robots_ + r] = r == flat.robot_of[v] ? flat.node_of[v] : counts_[r];
  for (auto it = order.rbegin(); it != order.rend(); ++it)
    for (const int* w = flat.begin(*it); w != flat.end(*it); ++w)
      for (int r = 0; r < robots_; ++r)
        first_[*it * robots_ + r] = std::min(first_[*it * robots_ + r], first_[*w * robots_ + r]);
}

bool TpgReach::add(const TpgEdge& e) {
  if (reaches(e.to_robot, e.to_node, e.from_robot, e.from_node)) return false;
  std::vector<int> target(first_.begin() + (base_[e.to_robot] + e.to_node) * robots_,
                          first_.begin() + (base_[e.to_robot] + e.to_node + 1) * robots_);
  // The source's ancestors on each robot are a prefix of its nodes (an earlier node reaches
  // what a later one does).
  for (int s = 0; s < robots_; ++s)
    for (int c = 0; c < counts_[s] && reaches(s, c, e.from_robot, e.from_node); ++c) {
      int* row = &first_[(base_[s] + c) * robots_];
      for (int r = 0; r < robots_; ++r) row[r] = std::min(row[r], target[r]);
    }
  return true;
}

bool TpgReach::can_co_occur(int i, int a, int j, int b) const {
  const bool i_leaves = a + 1 < counts_[i], j_leaves = b + 1 < counts_[j];
  if (i_leaves && reaches(i, a + 1, j, b)) return false;
  if (j_leaves && reaches(j, b + 1, i, a)) return false;
  return true;
}

bool tpg_acyclic(const Tpg& graph) {
  const Flat flat(graph);
  return static_cast<int>(flat.topological().size()) == flat.total;
}

void reduce_transitively(Tpg& graph) {
  std::sort(graph.edges.begin(), graph.edges.end());
  graph.edges.erase(std::unique(graph.edges.begin(), graph.edges.end()), graph.edges.end());
  const TpgReach reach(graph);
  // An edge u -> w is implied when w is reachable from u another way: through u's next node or
  // through another edge leaving u (a path through the edge itself would close a cycle).
  std::vector<TpgEdge> kept;
  for (std::size_t k = 0; k < graph.edges.size(); ++k) {
    const TpgEdge& e = graph.edges[k];
    bool implied = e.from_node + 1 < graph.node_count(e.from_robot) &&
                   reach.reaches(e.from_robot, e.from_node + 1, e.to_robot, e.to_node);
    // Edges leaving the same node are adjacent after sorting.
    for (std::size_t m = k; !implied && m-- > 0;) {
      const TpgEdge& o = graph.edges[m];
      if (o.from_robot != e.from_robot || o.from_node != e.from_node) break;
      implied = reach.reaches(o.to_robot, o.to_node, e.to_robot, e.to_node);
    }
    for (std::size_t m = k + 1; !implied && m < graph.edges.size(); ++m) {
      const TpgEdge& o = graph.edges[m];
      if (o.from_robot != e.from_robot || o.from_node != e.from_node) break;
      implied = reach.reaches(o.to_robot, o.to_node, e.to_robot, e.to_node);
    }
    if (!implied) kept.push_back(e);
  }
  graph.edges.swap(kept);
}

namespace {

// The earliest schedule's ticks, flat; empty when the edges close a cycle.
std::vector<int> flat_ticks(const Flat& flat) {
  const std::vector<int> order = flat.topological();
  if (static_cast<int>(order.size()) != flat.total) return {};
  std::vector<int> tick(flat.total, 0);
  // A node is reached one tick after the latest of its predecessors (its robot's previous node
  // and the edges' sources); node 0 at tick 0.
  for (int v : order)
    for (const int* w = flat.begin(v); w != flat.end(v); ++w)
      tick[*w] = std::max(tick[*w], tick[v] + 1);
  return tick;
}

double last_tick_seconds(const Tpg& graph, const Flat& flat, const std::vector<int>& tick) {
  int last = 0;
  for (int r = 0; r < graph.robot_count(); ++r)
    if (graph.node_count(r) > 0) last = std::max(last, tick[flat.base[r + 1] - 1]);
  return last * graph.dt;
}

}  // namespace

std::vector<std::vector<int>> earliest_ticks(const Tpg& graph) {
  const Flat flat(graph);
  const std::vector<int> tick = flat_ticks(flat);
  if (tick.empty() && flat.total > 0) throw Error("tpg", "edges", "the graph has a cycle");
  std::vector<std::vector<int>> out(graph.robot_count());
  for (int r = 0; r < graph.robot_count(); ++r)
    out[r].assign(tick.begin() + flat.base[r], tick.begin() + flat.base[r + 1]);
  return out;
}

double tpg_makespan(const Tpg& graph) {
  const Flat flat(graph);
  const std::vector<int> tick = flat_ticks(flat);
  if (tick.empty() && flat.total > 0) throw Error("tpg", "edges", "the graph has a cycle");
  return last_tick_seconds(graph, flat, tick);
}

double tpg_makespan_if_acyclic(const Tpg& graph) {
  const Flat flat(graph);
  const std::vector<int> tick = flat_ticks(flat);
  if (tick.empty() && flat.total > 0) return -1;
  return last_tick_seconds(graph, flat, tick);
}

void validate_tpg(const Tpg& graph, const std::vector<int>& dofs,
                  const char* source) {
  if (!(graph.dt > 0 && std::isfinite(graph.dt)))
    throw Error(source, "dt", "must be a positive number, got " + std::to_string(graph.dt));
  if (graph.robot_count() != static_cast<int>(dofs.size()))
    throw Error(source, "robots",
                "has " + std::to_string(graph.robot_count()) + " robots, the scene " +
                    std::to_string(dofs.size()));
  for (int r = 0; r < graph.robot_count(); ++r) {
    const std::string field = "robots[" + std::to_string(r) + "].nodes";
    if (graph.nodes[r].empty()) throw Error(source, field, "is empty");
    for (std::size_t c = 0; c < graph.nodes[r].size(); ++c) {
      const auto& q = graph.nodes[r][c];
      if (static_cast<int>(q.size()) != dofs[r])
        throw Error(source, field + "[" + std::to_string(c) + "]",
                    "has " + std::to_string(q.size()) + " values, the robot " +
                        std::to_string(dofs[r]) + " joints");
      for (double v : q)
        if (!std::isfinite(v))
          throw Error(source, field + "[" + std::to_string(c) + "]", "is not finite");
    }
  }
  for (std::size_t k = 0; k < graph.edges.size(); ++k) {
    const TpgEdge& e = graph.edges[k];
    const std::string field = "edges[" + std::to_string(k) + "]";
    const auto in_range = [&](int robot, int node) {
      return robot >= 0 && robot < graph.robot_count() && node >= 0 &&
             node < graph.node_count(robot);
    };
    if (!in_range(e.from_robot, e.from_node) || !in_range(e.to_robot, e.to_node))
      throw Error(source, field, "names a robot or node that does not exist");
    if (e.from_robot == e.to_robot) throw Error(source, field, "joins a robot to itself");
    if (e.to_node == 0) throw Error(source, field, "leads into a start node");
  }
  if (!tpg_acyclic(graph)) throw Error(source, "edges", "close a cycle");
}

}  // namespace armada
