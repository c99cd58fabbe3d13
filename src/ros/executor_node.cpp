// armada_executor: serves ~execute (armada/ExecuteTpgAction): runs a temporal plan graph on the
// arms' controllers (one follow_joint_trajectory action and joint_states topic per arm's
// namespace) with the core's executor, and checks every composite measured state with the full
// collision check (the safety monitor): a contact stops every arm and aborts the goal. Publishes
// feedback per step and the latched ~execution_markers. A multi-modal graph (the goal's
// modal_graph) runs with its parts: the monitor's scene follows them (core: ModalSceneTracker).
// A thin adapter over the core.
#include <actionlib/server/simple_action_server.h>
#include <armada/ExecuteTpgAction.h>
#include <armada/SetDelays.h>
#include <ros/ros.h>

#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "armada/collision/simd_checker.hpp"
#include "armada/execution/executor.hpp"
#include "armada/execution/modal_scene.hpp"
#include "armada/execution/safety_monitor.hpp"
#include "armada/scene/scene_loader.hpp"
#include "conversions.hpp"
#include "execution_markers.hpp"
#include "request_error.hpp"
#include "ros_arm_controller.hpp"
#include "scene_conversions.hpp"
#include "tpg_conversions.hpp"

namespace armada_ros {
namespace {

using Server = actionlib::SimpleActionServer<armada::ExecuteTpgAction>;
using Codes = armada::ErrorCodes;

struct Settings {
  std::vector<std::string> namespaces;  // per robot, scene order
  double reach_threshold = 1e-3;
  double rate = 100;           // control steps per second
  double state_timeout = 1.0;  // s after which an arm's joint_states count as lost
  double marker_rate = 10;
};

class ExecutorNode {
 public:
  ExecutorNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh, armada::Scene scene,
               const Settings& settings)
      : scene_(scene),
        checker_(std::move(scene)),
        settings_(settings),
        markers_(private_nh.advertise<visualization_msgs::MarkerArray>("execution_markers", 1,
                                                                       true)),
        server_(private_nh, "execute", [this](const auto& goal) { execute(goal); }, false) {
    for (int r = 0; r < scene_.robot_count(); ++r) {
      controllers_.push_back(std::make_unique<RosArmController>(
          nh, settings_.namespaces[r], *scene_.robots()[r].model, settings_.state_timeout));
      arms_.push_back(controllers_.back().get());
      delay_services_.push_back(
          nh.serviceClient<armada::SetDelays>(settings_.namespaces[r] + "/set_delays"));
    }
    server_.start();
  }

 private:
  // Checks before anything moves; throws RequestError.
  void check_start(const armada::Tpg& graph) {
    for (int r = 0; r < scene_.robot_count(); ++r) {
      RosArmController& c = *controllers_[r];
      std::string why;
      if (!c.has_state(why)) throw RequestError(Codes::CONTROL_FAILED, "execute", scene_.robots()[r].name, why);
      if (!c.server_ready(2.0))
        throw RequestError(Codes::CONTROL_FAILED, "execute", scene_.robots()[r].name,
                           "no follow_joint_trajectory server at " + c.ns());
      const std::vector<double> q = c.measured();
      double worst = 0;
      for (std::size_t j = 0; j < q.size(); ++j)
        worst = std::max(worst, std::abs(q[j] - graph.nodes[r][0][j]));
      if (worst > std::max(settings_.reach_threshold, 1e-3)) {
        std::ostringstream m;
        m << "stands " << worst << " rad from the graph's start; move it there first";
        throw RequestError(Codes::INVALID_REQUEST, "execute", scene_.robots()[r].name, m.str());
      }
    }
  }

