// armada_planner: the long-running planning service. Loads the scene named by ~scene and keeps it
// (robot models, per-base obstacle caches, roadmaps) for its lifetime; serves ~check_state,
// ~get_state_markers, the scene services and the ~plan / ~shortcut / ~build_tpg actions;
// publishes the bases as static transforms and the scene as latched markers. A thin adapter over
// the core.
#include <armada/CheckState.h>
#include <armada/ComputeIk.h>
#include <armada/ErrorCodes.h>
#include <armada/GetStateMarkers.h>
#include <geometry_msgs/TransformStamped.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "armada/collision/simd_checker.hpp"
#include "armada/planning/pose_goal.hpp"
#include "armada/scene/scene_loader.hpp"
#include "conversions.hpp"
#include "motion_actions.hpp"
#include "pose_goal_conversions.hpp"
#include "request_error.hpp"
#include "scene_markers.hpp"
#include "scene_services.hpp"
#include "shared_scene.hpp"

namespace armada_ros {
namespace {

constexpr const char* kWorldFrame = "world";

geometry_msgs::TransformStamped base_transform(const armada::SceneRobot& robot) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = ros::Time::now();
  t.header.frame_id = kWorldFrame;
  t.child_frame_id = robot.name + "/base";
  const Eigen::Vector3d p = robot.base.translation();
  const Eigen::Quaterniond r(robot.base.rotation());
  t.transform.translation.x = p.x();
  t.transform.translation.y = p.y();
  t.transform.translation.z = p.z();
  t.transform.rotation.x = r.x();
  t.transform.rotation.y = r.y();
  t.transform.rotation.z = r.z();
  t.transform.rotation.w = r.w();
  return t;
}

std::string scene_summary(const armada::Scene& scene, const std::string& source) {
  std::ostringstream out;
  out << "armada_planner: scene '" << scene.name() << "' (" << source
      << "): " << scene.robot_count() << " robots, " << scene.dof() << " dof [";
  for (size_t i = 0; i < scene.robots().size(); ++i) {
    const auto& r = scene.robots()[i];
    const Eigen::Vector3d p = r.base.translation();
    char xyz[96];
    std::snprintf(xyz, sizeof xyz, "(%.3f, %.3f, %.3f)", p.x(), p.y(), p.z());
    out << (i ? ", " : "") << r.name << ": " << r.model->name << " " << r.model->dof() << " dof at "
        << xyz;
  }
  out << "], " << scene.obstacles().size() << " obstacles, " << scene.attachments().size()
      << " attachments";
  return out.str();
}

// The state the scene markers show before anything was planned: the first named pose, or each
// joint at the middle of its limits.
std::vector<double> display_state(const armada::Scene& scene,
                                  const std::vector<armada::NamedPose>& poses) {
  if (!poses.empty()) return poses.front().config;
  std::vector<double> q(static_cast<std::size_t>(scene.dof()));
  for (const auto& r : scene.robots())
    for (int j = 0; j < r.model->dof(); ++j)
      q[r.offset + j] = 0.5 * (r.model->joints[j].lower + r.model->joints[j].upper);
  return q;
}

std::vector<std::string> names_of(const std::vector<armada::NamedPose>& poses) {
  std::vector<std::string> out;
  for (const auto& p : poses) out.push_back(p.name);
  return out;
}

class PlannerNode {
 public:
  PlannerNode(ros::NodeHandle& private_nh, armada::Scene scene,
              std::vector<armada::NamedPose> poses, const ActionSettings& settings)
      : shared_(scene),
        checker_(std::move(scene)),
        display_(display_state(checker_.scene(), poses)),
        markers_(private_nh.advertise<visualization_msgs::MarkerArray>("scene_markers", 1, true)),
        check_state_(
            private_nh.advertiseService("check_state", &PlannerNode::on_check_state, this)),
        state_markers_(
            private_nh.advertiseService("get_state_markers", &PlannerNode::on_state_markers, this)),
        compute_ik_(private_nh.advertiseService("compute_ik", &PlannerNode::on_compute_ik, this)),
        first_pose_(poses.empty() ? std::vector<double>() : poses.front().config),
        services_(private_nh, shared_, names_of(poses), [this] { scene_changed(); }),
        actions_(private_nh, shared_, std::move(poses), settings,
                 [this](const std::vector<double>& goal) { show(goal); }) {
    scene_changed();
  }

  // Which build of the collision kernels this machine runs ("avx512" or "avx2") and its lanes.
  std::string kernels() const {
    return std::string(checker_.isa()) + ", " + std::to_string(checker_.lanes()) + " lanes";
  }

