#pragma once
// The pose messages clients gave, as they were applied. The scene stores a pose as a rotation
// matrix; turning it back into a quaternion drifts by a few ulps and may flip its sign, so a
// client that reads a pose with get_scene and sends it back would move the object. get_scene
// reports the message a pose came from for as long as the stored pose is the one it produced,
// and a message equal to the one reported leaves the stored pose exactly as it is.
#include <geometry_msgs/Pose.h>

#include <map>
#include <mutex>
#include <string>

#include "armada/common/pose.hpp"

namespace armada_ros {

class GivenPoses {
 public:
  // What get_scene says for `key` ("base:NAME", "obstacle:NAME", "attachment:NAME") stored at
  // `stored`.
  geometry_msgs::Pose report(const std::string& key, const armada::Pose& stored) const;
  // True if `msg` is what report() says for `stored`: applying it must change nothing.
  bool reports(const std::string& key, const armada::Pose& stored,
               const geometry_msgs::Pose& msg) const;
  // After `msg` (as_applied) was stored as `pose`.
  void remember(const std::string& key, const geometry_msgs::Pose& msg, const armada::Pose& pose);
  void forget(const std::string& key);

 private:
  struct Given {
    geometry_msgs::Pose msg;
    armada::Pose pose;
  };
  mutable std::mutex mutex_;
  std::map<std::string, Given> given_;
};

}  // namespace armada_ros