  void set_delays(const armada::ExecuteTpgGoal& goal) {
    if (goal.delay_seed == 0) return;
    for (int r = 0; r < scene_.robot_count(); ++r) {
      if (!delay_services_[r].waitForExistence(ros::Duration(1.0))) {
        ROS_INFO_STREAM("armada_executor: " << settings_.namespaces[r]
                                            << " takes no delay seed (no set_delays)");
        continue;
      }
      armada::SetDelays srv;
      srv.request.delays = goal.delays.substr(0, 2000);
      srv.request.seed = goal.delay_seed;
      if (!delay_services_[r].call(srv) || !srv.response.success)
        throw RequestError(Codes::INVALID_REQUEST, "execute", "delays",
                           srv.response.message.empty() ? settings_.namespaces[r] + "/set_delays failed"
                                                        : srv.response.message);
    }
  }

  void execute(const armada::ExecuteTpgGoalConstPtr& goal) {
    armada::ExecuteTpgResult result;
    for (const auto& r : scene_.robots()) result.robot_names.push_back(r.name);
    std::unique_ptr<armada::TpgExecutor> executor;
    // A multi-modal graph: the monitor's scene follows its parts (restored after the goal).
    const bool modal = !goal->modal_graph.graph.robot_names.empty();
    armada::ModalTpg modal_graph;
    std::unique_ptr<armada::ModalSceneTracker> parts;
    const armada::Scene before = checker_.scene();
    try {
      if (modal && !goal->graph.robot_names.empty())
        throw RequestError(Codes::INVALID_REQUEST, "execute", "graph, modal_graph",
                           "give one graph, not both");
      if (modal) modal_graph = from_msg(goal->modal_graph, scene_, "execute");
      const armada::Tpg graph =
          modal ? modal_graph.graph : from_msg(goal->graph, scene_, "execute");
      for (auto& c : controllers_) c->reset();
      check_start(graph);
      set_delays(*goal);
      std::vector<armada::JointLimits> limits;
      armada::ExecutorOptions options;
      options.reach_threshold = settings_.reach_threshold;
      for (const auto& r : scene_.robots()) {
        limits.push_back(armada::robot_joint_limits(*r.model));
        options.robot_names.push_back(r.name);
      }
      if (modal) {
        options.stops = armada::mode_change_stops(modal_graph);
        options.skills = armada::executor_skills(modal_graph);
      }
      executor = std::make_unique<armada::TpgExecutor>(graph, limits, options);
      if (modal)
        parts = std::make_unique<armada::ModalSceneTracker>(checker_.scene(), modal_graph);
    } catch (...) {
      parts.reset();
      checker_.scene() = before;
      result.error_code.val = current_error(Codes::INVALID_REQUEST, result.message);
      ROS_WARN_STREAM("armada_executor: refused a goal: " << result.message);
      server_.setAborted(result, result.message);
      return;
    }
    result.planned_makespan = executor->planned_makespan();
    armada::SafetyMonitor monitor(checker_);
    const double limit = 30 + 10 * result.planned_makespan;
    const ros::Time start = ros::Time::now();
    ros::Time last = start, last_markers;
    const ros::Duration period(1.0 / settings_.rate);
    ros::Time next = start;
    std::vector<double> q(scene_.dof());
    ROS_INFO_STREAM("armada_executor: executing a graph of " << executor->graph().total_nodes()
                                                            << " nodes, planned makespan "
                                                            << result.planned_makespan << " s");
    while (true) try {
      const ros::Time now_time = ros::Time::now();
      const double now = (now_time - start).toSec(), elapsed = (now_time - last).toSec();
      last = now_time;
      if (server_.isPreemptRequested() || !ros::ok()) {
        executor->abort(arms_, armada::ExecutionStatus::kCancelled, "cancelled");
        break;
      }
      if (executor->step(now, elapsed, arms_) != armada::ExecutionStatus::kRunning) break;
      for (int r = 0; r < scene_.robot_count(); ++r) {
        const std::vector<double> m = controllers_[r]->measured();
        std::copy(m.begin(), m.end(), q.begin() + scene_.robots()[r].offset);
      }
      if (parts) parts->update(executor->progress(), arms_);
      if (!monitor.check(now, q.data())) {
        const armada::Contact& c = monitor.contacts().back().contact;
        executor->abort(arms_, armada::ExecutionStatus::kCollision,
                        std::string(armada::contact_kind_name(c.kind)) + " contact " + c.first +
                            " - " + c.second + " at t = " + std::to_string(now) + " s");
        break;
      }
      if (now > limit) {
        executor->abort(arms_, armada::ExecutionStatus::kTimedOut,
                        "not done after " + std::to_string(limit) + " s");
        break;
      }
      publish_feedback(*executor, now);
      if ((now_time - last_markers).toSec() >= 1.0 / settings_.marker_rate) {
        publish_markers(*executor, q, modal_graph, parts.get());
        last_markers = now_time;
      }
      next += period;
      if (next < now_time) next = now_time + period;  // fell behind: no burst of steps
      if (!wait_until(next)) {
        executor->abort(arms_, armada::ExecutionStatus::kControlFailed,
                        "ROS time stopped for " + std::to_string(settings_.state_timeout) +
                            " s of wall time (use_sim_time without /clock?)");
        break;
      }
    } catch (const std::exception& e) {
      // Nothing may leave a goal unanswered or the arms moving.
      executor->abort(arms_, armada::ExecutionStatus::kControlFailed,
                      std::string("internal error: ") + e.what());
      break;
    }
    publish_markers(*executor, q, modal_graph, parts.get());
    if (parts)
      for (std::size_t o = 0; o < modal_graph.objects.size(); ++o) {
        const armada::TpgObject& ob = modal_graph.objects[o];
        result.parts.push_back(to_msg(armada::Obstacle{
            ob.name, ob.shape, part_pose(scene_, modal_graph, *parts, static_cast<int>(o), q)}));
      }
    parts.reset();
    checker_.scene() = before;
    result.message = executor->message();
    result.executed_makespan = std::max(0.0, executor->finish_time());
    for (const auto& p : executor->progress()) result.wait_time.push_back(p.wait_time);
    for (const auto& e : monitor.contacts()) {
      result.contacts.push_back(to_msg(e.contact));
      result.contact_times.push_back(e.time);
    }
    switch (executor->status()) {
      case armada::ExecutionStatus::kSucceeded:
        result.error_code.val = Codes::SUCCESS;
        result.message = "executed";
        server_.setSucceeded(result);
        break;
      case armada::ExecutionStatus::kCancelled:
        result.error_code.val = Codes::PREEMPTED;
        server_.setPreempted(result, result.message);
        break;
      case armada::ExecutionStatus::kCollision:
        result.error_code.val = Codes::COLLISION;
        server_.setAborted(result, result.message);
        break;
      case armada::ExecutionStatus::kTimedOut:
        result.error_code.val = Codes::TIMED_OUT;
        server_.setAborted(result, result.message);
        break;
      default:
        result.error_code.val = Codes::CONTROL_FAILED;
        server_.setAborted(result, result.message);
    }
    ROS_INFO_STREAM("armada_executor: " << armada::execution_status_name(executor->status())
                                        << (result.message.empty() ? "" : ": " + result.message));
  }

