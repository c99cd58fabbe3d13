#pragma once
// A robot arm as the checker sees it: movable joints in configuration order, each link's
// collision spheres, and the link pairs that self-collision must check. Loaded at run time from
// a URDF whose <collision> elements are spheres and an SRDF with disable_collisions pairs.
#include <cmath>
#include <memory>
#include <string>
#include <utility>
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

// `to` moved by whole turns on its continuous joints to lie within half a turn of `from`, so
// that the straight line from `from` takes the shortest way round (other joints: `to` as is).
// Any value and that value +- 2 pi are the same pose, so `out` is the pose `to` names.
inline void unwrap_toward(const std::vector<JointInfo>& joints, const double* from,
                          const double* to, double* out) {
  for (std::size_t j = 0; j < joints.size(); ++j)
    out[j] = joints[j].continuous ? from[j] + joint_difference(joints[j], from[j], to[j]) : to[j];
}

// The same for the n joints from `joints`, telling the whole turns apart: out[j] is to[j] moved by
// turns[j] (whole turns on continuous joints, exactly 0 where the short way is the direct one,
// so that `out` then equals `to` bit for bit). False when no joint turned.
inline bool turns_toward(const JointInfo* joints, int n, const double* from, const double* to,
                         double* out, double* turns) {
  bool turned = false;
  for (int j = 0; j < n; ++j) {
    out[j] = joints[j].continuous ? from[j] + joint_difference(joints[j], from[j], to[j]) : to[j];
    turns[j] = out[j] - to[j];
    if (std::abs(turns[j]) < M_PI) {  // less than half a turn apart: rounding, not a turn
      out[j] = to[j];
      turns[j] = 0;
    }
    turned |= turns[j] != 0;
  }
  return turned;
}

// The L1 distance the shortest way round.
inline double wrapped_l1_distance(const std::vector<JointInfo>& joints, const double* a,
                                  const double* b) {
  double d = 0;
  for (std::size_t j = 0; j < joints.size(); ++j) d += std::abs(joint_difference(joints[j], a[j], b[j]));
  return d;
}

// Joint acceleration where a robot's config gives none (rad/s^2, m/s^2 for prismatic joints):
// slow enough for any industrial arm's drives, so a missing file errs on the safe side.
constexpr double kDefaultMaxAcceleration = 2.0;

// Forward kinematics runs over "frames": frame 0 is the robot base, frame s+1 moves with step
// s, one step per moving URDF joint. Each joint's axis is rotated onto the frame's z axis at
// load time, so every step is
//   frame[s+1] = frame[parent] * fixed * Rz(v_s)    (revolute)
//   frame[s+1] = frame[parent] * fixed * Tz(v_s)    (prismatic)
// with v_s = multiplier * q[joint] + offset, and fixed joints disappear into the constant
// transforms. A step of its own joint has multiplier 1 and offset 0; a URDF <mimic> joint (a
// gripper's second finger) is a step driven by its master's configuration variable, so it is
// not a degree of freedom: planning it on its own would plan motions the robot cannot make.
struct FkStep {
  int parent_frame = 0;
  Pose fixed = Pose::Identity();
  JointType type = JointType::kRevolute;
  int joint = 0;  // the configuration variable (index in RobotModel::joints) that drives it
  double multiplier = 1, offset = 0;
  bool mimic = false;  // a URDF <mimic> joint, following `joint`
  std::string name;    // the URDF joint
  double value(const double* q) const { return multiplier * q[joint] + offset; }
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
  // File the links' mesh names resolve from: the source, or for a model spherized on load the
  // vendor's URDF (model_cache.hpp).
  std::string mesh_source;
  std::vector<JointInfo> joints;  // the degrees of freedom, in configuration order
  // One per moving URDF joint in tree order, each naming the joint that drives it (FkStep).
  // Without mimic joints, step j is joint j's own.
  std::vector<FkStep> steps;
  std::vector<LinkInfo> links;
  // Pairs of sphere-carrying links checked for self-collision (SRDF-disabled pairs removed).
  std::vector<std::pair<int, int>> self_pairs;

  int dof() const { return static_cast<int>(joints.size()); }
  bool has_mimic_joints() const;
  // The range step s's value covers over its joint's limits (for bounds on prismatic travel).
  std::pair<double, double> step_range(int s) const;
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
