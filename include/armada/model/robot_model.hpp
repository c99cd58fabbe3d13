#pragma once
// A robot arm as the checker sees it: movable joints in configuration order, each link's
// collision spheres, and the link pairs that self-collision must check. Loaded at run time from
// a URDF whose <collision> elements are spheres and an SRDF with disable_collisions pairs.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "armada/common/pose.hpp"

namespace armada {

enum class JointType { kRevolute, kPrismatic };

struct JointInfo {
  std::string name;
  JointType type = JointType::kRevolute;
  double lower = 0, upper = 0;  // position limits (rad or m); continuous: -pi, pi for sampling
  // A URDF continuous joint: no limits; every value and that value +- 2 pi are the same pose,
  // and motions take the shortest way round (joint_difference).
  bool continuous = false;
  double max_velocity = 0;  // URDF <limit velocity>; 0: none given
  // From joint_limits.yaml beside the URDF (MoveIt's format), else kDefaultMaxAcceleration.
  double max_acceleration = 0;
};

// How far `to` lies from `from` along the joint: to - from, or for a continuous joint the same
// wrapped into [-pi, pi] (the shortest way round).
inline double joint_difference(const JointInfo& joint, double from, double to) {
  return joint.continuous ? std::remainder(to - from, 2 * M_PI) : to - from;
}

// Joint acceleration where a robot's config gives none (rad/s^2, m/s^2 for prismatic joints):
// slow enough for any industrial arm's drives, so a missing file errs on the safe side.
constexpr double kDefaultMaxAcceleration = 2.0;

// Forward kinematics runs over "frames": frame 0 is the robot base, frame j+1 moves with joint j.
// Each joint's axis is rotated onto the frame's z axis at load time, so every step is
//   frame[j+1] = frame[parent] * fixed * Rz(q_j)    (revolute)
//   frame[j+1] = frame[parent] * fixed * Tz(q_j)    (prismatic)
// and fixed joints disappear into the constant transforms.
struct FkStep {
  int parent_frame = 0;
  Pose fixed = Pose::Identity();
  JointType type = JointType::kRevolute;
};

struct Sphere {
  Eigen::Vector3d center;  // in the link's FK frame
  double radius = 0;
};

struct LinkInfo {
  std::string name;
  int frame = 0;                          // FK frame the link moves with
  Pose frame_to_link = Pose::Identity();  // the link's URDF origin in that frame
  std::vector<Sphere> spheres;            // collision spheres, centres in the FK frame
  std::string mesh;  // display mesh (URDF visual or collision mesh), may be empty
  Pose mesh_origin = Pose::Identity();  // the visual's <origin>, in the link's frame
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();
};

class RobotModel {
 public:
  std::string name;
  std::string source;  // file the model came from, for messages
  std::vector<JointInfo> joints;
  std::vector<FkStep> steps;  // one per joint, same order
  std::vector<LinkInfo> links;
  // Pairs of sphere-carrying links checked for self-collision (SRDF-disabled pairs removed).
  std::vector<std::pair<int, int>> self_pairs;

  int dof() const { return static_cast<int>(joints.size()); }
  int link_index(const std::string& link) const;  // -1 if unknown
  size_t sphere_count() const;
  // Double-precision FK of every link origin in the base frame (display, attachments, tests).
  std::vector<Pose> link_poses(const double* q) const;
  std::vector<Pose> frame_poses(const double* q) const;
};

// Throws armada::Error naming the file and the element on any malformed input. An optional
// joint_limits.yaml in the URDF's folder sets joints' max_acceleration (and may lower
// max_velocity), in MoveIt's joint_limits.yaml schema. An empty srdf_path checks every pair
// (what the SRDF generator starts from).
std::shared_ptr<const RobotModel> load_robot_model(const std::string& urdf_path,
                                                   const std::string& srdf_path);

}  // namespace armada