  // Sleeps until ROS time reaches `t`, polling on wall time: false when ROS time does not move
  // for ~state_timeout wall seconds (a stopped /clock); returns early on a cancel.
  bool wait_until(const ros::Time& t) {
    ros::Time seen = ros::Time::now();
    ros::WallTime moved = ros::WallTime::now();
    while (ros::ok() && !server_.isPreemptRequested()) {
      const ros::Time now = ros::Time::now();
      if (now >= t) return true;
      if (now != seen) {
        seen = now;
        moved = ros::WallTime::now();
      } else if ((ros::WallTime::now() - moved).toSec() > settings_.state_timeout) {
        return false;
      }
      ros::WallDuration(0.0005).sleep();
    }
    return true;
  }

  void publish_feedback(const armada::TpgExecutor& executor, double now) {
    armada::ExecuteTpgFeedback f;
    f.elapsed = now;
    for (int r = 0; r < scene_.robot_count(); ++r) {
      const armada::RobotProgress& p = executor.progress()[r];
      f.robot_names.push_back(scene_.robots()[r].name);
      f.reached_node.push_back(p.reached);
      f.target_node.push_back(p.target);
      const bool waiting = p.waiting && p.reached == p.target;
      f.waiting_on_robot.push_back(waiting ? p.blocker.from_robot : -1);
      f.waiting_on_node.push_back(waiting ? p.blocker.from_node : -1);
    }
    server_.publishFeedback(f);
  }

