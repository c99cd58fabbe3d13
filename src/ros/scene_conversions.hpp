#pragma once
// Scene messages <-> core types: poses, shapes, obstacles, attached objects, robots. Malformed
// messages throw RequestError (INVALID_REQUEST) naming the field.
#include <armada/AttachedObject.h>
#include <armada/CollisionObject.h>
#include <armada/RobotInfo.h>
#include <geometry_msgs/Pose.h>
#include <shape_msgs/SolidPrimitive.h>

#include <string>

#include "armada/scene/scene.hpp"

namespace armada_ros {

// A finite position and a quaternion of non-zero norm (normalized here).
armada::Pose to_pose(const geometry_msgs::Pose& msg, const std::string& source,
                     const std::string& field);
geometry_msgs::Pose to_msg(const armada::Pose& pose);
// A pose message that to_pose accepted, as get_scene reports it: a quaternion of unit norm (to
// 1e-12) as given, any other normalized with its sign kept.
geometry_msgs::Pose as_applied(const geometry_msgs::Pose& msg);

// BOX [x, y, z], SPHERE [radius], CYLINDER [height, radius], CAPSULE (type 100) [length, radius].
armada::Shape to_shape(const shape_msgs::SolidPrimitive& msg, const std::string& source,
                       const std::string& field);
shape_msgs::SolidPrimitive to_msg(const armada::Shape& shape);

armada::Obstacle to_obstacle(const armada::CollisionObject& msg, const std::string& source);
// Robot and link names are resolved against the scene: unknown ones are INVALID_ROBOT_OR_JOINT.
armada::Attachment to_attachment(const armada::AttachedObject& msg, const armada::Scene& scene,
                                 const std::string& source);

armada::CollisionObject to_msg(const armada::Obstacle& obstacle);
armada::AttachedObject to_msg(const armada::Attachment& attachment, const armada::Scene& scene);
armada::RobotInfo to_msg(const armada::SceneRobot& robot);

}  // namespace armada_ros
