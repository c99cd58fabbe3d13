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

}  // namespace armada_ros
