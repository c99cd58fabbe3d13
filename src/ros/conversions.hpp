#pragma once
// Message <-> core conversions for the ROS layer. Conversion only: no checking beyond the shape
// of the message (lengths, names, finite numbers); joint limits are Scene::check_config's job.
#include <armada/ContactPair.h>
#include <sensor_msgs/JointState.h>

#include <string>
#include <vector>

#include "armada/collision/checker.hpp"
#include "armada/scene/scene.hpp"
#include "request_error.hpp"

namespace armada_ros {

// JointState -> composite configuration in scene order. Two forms:
//   - name empty: position holds every joint in scene order;
//   - every joint named "robot/joint", in any order (position[i] belongs to name[i]).
// Throws RequestError naming the field (e.g. "state.name[3]") on any malformed state:
// INVALID_ROBOT_OR_JOINT for a name that is not robot/joint of this scene, INVALID_ROBOT_STATE
// otherwise. `field` is the message field the state came from, the prefix of error fields.
std::vector<double> to_configuration(const sensor_msgs::JointState& state,
                                     const armada::Scene& scene, const std::string& source,
                                     const std::string& field = "state");
// to_configuration, then within the joint limits (else INVALID_ROBOT_STATE).
std::vector<double> to_checked_configuration(const sensor_msgs::JointState& state,
                                             const armada::Scene& scene, const std::string& source,
                                             const std::string& field = "state");

// One arm's positions from a controller's joint_states (its own joint names, any order, other
// joints ignored): false when a joint is missing or not finite (the message is not this arm's
// full state).
bool arm_positions(const sensor_msgs::JointState& state, const std::vector<std::string>& joints,
                   std::vector<double>& q);

// Joint names of a composite configuration in scene order ("robot/joint").
std::vector<std::string> joint_names(const armada::Scene& scene);

// Core contact -> armada/ContactPair message.
armada::ContactPair to_msg(const armada::Contact& contact);
std::vector<armada::ContactPair> to_msg(const std::vector<armada::Contact>& contacts);

}  // namespace armada_ros