 private:
  // After a scene change: new static transforms and markers.
  void scene_changed() {
    const armada::Scene scene = shared_.snapshot();
    std::vector<geometry_msgs::TransformStamped> bases;
    for (const auto& r : scene.robots()) bases.push_back(base_transform(r));
    tf_.sendTransform(bases);
    std::lock_guard<std::mutex> lock(display_mutex_);
    markers_.publish(scene_markers(scene, display_));
  }
  // After a plan (worker thread): the robots at its goal.
  void show(const std::vector<double>& q) {
    const armada::Scene scene = shared_.snapshot();
    std::lock_guard<std::mutex> lock(display_mutex_);
    display_ = q;
    markers_.publish(scene_markers(scene, display_));
  }

  bool on_state_markers(armada::GetStateMarkers::Request& req,
                        armada::GetStateMarkers::Response& res) {
    try {
      std::lock_guard<std::mutex> lock(checker_mutex_);
      shared_.sync(checker_, seen_revision_);
      const armada::Scene& scene = checker_.scene();
      if (req.ns.size() > armada::kMaxNameLength)
        throw RequestError(armada::ErrorCodes::INVALID_REQUEST, "get_state_markers", "ns",
                           "longer than 256 characters");
      const auto q = to_checked_configuration(req.state, scene, "get_state_markers");
      res.markers = state_markers(scene, q, req.ns.empty() ? "" : req.ns + "/");
      res.error_code.val = armada::ErrorCodes::SUCCESS;
    } catch (...) {
      res.error_code.val = current_error(armada::ErrorCodes::INVALID_ROBOT_STATE, res.message);
      res.markers.markers.clear();
    }
    return true;  // the answer is in error_code; a false return would hide the message
  }

  bool on_check_state(armada::CheckState::Request& req, armada::CheckState::Response& res) {
    using Codes = armada::ErrorCodes;
    res.valid = false;
    res.contacts.clear();
    try {
      std::lock_guard<std::mutex> lock(checker_mutex_);
      shared_.sync(checker_, seen_revision_);
      const auto q = to_checked_configuration(req.state, checker_.scene(), "check_state");
      // Validity from the contact search itself, so the answer and its contacts always agree.
      res.contacts = to_msg(checker_.contacts(q.data(), req.all_contacts));
      res.valid = res.contacts.empty();
      res.error_code.val = Codes::SUCCESS;
      res.message = res.valid ? "collision-free"
                              : "in collision (" + std::to_string(res.contacts.size()) +
                                    (req.all_contacts ? " contacts)" : " contact shown)");
    } catch (...) {
      res.error_code.val = current_error(Codes::INVALID_ROBOT_STATE, res.message);
      res.valid = false;
      res.contacts.clear();
      ROS_DEBUG_STREAM("armada_planner: rejected check_state request: " << res.message);
    }
    return true;  // the answer is in error_code; a false return would hide the message
  }

  bool on_compute_ik(armada::ComputeIk::Request& req, armada::ComputeIk::Response& res) {
    using Codes = armada::ErrorCodes;
    try {
      std::lock_guard<std::mutex> lock(checker_mutex_);
      shared_.sync(checker_, seen_revision_);
      const armada::Scene& scene = checker_.scene();
      const armada::PoseTarget target = to_pose_target(req.target, scene, "compute_ik", "target");
      std::vector<double> state;
      if (req.state.name.empty() && req.state.position.empty()) {
        if (static_cast<int>(first_pose_.size()) != scene.dof())
          throw RequestError(Codes::INVALID_ROBOT_STATE, "compute_ik", "state",
                             "empty, and the scene has no named pose to use instead");
        state = first_pose_;
      } else {
        state = to_checked_configuration(req.state, scene, "compute_ik", "state");
      }
      if (req.attempts > 10000)
        throw RequestError(Codes::INVALID_REQUEST, "compute_ik", "attempts",
                           "at most 10000 (0: 64)");
      armada::IkOptions options;
      if (req.attempts > 0) options.attempts = static_cast<int>(req.attempts);
      options.seed = req.seed == 0 ? 1 : req.seed;
      const armada::PoseGoal g =
          armada::solve_pose_goal(checker_, target, state, options, "target");
      res.position_error = g.position_error;
      res.orientation_error = g.orientation_error;
      if (!g.found) {
        res.error_code.val = Codes::NO_IK_SOLUTION;
        res.message = "compute_ik: " + g.message;
        return true;
      }
      res.solution.name = joint_names(scene);
      res.solution.position = g.state;
      res.error_code.val = Codes::SUCCESS;
      res.message = g.message;
    } catch (...) {
      res.error_code.val = current_error(Codes::INVALID_REQUEST, res.message);
      res.solution = sensor_msgs::JointState();
    }
    return true;  // the answer is in error_code; a false return would hide the message
  }

