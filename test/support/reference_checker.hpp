#pragma once
// An independent, scalar, double-precision collision checker for tests: the yardstick the SIMD
// checker (and the FCL baseline) are held against.
//
// Independent of the code under test where it matters: forward kinematics is done straight from
// the URDF with urdfdom (joint origin * rotation about the joint axis, fixed joints included),
// not through RobotModel's folded steps, and every sphere-versus-primitive test is an exact
// signed distance in double. What it shares with the others is the specification: the Scene's
// filters, motion_state_count / rake_order for edges, and RobotModel's joint and link order (to
// index configurations and to list spheres in the same order). An attachment's cover
// (SimdChecker::cover_shape) only gives its bounding sphere for culling.
//
// Semantics (touching counts as collision, i.e. a pair collides when its signed distance <= 0):
//   self      link-link pairs of one robot with Scene::link_pair_enabled; an attachment against
//             its own robot's links unless Scene::attachment_may_touch; two attachments of the
//             same robot.
//   env       robot link spheres and attachments against every obstacle with
//             Scene::robot_obstacle_enabled.
//   robot     two robots with Scene::robot_pair_enabled: link-link pairs with
//             Scene::link_pair_enabled, attachments against the other's links and attachments.
// Attachments are their exact shapes throughout: against link spheres by exact point distance,
// against obstacles and other attachments by FCL's GJK/EPA signed distance in double. The SIMD
// checker may report contact up to SimdChecker::kConvexSlack early on those last two kinds.
#include <Eigen/Core>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "armada/collision/checker.hpp"

namespace armada::test {

class ReferenceChecker final : public CollisionChecker {
 public:
  explicit ReferenceChecker(Scene scene);
  ~ReferenceChecker() override;
  const char* backend_name() const override { return "reference"; }

  bool valid(const double* q) override;
  bool valid_batch(const double* qs, std::size_t count) override;
  bool robot_valid(int robot, const double* q) override;
  bool robot_valid_batch(int robot, const double* qs, std::size_t count) override;
  std::vector<char> colliding_pairs(const double* qs, std::size_t count,
                                    const std::vector<RobotPair>& pairs) override;
  bool robot_valid_against(int robot, const double* qs, std::size_t count, const double* others,
                           bool with_self_and_env) override;
  bool groups_collide(int a, const double* qa, std::size_t na, int b, const double* qb,
                      std::size_t nb) override;
  std::vector<Contact> contacts(const double* q, bool all) override;
  using CollisionChecker::valid;

  // Minimum signed distance over every pair the full check (a) tests: negative = penetration,
  // <= 0 = collision. +infinity when there is no pair at all.
  double signed_clearance(const double* q);
  // The same over a chosen subset: self and environment of the robots in `self_env` (robot
  // configurations taken from the composite q) and the robot-robot pairs in `pairs` (skipped
  // when the scene disables them).
  double query_clearance(const double* q, const std::vector<int>& self_env,
                         const std::vector<RobotPair>& pairs);
  // Every pair the full check tests whose signed distance is <= margin, with that distance
  // (contacts(q, true) is near_contacts(q, 0) without the distances).
  struct ContactDistance {
    Contact contact;
    double distance = 0;
  };
  std::vector<ContactDistance> near_contacts(const double* q, double margin);
  // (b) in clearance form: one robot (robot configuration q) against itself and the environment.
  double robot_signed_clearance(int robot, const double* q);

  // World-frame sphere centres and radii of one robot (robot configuration q), in RobotModel
  // link order and, within a link, URDF collision order. Attachments not included.
  std::vector<Eigen::Vector4d> robot_spheres(int robot, const double* q);
  // World poses of every link of one robot, indexed like RobotModel::links.
  std::vector<Pose> link_poses(int robot, const double* q);

  // The interpolated states the discrete motion check visits, in checking order (start
  // excluded).
  std::vector<std::vector<double>> motion_states(const double* a, const double* b) const;

 protected:
  bool discrete_motion_valid(const double* a, const double* b) override;
  bool discrete_robot_motion_valid(int robot, const double* a, const double* b) override;
  // Inflation here is exact: a pair's signed distance less its two margins (the backends grow
  // attached boxes and cylinders, which contains that).
  void inflate(const BodyMargins* margins) override;
  int sweep_batch() const override { return 1; }
  int sweep_rake_lanes() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace armada::test
