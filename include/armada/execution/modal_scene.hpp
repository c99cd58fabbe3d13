#pragma once
// The scene of a multi-modal TPG's execution (tpg/modal_tpg.hpp), following its parts: each stands
// at its source from the start, is attached to the gripper when its arm reaches the attach node
// and released where the arm actually is when it reaches the detach node (an obstacle from then
// on), and an arm may touch a part in the phases the graph allows (closing in on it, leaving it
// just released). The simulation (modal_execution.hpp) and the executor node drive it every
// tick before the safety monitor checks that tick's state, so the monitor sees every tick in its
// mode: arms, held parts, parts standing at their sources or where they were released.
#include <vector>

#include "armada/execution/controller.hpp"
#include "armada/execution/executor.hpp"
#include "armada/scene/scene.hpp"
#include "armada/tpg/modal_tpg.hpp"

namespace armada {

enum class PartState { kAtSource, kCarried, kPlaced };

// Per robot, the nodes of its mode changes: where the executor lets the arm come to rest
// (ExecutorOptions::stops) before the gripper takes or releases a part.
std::vector<std::vector<int>> mode_change_stops(const ModalTpg& tpg);
// Its skills, for ExecutorOptions::skills (each sent as one segment the controller paces).
std::vector<ExecutorOptions::Skill> executor_skills(const ModalTpg& tpg);

class ModalSceneTracker {
 public:
  // Adds every part at its source to `scene`, which must hold none of them (and outlive the
  // tracker); throws armada::Error (the scene's refusal) otherwise.
  ModalSceneTracker(Scene& scene, const ModalTpg& tpg);
  // Applies the mode changes up to each robot's reached node, and the touch filters of the
  // phases they are in; `arms` give the measured states where parts are released.
  void update(const std::vector<RobotProgress>& progress, const std::vector<ArmController*>& arms);

  PartState state(int object) const { return state_[object]; }
  int carrier(int object) const { return carrier_[object]; }  // -1 unless carried
  // Where it stands (at its source or released; while carried, where it stood last).
  const Pose& pose(int object) const { return pose_[object]; }
  // While carried: the part in the gripper frame.
  const Pose& grasp(int object) const { return grasp_[object]; }
  int attaches() const { return attaches_; }
  int detaches() const { return detaches_; }

 private:
  Scene& scene_;
  const ModalTpg& tpg_;
  std::vector<std::vector<const TpgModeChange*>> changes_;  // per robot, in node order
  std::vector<std::size_t> next_;                           // per robot: its next change
  std::vector<int> touching_;                               // per robot: -1 or the part
  std::vector<std::vector<int>> touch_in_phase_;            // [robot][phase]: -1 or the part
  std::vector<PartState> state_;
  std::vector<int> carrier_;
  std::vector<Pose> pose_, grasp_;
  int attaches_ = 0, detaches_ = 0;
};

}  // namespace armada
