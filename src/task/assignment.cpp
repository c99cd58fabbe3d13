#include <algorithm>
#include <chrono>

#include "armada/common/error.hpp"
#include "armada/planning/pose_goal.hpp"
#include "armada/task/assembly_plan.hpp"

namespace armada {

Pose gripper_pose(const Pose& part_pose, const Pose& grasp, double lift) {
  Pose p = part_pose * grasp.inverse();
  p.translation().z() += lift;
  return p;
}

std::vector<int> assign_steps(CollisionChecker& checker, const Task& task) {
  const Scene original = checker.scene();
  Scene& scene = checker.scene();
  for (const auto& p : task.parts) scene.add_obstacle({p.name, p.shape, p.source});
  std::vector<int> robot_of(task.steps.size(), -1), load(scene.robot_count(), 0);
  std::vector<Pose> where(task.parts.size());
  for (std::size_t k = 0; k < task.parts.size(); ++k) where[k] = task.parts[k].source;
  // Can robot r hold the part at `pose` (in contact with it, every arm else at home)?
  auto reaches = [&](int r, const TaskStep& s, const Pose& pose, const std::string& part) {
    PoseTarget t;
    t.robot = r;
    t.link = task.gripper_link;
    t.pose = gripper_pose(pose, s.grasp, 0);
    scene.set_robot_obstacle_enabled(r, part, false);
    IkOptions ik;
    ik.attempts = 32;
    const PoseGoal g = solve_pose_goal(checker, t, task.home, ik, "assignment");
    scene.set_robot_obstacle_enabled(r, part, true);
    return g.found;
  };
  for (int i : step_order(task)) {
    const TaskStep& s = task.steps[i];
    const std::string& part = task.parts[s.part].name;
    std::vector<int> candidates;
    if (s.robot >= 0) {
      candidates = {s.robot};
    } else {
      for (int r = 0; r < scene.robot_count(); ++r) candidates.push_back(r);
      std::stable_sort(candidates.begin(), candidates.end(),
                       [&](int a, int b) { return load[a] < load[b]; });
    }
    std::string missed;  // what the last candidate could not reach
    for (int r : candidates) {
      if (!reaches(r, s, where[s.part], part)) {
        missed = "its pick";
        continue;
      }
      if (!reaches(r, s, s.target, part)) {
        missed = "its target";
        continue;
      }
      robot_of[i] = r;
      break;
    }
    if (robot_of[i] < 0) {
      scene = original;
      throw Error("steps[" + std::to_string(i) + "]",
                  s.robot >= 0 ? "robot" : (missed == "its pick" ? "part" : "target"),
                  (s.robot >= 0 ? "'" + scene.robots()[s.robot].name + "' does not reach"
                                : std::string("no arm reaches")) +
                      " part '" + part + "' at both its pick and its target collision-free (" +
                      missed + " is out of reach or in collision)");
    }
    ++load[robot_of[i]];
    where[s.part] = s.target;
    scene.move_obstacle(part, s.target);  // the next steps see it placed
  }
  scene = original;
  return robot_of;
}

}  // namespace armada
