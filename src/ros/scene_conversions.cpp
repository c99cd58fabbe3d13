#include "scene_conversions.hpp"

#include <cmath>

#include "request_error.hpp"

namespace armada_ros {
namespace {

using Codes = armada::ErrorCodes;

RequestError bad(const std::string& source, const std::string& field, const std::string& what) {
  return RequestError(Codes::INVALID_REQUEST, source, field, what);
}

double positive(double v, const std::string& source, const std::string& field) {
  if (!std::isfinite(v) || !(v > 0)) throw bad(source, field, "must be a positive finite number");
  return v;
}

}  // namespace

namespace {

// The unit quaternion a message's orientation stands for. Scaled by its largest component
// first, so that a norm beyond the doubles (1e200, 1e200, 0, 0) still gives its rotation
// instead of overflowing.
Eigen::Quaterniond unit_rotation(const geometry_msgs::Quaternion& msg, const std::string& source,
                                 const std::string& field) {
  Eigen::Quaterniond q(msg.w, msg.x, msg.y, msg.z);
  if (!q.coeffs().allFinite()) throw bad(source, field + ".orientation", "not finite");
  const double largest = q.coeffs().cwiseAbs().maxCoeff();
  if (largest > 0) q.coeffs() /= largest;
  if (!(largest > 0) || q.norm() * largest < 1e-6)
    throw bad(source, field + ".orientation", "is not a rotation (quaternion of norm 0)");
  return q.normalized();
}

}  // namespace

armada::Pose to_pose(const geometry_msgs::Pose& msg, const std::string& source,
                     const std::string& field) {
  const Eigen::Vector3d p(msg.position.x, msg.position.y, msg.position.z);
  if (!p.allFinite()) throw bad(source, field + ".position", "not finite");
  armada::Pose pose = armada::Pose::Identity();
  pose.linear() = unit_rotation(msg.orientation, source, field).toRotationMatrix();
  pose.translation() = p;
  return pose;
}

geometry_msgs::Pose as_applied(const geometry_msgs::Pose& msg) {
  geometry_msgs::Pose out = msg;
  const Eigen::Quaterniond q = unit_rotation(msg.orientation, "", "pose");
  // A quaternion of unit norm up to rounding is kept bit for bit: what a client read from
  // get_scene (itself converted from a matrix, so a few ulps off unit) comes back unchanged.
  const Eigen::Vector4d given(msg.orientation.x, msg.orientation.y, msg.orientation.z,
                              msg.orientation.w);
  if (std::abs(given.squaredNorm() - 1.0) <= 1e-12) return out;
  out.orientation.x = q.x();
  out.orientation.y = q.y();
  out.orientation.z = q.z();
  out.orientation.w = q.w();
  return out;
}

geometry_msgs::Pose to_msg(const armada::Pose& pose) {
  geometry_msgs::Pose msg;
  const Eigen::Quaterniond q(pose.rotation());
  msg.position.x = pose.translation().x();
  msg.position.y = pose.translation().y();
  msg.position.z = pose.translation().z();
  msg.orientation.x = q.x();
  msg.orientation.y = q.y();
  msg.orientation.z = q.z();
  msg.orientation.w = q.w();
  return msg;
}

armada::Shape to_shape(const shape_msgs::SolidPrimitive& msg, const std::string& source,
                       const std::string& field) {
  using Primitive = shape_msgs::SolidPrimitive;
  const std::string dims = field + ".dimensions";
  auto need = [&](std::size_t n, const char* layout) {
    if (msg.dimensions.size() != n)
      throw bad(source, dims,
                std::string("expected ") + layout + ", got " +
                    std::to_string(msg.dimensions.size()) + " numbers");
    for (std::size_t i = 0; i < n; ++i)
      positive(msg.dimensions[i], source, dims + "[" + std::to_string(i) + "]");
  };
  armada::Shape s;
  switch (msg.type) {
    case Primitive::BOX:
      need(3, "[x, y, z]");
      s.type = armada::ShapeType::kBox;
      s.size = Eigen::Vector3d(msg.dimensions[0], msg.dimensions[1], msg.dimensions[2]);
      break;
    case Primitive::SPHERE:
      need(1, "[radius]");
      s.type = armada::ShapeType::kSphere;
      s.radius = msg.dimensions[0];
      break;
    case Primitive::CYLINDER:
    case armada::CollisionObject::CAPSULE:
      need(2, "[height, radius]");
      s.type = msg.type == Primitive::CYLINDER ? armada::ShapeType::kCylinder
                                               : armada::ShapeType::kCapsule;
      s.length = msg.dimensions[Primitive::CYLINDER_HEIGHT];
      s.radius = msg.dimensions[Primitive::CYLINDER_RADIUS];
      break;
    default:
      throw bad(source, field + ".type",
                "unsupported shape type " + std::to_string(msg.type) +
                    " (BOX 1, SPHERE 2, CYLINDER 3, CAPSULE 100)");
  }
  return s;
}

shape_msgs::SolidPrimitive to_msg(const armada::Shape& shape) {
  using Primitive = shape_msgs::SolidPrimitive;
  Primitive msg;
  switch (shape.type) {
    case armada::ShapeType::kBox:
      msg.type = Primitive::BOX;
      msg.dimensions = {shape.size.x(), shape.size.y(), shape.size.z()};
      break;
    case armada::ShapeType::kSphere:
      msg.type = Primitive::SPHERE;
      msg.dimensions = {shape.radius};
      break;
    case armada::ShapeType::kCylinder:
    case armada::ShapeType::kCapsule:
      msg.type = shape.type == armada::ShapeType::kCylinder
                     ? static_cast<std::uint8_t>(Primitive::CYLINDER)
                     : static_cast<std::uint8_t>(armada::CollisionObject::CAPSULE);
      msg.dimensions = {shape.length, shape.radius};
      break;
  }
  return msg;
}

armada::Obstacle to_obstacle(const armada::CollisionObject& msg, const std::string& source) {
  if (msg.name.empty()) throw bad(source, "obstacle.name", "must not be empty");
  armada::Obstacle o;
  o.name = msg.name;
  o.shape = to_shape(msg.shape, source, "obstacle.shape");
  o.pose = to_pose(msg.pose, source, "obstacle.pose");
  return o;
}

armada::Attachment to_attachment(const armada::AttachedObject& msg, const armada::Scene& scene,
                                 const std::string& source) {
  if (msg.name.empty()) throw bad(source, "object.name", "must not be empty");
  armada::Attachment a;
  a.name = msg.name;
  a.robot = scene.robot_index(msg.robot);
  if (a.robot < 0)
    throw RequestError(Codes::INVALID_ROBOT_OR_JOINT, source, "object.robot",
                       "unknown robot '" + msg.robot + "'");
  a.link = msg.link;
  if (scene.robots()[a.robot].model->link_index(msg.link) < 0)
    throw RequestError(Codes::INVALID_ROBOT_OR_JOINT, source, "object.link",
                       "robot '" + msg.robot + "' has no link '" + msg.link + "'");
  a.shape = to_shape(msg.shape, source, "object.shape");
  a.pose = to_pose(msg.pose, source, "object.pose");
  for (std::size_t i = 0; i < msg.allowed_contacts.size(); ++i)
    if (scene.robots()[a.robot].model->link_index(msg.allowed_contacts[i]) < 0)
      throw RequestError(Codes::INVALID_ROBOT_OR_JOINT, source,
                         "object.allowed_contacts[" + std::to_string(i) + "]",
                         "robot '" + msg.robot + "' has no link '" + msg.allowed_contacts[i] + "'");
  a.allowed_contacts = msg.allowed_contacts;
  return a;
}

armada::CollisionObject to_msg(const armada::Obstacle& obstacle) {
  armada::CollisionObject msg;
  msg.name = obstacle.name;
  msg.shape = to_msg(obstacle.shape);
  msg.pose = to_msg(obstacle.pose);
  return msg;
}

armada::AttachedObject to_msg(const armada::Attachment& attachment, const armada::Scene& scene) {
  armada::AttachedObject msg;
  msg.name = attachment.name;
  msg.robot = scene.robots()[attachment.robot].name;
  msg.link = attachment.link;
  msg.shape = to_msg(attachment.shape);
  msg.pose = to_msg(attachment.pose);
  msg.allowed_contacts = attachment.allowed_contacts;
  return msg;
}

armada::RobotInfo to_msg(const armada::SceneRobot& robot) {
  armada::RobotInfo msg;
  msg.name = robot.name;
  msg.model = robot.model->name;
  msg.base = to_msg(robot.base);
  for (const auto& j : robot.model->joints) {
    msg.joint_names.push_back(robot.name + "/" + j.name);
    msg.lower_limits.push_back(j.lower);
    msg.upper_limits.push_back(j.upper);
  }
  return msg;
}

}  // namespace armada_ros
