// armada_sim_controller: one simulated arm controller, run in the arm's namespace (/panda0/...).
// Serves follow_joint_trajectory (armada/FollowJointTrajectoryAction, control_msgs' fields) and
// set_delays, and publishes joint_states every tick. The core's SimulatedController does the
// work: it integrates the commanded trajectory on a fixed tick, lags behind it, and injects the
// seeded delays. Ticks follow ROS time, so under use_sim_time the arm runs as fast as /clock.
#include <actionlib/server/simple_action_server.h>
#include <armada/FollowJointTrajectoryAction.h>
#include <armada/SetDelays.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "armada/common/error.hpp"
#include "armada/execution/sim_controller.hpp"
#include "armada/scene/scene_loader.hpp"

namespace armada_ros {
namespace {

using Server = actionlib::SimpleActionServer<armada::FollowJointTrajectoryAction>;
using Result = armada::FollowJointTrajectoryResult;

constexpr std::size_t kMaxPoints = 100000;

class SimControllerNode {
 public:
  // `arm`: the robot's index in the scene, so that arms given one seed draw their own delays.
  SimControllerNode(ros::NodeHandle& nh, const armada::SceneRobot& robot, int arm,
                    std::vector<double> start, armada::DelayModel delays, std::uint64_t seed,
                    double rate)
      : robot_(robot),
        arm_(arm),
        delays_(delays),
        tick_(1.0 / rate),
        controller_(std::make_unique<armada::SimulatedController>(start, delays, seed, arm, tick_)),
        joint_states_(nh.advertise<sensor_msgs::JointState>("joint_states", 10)),
        server_(nh, "follow_joint_trajectory", false),
        set_delays_(nh.advertiseService("set_delays", &SimControllerNode::on_set_delays, this)) {
    previous_ = controller_->measured();
    server_.registerGoalCallback([this] { on_goal(); });
    server_.registerPreemptCallback([this] { on_preempt(); });
    server_.start();
    timer_ = nh.createTimer(ros::Duration(tick_), [this](const ros::TimerEvent&) { on_tick(); });
  }

 private:
  // The goal as a timed segment of this arm's joints in model order; throws armada::Error with
  // the FollowJointTrajectory code in `code`.
  armada::TimedSegment segment_of(const trajectory_msgs::JointTrajectory& t, int& code) const {
    const auto& joints = robot_.model->joints;
    const int dof = robot_.model->dof();
    code = Result::INVALID_JOINTS;
    if (static_cast<int>(t.joint_names.size()) != dof)
      throw armada::Error("follow_joint_trajectory", "trajectory.joint_names",
                          "expected the arm's " + std::to_string(dof) + " joints, got " +
                              std::to_string(t.joint_names.size()));
    std::vector<int> column(dof, -1);
    for (int k = 0; k < dof; ++k) {
      int j = 0;
      while (j < dof && joints[j].name != t.joint_names[k]) ++j;
      if (j == dof || column[j] >= 0)
        throw armada::Error("follow_joint_trajectory", "trajectory.joint_names",
                            "'" + t.joint_names[k].substr(0, 100) +
                                "' is not a joint of this arm, or is named twice");
      column[j] = k;
    }
    code = Result::INVALID_GOAL;
    if (t.points.empty() || t.points.size() > kMaxPoints)
      throw armada::Error("follow_joint_trajectory", "trajectory.points",
                          "expected 1 to 100000 points");
    armada::TimedSegment s;
    s.dof = dof;
    auto add = [&](double time, const std::vector<double>& q, const std::vector<double>& v) {
      s.times.push_back(time);
      s.positions.insert(s.positions.end(), q.begin(), q.end());
      s.velocities.insert(s.velocities.end(), v.begin(), v.end());
      s.accelerations.insert(s.accelerations.end(), dof, 0.0);
    };
    if (t.points.front().time_from_start.toSec() > 0)  // reached from where the arm stands
      add(0, controller_->commanded(), std::vector<double>(dof, 0.0));
    for (std::size_t p = 0; p < t.points.size(); ++p) {
      const auto& point = t.points[p];
      const std::string field = "trajectory.points[" + std::to_string(p) + "]";
      if (static_cast<int>(point.positions.size()) != dof ||
          !(point.velocities.empty() || static_cast<int>(point.velocities.size()) == dof))
        throw armada::Error("follow_joint_trajectory", field,
                            "needs one position (and optionally one velocity) per joint");
      std::vector<double> q(dof), v(dof, 0.0);
      for (int j = 0; j < dof; ++j) {
        q[j] = point.positions[column[j]];
        if (!point.velocities.empty()) v[j] = point.velocities[column[j]];
        if (!std::isfinite(q[j]) || !(std::abs(v[j]) <= 1e3) ||
            q[j] < joints[j].lower - 1e-6 || q[j] > joints[j].upper + 1e-6)
          throw armada::Error("follow_joint_trajectory", field + "." + joints[j].name,
                              "not finite or outside the joint's limits");
      }
      const double time = point.time_from_start.toSec();
      if (!std::isfinite(time) || time < 0 || time > 1e6 ||
          (!s.times.empty() && !(time > s.times.back())))
        throw armada::Error("follow_joint_trajectory", field + ".time_from_start",
                            "times must increase from 0 and stay below 1e6 s");
      add(time, q, v);
    }
    return s;
  }

