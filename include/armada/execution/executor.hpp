#pragma once
// Runs a temporal plan graph on a team of arm controllers. Per robot, it dispatches the longest
// run of next nodes whose type-2 sources have all been reached; a robot whose next node is
// blocked holds still and resumes once it is free. Progress comes only from the arms' measured
// joint states (a node counts as reached when the arm is within reach_threshold of it, or has
// passed it along its segment), never from the clock, so any controller delay is absorbed.
// A controller failure or a cancel stops every arm.
#include <string>
#include <vector>

#include "armada/execution/controller.hpp"
#include "armada/tpg/graph.hpp"

namespace armada {

constexpr double kMaxReachThreshold = 1e-3;

struct ExecutorOptions {
  // Euclidean over one robot's joints (rad, m). The tolerance within which a measured state
  // stands for a node: the certified segments do not cover an arm further off its path. At most
  // kMaxReachThreshold: each segment starts at its first node, and a controller takes a
  // segment only from where it stands (the simulated one within 1e-3 per joint).
  double reach_threshold = 1e-3;
  double sample_period = 0.05;  // of the segments sent (s)
  std::vector<std::string> robot_names;  // for messages (default "robot R")
  // Per robot (empty: none), nodes where the arm comes to rest before it goes on: a run ends
  // there, and the node counts as reached only once the arm stands within settle_threshold of
  // it. A multi-modal TPG's attach and release nodes (the gripper closes or opens there, so a
  // part is released where the plan leaves it, not up to reach_threshold off).
  std::vector<std::vector<int>> stops;
  double settle_threshold = 1e-5;  // Euclidean, rad; in (0, reach_threshold]
  // Skills: robot's nodes first..last sent as one segment marked with the name (the controller
  // runs it at its own pace); the arm rests at `first` before it (a stop).
  struct Skill {
    int robot = 0, first = 0, last = 0;
    std::string name;
  };
  std::vector<Skill> skills;
};

enum class ExecutionStatus {
  kRunning,
  kSucceeded,      // every robot at its last node
  kControlFailed,  // a controller refused a segment or failed; every arm stopped
  kCancelled,      // every arm stopped
  kDeadlocked,     // no robot moving and none can start (never for a valid graph)
  kCollision,      // the safety monitor saw a contact (set by the loop that runs the monitor)
  kTimedOut,       // the loop's time limit passed
};
const char* execution_status_name(ExecutionStatus s);

struct RobotProgress {
  int reached = 0;  // the last node reached
  int target = 0;   // the end of the run dispatched (== reached while holding)
  bool waiting = false;
  TpgEdge blocker;         // while waiting: the edge whose source is not reached yet
  double wait_time = 0;    // s held by blocked nodes
  double finish_time = -1; // when it reached its last node (-1: not yet)
  std::vector<double> reached_at;  // per node: the step time it was first counted reached
};

class TpgExecutor {
 public:
  // `limits` per robot (robot_joint_limits). Throws armada::Error when the graph breaks
  // validate_tpg's rules for these joint counts or the options are out of range.
  TpgExecutor(Tpg graph, std::vector<JointLimits> limits, ExecutorOptions options = {});

  // One control step at time `now` (s since the start; `elapsed` since the previous step):
  // reads every arm's measured state, advances reached nodes, dispatches free runs to idle
  // arms. `arms` holds one controller per robot, in graph order.
  ExecutionStatus step(double now, double elapsed, const std::vector<ArmController*>& arms);
  // Stops every arm; the status becomes `why` (kCancelled, kCollision, kTimedOut) with
  // `message`, unless the execution had already ended.
  void abort(const std::vector<ArmController*>& arms, ExecutionStatus why,
             const std::string& message);

  ExecutionStatus status() const { return status_; }
  const std::string& message() const { return message_; }
  const std::vector<RobotProgress>& progress() const { return progress_; }
  const Tpg& graph() const { return graph_; }
  double finish_time() const;  // when the last robot reached its last node (-1: not yet)
  double planned_makespan() const { return planned_makespan_; }

 private:
  bool node_free(int robot, int node, TpgEdge* blocker) const;
  void advance(int robot, const std::vector<double>& q, double now);

  Tpg graph_;
  std::vector<JointLimits> limits_;
  ExecutorOptions options_;
  std::vector<std::vector<std::vector<TpgEdge>>> sources_;  // [robot][node]: edges into it
  std::vector<std::vector<char>> stop_;                      // [robot][node]: options.stops
  std::vector<std::vector<int>> skill_at_;  // [robot][node]: the skill starting there, or -1
  std::vector<RobotProgress> progress_;
  // Where each arm is along its nodes: on the segment from node `segment`, `fraction` of it.
  // Only moves forward.
  struct Place {
    int segment = 0;
    double fraction = 0;
  };
  std::vector<Place> place_;
  ExecutionStatus status_ = ExecutionStatus::kRunning;
  std::string message_;
  double planned_makespan_ = 0;
};

}  // namespace armada
