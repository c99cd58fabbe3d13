#pragma once
// The scene services: add / move / remove obstacles, set a base, attach / detach objects, allow
// contacts, enable / disable collision pairs, get the scene. Every change goes through
// SharedScene::modify, so a refused one leaves the scene as it was.
#include <armada/AddObstacle.h>
#include <armada/AllowContacts.h>
#include <armada/AttachObject.h>
#include <armada/DetachObject.h>
#include <armada/GetScene.h>
#include <armada/MoveObstacle.h>
#include <armada/RemoveObstacle.h>
#include <armada/SetBase.h>
#include <armada/SetCollisionPair.h>
#include <ros/ros.h>

#include <functional>
#include <string>
#include <vector>

#include "given_poses.hpp"
#include "shared_scene.hpp"

namespace armada_ros {

class SceneServices {
 public:
  // `changed` runs (on the service thread) after every change that was applied.
  SceneServices(ros::NodeHandle& nh, SharedScene& scene, std::vector<std::string> pose_names,
                std::function<void()> changed);

 private:
  // Applies `change` and fills the response's error_code and message.
  template <class Response>
  bool apply(const char* service, Response& res,
             const std::function<std::string(armada::Scene&)>& change);

  bool add_obstacle(armada::AddObstacle::Request& req, armada::AddObstacle::Response& res);
  bool move_obstacle(armada::MoveObstacle::Request& req, armada::MoveObstacle::Response& res);
  bool remove_obstacle(armada::RemoveObstacle::Request& req, armada::RemoveObstacle::Response& res);
  bool set_base(armada::SetBase::Request& req, armada::SetBase::Response& res);
  bool attach_object(armada::AttachObject::Request& req, armada::AttachObject::Response& res);
  bool detach_object(armada::DetachObject::Request& req, armada::DetachObject::Response& res);
  bool allow_contacts(armada::AllowContacts::Request& req, armada::AllowContacts::Response& res);
  bool set_collision_pair(armada::SetCollisionPair::Request& req,
                          armada::SetCollisionPair::Response& res);
  bool get_scene(armada::GetScene::Request& req, armada::GetScene::Response& res);

  SharedScene& scene_;
  std::vector<std::string> pose_names_;
  std::function<void()> changed_;
  GivenPoses poses_;  // what get_scene reports for poses clients set
  std::vector<ros::ServiceServer> servers_;
};

}  // namespace armada_ros