  void on_goal() {
    const auto goal = server_.acceptNewGoal();
    if (server_.isPreemptRequested()) {  // cancelled before it was taken
      controller_->stop();
      server_.setPreempted();
      return;
    }
    int code = Result::INVALID_GOAL;
    std::string error;
    try {
      armada::TimedSegment s = segment_of(goal->trajectory, code);
      if (goal->skill.size() > 100)
        throw armada::Error("follow_joint_trajectory", "skill", "longer than 100 characters");
      s.skill = goal->skill;  // paced by the skill factor of the delay model
      if (controller_->send(s, error)) return;
      code = Result::INVALID_GOAL;
    } catch (const armada::Error& e) {
      error = e.what();
    }
    controller_->stop();
    Result r;
    r.error_code = code;
    r.error_string = error;
    server_.setAborted(r, error);
  }

  void on_preempt() {
    controller_->stop();
    if (server_.isActive()) server_.setPreempted();
  }

  bool on_set_delays(armada::SetDelays::Request& req, armada::SetDelays::Response& res) {
    res.success = false;
    if (controller_->state() == armada::ControllerState::kMoving || server_.isActive()) {
      res.message = "set_delays: the arm is moving; stop it first";
      return true;
    }
    try {
      if (!req.delays.empty()) delays_ = armada::parse_delay_model(req.delays);
    } catch (const armada::Error& e) {
      res.message = e.what();
      return true;
    }
    const std::vector<double> here = controller_->measured();
    controller_ =
        std::make_unique<armada::SimulatedController>(here, delays_, req.seed, arm_, tick_);
    res.success = true;
    res.message = "delays: " + armada::describe_delay_model(delays_) + ", seed " +
                  std::to_string(req.seed);
    return true;
  }

