#include "armada/model/robot_model.hpp"

#include <algorithm>

namespace armada {

int RobotModel::link_index(const std::string& link) const {
  for (size_t i = 0; i < links.size(); ++i)
    if (links[i].name == link) return static_cast<int>(i);
  return -1;
}

size_t RobotModel::sphere_count() const {
  size_t n = 0;
  for (const auto& l : links) n += l.spheres.size();
  return n;
}

bool RobotModel::has_mimic_joints() const {
  for (const auto& s : steps)
    if (s.mimic) return true;
  return false;
}

std::pair<double, double> RobotModel::step_range(int s) const {
  const FkStep& st = steps[s];
  const JointInfo& j = joints[st.joint];
  const double a = st.multiplier * j.lower + st.offset, b = st.multiplier * j.upper + st.offset;
  return {std::min(a, b), std::max(a, b)};
}

std::vector<Pose> RobotModel::frame_poses(const double* q) const {
  std::vector<Pose> frames(steps.size() + 1, Pose::Identity());
  for (size_t j = 0; j < steps.size(); ++j) {
    Pose motion = Pose::Identity();
    const double v = steps[j].value(q);
    if (steps[j].type == JointType::kRevolute)
      motion.linear() = Eigen::AngleAxisd(v, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    else
      motion.translation() = Eigen::Vector3d(0, 0, v);
    frames[j + 1] = frames[steps[j].parent_frame] * steps[j].fixed * motion;
  }
  return frames;
}

std::vector<Pose> RobotModel::link_poses(const double* q) const {
  const auto frames = frame_poses(q);
  std::vector<Pose> out;
  out.reserve(links.size());
  for (const auto& l : links) out.push_back(frames[l.frame] * l.frame_to_link);
  return out;
}

}  // namespace armada
