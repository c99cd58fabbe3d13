// Named poses are collision-free for the double-precision reference and both backends
// (benchmarks and tests take them as start and goal states): every one of our scenes' poses, and
// in the paper's scenes as many as bench planning pairs up (10 to 12), since
// a few of their published poses collide. The scenes of other models and larger teams have
// twelve poses.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include "armada/baseline/fcl_checker.hpp"
#include "armada/collision/simd_checker.hpp"
#include "armada/scene/scene_loader.hpp"
#include "support/reference_checker.hpp"

namespace armada {
namespace {

TEST(NamedPoses, EveryShippedSceneHasOnlyCollisionFreePoses) {
  const std::map<std::string, size_t> paper_scenes = {
      {"panda_two", 10}, {"panda_two_rod", 11}, {"panda_four", 11}, {"panda_four_bins", 12}};
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator("config/envs")) {
    const std::string name = entry.path().stem().string();
    if (!std::filesystem::exists("config/poses/" + name + ".yaml")) continue;
    const Scene scene = load_scene(name);
    const std::vector<NamedPose> poses = load_poses(name, scene);
    test::ReferenceChecker reference(scene);
    SimdChecker simd(scene);
    FclChecker fcl(scene);
    const bool papers = paper_scenes.count(name) != 0;
    size_t valid = 0;
    for (const NamedPose& p : poses) {
      const bool ok = reference.valid(p.config.data());
      EXPECT_EQ(simd.valid(p.config.data()), ok) << name << " " << p.name;
      EXPECT_EQ(fcl.valid(p.config.data()), ok) << name << " " << p.name;
      if (!papers) {
        EXPECT_TRUE(ok) << name << " " << p.name;
      }
      valid += ok;
    }
    if (papers) {
      EXPECT_GE(valid, paper_scenes.at(name)) << name;
    }
    ++scenes;
  }
  EXPECT_GE(scenes, 12);
}

TEST(NamedPoses, NewModelsAndTeamsHaveTwelvePoses) {
  const std::map<std::string, size_t> robots = {
      {"gen3_three", 3}, {"mixed_four", 4}, {"panda_eight", 8}};
  for (const auto& [name, count] : robots) {
    const Scene scene = load_scene(name);
    EXPECT_EQ(scene.robot_count(), count) << name;
    EXPECT_GE(load_poses(name, scene).size(), 12u) << name;
  }
  // The two models side by side in one scene.
  const Scene mixed = load_scene("mixed_four");
  EXPECT_EQ(mixed.robots()[0].model->name, "panda");
  EXPECT_EQ(mixed.robots()[1].model->name, "gen3");
}

}  // namespace
}  // namespace armada
