// Boxes and carried parts of a multi-modal TPG's phases (modal_internal.hpp).
#include <algorithm>
#include <cmath>

#include "modal_internal.hpp"

namespace armada::tpg {

double phase_bulge(double dt, double max_velocity) {
  const double theta = dt * max_velocity;
  return 0.005 + 0.5 * theta * theta;
}

double part_radius(const Shape& s) {
  switch (s.type) {
    case ShapeType::kBox:
      return 0.5 * s.size.norm();
    case ShapeType::kSphere:
      return s.radius;
    case ShapeType::kCylinder:
      return std::hypot(s.radius, 0.5 * s.length);
    case ShapeType::kCapsule:
      return s.radius + 0.5 * s.length;
  }
  return 0;
}

PhaseModes phase_modes(const ModalTpg& tpg, int robot) {
  const std::size_t n = tpg.graph.nodes[robot].size();
  PhaseModes out;
  out.held.assign(n, -1);
  out.grasp.assign(n, Pose::Identity());
  // Changes come per robot in node order: each holds from its node to the robot's next one.
  std::vector<const TpgModeChange*> mine;
  for (const auto& c : tpg.changes)
    if (c.robot == robot) mine.push_back(&c);
  for (std::size_t m = 0; m < mine.size(); ++m) {
    if (!mine[m]->attach) continue;  // released: -1 and the identity, as filled
    const std::size_t until = m + 1 < mine.size() ? mine[m + 1]->node : n;
    for (std::size_t k = mine[m]->node; k < until; ++k) {
      out.held[k] = mine[m]->object;
      out.grasp[k] = mine[m]->pose;
    }
  }
  return out;
}

std::vector<Box> phase_boxes(const SceneRobot& robot, const std::string& gripper_link,
                             const std::vector<TpgObject>& objects,
                             const std::vector<std::vector<double>>& nodes,
                             const std::vector<int>& held, const std::vector<Pose>& grasp,
                             double bulge) {
  const RobotModel& model = *robot.model;
  const int gripper = model.link_index(gripper_link);
  std::vector<Box> node_box(nodes.size());
  std::vector<Pose> grips(nodes.size(), Pose::Identity());
  for (std::size_t c = 0; c < nodes.size(); ++c) {
    const auto frames = model.frame_poses(nodes[c].data());
    for (const auto& link : model.links)
      for (const auto& s : link.spheres)
        node_box[c].add(robot.base * (frames[link.frame] * s.center), s.radius);
    if (gripper >= 0)
      grips[c] =
          robot.base * frames[model.links[gripper].frame] * model.links[gripper].frame_to_link;
  }
  std::vector<Box> out;
  const std::size_t phases = nodes.size() > 1 ? nodes.size() - 1 : nodes.size();
  for (std::size_t n = 0; n < phases; ++n) {
    Box b = node_box[n];
    const std::size_t next = std::min(n + 1, nodes.size() - 1);
    b.add(node_box[next]);
    if (held[n] >= 0) {
      const double radius = part_radius(objects[held[n]].shape);
      for (std::size_t c : {n, next}) b.add((grips[c] * grasp[n]).translation(), radius);
    }
    b.lo -= Eigen::Vector3d::Constant(bulge);
    b.hi += Eigen::Vector3d::Constant(bulge);
    out.push_back(b);
  }
  return out;
}

}  // namespace armada::tpg
