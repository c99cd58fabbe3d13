#pragma once
// A workcell: robots with their base poses, obstacles, attached objects and the collision
// filters (which pairs are checked). Every change goes through this class, which validates it
// and bumps a version counter; checkers compare versions to refresh only their stale caches.
#include <cstdint>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "armada/common/pose.hpp"
#include "armada/model/robot_model.hpp"

namespace armada {

// Every position (bases, obstacles, attachment offsets) and every size within this many metres:
// the checkers place spheres in float32, whose resolution at 1e8 m is metres, and no workcell
// is larger. Refused beyond it, in scene files and every change alike.
constexpr double kWorkspaceBound = 1e4;
// Obstacle and attachment names: at most this many characters, no '/', not starting with
// "attachment:", and not a robot's name, so that every name in a contact or a filter means one
// thing.
constexpr std::size_t kMaxNameLength = 256;

enum class ShapeType { kSphere, kBox, kCylinder, kCapsule };
const char* shape_name(ShapeType t);

struct Shape {
  ShapeType type = ShapeType::kSphere;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box: full extents
  double radius = 0;                               // sphere, cylinder, capsule
  double length = 0;  // cylinder: height; capsule: between the cap centres; along local z
};

struct Obstacle {
  std::string name;
  Shape shape;
  Pose pose = Pose::Identity();  // world frame
};

struct Attachment {
  std::string name;
  int robot = 0;
  std::string link;
  Shape shape;
  Pose pose = Pose::Identity();  // in the link's frame
  // Links of its own robot it may touch. The link it hangs on is always allowed.
  std::vector<std::string> allowed_contacts;
};

// One difference from the default collision filters (the SRDF's self pairs; every robot pair
// and every robot-obstacle pair checked), named as set_collision_pair names parts: "robot",
// "robot/link" or an obstacle. Applying a scene's list to the same scene as loaded restores its
// filters.
struct FilterOverride {
  std::string first, second;
  bool enabled = false;
};

struct SceneRobot {
  std::string name;
  std::shared_ptr<const RobotModel> model;
  Pose base = Pose::Identity();
  int offset = 0;  // first index of this robot's joints in a composite configuration
};

// Counters only grow, and changes draw them from one process-wide sequence, so two scenes that
// diverged from a common copy never show the same counter for different contents. `lineage`
// names the construction a scene (or its copy) comes from: a checker whose scene is replaced by
// another construction rebuilds everything.
struct SceneVersions {
  std::uint64_t lineage = 0;
  std::uint64_t obstacles = 0, attachments = 0, filters = 0;
  std::vector<std::uint64_t> bases;  // one per robot
};

class Scene {
 public:
  Scene() = default;
  Scene(std::string name, std::vector<SceneRobot> robots, std::vector<Obstacle> obstacles,
        std::vector<Attachment> attachments);  // validates

  const std::string& name() const { return name_; }
  const std::vector<SceneRobot>& robots() const { return robots_; }
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }
  const std::vector<Attachment>& attachments() const { return attachments_; }
  const SceneVersions& versions() const { return versions_; }
  int robot_count() const { return static_cast<int>(robots_.size()); }
  int dof() const { return dof_; }                      // composite
  int robot_index(const std::string& name) const;       // -1 if unknown
  int obstacle_index(const std::string& name) const;    // -1 if unknown
  int attachment_index(const std::string& name) const;  // -1 if unknown

  // Changes. Each throws armada::Error (source "scene") on bad input and leaves the scene as it
  // was.
  void set_base(int robot, const Pose& base);
  void add_obstacle(const Obstacle& obstacle);
  void move_obstacle(const std::string& name, const Pose& pose);
  void remove_obstacle(const std::string& name);
  void attach(const Attachment& attachment);
  void detach(const std::string& name);
  void set_allowed_contact(const std::string& attachment, const std::string& link, bool allowed);
  // Any link pair: the same robot (self-collision) or two robots.
  void set_link_pair_enabled(int robot_a, const std::string& link_a, int robot_b,
                             const std::string& link_b, bool enabled);
  void set_robot_pair_enabled(int robot_a, int robot_b, bool enabled);
  void set_robot_obstacle_enabled(int robot, const std::string& obstacle, bool enabled);

  // Padding (metres, default 0, as MoveIt's link padding): a safety margin by which every
  // robot body (link spheres and held objects) grows against obstacles and other robots. A
  // robot's own links and what it holds are checked against each other unpadded, as MoveIt
  // checks self-collision, since their geometry relative to each other is known exactly.
  static constexpr double kMaxPadding = 0.5;
  double padding() const { return padding_; }
  void set_padding(double metres);  // [0, kMaxPadding]; throws Error otherwise

  // Filters as the checkers read them.
  bool robot_pair_enabled(int a, int b) const;
  bool link_pair_enabled(int robot_a, int link_a, int robot_b, int link_b) const;
  bool robot_obstacle_enabled(int robot, int obstacle) const;
  bool attachment_may_touch(int attachment, int link) const;  // own-robot link allowed?
  std::vector<FilterOverride> filter_overrides() const;       // robot, link, then obstacle pairs

  // Continuous joints accept values within this many radians of 0 (a thousand turns).
  static constexpr double kMaxContinuousTurn = 2000 * M_PI;
  // Validation helpers shared by loaders and services.
  void check_config(const double* q, int size, const std::string& source) const;

 private:
  struct LinkPair {
    int ra, la, rb, lb;
    bool operator==(const LinkPair& o) const {
      return ra == o.ra && la == o.la && rb == o.rb && lb == o.lb;
    }
  };
  static LinkPair normalized(int ra, int la, int rb, int lb);
  void validate_shape(const Shape& s, const std::string& field) const;
  void validate_pose(const Pose& p, const std::string& field) const;
  void validate_name(const std::string& name, const char* what) const;
  void validate_attachment(const Attachment& a) const;
  int require_link(int robot, const std::string& link, const std::string& field) const;

  std::string name_;
  std::vector<SceneRobot> robots_;
  std::vector<Obstacle> obstacles_;
  std::vector<Attachment> attachments_;
  int dof_ = 0;
  // Overrides of the SRDF / default filters: pairs listed here are flipped from the default.
  std::vector<LinkPair> link_pair_overrides_;
  std::vector<char> robot_pair_disabled_;  // robot_count^2
  std::vector<std::pair<int, std::string>> robot_obstacle_disabled_;
  double padding_ = 0;
  SceneVersions versions_;
};

}  // namespace armada
