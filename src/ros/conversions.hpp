#pragma once
// Message <-> core conversions for the ROS layer. Conversion only: no checking beyond the shape
// of the message (lengths, names, finite numbers); joint limits are Scene::check_config's job.
#include <armada/ContactPair.h>
#include <sensor_msgs/JointState.h>

#include <string>
#include <vector>

#include "armada/collision/checker.hpp"
#include "armada/common/error.hpp"
#include "armada/scene/scene.hpp"

namespace armada_ros {

// A request whose robot state cannot be turned into a composite configuration. kind tells the
// service which error code to answer with.
class StateError : public armada::Error {
 public:
  enum class Kind {
    kBadState,    // wrong length, duplicate or missing joint, not a finite number
    kUnknownName  // a name that is not "robot/joint" of this scene
  };
  StateError(Kind kind, const std::string& source, const std::string& field,
             const std::string& message)
      : armada::Error(source, field, message), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

// JointState -> composite configuration in scene order. Two forms:
//   - name empty: position holds every joint in scene order;
//   - every joint named "robot/joint", in any order (position[i] belongs to name[i]).
// Throws StateError naming the field (e.g. "state.name[3]") on any malformed state.
// `field` is the message field the state came from, used as the prefix of error fields.
std::vector<double> to_configuration(const sensor_msgs::JointState& state,
                                     const armada::Scene& scene, const std::string& source,
                                     const std::string& field = "state");

// Joint names of a composite configuration in scene order ("robot/joint").
std::vector<std::string> joint_names(const armada::Scene& scene);

// Core contact -> armada/ContactPair message.
armada::ContactPair to_msg(const armada::Contact& contact);
std::vector<armada::ContactPair> to_msg(const std::vector<armada::Contact>& contacts);

}  // namespace armada_ros
