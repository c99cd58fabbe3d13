#pragma once
// The arms' latest joint_states, one topic per arm's controller namespace (/panda0/joint_states,
// ...), for goals that start from where the arms are (Plan's start_from_current), as MoveIt
// plans from the current state.
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>

#include <mutex>
#include <string>
#include <vector>

#include "armada/scene/scene.hpp"

namespace armada_ros {

class CurrentStates {
 public:
  // `namespaces`: per robot of `scene`, in scene order (empty: "/ROBOT" for each).
  CurrentStates(ros::NodeHandle& nh, const armada::Scene& scene,
                std::vector<std::string> namespaces, double timeout);
  // The composite state; throws RequestError (INVALID_ROBOT_STATE) naming the arm whose state is
  // missing or older than the timeout.
  std::vector<double> composite(const armada::Scene& scene) const;

 private:
  struct Arm {
    std::string ns;
    std::vector<std::string> joints;
    std::vector<double> q;
    ros::WallTime stamp;  // wall time: a stopped /clock must not make old states look fresh
    bool seen = false;
  };
  void on_state(std::size_t arm, const sensor_msgs::JointState::ConstPtr& msg);

  double timeout_;
  mutable std::mutex mutex_;
  std::vector<Arm> arms_;
  std::vector<ros::Subscriber> subs_;
};

}  // namespace armada_ros
