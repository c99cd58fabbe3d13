// armada_planner: the long-running node. Loads the scene named by ~scene, keeps one SimdChecker
// for its lifetime, publishes each robot's base as a static transform and answers ~check_state.
// A thin adapter: conversions in conversions.cpp, checking in the core.
#include <armada/CheckState.h>
#include <armada/ErrorCodes.h>
#include <geometry_msgs/TransformStamped.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <cstdio>
#include <exception>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "armada/collision/simd_checker.hpp"
#include "armada/scene/scene_loader.hpp"
#include "conversions.hpp"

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

class PlannerNode {
 public:
  PlannerNode(ros::NodeHandle& private_nh, armada::Scene scene)
      : checker_(std::move(scene)),
        check_state_(
            private_nh.advertiseService("check_state", &PlannerNode::on_check_state, this)) {
    std::vector<geometry_msgs::TransformStamped> bases;
    for (const auto& r : checker_.scene().robots()) bases.push_back(base_transform(r));
    tf_.sendTransform(bases);
  }

 private:
  bool on_check_state(armada::CheckState::Request& req, armada::CheckState::Response& res) {
    using Codes = armada::ErrorCodes;
    res.valid = false;
    res.contacts.clear();
    try {
      const armada::Scene& scene = checker_.scene();
      const std::vector<double> q = to_configuration(req.state, scene, "check_state");
      scene.check_config(q.data(), static_cast<int>(q.size()), "check_state");
      // Validity from the contact search itself, so the answer and its contacts always agree.
      res.contacts = to_msg(checker_.contacts(q.data(), req.all_contacts));
      res.valid = res.contacts.empty();
      res.error_code.val = Codes::SUCCESS;
      res.message = res.valid ? "collision-free"
                              : "in collision (" + std::to_string(res.contacts.size()) +
                                    (req.all_contacts ? " contacts)" : " contact shown)");
    } catch (const StateError& e) {
      res.error_code.val = e.kind() == StateError::Kind::kUnknownName
                               ? Codes::INVALID_ROBOT_OR_JOINT
                               : Codes::INVALID_ROBOT_STATE;
      res.message = e.what();
    } catch (const armada::Error& e) {  // Scene::check_config: length, NaN, limits
      res.error_code.val = Codes::INVALID_ROBOT_STATE;
      res.message = e.what();
    } catch (const std::exception& e) {
      res.error_code.val = Codes::FAILURE;
      res.message = std::string("check_state: internal error: ") + e.what();
      ROS_ERROR_STREAM("armada_planner: " << res.message);
    } catch (...) {
      res.error_code.val = Codes::FAILURE;
      res.message = "check_state: internal error";
      ROS_ERROR_STREAM("armada_planner: " << res.message);
    }
    if (res.error_code.val != Codes::SUCCESS) {
      res.valid = false;
      res.contacts.clear();
      ROS_DEBUG_STREAM("armada_planner: rejected check_state request: " << res.message);
    }
    return true;  // the answer is in error_code; a false return would hide the message
  }

  armada::SimdChecker checker_;
  tf2_ros::StaticTransformBroadcaster tf_;
  ros::ServiceServer check_state_;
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

  std::unique_ptr<armada_ros::PlannerNode> node;
  try {
    armada::Scene scene = armada::load_scene(scene_arg);
    const std::string summary =
        armada_ros::scene_summary(scene, armada::resolve_scene_path(scene_arg));
    node = std::make_unique<armada_ros::PlannerNode>(private_nh, std::move(scene));
    ROS_INFO_STREAM(summary << "; serving " << private_nh.resolveName("check_state"));
  } catch (const std::exception& e) {
    ROS_FATAL("armada_planner: cannot load scene '%s': %s", scene_arg.c_str(), e.what());
    return 1;
  }

  ros::spin();
  return 0;
}