  void on_tick() {
    const armada::ControllerState before = controller_->state();
    controller_->tick();
    const std::vector<double> q = controller_->measured();
    sensor_msgs::JointState js;
    js.header.stamp = ros::Time::now();
    for (const auto& j : robot_.model->joints) js.name.push_back(j.name);
    js.position = q;
    for (std::size_t j = 0; j < q.size(); ++j) js.velocity.push_back((q[j] - previous_[j]) / tick_);
    previous_ = q;
    joint_states_.publish(js);
    if (!server_.isActive()) return;
    armada::FollowJointTrajectoryFeedback feedback;
    feedback.header.stamp = js.header.stamp;
    feedback.joint_names = js.name;
    feedback.desired.positions = controller_->commanded();
    feedback.actual.positions = q;
    for (std::size_t j = 0; j < q.size(); ++j)
      feedback.error.positions.push_back(controller_->commanded()[j] - q[j]);
    server_.publishFeedback(feedback);
    const armada::ControllerState now = controller_->state();
    if (now == armada::ControllerState::kFailed && before != now) {
      Result r;
      r.error_code = Result::PATH_TOLERANCE_VIOLATED;
      r.error_string = controller_->error();
      server_.setAborted(r, r.error_string);
    } else if (now == armada::ControllerState::kIdle && q == controller_->commanded()) {
      server_.setSucceeded(Result());  // at the last point, the lag drained
    }
  }

  armada::SceneRobot robot_;
  int arm_;
  armada::DelayModel delays_;
  double tick_;
  std::unique_ptr<armada::SimulatedController> controller_;
  std::vector<double> previous_;
  ros::Publisher joint_states_;
  Server server_;
  ros::ServiceServer set_delays_;
  ros::Timer timer_;
};

}  // namespace
}  // namespace armada_ros

int main(int argc, char** argv) {
  ros::init(argc, argv, "armada_sim_controller");
  ros::NodeHandle nh, private_nh("~");
  std::string scene_arg, robot_name, pose, delays;
  private_nh.param<std::string>("scene", scene_arg, "");
  private_nh.param<std::string>("robot", robot_name, "");
  private_nh.param<std::string>("initial_pose", pose, "");
  private_nh.param<std::string>("delays", delays, "none");
  int seed = 1;
  double rate = 100;
  private_nh.param("seed", seed, 1);
  private_nh.param("rate", rate, 100.0);
  std::vector<double> initial;
  private_nh.getParam("initial_positions", initial);
  try {
    if (scene_arg.empty() || robot_name.empty())
      throw armada::Error("armada_sim_controller", "~scene, ~robot",
                          "both must be set (a scene name or YAML path, and one of its robots)");
    if (!(rate >= 1 && rate <= 10000))
      throw armada::Error("armada_sim_controller", "~rate", "must lie in [1, 10000] Hz");
    const armada::Scene scene = armada::load_scene(scene_arg);
    const int r = scene.robot_index(robot_name);
    if (r < 0) throw armada::Error(scene_arg, "~robot", "no robot '" + robot_name + "' in the scene");
    const armada::SceneRobot& robot = scene.robots()[r];
    if (initial.empty()) {
      // The named pose (default: the first of the scene's pose file), this arm's share.
      const auto poses = armada::load_poses(scene.name(), scene);
      const armada::NamedPose* chosen = poses.empty() ? nullptr : &poses.front();
      for (const auto& p : poses)
        if (p.name == pose) chosen = &p;
      if (!pose.empty() && (!chosen || chosen->name != pose))
        throw armada::Error(scene_arg, "~initial_pose", "no pose '" + pose + "'");
      if (!chosen) throw armada::Error(scene_arg, "~initial_positions", "not set and no poses");
      initial.assign(chosen->config.begin() + robot.offset,
                     chosen->config.begin() + robot.offset + robot.model->dof());
    }
    if (static_cast<int>(initial.size()) != robot.model->dof())
      throw armada::Error("armada_sim_controller", "~initial_positions",
                          "needs " + std::to_string(robot.model->dof()) + " values");
    armada_ros::SimControllerNode node(nh, robot, r, initial, armada::parse_delay_model(delays),
                                       static_cast<std::uint64_t>(seed), rate);
    ROS_INFO_STREAM("armada_sim_controller: " << robot.name << " in " << nh.getNamespace()
                                              << ", " << rate << " Hz");
    ros::spin();
  } catch (const armada::Error& e) {
    ROS_FATAL_STREAM("armada_sim_controller: " << e.what());
    return 1;
  }
  return 0;
}
