#pragma once
// FK_CC_Multi: forward kinematics and collision checking for N arms over a batch of composite
// configurations, one configuration per SIMD lane (lanes()), struct-of-arrays.
#include <memory>

#include "armada/collision/checker.hpp"

namespace armada {
namespace collision {
class SimdKernel;
}

class SimdChecker final : public CollisionChecker {
 public:
  explicit SimdChecker(Scene scene);
  ~SimdChecker() override;
  const char* backend_name() const override { return "simd"; }
  using CollisionChecker::valid;

  bool valid(const double* q) override;
  bool valid_batch(const double* qs, std::size_t count) override;
  bool robot_valid(int robot, const double* q) override;
  bool robot_valid_batch(int robot, const double* qs, std::size_t count) override;
  std::vector<char> colliding_pairs(const double* qs, std::size_t count,
                                    const std::vector<RobotPair>& pairs) override;
  bool robot_valid_against(int robot, const double* qs, std::size_t count, const double* others,
                           bool with_self_and_env) override;
  // The larger group in lanes, the other's states one at a time broadcast across them: the FK
  // of each state is computed once.
  bool groups_collide(int a, const double* qa, std::size_t na, int b, const double* qb,
                      std::size_t nb) override;
  std::vector<Contact> contacts(const double* q, bool all) override;

  // The kernels' instruction set, chosen once per process: "avx512" (16 lanes) where the CPU
  // runs it, else "avx2" (8 lanes); the environment variable ARMADA_SIMD=avx2|avx512 forces
  // one (an Error if the CPU cannot). Motions are raked over lanes() states at a time.
  const char* isa() const { return isa_; }
  int lanes() const;

  // The kernel's sphere centres (x, y, z, radius) of one robot in the world frame, in model
  // link order, for configuration q of that robot: lets tests hold the vectorized FK against an
  // independent reference. Attachment spheres are not included.
  std::vector<Eigen::Vector4d> robot_spheres(int robot, const double* q);

  // Attached objects: robot spheres (own links and other robots') are tested against the
  // attachment's exact shape, and so are obstacles and other attachments, shape to shape
  // (collision/convex.hpp). That last test is conservative: it reports contact when the shapes
  // overlap or come within kConvexSlack (metres), and otherwise only for the rare pair its
  // search leaves undecided at its iteration cap (README: the measured rate).
  static constexpr double kConvexSlack = 5e-5;
  // The attachment's sphere cover, which contains the shape: its spheres give the part's
  // bounding sphere (and the reference checker's culling). Returns the cover's spheres (centre
  // in the shape frame, radius) and its excess, the largest distance from a cover point to the
  // exact shape.
  struct Cover {
    std::vector<Eigen::Vector4d> spheres;
    double excess = 0;
  };
  // Throws armada::Error (source "attachment") when the cover would need more than
  // kMaxCoverSpheres spheres; cover_size() says how many, without building anything.
  static Cover cover_shape(const Shape& shape);
  static constexpr std::size_t kMaxCoverSpheres = 4096;
  static double cover_size(const Shape& shape);  // a double: extreme shapes overflow integers

 protected:
  bool discrete_motion_valid(const double* a, const double* b) override;
  bool discrete_robot_motion_valid(int robot, const double* a, const double* b) override;
  void inflate(const BodyMargins* margins) override;
  int sweep_batch() const override { return lanes(); }
  int sweep_rake_lanes() const override { return lanes(); }

 private:
  std::unique_ptr<collision::SimdKernel> kernel_;
  const char* isa_ = "avx2";
};

}  // namespace armada
