// The order in which the SIMD kernels meet a robot's obstacles: the obstacles sampled
// configurations hit most come first, so that a colliding batch exits early. Internal, so the
// test reads the compiled obstacle cache itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "armada/scene/scene_loader.hpp"
#include "collision/simd_compile.hpp"

namespace armada {
namespace {

Obstacle box(const std::string& name, const Eigen::Vector3d& size, const Eigen::Vector3d& at) {
  Obstacle o;
  o.name = name;
  o.shape.type = ShapeType::kBox;
  o.shape.size = size;
  o.pose.translation() = at;
  return o;
}

// Scene names of robot 0's cached boxes, in the order the kernels test them.
std::vector<std::string> tested_order(const Scene& scene) {
  collision::CompiledRobot cr = collision::compile_robot(scene, 0);
  collision::cache_obstacles(scene, 0, cr);
  std::vector<std::string> names;
  for (const int id : cr.obstacles.box_ids) names.push_back(scene.obstacles()[id].name);
  return names;
}

int position(const std::vector<std::string>& order, const std::string& name) {
  const auto it = std::find(order.begin(), order.end(), name);
  EXPECT_NE(it, order.end()) << name << " is not cached";
  return static_cast<int>(it - order.begin());
}

TEST(ObstacleOrder, MostOftenHitFirstAndTwinsAfterWhatTheyAddNothingTo) {
  Scene scene = load_scene("panda_single");
  while (!scene.obstacles().empty()) scene.remove_obstacle(scene.obstacles().front().name);
  // panda0 stands at the origin. The pebble is nearest to its base but small enough that few
  // configurations reach it; the slab above the shoulder meets most arms; its twin, in the
  // same place, is hit exactly when the slab is.
  scene.add_obstacle(box("pebble", {0.02, 0.02, 0.02}, {0.2, 0.2, 0.05}));
  scene.add_obstacle(box("slab", {2.0, 2.0, 0.1}, {0.0, 0.0, 0.45}));
  scene.add_obstacle(box("slab_twin", {2.0, 2.0, 0.1}, {0.0, 0.0, 0.45}));
  scene.add_obstacle(box("wall", {0.1, 1.6, 1.6}, {-0.6, 0.0, 0.0}));
  scene.add_obstacle(box("far_pebble", {0.02, 0.02, 0.02}, {0.0, 0.7, 0.05}));

  const std::vector<std::string> order = tested_order(scene);
  ASSERT_EQ(order.size(), 5u);
  EXPECT_EQ(order.front(), "slab");
  // Hit frequency, not distance: the slab is farther from the base than the pebble.
  EXPECT_LT(position(order, "slab"), position(order, "pebble"));
  // The twin catches no configuration the slab misses; the wall catches some.
  EXPECT_LT(position(order, "wall"), position(order, "slab_twin"));
  EXPECT_LT(position(order, "wall"), position(order, "far_pebble"));
  // Deterministic: the same scene always gives the same order (and the same reports).
  EXPECT_EQ(tested_order(scene), order);
}

}  // namespace
}  // namespace armada
