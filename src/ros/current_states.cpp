#include "current_states.hpp"

#include <algorithm>

#include "conversions.hpp"
#include "request_error.hpp"

namespace armada_ros {

CurrentStates::CurrentStates(ros::NodeHandle& nh, const armada::Scene& scene,
                             std::vector<std::string> namespaces, double timeout)
    : timeout_(timeout) {
  if (namespaces.empty())
    for (const auto& r : scene.robots()) namespaces.push_back("/" + r.name);
  for (int r = 0; r < scene.robot_count(); ++r) {
    Arm arm;
    arm.ns = r < static_cast<int>(namespaces.size()) ? namespaces[r] : "/" + scene.robots()[r].name;
    for (const auto& j : scene.robots()[r].model->joints) arm.joints.push_back(j.name);
    arms_.push_back(arm);
  }
  for (std::size_t a = 0; a < arms_.size(); ++a)
    subs_.push_back(nh.subscribe<sensor_msgs::JointState>(
        arms_[a].ns + "/joint_states", 10,
        [this, a](const sensor_msgs::JointState::ConstPtr& msg) { on_state(a, msg); }));
}

void CurrentStates::on_state(std::size_t a, const sensor_msgs::JointState::ConstPtr& msg) {
  Arm& arm = arms_[a];
  std::vector<double> q;
  if (!arm_positions(*msg, arm.joints, q)) return;
  std::lock_guard<std::mutex> lock(mutex_);
  arm.q = q;
  arm.stamp = ros::WallTime::now();
  arm.seen = true;
}

std::vector<double> CurrentStates::composite(const armada::Scene& scene) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<double> q(scene.dof());
  for (int r = 0; r < scene.robot_count(); ++r) {
    const Arm& arm = arms_[r];
    const std::string& name = scene.robots()[r].name;
    if (!arm.seen)
      throw RequestError(armada::ErrorCodes::INVALID_ROBOT_STATE, "plan", "start_from_current",
                         "no joint_states of " + name + " on " + arm.ns +
                             "/joint_states (is its controller running?)");
    const double age = (ros::WallTime::now() - arm.stamp).toSec();
    if (age > timeout_)
      throw RequestError(armada::ErrorCodes::INVALID_ROBOT_STATE, "plan", "start_from_current",
                         "the joint_states of " + name + " on " + arm.ns + "/joint_states are " +
                             std::to_string(age) + " s old (stale)");
    std::copy(arm.q.begin(), arm.q.end(), q.begin() + scene.robots()[r].offset);
  }
  return q;
}

}  // namespace armada_ros
