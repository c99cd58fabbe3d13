#include "pose_goal_conversions.hpp"

#include <cmath>

#include "request_error.hpp"
#include "scene_conversions.hpp"

namespace armada_ros {

armada::PoseTarget to_pose_target(const armada::LinkPoseGoal& msg, const armada::Scene& scene,
                                  const std::string& source, const std::string& field) {
  using Codes = armada::ErrorCodes;
  armada::PoseTarget t;
  t.robot = scene.robot_index(msg.robot);
  if (t.robot < 0)
    throw RequestError(Codes::INVALID_ROBOT_OR_JOINT, source, field + ".robot",
                       "unknown robot '" + msg.robot + "'");
  if (scene.robots()[t.robot].model->link_index(msg.link) < 0)
    throw RequestError(Codes::INVALID_ROBOT_OR_JOINT, source, field + ".link",
                       "robot '" + msg.robot + "' has no link '" + msg.link + "'");
  t.link = msg.link;
  t.pose = to_pose(msg.pose, source, field + ".pose");
  if (t.pose.translation().cwiseAbs().maxCoeff() > armada::kWorkspaceBound)
    throw RequestError(Codes::INVALID_REQUEST, source, field + ".pose.position",
                       "beyond the 1e4 m workspace bound");
  if (!std::isfinite(msg.position_tolerance) || msg.position_tolerance < 0 ||
      msg.position_tolerance > 1)
    throw RequestError(Codes::INVALID_REQUEST, source, field + ".position_tolerance",
                       "must lie in [0, 1] m (0: 1e-4)");
  if (std::isnan(msg.orientation_tolerance) || msg.orientation_tolerance < 0)
    throw RequestError(Codes::INVALID_REQUEST, source, field + ".orientation_tolerance",
                       "must be >= 0 rad (0: 1e-3; pi or more: position only)");
  if (msg.position_tolerance > 0) t.position_tolerance = msg.position_tolerance;
  if (msg.orientation_tolerance > 0) t.orientation_tolerance = msg.orientation_tolerance;
  return t;
}

}  // namespace armada_ros