  SharedScene shared_;
  // For check_state, get_state_markers and compute_ik; the actions have their own.
  std::mutex checker_mutex_;
  armada::SimdChecker checker_;
  std::uint64_t seen_revision_ = 0;
  std::mutex display_mutex_;
  std::vector<double> display_;
  tf2_ros::StaticTransformBroadcaster tf_;
  ros::Publisher markers_;
  ros::ServiceServer check_state_, state_markers_, compute_ik_;
  std::vector<double> first_pose_;  // compute_ik's state when a request gives none
  SceneServices services_;
  MotionActions actions_;
};

}  // namespace
}  // namespace armada_ros

int main(int argc, char** argv) {
  ros::init(argc, argv, "armada_planner");
  ros::NodeHandle private_nh("~");

  std::string scene_arg;
  if (!private_nh.getParam("scene", scene_arg) || scene_arg.empty()) {
    ROS_FATAL(
        "armada_planner: private parameter ~scene is not set (a scene name such as "
        "panda_four, or a path to a scene YAML file)");
    return 1;
  }

  armada_ros::ActionSettings settings;
  private_nh.param<std::string>("default_planner", settings.default_planner, "rrt");
  private_nh.param("default_time_budget", settings.default_time_budget, 10.0);
  private_nh.param("max_time_budget", settings.max_time_budget, 300.0);
  private_nh.param("discrete", settings.discrete, false);
  private_nh.param("sweep_step", settings.sweep_step, 0.04);
  private_nh.param("resolution", settings.resolution, 0.1);
  private_nh.getParam("controllers", settings.controllers);
  private_nh.param("state_timeout", settings.state_timeout, 1.0);
  if (!(settings.resolution > 0 && settings.resolution <= 10)) {
    ROS_FATAL("armada_planner: ~resolution must be in (0, 10] rad, got %g", settings.resolution);
    return 1;
  }
  int max_queued = 50;
  private_nh.param("max_queued_goals", max_queued, 50);
  settings.max_queued_goals = static_cast<std::size_t>(std::max(1, max_queued));
  // Goals of different clients run side by side, each worker on its own checker.
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  int workers = cores;
  private_nh.param("workers", workers, cores);
  if (workers < 1 || workers > 64) {
    ROS_FATAL("armada_planner: ~workers must be from 1 to 64, got %d", workers);
    return 1;
  }
  settings.workers = static_cast<std::size_t>(workers);
  // Each goal builds its temporal plan graphs on this many threads, one checker each.
  int tpg_threads = 1;
  private_nh.param("tpg_threads", tpg_threads, 1);
  if (tpg_threads < 1 || tpg_threads > 64) {
    ROS_FATAL("armada_planner: ~tpg_threads must be from 1 to 64, got %d", tpg_threads);
    return 1;
  }
  // Every worker keeps its own helpers: bound the checkers the node holds in all.
  if (workers * tpg_threads > 256) {
    ROS_FATAL("armada_planner: ~workers x ~tpg_threads must be at most 256 checkers, got %d x %d",
              workers, tpg_threads);
    return 1;
  }
  settings.tpg_threads = static_cast<std::size_t>(tpg_threads);

  std::unique_ptr<armada_ros::PlannerNode> node;
  try {
    armada::Scene scene = armada::load_scene(scene_arg);
    // ~padding overrides the scene file's padding (Scene::set_padding refuses a bad value).
    double padding = 0;
    if (private_nh.getParam("padding", padding)) scene.set_padding(padding);
    padding = scene.padding();
    const std::string summary =
        armada_ros::scene_summary(scene, armada::resolve_scene_path(scene_arg));
    std::vector<armada::NamedPose> poses;
    std::string poses_arg;
    private_nh.param<std::string>("poses", poses_arg, scene.name());
    try {
      poses = armada::load_poses(poses_arg, scene);
    } catch (const armada::Error& e) {
      // A scene without a pose file still plans between states.
      if (private_nh.hasParam("poses")) throw;
      ROS_WARN_STREAM("armada_planner: no named poses: " << e.what());
    }
    node = std::make_unique<armada_ros::PlannerNode>(private_nh, std::move(scene), std::move(poses),
                                                     settings);
    ROS_INFO_STREAM(summary << "; collision kernels " << node->kernels() << "; motion checks "
                            << (settings.discrete ? "discrete" : "certified") << "; padding "
                            << padding << " m; " << settings.workers
                            << (settings.workers == 1 ? " worker" : " workers") << "; serving "
                            << private_nh.resolveName("plan") << ", "
                            << private_nh.resolveName("shortcut") << ", "
                            << private_nh.resolveName("build_tpg") << " and the scene services");
  } catch (const std::exception& e) {
    ROS_FATAL("armada_planner: cannot start with scene '%s': %s", scene_arg.c_str(), e.what());
    return 1;
  }

  // Actions and services on two threads, so that a slow service never delays a cancel.
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::waitForShutdown();
  node.reset();
  return 0;
}
