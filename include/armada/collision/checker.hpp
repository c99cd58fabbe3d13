#pragma once
// The collision-checking interface every planner layer talks to. Two implementations: the SIMD
// checker (armada/collision/simd_checker.hpp) and the FCL baseline (armada/baseline/), so the same
// planner code runs on either and benchmarks compare like with like.
//
// Configurations are flat arrays of doubles: a composite configuration holds every robot's
// joints in scene order (robot r at scene.robots()[r].offset); a robot configuration holds one
// robot's joints. Batches are row-major arrays of `count` such configurations.
//
// Scene changes go through scene(): the checker sees the version counters move and refreshes
// only the caches that depend on what changed.
#include <cstddef>
#include <string>
#include <vector>

#include "armada/scene/scene.hpp"

namespace armada {

enum class ContactKind { kSelf, kEnvironment, kRobot };
const char* contact_kind_name(ContactKind k);  // "self", "env", "robot"

// One colliding pair. Parts are named "robot/link", "attachment:NAME" or the obstacle's name.
struct Contact {
  ContactKind kind;
  std::string first, second;
};

struct RobotPair {
  int a = 0, b = 0;
};

class CollisionChecker {
 public:
  explicit CollisionChecker(Scene scene) : scene_(std::move(scene)) {}
  virtual ~CollisionChecker() = default;
  CollisionChecker(const CollisionChecker&) = delete;
  CollisionChecker& operator=(const CollisionChecker&) = delete;

  // Which implementation this is ("simd", "fcl", ...): for messages and cache file names.
  virtual const char* backend_name() const = 0;

  Scene& scene() { return scene_; }
  const Scene& scene() const { return scene_; }

  // Motion validation resolution: the largest L1 joint distance per robot between consecutive
  // checked states of an edge.
  double resolution() const { return resolution_; }
  void set_resolution(double r) { resolution_ = r; }

  // Batch queries are true only when every configuration is; they stop at the first failure.
  // Filters: a disabled robot-obstacle pair also exempts that robot's attachments; attachments on
  // one robot are always checked against each other.
  // (a) Full check (self, environment, robot-robot, attachments) of composite configurations.
  virtual bool valid(const double* q) = 0;
  virtual bool valid_batch(const double* qs, std::size_t count) = 0;
  // Every interpolated state from a (exclusive; assumed already valid) to b (inclusive).
  virtual bool motion_valid(const double* a, const double* b) = 0;

  // (b) One robot alone against itself and the environment (roadmap construction).
  virtual bool robot_valid(int robot, const double* q) = 0;
  virtual bool robot_valid_batch(int robot, const double* qs, std::size_t count) = 0;
  virtual bool robot_motion_valid(int robot, const double* a, const double* b) = 0;

  // (c) Robot-robot only, for chosen pairs: result[c * pairs.size() + p] is 1 when pair p
  // collides in composite configuration c.
  virtual std::vector<char> colliding_pairs(const double* qs, std::size_t count,
                                            const std::vector<RobotPair>& pairs) = 0;

  // (d) One robot's configurations against the other robots frozen at `others` (a composite
  // configuration; the moving robot's entries in it are ignored). Robot-robot only unless
  // `with_self_and_env`.
  virtual bool robot_valid_against(int robot, const double* qs, std::size_t count,
                                   const double* others, bool with_self_and_env) = 0;

  // What collides in one composite configuration: the first contact found, or all of them.
  virtual std::vector<Contact> contacts(const double* q, bool all) = 0;

  // Convenience overloads.
  bool valid(const std::vector<double>& q) { return valid(q.data()); }
  bool motion_valid(const std::vector<double>& a, const std::vector<double>& b) {
    return motion_valid(a.data(), b.data());
  }

 private:
  Scene scene_;
  double resolution_ = 0.1;
};

}  // namespace armada
