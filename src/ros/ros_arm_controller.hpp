#pragma once
// The executor's view of one arm over ROS: its follow_joint_trajectory action (our simulated
// controller or a real one) and its joint_states topic, behind the core's ArmController seam.
#include <actionlib/client/simple_action_client.h>
#include <armada/FollowJointTrajectoryAction.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "armada/execution/controller.hpp"
#include "armada/model/robot_model.hpp"

namespace armada_ros {

class RosArmController : public armada::ArmController {
 public:
  // `ns`: the arm's namespace (follow_joint_trajectory and joint_states inside it). Joint
  // states older than `state_timeout` seconds of wall time count as lost (wall time: under
  // use_sim_time a stopped /clock must not make old states look fresh).
  RosArmController(ros::NodeHandle& nh, const std::string& ns, const armada::RobotModel& model,
                   double state_timeout);

  int dof() const override { return static_cast<int>(joints_.size()); }
  bool send(const armada::TimedSegment& segment, std::string& error) override;
  void stop() override;
  armada::ControllerState state() const override;
  std::string error() const override;
  std::vector<double> measured() const override;

  const std::string& ns() const { return ns_; }
  // Whether a joint state has arrived and is fresh; else why not (for the start checks).
  bool has_state(std::string& why) const;
  bool server_ready(double timeout);
  // A failure seen by the caller (the executor forgets a controller's own error otherwise).
  void fail(const std::string& why);
  // Starts a new execution: forgets an earlier failure.
  void reset();

 private:
  void on_state(const sensor_msgs::JointState::ConstPtr& msg);

  std::string ns_;
  std::vector<std::string> joints_;
  double state_timeout_;
  mutable std::mutex mutex_;
  std::vector<double> measured_;
  ros::WallTime stamp_;
  bool has_state_ = false;
  armada::ControllerState state_ = armada::ControllerState::kIdle;
  std::string error_;
  std::uint64_t generation_ = 0;  // of the goal in flight; older results are ignored
  ros::Subscriber sub_;
  std::unique_ptr<actionlib::SimpleActionClient<armada::FollowJointTrajectoryAction>> client_;
};

}  // namespace armada_ros
