#pragma once
// The FCL 0.7 baseline: the CollisionChecker interface implemented the way a careful MoveIt-style
// user would with FCL alone. Every robot collision sphere, obstacle and attached object is an
// fcl::CollisionObjectd of its exact FCL shape; each robot (spheres + attachments) and the
// environment get one DynamicAABBTree broadphase manager, built once and refitted per query.
// It is the yardstick for the SIMD checker's speed and the reference for its answers.
#include <memory>

#include "armada/collision/checker.hpp"

namespace armada {

class FclChecker final : public CollisionChecker {
 public:
  explicit FclChecker(Scene scene);
  const char* backend_name() const override { return "fcl"; }
  ~FclChecker() override;

  bool valid(const double* q) override;
  bool valid_batch(const double* qs, std::size_t count) override;
  bool robot_valid(int robot, const double* q) override;
  bool robot_valid_batch(int robot, const double* qs, std::size_t count) override;
  std::vector<char> colliding_pairs(const double* qs, std::size_t count,
                                    const std::vector<RobotPair>& pairs) override;
  bool robot_valid_against(int robot, const double* qs, std::size_t count, const double* others,
                           bool with_self_and_env) override;
  // Each state's FK once; every pair then places both robots' objects from those frames and
  // runs the broadphase pair test.
  bool groups_collide(int a, const double* qa, std::size_t na, int b, const double* qb,
                      std::size_t nb) override;
  std::vector<Contact> contacts(const double* q, bool all) override;

  // Smallest signed distance over every pair valid() checks, with the same filters:
  // fcl::distance for separate pairs, minus FCL's penetration depth for pairs in contact (so
  // <= 0 when valid() is false), +infinity when there is nothing to check. Slow; meant for
  // tests that bound how far from contact two checkers may disagree.
  double clearance(const double* q);
  double clearance(const std::vector<double>& q) { return clearance(q.data()); }

  // Motions visit their states one at a time, in the order a checker with `lanes` lanes rakes
  // them (default 8): set it to SimdChecker::lanes() so that both meet an edge's states in the
  // same order.
  void set_rake_lanes(int lanes);

  using CollisionChecker::valid;

 protected:
  bool discrete_motion_valid(const double* a, const double* b) override;
  bool discrete_robot_motion_valid(int robot, const double* a, const double* b) override;
  void inflate(const BodyMargins* margins) override;
  // One state at a time: a failing state is refined alone (no batch to share it with).
  int sweep_batch() const override { return 1; }
  int sweep_rake_lanes() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace armada
