#include "armada/planning/pose_goal.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "armada/common/error.hpp"

namespace armada {
namespace {

std::string figure(const char* format, double v) {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

}  // namespace

PoseGoal solve_pose_goal(CollisionChecker& checker, const PoseTarget& target,
                         const std::vector<double>& around, IkOptions options,
                         const std::string& field) {
  const Scene& scene = checker.scene();
  if (target.robot < 0 || target.robot >= scene.robot_count())
    throw Error(field, "robot", "index " + std::to_string(target.robot) + " out of range");
  const SceneRobot& robot = scene.robots()[target.robot];
  const RobotModel& model = *robot.model;
  const int link = model.link_index(target.link);
  if (link < 0)
    throw Error(field, "link", "robot '" + robot.name + "' has no link '" + target.link + "'");
  if (model.links[link].frame == 0)
    throw Error(field, "link", "no joint of '" + robot.name + "' moves '" + target.link + "'");
  if (static_cast<int>(around.size()) != scene.dof())
    throw Error(field, "state", "expected " + std::to_string(scene.dof()) + " joint values");
  if (!target.pose.matrix().allFinite() ||
      target.pose.translation().cwiseAbs().maxCoeff() > kWorkspaceBound)
    throw Error(field, "pose", "must be finite and within 1e4 m");
  if (!(target.position_tolerance > 0) || !(target.position_tolerance <= 1) ||
      !(target.orientation_tolerance > 0) || std::isnan(target.orientation_tolerance))
    throw Error(field, "tolerance",
                "position tolerance in (0, 1] m and orientation tolerance > 0 rad");
  options.position_tolerance = target.position_tolerance;
  options.orientation_tolerance = target.orientation_tolerance;

  PoseGoal out;
  out.state = around;
  const Pose in_base = robot.base.inverse() * target.pose;
  const double distance = in_base.translation().norm();
  const double reach = reach_bound(model, link);
  if (distance > reach + target.position_tolerance) {
    out.message = field + ": out of reach: " + figure("%.3g", distance) + " m from " + robot.name +
                  "'s base, and " + target.link + " reaches at most " + figure("%.3g", reach) +
                  " m";
    return out;
  }
  double* joints = out.state.data() + robot.offset;
  std::vector<Contact> first_contact;
  const auto collision_free = [&](const double* q) {
    std::copy(q, q + model.dof(), joints);
    if (checker.valid(out.state.data())) return true;
    if (first_contact.empty()) first_contact = checker.contacts(out.state.data(), false);
    return false;
  };
  const IkSolution ik =
      solve_ik(model, link, in_base, around.data() + robot.offset, options, collision_free);
  out.attempts = ik.attempts;
  out.position_error = ik.position_error;
  out.orientation_error = ik.orientation_error;
  if (ik.found) {
    std::copy(ik.joints.begin(), ik.joints.end(), joints);
    out.found = true;
    out.message = "solved in " + std::to_string(ik.attempts) + " attempt(s)";
    return out;
  }
  std::copy(around.begin() + robot.offset, around.begin() + robot.offset + model.dof(), joints);
  if (ik.rejected > 0) {
    out.message = field + ": " + std::to_string(ik.rejected) + " IK solution(s) for " + robot.name +
                  "/" + target.link + ", all in collision";
    if (!first_contact.empty())
      out.message += std::string(" (first: ") + contact_kind_name(first_contact[0].kind) + " " +
                     first_contact[0].first + " - " + first_contact[0].second + ")";
  } else {
    out.message = field + ": no IK solution for " + robot.name + "/" + target.link + " within " +
                  figure("%g", target.position_tolerance) + " m and " +
                  figure("%g", target.orientation_tolerance) + " rad after " +
                  std::to_string(ik.attempts) +
                  " attempts (closest: " + figure("%.3g", ik.position_error) + " m, " +
                  figure("%.3g", ik.orientation_error) + " rad)";
  }
  return out;
}

PoseGoal solve_pose_goals(CollisionChecker& checker, const std::vector<PoseTarget>& targets,
                          const std::vector<double>& goal, const IkOptions& options,
                          const std::string& field) {
  PoseGoal out;
  out.found = true;
  out.state = goal;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const std::string name = field + "[" + std::to_string(i) + "]";
    for (std::size_t k = 0; k < i; ++k)
      if (targets[k].robot == targets[i].robot)
        throw Error(name, "robot", "a second pose goal for the same robot");
    PoseGoal one = solve_pose_goal(checker, targets[i], out.state, options, name);
    out.attempts += one.attempts;
    if (!one.found) {
      one.state = goal;
      return one;
    }
    out.state = one.state;
    out.position_error = std::max(out.position_error, one.position_error);
    out.orientation_error = std::max(out.orientation_error, one.orientation_error);
  }
  out.message = "solved " + std::to_string(targets.size()) + " pose goal(s)";
  return out;
}

}  // namespace armada
