#pragma once
// The multi-modal temporal plan graph of an assembly plan (task/assembly_plan.hpp): what each
// arm waits for so that the arms can run their steps asynchronously, with the parts they carry
// and the parts they leave standing.
//
// Nodes. Per robot: node 0 at home, then for each of its steps (in the plan's order) a gate node
// (home again: waiting before a step is standing still) and the samples of the step's motions.
// Mode changes sit at nodes: reaching the attach node, the arm takes hold of the part; reaching
// the detach node, it lets go. Between them it carries the part (phases attach .. detach - 1).
// A skill (a placing motion the controller runs as one unit, of unknown duration) spans nodes
// first..last of one robot; no edge enters its nodes first+1..last or leaves its nodes
// first..last-1.
//
// Objects. A part is static at a pose from the start (its source) or from the detach node that
// left it there, until the attach node that takes it (or for ever). An interval and a phase
// (i, n) can co-occur unless a path leads from (i, n + 1) to the node that starts the interval,
// or from the node that ends it to (i, n).
//
// Extended invariant (graph.hpp's for the robots, plus the objects). For every pair of phases of
// different robots that can co-occur, no state of one segment collides with any state of the
// other, each arm carrying what it carries in its phase. For every phase and every static
// interval of a part that can co-occur, no state of the segment (with what the arm carries)
// collides with the part at its pose; except the phases in which the arm may touch that part
// (closing in on it to pick it, or leaving it just released). Task dependencies (a part placed
// on another; a part's later step after its earlier one) are edges from the detach node of the
// earlier step to the start of the later step's descent (or of its approach to the part).
//
// Construction. Every edge goes from an earlier step of the plan to a later one, so the graph
// is acyclic: for each step, in order, the phases of other arms' earlier steps that collide with
// it (grouped stretch checks refined by halves, the held parts attached), and the dependencies.
// Edges implied by ones already found (along a robot's own order) are not searched for.
//
// Parts at rest need no edges of their own. Take a phase P of arm j and a part at rest at X
// over an interval that P can co-occur with. If P comes after the interval in the plan's order
// (the interval ends with a pick by arm k at node a), P collides with the part at X only if it
// collides with k's phase a, which starts at X carrying the part: the robot edge between them
// makes P start after k has left a. If P comes before the interval (it starts with a release by
// arm k at node d), likewise with k's phase d - 1, which ends at X carrying the part: the robot
// edge makes k reach d - 1 only after P. If P lies within the interval in the plan's order, the
// plan checked it with the part at X. (The modal TPG test checks this on the shipped tasks.)
#include <string>
#include <vector>

#include "armada/collision/checker.hpp"
#include "armada/task/assembly_plan.hpp"
#include "armada/tpg/graph.hpp"

namespace armada {

struct TpgObject {
  std::string name;
  Shape shape;
  Pose source = Pose::Identity();
};

struct TpgModeChange {
  int robot = 0, node = 0;
  bool attach = true;
  int object = 0;
  Pose pose = Pose::Identity();  // attach: the part in the gripper frame; detach: world pose
};

struct TpgSkill {
  int robot = 0, first = 0, last = 0;
  std::string name;
};

// Phases in which an arm may touch a part (closing in on it, or leaving it just released).
struct TpgTouch {
  int robot = 0, first = 0, last = 0;  // phases first .. last - 1
  int object = 0;
};

// The straight moves a step asks for (down onto the part, the lift, down onto the target or the
// skill, the retreat): TPG shortcutting keeps them as planned.
struct TpgLine {
  int robot = 0, first = 0, last = 0;  // phases first .. last - 1
};

// Where each plan step sits in its arm's nodes (plan order).
struct TpgStepNodes {
  int step = 0, robot = 0;
  int gate = -1;            // the step's first node (home)
  int approach_first = -1;  // where the arm starts down onto the part
  int attach = -1, detach = -1;
  int descent_first = -1;  // where it starts down onto the target, carrying the part
  int last = -1;           // back home
};

struct ModalTpg {
  Tpg graph;
  std::string gripper_link;
  std::vector<std::string> gripper_links;  // links a held part may touch
  std::vector<TpgObject> objects;
  std::vector<TpgModeChange> changes;  // per robot in node order
  std::vector<TpgSkill> skills;
  std::vector<TpgTouch> touches;
  std::vector<TpgLine> lines;
  std::vector<std::vector<int>> step_of;  // [robot][node]: the plan position of its phase, -1
                                          // while waiting at home
  std::vector<TpgStepNodes> steps;        // per plan position
};

struct ModalBuildStats {
  std::uint64_t checks = 0, colliding = 0;  // grouped stretch checks
  std::size_t robot_edges = 0, task_edges = 0;
  std::size_t edges_after = 0;  // after the transitive reduction
  double build_seconds = 0;
  double synchronous_makespan = 0, makespan = 0;
};

// `checker` holds the task's scene (its obstacles are set aside while building and restored).
ModalTpg build_modal_tpg(CollisionChecker& checker, const Task& task, const AssemblyPlan& plan,
                         ModalBuildStats* stats = nullptr);
// The same on one thread per checker (each holding the task's scene): the plan's steps dealt
// out in turn. Every edge found holds whoever finds it; a worker prunes only with its own, so
// more pairs are checked than on one thread, and the transitive reduction removes what more
// it finds.
ModalTpg build_modal_tpg(const std::vector<CollisionChecker*>& checkers, const Task& task,
                         const AssemblyPlan& plan, ModalBuildStats* stats = nullptr);

// The rules a multi-modal TPG from outside (a file, a message) must keep, beyond validate_tpg's
// for its graph (which it must have passed): the gripper link is a link of every robot; at most
// kMaxModalObjects parts, with names a scene takes, valid shapes and poses; each robot's mode
// changes come in node order, taking and releasing one part at a time, and a part is in one
// hand at a time; skills, touches, lines and steps lie within their robot's nodes (first <
// last), each list's per robot in node order without overlap; no edge enters a skill's nodes
// first+1..last or leaves its nodes first..last-1. Throws armada::Error naming
// `source` and the field as prefix + field ("modes.changes[2].node").
constexpr std::size_t kMaxModalObjects = 10000;
void validate_modal_tpg(const Scene& scene, const ModalTpg& tpg, const std::string& source,
                        const std::string& prefix);
// step_of from the steps: [robot][node] the plan position whose gate .. last - 1 holds it.
std::vector<std::vector<int>> steps_of_nodes(const ModalTpg& tpg);

// The static intervals of every object: (object, pose, starting node or -1 for the start,
// ending node or -1 for never), for checks and displays.
struct TpgObjectInterval {
  int object = 0;
  Pose pose = Pose::Identity();
  int start_robot = -1, start_node = -1;  // the detach that leaves it (-1: from the start)
  int end_robot = -1, end_node = -1;      // the attach that takes it (-1: never)
};
std::vector<TpgObjectInterval> object_intervals(const ModalTpg& tpg);
// The part robot r carries in phase n (-1: none).
int held_in_phase(const ModalTpg& tpg, int robot, int node);

}  // namespace armada
