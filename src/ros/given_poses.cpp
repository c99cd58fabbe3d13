#include "given_poses.hpp"

#include "scene_conversions.hpp"

namespace armada_ros {
namespace {

bool same(const geometry_msgs::Pose& a, const geometry_msgs::Pose& b) {
  return a.position.x == b.position.x && a.position.y == b.position.y &&
         a.position.z == b.position.z && a.orientation.x == b.orientation.x &&
         a.orientation.y == b.orientation.y && a.orientation.z == b.orientation.z &&
         a.orientation.w == b.orientation.w;
}

}  // namespace

geometry_msgs::Pose GivenPoses::report(const std::string& key, const armada::Pose& stored) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = given_.find(key);
  // Only while the stored pose is still the one the message produced, bit for bit.
  if (it != given_.end() && it->second.pose.matrix() == stored.matrix()) return it->second.msg;
  return to_msg(stored);
}

bool GivenPoses::reports(const std::string& key, const armada::Pose& stored,
                         const geometry_msgs::Pose& msg) const {
  return same(report(key, stored), msg);
}

void GivenPoses::remember(const std::string& key, const geometry_msgs::Pose& msg,
                          const armada::Pose& pose) {
  std::lock_guard<std::mutex> lock(mutex_);
  given_[key] = Given{msg, pose};
}

void GivenPoses::forget(const std::string& key) {
  std::lock_guard<std::mutex> lock(mutex_);
  given_.erase(key);
}

}  // namespace armada_ros
