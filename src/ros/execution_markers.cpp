#include "execution_markers.hpp"

#include "scene_markers.hpp"

namespace armada_ros {

visualization_msgs::MarkerArray execution_markers(const armada::Scene& scene,
                                                  const std::vector<double>& measured,
                                                  const std::vector<double>& targets,
                                                  const std::vector<ArmStatus>& status) {
  using visualization_msgs::Marker;
  visualization_msgs::MarkerArray out;
  Marker clear;
  clear.header.frame_id = "world";
  clear.action = Marker::DELETEALL;
  out.markers.push_back(clear);
  // state_markers lists every robot's spheres in scene order: recolour them per robot.
  auto add = [&](const std::vector<double>& q, const std::string& ns, bool target) {
    visualization_msgs::MarkerArray m = state_markers(scene, q, "execution_");
    std::size_t k = 0;
    for (int r = 0; r < scene.robot_count(); ++r) {
      std::size_t spheres = scene.robots()[r].model->sphere_count();
      std_msgs::ColorRGBA c = robot_color(r);
      if (target) {
        c.a = 0.15f;
      } else if (status[r] == ArmStatus::kMoving) {
        c = rgba(0.2f, 0.8f, 0.3f, 0.9f);
      } else if (status[r] == ArmStatus::kWaiting) {
        c = rgba(1.0f, 0.6f, 0.1f, 0.9f);
      } else {
        c = rgba(0.25f, 0.45f, 0.95f, 0.9f);
      }
      for (; spheres > 0 && k < m.markers.size(); --spheres, ++k) {
        m.markers[k].ns = ns;
        m.markers[k].color = c;
        out.markers.push_back(m.markers[k]);
      }
    }
  };
  add(measured, "execution_arms", false);
  add(targets, "execution_targets", true);
  return out;
}

armada::Pose part_pose(const armada::Scene& scene, const armada::ModalTpg& tpg,
                       const armada::ModalSceneTracker& parts, int object,
                       const std::vector<double>& measured) {
  if (parts.state(object) != armada::PartState::kCarried) return parts.pose(object);
  const armada::SceneRobot& robot = scene.robots()[parts.carrier(object)];
  const armada::RobotModel& model = *robot.model;
  return robot.base *
         model.link_poses(measured.data() + robot.offset)[model.link_index(tpg.gripper_link)] *
         parts.grasp(object);
}

void append_part_markers(visualization_msgs::MarkerArray& out, const armada::Scene& scene,
                         const armada::ModalTpg& tpg, const armada::ModalSceneTracker& parts,
                         const std::vector<double>& measured) {
  int id = 0;
  for (std::size_t o = 0; o < tpg.objects.size(); ++o) {
    const int k = static_cast<int>(o);
    const armada::PartState s = parts.state(k);
    const std_msgs::ColorRGBA color =
        s == armada::PartState::kAtSource  ? rgba(0.85f, 0.7f, 0.4f, 0.9f)
        : s == armada::PartState::kCarried ? rgba(0.2f, 0.8f, 0.3f, 0.9f)
                                           : rgba(0.25f, 0.45f, 0.95f, 0.9f);
    add_shape(out, "execution_parts", id, tpg.objects[o].shape,
              part_pose(scene, tpg, parts, k, measured), color);
  }
}

}  // namespace armada_ros
