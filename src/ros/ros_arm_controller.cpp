#include "ros_arm_controller.hpp"

#include "conversions.hpp"

namespace armada_ros {

RosArmController::RosArmController(ros::NodeHandle& nh, const std::string& ns,
                                   const armada::RobotModel& model, double state_timeout)
    : ns_(ns), state_timeout_(state_timeout) {
  for (const auto& j : model.joints) joints_.push_back(j.name);
  measured_.assign(joints_.size(), 0.0);
  sub_ = nh.subscribe(ns + "/joint_states", 10, &RosArmController::on_state, this);
  client_ = std::make_unique<actionlib::SimpleActionClient<armada::FollowJointTrajectoryAction>>(
      nh, ns + "/follow_joint_trajectory", false);
}

void RosArmController::on_state(const sensor_msgs::JointState::ConstPtr& msg) {
  std::vector<double> q;
  if (!arm_positions(*msg, joints_, q)) return;  // not this arm's full state
  std::lock_guard<std::mutex> lock(mutex_);
  measured_ = q;
  stamp_ = ros::WallTime::now();
  has_state_ = true;
}

bool RosArmController::has_state(std::string& why) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!has_state_) {
    why = "no joint_states from " + ns_ + " (is its controller running?)";
    return false;
  }
  const double age = (ros::WallTime::now() - stamp_).toSec();
  if (age > state_timeout_) {
    why = "the joint_states of " + ns_ + " are " + std::to_string(age) + " s old";
    return false;
  }
  return true;
}

bool RosArmController::server_ready(double timeout) {
  // Wall time: under use_sim_time without /clock, waitForServer would wait for ever.
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
  while (!client_->isServerConnected() && ros::WallTime::now() < deadline && ros::ok())
    ros::WallDuration(0.01).sleep();
  return client_->isServerConnected();
}

bool RosArmController::send(const armada::TimedSegment& segment, std::string& error) {
  if (!client_->isServerConnected()) {
    error = "no follow_joint_trajectory server at " + ns_;
    return false;
  }
  armada::FollowJointTrajectoryGoal goal;
  goal.trajectory.joint_names = joints_;
  goal.skill = segment.skill;  // the controller paces a skill itself
  for (std::size_t k = 0; k < segment.size(); ++k) {
    trajectory_msgs::JointTrajectoryPoint p;
    p.positions.assign(segment.position(k), segment.position(k) + segment.dof);
    p.velocities.assign(segment.velocity(k), segment.velocity(k) + segment.dof);
    p.accelerations.assign(segment.acceleration(k), segment.acceleration(k) + segment.dof);
    p.time_from_start = ros::Duration(segment.times[k]);
    goal.trajectory.points.push_back(std::move(p));
  }
  std::uint64_t generation;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    generation = ++generation_;
    state_ = armada::ControllerState::kMoving;
  }
  using Client = actionlib::SimpleActionClient<armada::FollowJointTrajectoryAction>;
  client_->sendGoal(
      goal, [this, generation](const actionlib::SimpleClientGoalState& s,
                               const armada::FollowJointTrajectoryResultConstPtr& result) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (generation != generation_ || state_ != armada::ControllerState::kMoving) return;
        if (s == actionlib::SimpleClientGoalState::SUCCEEDED && result && result->error_code == 0) {
          state_ = armada::ControllerState::kIdle;
          return;
        }
        state_ = armada::ControllerState::kFailed;
        error_ = ns_ + "/follow_joint_trajectory: " + s.toString() +
                 (result ? " (error_code " + std::to_string(result->error_code) + ": " +
                               result->error_string + ")"
                         : std::string());
      },
      Client::SimpleActiveCallback(), Client::SimpleFeedbackCallback());
  return true;
}

void RosArmController::stop() {
  bool moving;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    moving = state_ == armada::ControllerState::kMoving;
    ++generation_;
    if (moving) state_ = armada::ControllerState::kIdle;
  }
  if (moving) client_->cancelGoal();
}

armada::ControllerState RosArmController::state() const {
  std::string why;
  if (!has_state(why)) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (has_state_) return armada::ControllerState::kFailed;  // it stopped reporting
  }
  std::lock_guard<std::mutex> lock(mutex_);
  return state_;
}

std::string RosArmController::error() const {
  std::string why;
  if (!has_state(why)) return why;
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

void RosArmController::fail(const std::string& why) {
  std::lock_guard<std::mutex> lock(mutex_);
  state_ = armada::ControllerState::kFailed;
  error_ = why;
}

void RosArmController::reset() {
  std::lock_guard<std::mutex> lock(mutex_);
  ++generation_;
  state_ = armada::ControllerState::kIdle;
  error_.clear();
}

std::vector<double> RosArmController::measured() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return measured_;
}

}  // namespace armada_ros
