#include "support/scene_helpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "armada/baseline/fcl_checker.hpp"
#include "armada/collision/simd_checker.hpp"
#include "armada/scene/scene_loader.hpp"
#include "support/reference_checker.hpp"

namespace armada {

void discrete_for_bins(CollisionChecker& checker) {
  if (checker.scene().name() == "panda_four_bins") checker.set_discrete(true);
}

std::vector<double> random_config(const Scene& scene, std::mt19937_64& rng) {
  std::vector<double> q;
  for (const auto& r : scene.robots()) {
    const auto qr = random_robot_config(*r.model, rng);
    q.insert(q.end(), qr.begin(), qr.end());
  }
  return q;
}

std::unique_ptr<CollisionChecker> make_backend(const std::string& backend, const Scene& scene) {
  if (backend == "simd") return std::make_unique<SimdChecker>(scene);
  if (backend == "fcl") return std::make_unique<FclChecker>(scene);
  return std::make_unique<test::ReferenceChecker>(scene);
}

std::vector<double> random_robot_config(const RobotModel& model, std::mt19937_64& rng) {
  std::vector<double> q(model.dof());
  for (int j = 0; j < model.dof(); ++j)
    q[j] =
        std::uniform_real_distribution<double>(model.joints[j].lower, model.joints[j].upper)(rng);
  return q;
}

Obstacle sphere_obstacle(const std::string& name, const Eigen::Vector3d& centre, double radius) {
  Obstacle o;
  o.name = name;
  o.shape.type = ShapeType::kSphere;
  o.shape.radius = radius;
  o.pose.translation() = centre;
  return o;
}

Obstacle box_obstacle(const std::string& name, const Eigen::Vector3d& size,
                      const Eigen::Vector3d& centre) {
  Obstacle o;
  o.name = name;
  o.shape.type = ShapeType::kBox;
  o.shape.size = size;
  o.pose.translation() = centre;
  return o;
}

Obstacle shoulder_barrier() {
  return sphere_obstacle("barrier", Eigen::Vector3d(0.4, 0.2, 0.433), 0.08);
}

std::vector<double> named_pose(const Scene& scene, const std::string& file,
                               const std::string& name) {
  for (const auto& p : load_poses(file, scene))
    if (p.name == name) return p.config;
  ADD_FAILURE() << "no pose '" << name << "' in " << file;
  return std::vector<double>(scene.dof(), 0.0);
}

std::vector<double> with_robot(const Scene& scene, std::vector<double> q, int r,
                               const std::vector<double>& q_robot) {
  std::copy(q_robot.begin(), q_robot.end(), q.begin() + scene.robots()[r].offset);
  return q;
}

std::vector<double> robot_part(const Scene& scene, const std::vector<double>& q, int r) {
  const auto& sr = scene.robots()[r];
  return {q.begin() + sr.offset, q.begin() + sr.offset + sr.model->dof()};
}

}  // namespace armada
