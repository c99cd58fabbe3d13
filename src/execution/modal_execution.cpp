#include "armada/execution/modal_execution.hpp"

namespace armada {

ModalExecutionResult simulate_modal_execution(CollisionChecker& checker, const ModalTpg& tpg,
                                              const DelayModel& delays, std::uint64_t seed,
                                              const SimulationOptions& options) {
  const Scene original = checker.scene();
  Scene& scene = checker.scene();
  ModalExecutionResult out;
  const int robots = tpg.graph.robot_count();
  std::vector<std::size_t> next(robots, 0);  // per robot: its next change in tpg.changes order
  std::vector<std::vector<const TpgModeChange*>> changes(robots);
  for (const auto& c : tpg.changes) changes[c.robot].push_back(&c);
  std::vector<int> touching(robots, -1);
  std::vector<Pose> grasp(robots, Pose::Identity());

  const auto on_tick = [&](double, const TpgExecutor& executor,
                           const std::vector<ArmController*>& arms) {
    for (int r = 0; r < robots; ++r) {
      const int reached = executor.progress()[r].reached;
      const SceneRobot& robot = scene.robots()[r];
      while (next[r] < changes[r].size() && changes[r][next[r]]->node <= reached) {
        const TpgModeChange& c = *changes[r][next[r]++];
        const TpgObject& o = tpg.objects[c.object];
        if (c.attach) {
          if (touching[r] == c.object) touching[r] = -1;  // its filter goes with the obstacle
          scene.remove_obstacle(o.name);
          scene.attach({o.name, r, tpg.gripper_link, o.shape, c.pose, tpg.gripper_links});
          grasp[r] = c.pose;
          ++out.attaches;
        } else {
          // Where the arm actually lets go of it.
          const std::vector<double> q = arms[r]->measured();
          const RobotModel& model = *robot.model;
          const Pose at = robot.base *
                          model.link_poses(q.data())[model.link_index(tpg.gripper_link)] * grasp[r];
          scene.detach(o.name);
          scene.add_obstacle({o.name, o.shape, at});
          out.final_poses[c.object] = at;
          ++out.detaches;
        }
      }
      // The part this arm may touch in its current phase.
      int touch = -1;
      for (const auto& t : tpg.touches)
        if (t.robot == r && reached >= t.first && reached < t.last) touch = t.object;
      if (touch != touching[r]) {
        if (touching[r] >= 0 && scene.obstacle_index(tpg.objects[touching[r]].name) >= 0)
          scene.set_robot_obstacle_enabled(r, tpg.objects[touching[r]].name, true);
        if (touch >= 0 && scene.obstacle_index(tpg.objects[touch].name) >= 0)
          scene.set_robot_obstacle_enabled(r, tpg.objects[touch].name, false);
        touching[r] = touch;
      }
    }
  };
  try {
    for (const auto& o : tpg.objects) {
      scene.add_obstacle({o.name, o.shape, o.source});
      out.final_poses.push_back(o.source);
    }
    out.run = simulate_tpg_execution(checker, tpg.graph, delays, seed, options, on_tick);
  } catch (...) {
    checker.scene() = original;
    throw;
  }
  checker.scene() = original;
  return out;
}

}  // namespace armada
