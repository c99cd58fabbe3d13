#pragma once
// Internal: what SimdChecker asks of its kernels. simd_checker.cpp implements it once, compiled
// twice: for AVX2 into the core library and for AVX-512 into a plugin that simd_dispatch.cpp
// loads only on a CPU that runs it.
#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <vector>

#include "armada/collision/checker.hpp"

namespace armada::collision {

class SimdKernel {
 public:
  virtual ~SimdKernel() = default;
  virtual int lanes() const = 0;
  virtual bool valid(const double* q) = 0;
  virtual bool valid_batch(const double* qs, std::size_t count) = 0;
  virtual bool motion_valid(const double* a, const double* b, double resolution) = 0;
  // Every body inflated by its margin (nullptr: none) for the batch queries that follow; the
  // single-configuration kernels are not used meanwhile.
  virtual void inflate(const BodyMargins* margins) = 0;
  virtual bool robot_valid(int robot, const double* q) = 0;
  virtual bool robot_valid_batch(int robot, const double* qs, std::size_t count) = 0;
  virtual bool robot_motion_valid(int robot, const double* a, const double* b,
                                  double resolution) = 0;
  virtual std::vector<char> colliding_pairs(const double* qs, std::size_t count,
                                            const std::vector<RobotPair>& pairs) = 0;
  virtual bool robot_valid_against(int robot, const double* qs, std::size_t count,
                                   const double* others, bool with_self_and_env) = 0;
  virtual bool groups_collide(int a, const double* qa, std::size_t na, int b, const double* qb,
                              std::size_t nb) = 0;
  virtual std::vector<Contact> contacts(const double* q, bool all) = 0;
  virtual std::vector<Eigen::Vector4d> robot_spheres(int robot, const double* q) = 0;
};

// The sizes of the types the plugin reads from the core, as each build sees them: the core
// opens the plugin only if they agree (an instruction set can change a layout, e.g. Eigen's
// alignment; CMakeLists.txt pins that one).
inline std::size_t layout_fingerprint() {
  std::size_t f = 0;
  for (const std::size_t s :
       {sizeof(Scene), sizeof(SceneRobot), sizeof(RobotModel), sizeof(Obstacle), sizeof(Attachment),
        sizeof(Shape), sizeof(Pose), alignof(Pose), sizeof(Contact), sizeof(Eigen::Vector4d),
        sizeof(BodyMargins)})
    f = f * 1000003u + s;
  return f;
}

// The kernel for the instruction set this build of simd_checker.cpp targets. It reads `scene`
// at every query, so the scene must outlive it.
std::unique_ptr<SimdKernel> make_simd_kernel(const Scene& scene);

}  // namespace armada::collision

// The plugin's one exported symbol (a plain name, looked up with dlsym): null if `layout`
// differs from its own layout_fingerprint().
extern "C" armada::collision::SimdKernel* armada_simd_kernel_create(const armada::Scene* scene,
                                                                    std::size_t layout);
