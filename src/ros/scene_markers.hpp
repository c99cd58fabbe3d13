#pragma once
// RViz markers of a scene: obstacles, and the robots' collision spheres and attached objects at a
// composite state, all in the world frame.
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

#include "armada/scene/scene.hpp"

namespace armada_ros {

std_msgs::ColorRGBA rgba(float r, float g, float b, float a);
// One colour per robot, so that arms are told apart at a glance.
std_msgs::ColorRGBA robot_color(int robot);

// Appends a shape at a world pose (capsules: a cylinder and two spheres), ids counting from `id`.
void add_shape(visualization_msgs::MarkerArray& out, const std::string& ns, int& id,
               const armada::Shape& shape, const armada::Pose& pose,
               const std_msgs::ColorRGBA& color);

// Obstacles (namespace "obstacles") and, at state q, robots and attached objects (ns_prefix +
// "robots", ns_prefix + "attachments"); the first marker deletes every earlier one of those
// namespaces when `replace_all`.
visualization_msgs::MarkerArray scene_markers(const armada::Scene& scene,
                                              const std::vector<double>& q);
visualization_msgs::MarkerArray state_markers(const armada::Scene& scene,
                                              const std::vector<double>& q,
                                              const std::string& ns_prefix);

}  // namespace armada_ros