  void publish_markers(const armada::TpgExecutor& executor, const std::vector<double>& q,
                       const armada::ModalTpg& modal_graph,
                       const armada::ModalSceneTracker* parts) {
    std::vector<double> targets(scene_.dof());
    std::vector<ArmStatus> status;
    for (int r = 0; r < scene_.robot_count(); ++r) {
      const armada::RobotProgress& p = executor.progress()[r];
      const auto& node = executor.graph().nodes[r][p.target];
      std::copy(node.begin(), node.end(), targets.begin() + scene_.robots()[r].offset);
      status.push_back(p.reached == executor.graph().node_count(r) - 1 ? ArmStatus::kDone
                       : p.waiting && p.reached == p.target          ? ArmStatus::kWaiting
                                                                     : ArmStatus::kMoving);
    }
    visualization_msgs::MarkerArray m = execution_markers(scene_, q, targets, status);
    if (parts) append_part_markers(m, scene_, modal_graph, *parts, q);
    markers_.publish(m);
  }

  armada::Scene scene_;
  armada::SimdChecker checker_;
  Settings settings_;
  std::vector<std::unique_ptr<RosArmController>> controllers_;
  std::vector<armada::ArmController*> arms_;
  std::vector<ros::ServiceClient> delay_services_;
  ros::Publisher markers_;
  Server server_;
};

}  // namespace
}  // namespace armada_ros

int main(int argc, char** argv) {
  ros::init(argc, argv, "armada_executor");
  ros::NodeHandle nh, private_nh("~");
  std::string scene_arg;
  armada_ros::Settings settings;
  private_nh.param<std::string>("scene", scene_arg, "");
  private_nh.param("reach_threshold", settings.reach_threshold, 1e-3);
  private_nh.param("rate", settings.rate, 100.0);
  private_nh.param("state_timeout", settings.state_timeout, 1.0);
  private_nh.param("marker_rate", settings.marker_rate, 10.0);
  private_nh.getParam("controllers", settings.namespaces);
  try {
    if (scene_arg.empty())
      throw armada::Error("armada_executor", "~scene", "not set (a scene name or YAML path)");
    const armada::Scene scene = armada::load_scene(scene_arg);
    if (settings.namespaces.empty())
      for (const auto& r : scene.robots()) settings.namespaces.push_back("/" + r.name);
    if (static_cast<int>(settings.namespaces.size()) != scene.robot_count())
      throw armada::Error("armada_executor", "~controllers",
                          "one namespace per robot of the scene (" +
                              std::to_string(scene.robot_count()) + ")");
    if (!(settings.reach_threshold > 0 && settings.reach_threshold <= armada::kMaxReachThreshold))
      throw armada::Error("armada_executor", "~reach_threshold", "must lie in (0, 0.001]");
    if (!(settings.rate >= 1 && settings.rate <= 10000) ||
        !(settings.marker_rate > 0 && settings.marker_rate <= 1000) ||
        !(settings.state_timeout > 0 && settings.state_timeout <= 3600))
      throw armada::Error("armada_executor", "~rate, ~marker_rate, ~state_timeout",
                          "out of range");
    ros::AsyncSpinner spinner(2);
    spinner.start();
    armada_ros::ExecutorNode node(nh, private_nh, scene, settings);
    ROS_INFO_STREAM("armada_executor: scene '" << scene.name() << "', "
                                               << scene.robot_count() << " arms");
    ros::waitForShutdown();
  } catch (const armada::Error& e) {
    ROS_FATAL_STREAM("armada_executor: " << e.what());
    return 1;
  }
  return 0;
}
