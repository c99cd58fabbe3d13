#pragma once
// Trajectories <-> trajectory_msgs/JointTrajectory: joints named "robot/joint", one point per dt
// with time_from_start = k * dt.
#include <trajectory_msgs/JointTrajectory.h>

#include <string>

#include "armada/planning/trajectory.hpp"

namespace armada_ros {

trajectory_msgs::JointTrajectory to_msg(const armada::Trajectory& trajectory,
                                        const armada::Scene& scene);

// Every joint of the scene named once ("robot/joint", any order; unknown names are
// INVALID_ROBOT_OR_JOINT), points on a uniform time grid from 0 (else INVALID_REQUEST), each
// with one finite position per joint within its limits (else INVALID_ROBOT_STATE); the
// RequestError names the field.
armada::Trajectory to_trajectory(const trajectory_msgs::JointTrajectory& msg,
                                 const armada::Scene& scene, const std::string& source);

}  // namespace armada_ros
