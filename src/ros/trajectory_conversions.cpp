#include "trajectory_conversions.hpp"

#include <cmath>
#include <cstdio>
#include <unordered_map>

#include "conversions.hpp"
#include "request_error.hpp"

namespace armada_ros {

trajectory_msgs::JointTrajectory to_msg(const armada::Trajectory& trajectory,
                                        const armada::Scene& scene) {
  trajectory_msgs::JointTrajectory msg;
  msg.header.frame_id = "world";
  msg.joint_names = joint_names(scene);
  msg.points.resize(trajectory.points.size());
  for (std::size_t k = 0; k < trajectory.points.size(); ++k) {
    msg.points[k].positions = trajectory.points[k];
    msg.points[k].time_from_start = ros::Duration(static_cast<double>(k) * trajectory.dt);
  }
  return msg;
}

armada::Trajectory to_trajectory(const trajectory_msgs::JointTrajectory& msg,
                                 const armada::Scene& scene, const std::string& source) {
  using Codes = armada::ErrorCodes;
  const std::vector<std::string> names = joint_names(scene);
  const std::size_t dof = names.size();
  std::unordered_map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < dof; ++i) index.emplace(names[i], i);
  if (msg.points.empty())
    throw RequestError(Codes::INVALID_REQUEST, source, "trajectory.points", "is empty");
  if (msg.joint_names.size() != dof)
    throw RequestError(Codes::INVALID_REQUEST, source, "trajectory.joint_names",
                       "expected the scene's " + std::to_string(dof) +
                           " joints (robot/joint), got " + std::to_string(msg.joint_names.size()));
  std::vector<std::size_t> column(dof);
  std::vector<char> seen(dof, 0);
  for (std::size_t i = 0; i < dof; ++i) {
    const auto it = index.find(msg.joint_names[i]);
    const std::string field = "trajectory.joint_names[" + std::to_string(i) + "]";
    if (it == index.end())
      throw RequestError(Codes::INVALID_ROBOT_OR_JOINT, source, field,
                         "unknown joint '" + msg.joint_names[i] + "' (expected robot/joint)");
    if (seen[it->second])
      throw RequestError(Codes::INVALID_REQUEST, source, field,
                         "duplicate joint '" + msg.joint_names[i] + "'");
    seen[it->second] = 1;
    column[i] = it->second;
  }
  armada::Trajectory t;
  const double t1 = msg.points.size() > 1 ? msg.points[1].time_from_start.toSec() : 0.1;
  t.dt = t1 - msg.points[0].time_from_start.toSec();
  for (std::size_t k = 0; k < msg.points.size(); ++k) {
    const auto& p = msg.points[k];
    const std::string field = "trajectory.points[" + std::to_string(k) + "]";
    if (p.positions.size() != dof)
      throw RequestError(Codes::INVALID_ROBOT_STATE, source, field + ".positions",
                         "expected " + std::to_string(dof) + " positions, got " +
                             std::to_string(p.positions.size()));
    const double expected = static_cast<double>(k) * t.dt;
    const double at = p.time_from_start.toSec();
    // The first point that breaks the rule is named: the first if it is not at 0, the second
    // if it does not come later, any later one off the grid the first two set.
    char got[64];
    std::snprintf(got, sizeof got, "%.9g s", at);
    if (k == 0 && std::abs(at) > 1e-9)
      throw RequestError(Codes::INVALID_REQUEST, source, field + ".time_from_start",
                         std::string("the first point must be at time 0 (got ") + got + ")");
    if (k == 1 && !(t.dt > 0))
      throw RequestError(Codes::INVALID_REQUEST, source, field + ".time_from_start",
                         std::string("times must increase (got ") + got + " after 0 s)");
    if (std::abs(at - expected) > 1e-6 * std::max(1.0, expected))
      throw RequestError(
          Codes::INVALID_REQUEST, source, field + ".time_from_start",
          std::string("points must be evenly spaced in time from 0 (got ") + got + ")");
    std::vector<double> q(dof);
    for (std::size_t i = 0; i < dof; ++i) {
      if (!std::isfinite(p.positions[i]))
        throw RequestError(Codes::INVALID_ROBOT_STATE, source,
                           field + ".positions[" + std::to_string(i) + "]", "not finite");
      q[column[i]] = p.positions[i];
    }
    try {
      scene.check_config(q.data(), static_cast<int>(dof), field);
    } catch (const armada::Error& e) {
      throw RequestError(Codes::INVALID_ROBOT_STATE, source, "", e.what());
    }
    t.points.push_back(std::move(q));
  }
  return t;
}

}  // namespace armada_ros
