#include "conversions.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace armada_ros {
namespace {

std::string robot_list(const armada::Scene& scene) {
  std::string out;
  for (const auto& r : scene.robots()) out += (out.empty() ? "" : ", ") + r.name;
  return out;
}

}  // namespace

bool arm_positions(const sensor_msgs::JointState& state, const std::vector<std::string>& joints,
                   std::vector<double>& q) {
  if (state.name.size() != state.position.size()) return false;
  q.resize(joints.size());
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const auto it = std::find(state.name.begin(), state.name.end(), joints[j]);
    if (it == state.name.end()) return false;
    q[j] = state.position[it - state.name.begin()];
    if (!std::isfinite(q[j])) return false;
  }
  return true;
}

std::vector<std::string> joint_names(const armada::Scene& scene) {
  std::vector<std::string> names(static_cast<size_t>(scene.dof()));
  for (const auto& r : scene.robots())
    for (int j = 0; j < r.model->dof(); ++j)
      names[static_cast<size_t>(r.offset + j)] = r.name + "/" + r.model->joints[j].name;
  return names;
}

std::vector<double> to_configuration(const sensor_msgs::JointState& state,
                                     const armada::Scene& scene, const std::string& source,
                                     const std::string& field) {
  constexpr int kBadState = armada::ErrorCodes::INVALID_ROBOT_STATE;
  constexpr int kUnknownName = armada::ErrorCodes::INVALID_ROBOT_OR_JOINT;
  const size_t dof = static_cast<size_t>(scene.dof());
  const std::vector<std::string> names = joint_names(scene);
  const std::string position_field = field + ".position";

  auto check_finite = [&](size_t i, const std::string& joint) {
    if (!std::isfinite(state.position[i]))
      throw RequestError(kBadState, source,
                         position_field + "[" + std::to_string(i) + "] (" + joint + ")",
                         "not a finite number");
  };

  if (state.name.empty()) {
    if (state.position.size() != dof)
      throw RequestError(kBadState, source, position_field,
                         "expected " + std::to_string(dof) +
                             " positions in scene order (or every joint named robot/joint), got " +
                             std::to_string(state.position.size()));
    for (size_t i = 0; i < dof; ++i) check_finite(i, names[i]);
    return std::vector<double>(state.position.begin(), state.position.end());
  }

  if (state.position.size() != state.name.size())
    throw RequestError(kBadState, source, position_field,
                       std::to_string(state.name.size()) + " names but " +
                           std::to_string(state.position.size()) + " positions");

  std::unordered_map<std::string, size_t> index;
  for (size_t i = 0; i < dof; ++i) index.emplace(names[i], i);

  std::vector<double> q(dof, 0.0);
  std::vector<char> seen(dof, 0);
  for (size_t i = 0; i < state.name.size(); ++i) {
    const std::string& name = state.name[i];
    const std::string name_field = field + ".name[" + std::to_string(i) + "]";
    const auto slash = name.find('/');
    if (slash == std::string::npos)
      throw RequestError(
          kUnknownName, source, name_field,
          "'" + name + "' is not of the form robot/joint (robots: " + robot_list(scene) + ")");
    const std::string robot = name.substr(0, slash);
    if (scene.robot_index(robot) < 0)
      throw RequestError(
          kUnknownName, source, name_field,
          "'" + name + "': unknown robot '" + robot + "' (robots: " + robot_list(scene) + ")");
    const auto it = index.find(name);
    if (it == index.end())
      throw RequestError(kUnknownName, source, name_field,
                         "'" + name + "': robot '" + robot + "' has no movable joint '" +
                             name.substr(slash + 1) + "'");
    if (seen[it->second])
      throw RequestError(kBadState, source, name_field, "duplicate joint '" + name + "'");
    seen[it->second] = 1;
    check_finite(i, name);
    q[it->second] = state.position[i];
  }
  for (size_t k = 0; k < dof; ++k)
    if (!seen[k])
      throw RequestError(kBadState, source, field + ".name",
                         "missing joint '" + names[k] + "' (named states must list all " +
                             std::to_string(dof) + " joints)");
  return q;
}

std::vector<double> to_checked_configuration(const sensor_msgs::JointState& state,
                                             const armada::Scene& scene, const std::string& source,
                                             const std::string& field) {
  std::vector<double> q = to_configuration(state, scene, source, field);
  try {
    scene.check_config(q.data(), static_cast<int>(q.size()), field);
  } catch (const armada::Error& e) {
    throw RequestError(armada::ErrorCodes::INVALID_ROBOT_STATE, source, "", e.what());
  }
  return q;
}

armada::ContactPair to_msg(const armada::Contact& contact) {
  armada::ContactPair msg;
  msg.kind = armada::contact_kind_name(contact.kind);
  msg.first = contact.first;
  msg.second = contact.second;
  return msg;
}

std::vector<armada::ContactPair> to_msg(const std::vector<armada::Contact>& contacts) {
  std::vector<armada::ContactPair> out;
  out.reserve(contacts.size());
  for (const auto& c : contacts) out.push_back(to_msg(c));
  return out;
}

}  // namespace armada_ros
