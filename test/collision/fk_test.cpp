// The SIMD checker's forward kinematics against the independent URDF reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <vector>

#include "armada/collision/simd_checker.hpp"
#include "armada/scene/scene_loader.hpp"
#include "support/reference_checker.hpp"
#include "support/scene_helpers.hpp"

namespace armada {
namespace {

// The reference's own FK (urdfdom chain) agrees with RobotModel's folded double FK: a check on
// the reference itself, so the SIMD comparison below measures the SIMD kernel only.
TEST(FkReference, MatchesRobotModelLinkPoses) {
  const Scene scene = load_scene("panda_four");
  test::ReferenceChecker ref(scene);
  std::mt19937_64 rng(7);
  double max_error = 0;
  for (int r = 0; r < scene.robot_count(); ++r) {
    const auto& robot = scene.robots()[r];
    for (int i = 0; i < 1000; ++i) {
      const auto q = random_robot_config(*robot.model, rng);
      const auto mine = ref.link_poses(r, q.data());
      const auto model = robot.model->link_poses(q.data());
      ASSERT_EQ(mine.size(), model.size());
      for (std::size_t l = 0; l < mine.size(); ++l)
        max_error =
            std::max(max_error, (mine[l].matrix() - (robot.base * model[l]).matrix()).norm());
    }
  }
  std::printf("[fk] reference vs RobotModel::link_poses: max matrix error %.3g\n", max_error);
  EXPECT_LT(max_error, 1e-9);
}

TEST(FkSimd, SpheresMatchReference) {
  const Scene scene = load_scene("panda_four");  // four Pandas, all with rotated, offset bases
  SimdChecker simd(scene);
  test::ReferenceChecker ref(scene);
  std::mt19937_64 rng(20240611);
  constexpr int kConfigs = 10000;
  for (int r = 0; r < scene.robot_count(); ++r) {
    const auto& robot = scene.robots()[r];
    double max_centre = 0, max_radius = 0;
    int worst_sphere = -1;
    for (int i = 0; i < kConfigs; ++i) {
      const auto q = random_robot_config(*robot.model, rng);
      const auto got = simd.robot_spheres(r, q.data());
      const auto want = ref.robot_spheres(r, q.data());
      ASSERT_EQ(got.size(), want.size()) << "robot " << robot.name;
      ASSERT_EQ(want.size(), robot.model->sphere_count());
      for (std::size_t s = 0; s < got.size(); ++s) {
        const double e = (got[s].head<3>() - want[s].head<3>()).norm();
        if (e > max_centre) {
          max_centre = e;
          worst_sphere = static_cast<int>(s);
        }
        max_radius = std::max(max_radius, std::abs(got[s].w() - want[s].w()));
      }
    }
    std::printf(
        "[fk] %s (%d configs, %zu spheres): max centre error %.3g m (sphere %d), max radius "
        "difference %.3g m\n",
        robot.name.c_str(), kConfigs, robot.model->sphere_count(), max_centre, worst_sphere,
        max_radius);
    EXPECT_LE(max_centre, 1e-4) << robot.name;
    // Radii are stored as floats by the kernel: equal up to float rounding.
    EXPECT_LE(max_radius, 1e-7) << robot.name;
  }
}

}  // namespace
}  // namespace armada
