#pragma once
// The temporal plan graph (TPG) of a multi-arm trajectory: what each arm must wait for so that
// any timing the arms actually achieve stays collision-free (paper Sec. V, after APEX-MR).
//
// Nodes: each robot's states of the trajectory on its dt grid, node 0 its start; a robot that
// finishes early ends at its last moving sample. Consecutive nodes of one robot are linked
// implicitly (type-1 edges). A type-2 edge (i, a) -> (j, b) says robot j may not reach its node
// b before robot i has reached its node a; no edge leads into a node 0 (every robot is at its
// start from the beginning).
//
// Safety invariant. Robot i is *in phase a* from reaching node a until reaching node a + 1 (it
// sits on a or moves from a to a + 1; its last phase lasts for ever). Phases (i, a) and (j, b)
// can co-occur unless a path of edges leads from (i, a + 1) to (j, b) or from (j, b + 1) to
// (i, a). For every pair of phases that can co-occur, no state of robot i on its segment
// a..a+1 collides with any state of robot j on b..b+1 (robot-robot, attachments included).
// Then every execution that respects the edges is collision-free, whatever the delays: at any
// moment the robots are in phases that pairwise can co-occur, and each is on its segment.
//
// Graphs are acyclic, carry no edge implied by other paths (transitive reduction), and their
// makespan is that of the earliest schedule: a robot moves to its next node one dt after it
// has reached its current one and every source of the next node has been reached.
#include <cstddef>
#include <vector>

namespace armada {

struct TpgEdge {
  int from_robot = 0, from_node = 0, to_robot = 0, to_node = 0;
  bool operator==(const TpgEdge& o) const {
    return from_robot == o.from_robot && from_node == o.from_node && to_robot == o.to_robot &&
           to_node == o.to_node;
  }
  bool operator<(const TpgEdge& o) const;
};

struct Tpg {
  double dt = 0.1;
  // [robot][node]: that robot's configuration (its joints only).
  std::vector<std::vector<std::vector<double>>> nodes;
  std::vector<TpgEdge> edges;  // type-2 only

  int robot_count() const { return static_cast<int>(nodes.size()); }
  int node_count(int robot) const { return static_cast<int>(nodes[robot].size()); }
  std::size_t total_nodes() const;
};

// Which nodes each node reaches along the graph's paths. Nodes of one robot reach every later
// node of it, so the reachable set from a node is, per robot, all nodes from the first reachable
// one on: first(s, c, r) stores that (node_count(r) when none).
class TpgReach {
 public:
  // Throws armada::Error when the graph has a cycle.
  explicit TpgReach(const Tpg& graph);
  int first(int robot, int node, int of_robot) const {
    return first_[(base_[robot] + node) * robots_ + of_robot];
  }
  // A path from (s, c) to (r, d) (of length zero when they are the same node).
  bool reaches(int s, int c, int r, int d) const { return first(s, c, r) <= d; }
  // Adds the edge unless it would close a cycle (then returns false and changes nothing).
  bool add(const TpgEdge& e);
  // The invariant's relation: whether phase (i, a) and phase (j, b) can co-occur.
  bool can_co_occur(int i, int a, int j, int b) const;

 private:
  int robots_ = 0;
  std::vector<int> counts_, base_;
  std::vector<int> first_;
};

// False when the type-2 edges close a cycle.
bool tpg_acyclic(const Tpg& graph);

// Removes duplicate edges and every edge implied by another path (the graph must be acyclic).
void reduce_transitively(Tpg& graph);

// The earliest schedule: ticks[r][c] (in units of dt) at which robot r reaches node c. Throws
// armada::Error on a cycle.
std::vector<std::vector<int>> earliest_ticks(const Tpg& graph);
// Seconds until the last robot reaches its last node in the earliest schedule.
double tpg_makespan(const Tpg& graph);
// The same, or -1 when the edges close a cycle (one pass where tpg_acyclic and tpg_makespan
// would take two).
double tpg_makespan_if_acyclic(const Tpg& graph);

// The structural rules: at least one node per robot, every configuration of its robot's size
// (`dofs`), edges between different robots, in range, none into a node 0, no cycle. Throws
// armada::Error naming the first broken rule (`source` names the graph in the message).
void validate_tpg(const Tpg& graph, const std::vector<int>& dofs,
                  const char* source);

}  // namespace armada
