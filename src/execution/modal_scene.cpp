#include "armada/execution/modal_scene.hpp"

namespace armada {

std::vector<std::vector<int>> mode_change_stops(const ModalTpg& tpg) {
  std::vector<std::vector<int>> out(tpg.graph.robot_count());
  for (const auto& c : tpg.changes) out[c.robot].push_back(c.node);
  return out;
}

std::vector<ExecutorOptions::Skill> executor_skills(const ModalTpg& tpg) {
  std::vector<ExecutorOptions::Skill> out;
  for (const auto& k : tpg.skills) out.push_back({k.robot, k.first, k.last, k.name});
  return out;
}

ModalSceneTracker::ModalSceneTracker(Scene& scene, const ModalTpg& tpg)
    : scene_(scene),
      tpg_(tpg),
      changes_(tpg.graph.robot_count()),
      next_(tpg.graph.robot_count(), 0),
      touching_(tpg.graph.robot_count(), -1),
      state_(tpg.objects.size(), PartState::kAtSource),
      carrier_(tpg.objects.size(), -1),
      grasp_(tpg.objects.size(), Pose::Identity()) {
  for (const auto& c : tpg.changes) changes_[c.robot].push_back(&c);
  touch_in_phase_.resize(tpg.graph.robot_count());
  for (int r = 0; r < tpg.graph.robot_count(); ++r)
    touch_in_phase_[r].assign(tpg.graph.node_count(r), -1);
  for (const auto& t : tpg.touches)
    for (int n = t.first; n < t.last; ++n) touch_in_phase_[t.robot][n] = t.object;
  for (const auto& o : tpg.objects) {
    scene_.add_obstacle({o.name, o.shape, o.source});
    pose_.push_back(o.source);
  }
}

void ModalSceneTracker::update(const std::vector<RobotProgress>& progress,
                               const std::vector<ArmController*>& arms) {
  for (int r = 0; r < tpg_.graph.robot_count(); ++r) {
    const int reached = progress[r].reached;
    const SceneRobot& robot = scene_.robots()[r];
    while (next_[r] < changes_[r].size() && changes_[r][next_[r]]->node <= reached) {
      const TpgModeChange& c = *changes_[r][next_[r]++];
      const TpgObject& o = tpg_.objects[c.object];
      if (c.attach) {
        if (touching_[r] == c.object) touching_[r] = -1;  // its filter goes with the obstacle
        scene_.remove_obstacle(o.name);
        scene_.attach({o.name, r, tpg_.gripper_link, o.shape, c.pose, tpg_.gripper_links});
        state_[c.object] = PartState::kCarried;
        carrier_[c.object] = r;
        grasp_[c.object] = c.pose;
        ++attaches_;
      } else {
        // Where the arm actually lets go of it.
        const std::vector<double> q = arms[r]->measured();
        const RobotModel& model = *robot.model;
        const Pose at = robot.base *
                        model.link_poses(q.data())[model.link_index(tpg_.gripper_link)] *
                        grasp_[c.object];
        scene_.detach(o.name);
        scene_.add_obstacle({o.name, o.shape, at});
        state_[c.object] = PartState::kPlaced;
        carrier_[c.object] = -1;
        pose_[c.object] = at;
        ++detaches_;
      }
    }
    // The part this arm may touch in its current phase.
    const int touch = touch_in_phase_[r][reached];
    if (touch != touching_[r]) {
      if (touching_[r] >= 0 && scene_.obstacle_index(tpg_.objects[touching_[r]].name) >= 0)
        scene_.set_robot_obstacle_enabled(r, tpg_.objects[touching_[r]].name, true);
      if (touch >= 0 && scene_.obstacle_index(tpg_.objects[touch].name) >= 0)
        scene_.set_robot_obstacle_enabled(r, tpg_.objects[touch].name, false);
      touching_[r] = touch;
    }
  }
}

}  // namespace armada
