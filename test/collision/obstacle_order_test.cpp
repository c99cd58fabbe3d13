// How the SIMD kernels hold a robot's obstacles: in the order that finds collisions soonest
// (the obstacles sampled configurations hit most come first, so that a colliding batch exits
// early), and with the boxes grouped by orientation. Internal, so the test reads the compiled
// obstacle cache itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "armada/collision/simd_checker.hpp"
#include "armada/common/pose.hpp"
#include "armada/scene/scene_loader.hpp"
#include "collision/simd_compile.hpp"
#include "support/scene_helpers.hpp"

namespace armada {
namespace {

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

// panda0 at the origin. The post is nearest to its base, but fewer configurations reach it than
// the slab above the shoulder, which meets most arms; the slab's twin, in the same place, is hit
// exactly when the slab is.
Scene ordering_scene() {
  Scene scene = load_scene("panda_single");
  while (!scene.obstacles().empty()) scene.remove_obstacle(scene.obstacles().front().name);
  scene.add_obstacle(box_obstacle("post", {0.1, 0.1, 0.3}, {0.3, 0.0, 0.15}));
  scene.add_obstacle(box_obstacle("slab", {2.0, 2.0, 0.1}, {0.0, 0.0, 0.45}));
  scene.add_obstacle(box_obstacle("slab_twin", {2.0, 2.0, 0.1}, {0.0, 0.0, 0.45}));
  scene.add_obstacle(box_obstacle("wall", {0.1, 1.6, 1.6}, {-0.6, 0.0, 0.0}));
  scene.add_obstacle(box_obstacle("far_pebble", {0.02, 0.02, 0.02}, {0.0, 0.7, 0.05}));
  return scene;
}

TEST(ObstacleOrder, MostOftenHitFirstAndTwinsAfterWhatTheyAddNothingTo) {
  const Scene scene = ordering_scene();
  const std::vector<std::string> order = tested_order(scene);
  ASSERT_EQ(order.size(), 5u);
  EXPECT_EQ(order.front(), "slab");
  // Hit frequency, not distance: the slab is farther from the base than the post.
  EXPECT_LT(position(order, "slab"), position(order, "post"));
  // The twin catches no configuration the slab misses; the wall catches some.
  EXPECT_LT(position(order, "wall"), position(order, "slab_twin"));
  EXPECT_LT(position(order, "wall"), position(order, "far_pebble"));
  // Deterministic: the same scene always gives the same order (and the same reports).
  EXPECT_EQ(tested_order(scene), order);
}

// The likely hits, which the kernels test before the rest of the arm is placed: link parts
// against the obstacles most samples hit, the slab first; never the slab's twin, which catches
// nothing the slab does not.
TEST(ObstacleOrder, LikelyHitsAreLinkPartsOnTheMostOftenHitObstacles) {
  const Scene scene = ordering_scene();
  collision::CompiledRobot cr = collision::compile_robot(scene, 0);
  collision::cache_obstacles(scene, 0, cr);
  const collision::ObstacleCache& c = cr.obstacles;
  ASSERT_FALSE(c.likely_hits.empty());
  EXPECT_LE(c.likely_hits.size(), 4u);
  std::vector<std::string> names;
  for (const collision::LikelyHit& h : c.likely_hits) {
    ASSERT_EQ(h.kind, collision::ObstacleKind::kBox);
    ASSERT_GE(h.index, 0);
    ASSERT_LT(h.index, static_cast<int>(c.boxes.size()));
    ASSERT_GE(h.part, 0);
    ASSERT_LT(h.part, static_cast<int>(cr.parts.size()));
    EXPECT_GE(cr.parts[h.part].link, 0) << "attachments meet obstacles shape to shape";
    EXPECT_GT(cr.parts[h.part].frame, 0) << "a part fixed to the base is decided once";
    names.push_back(scene.obstacles()[c.box_ids[h.index]].name);
  }
  EXPECT_EQ(names.front(), "slab");
  EXPECT_EQ(std::count(names.begin(), names.end(), "slab_twin"), 0);
}

// The first contact a report names is the obstacle tested first among those touched, and the
// order is the same in every build of the kernels (test_collision runs on both): the samples do
// not depend on the lane count.
TEST(ObstacleOrder, ReportsNameTheFirstTestedObstacleInEveryBuild) {
  const Scene scene = ordering_scene();
  const std::vector<std::string> order = tested_order(scene);  // the core (AVX2) build
  SimdChecker checker(scene);                                  // this run's build
  std::mt19937_64 rng(5);
  int compared = 0, post_and_slab = 0;  // the latter: where distance would name the post
  for (int i = 0; i < 5000 && post_and_slab < 10; ++i) {
    const std::vector<double> q = random_robot_config(*scene.robots()[0].model, rng);
    const std::vector<Contact> all = checker.contacts(q.data(), true);
    std::set<std::string> touched;
    bool self = false;
    for (const Contact& c : all) {
      self = self || c.kind != ContactKind::kEnvironment;
      touched.insert(c.second);
    }
    if (self || touched.size() < 2) continue;  // reports name self contacts first
    std::string expected;
    for (const std::string& name : order)
      if (expected.empty() && touched.count(name)) expected = name;
    const std::vector<Contact> first = checker.contacts(q.data(), false);
    ASSERT_EQ(first.size(), 1u);
    EXPECT_EQ(first[0].second, expected) << "kernels: " << checker.isa();
    ++compared;
    post_and_slab += touched.count("post") && touched.count("slab");
  }
  EXPECT_GE(compared, 30);
  EXPECT_GE(post_and_slab, 10);
}

// Boxes with the same axes in the robot's base frame share one orientation, into which the
// kernels turn the part bounds once per batch; an oblique box gets its own. Each box keeps its
// centre along its orientation's axes.
TEST(ObstacleCache, BoxesWithTheSameAxesShareAnOrientation) {
  Scene scene = ordering_scene();  // five boxes aligned with the world
  Obstacle crate = box_obstacle("crate", {0.2, 0.1, 0.1}, {0.3, 0.3, 0.4});
  crate.pose.linear() = pose_from_xyz_rpy({0, 0, 0}, {0.3, -0.2, 0.9}).linear();
  scene.add_obstacle(crate);
  // A turned base, so that neither orientation is the base frame's own.
  scene.set_base(0, pose_from_xyz_rpy({0.1, 0, 0}, {0, 0, 2.28}));
  collision::CompiledRobot cr = collision::compile_robot(scene, 0);
  collision::cache_obstacles(scene, 0, cr);
  const collision::ObstacleCache& c = cr.obstacles;
  ASSERT_EQ(c.boxes.size(), 6u);
  ASSERT_EQ(c.box_orientation.size(), 6u);
  ASSERT_EQ(c.aligned_boxes.size(), 6u);
  EXPECT_EQ(c.box_orientations.size(), 2u);
  std::set<int> world_aligned;
  int oblique = -1;
  for (size_t i = 0; i < c.boxes.size(); ++i) {
    const collision::BoxObstacle& b = c.boxes[i];
    const int k = c.box_orientation[i];
    ASSERT_GE(k, 0);
    ASSERT_LT(k, static_cast<int>(c.box_orientations.size()));
    for (int a = 0; a < 3; ++a) {
      for (int d = 0; d < 3; ++d) EXPECT_EQ(c.box_orientations[k].axes[a][d], b.axes[a][d]);
      const double along = b.axes[a][0] * b.cx + b.axes[a][1] * b.cy + b.axes[a][2] * b.cz;
      EXPECT_NEAR(c.aligned_boxes[i].c[a], along, 1e-6);
      EXPECT_EQ(c.aligned_boxes[i].half[a], b.half[a]);
    }
    if (scene.obstacles()[c.box_ids[i]].name == "crate")
      oblique = k;
    else
      world_aligned.insert(k);
  }
  EXPECT_EQ(world_aligned.size(), 1u);
  EXPECT_GE(oblique, 0);
  EXPECT_EQ(world_aligned.count(oblique), 0u);
}

}  // namespace
}  // namespace armada
