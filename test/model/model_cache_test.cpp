// Spherize on load: a scene's `model: NAME` with only a vendor's URDF (mesh collisions) loads as
// `armada spherize` would have made it, the result is cached, and the cache key follows the URDF,
// its meshes and its SRDF.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "armada/common/error.hpp"
#include "armada/model/model_cache.hpp"
#include "armada/scene/scene_loader.hpp"
#include "support/temp_files.hpp"

namespace armada {
namespace {

namespace fs = std::filesystem;
using armada_test::read_text;
using armada_test::replace_once;
using armada_test::TempDir;

// An ASCII STL of an axis-aligned box, centred on the origin.
std::string box_stl(double x, double y, double z) {
  const double h[3] = {x / 2, y / 2, z / 2};
  std::string out = "solid box\n";
  auto vertex = [&](int i) {
    return "vertex " + std::to_string(i & 1 ? h[0] : -h[0]) + " " +
           std::to_string(i & 2 ? h[1] : -h[1]) + " " + std::to_string(i & 4 ? h[2] : -h[2]) +
           "\n";
  };
  // Two triangles per face, wound outward.
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces)
    for (int half = 0; half < 2; ++half) {
      out += "facet normal 0 0 0\nouter loop\n";
      for (const int k : {0, half + 1, half + 2}) out += vertex(f[k]);
      out += "endloop\nendfacet\n";
    }
  return out + "endsolid box\n";
}

const char* const kVendorUrdf = R"(<?xml version="1.0"?>
<robot name="boxy">
  <link name="base">
    <collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision>
  </link>
  <link name="arm">
    <visual><geometry><mesh filename="meshes/arm.stl"/></geometry></visual>
    <collision><origin xyz="0 0 0.15"/><geometry><mesh filename="meshes/arm.stl"/></geometry></collision>
  </link>
  <joint name="turn" type="revolute">
    <parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.05"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" velocity="1" effort="1"/>
  </joint>
</robot>
)";

struct CacheDir {
  TempDir dir;
  SpherizeOnLoad options() const {
    SpherizeOnLoad o;
    o.cache_dir = dir.path();
    o.srdf_samples = 200;
    return o;
  }
  size_t entries() const {
    size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir.path())) n += e.is_directory();
    return n;
  }
};

TEST(SpherizeOnLoad, AVendorUrdfIsSpherizedOnceAndThenRead) {
  TempDir robot;
  robot.write("meshes/arm.stl", box_stl(0.06, 0.06, 0.3));
  const std::string urdf = robot.write("boxy.urdf", kVendorUrdf);
  const CacheDir cache;
  EXPECT_FALSE(urdf_has_only_spheres(urdf));
  const LoadedModel first = load_robot_model_spherizing(urdf, "", cache.options());
  EXPECT_TRUE(first.spherized);
  EXPECT_FALSE(first.from_cache);
  ASSERT_EQ(cache.entries(), 1u);
  EXPECT_TRUE(fs::is_regular_file(first.cache_entry + "/robot.urdf"));
  EXPECT_TRUE(fs::is_regular_file(first.cache_entry + "/robot.srdf"));
  ASSERT_EQ(first.model->dof(), 1);
  EXPECT_GT(first.model->links[first.model->link_index("arm")].spheres.size(), 1u);
  EXPECT_EQ(first.model->mesh_source, urdf);  // visual meshes resolve from the vendor's URDF
  // base-arm are adjacent: the generated SRDF leaves no self pair here.
  EXPECT_TRUE(first.model->self_pairs.empty());

  const LoadedModel again = load_robot_model_spherizing(urdf, "", cache.options());
  EXPECT_TRUE(again.from_cache);
  EXPECT_EQ(again.cache_entry, first.cache_entry);
  EXPECT_EQ(again.model->sphere_count(), first.model->sphere_count());
  EXPECT_EQ(cache.entries(), 1u);

  // A changed mesh is another entry with other spheres; so is a changed URDF.
  robot.write("meshes/arm.stl", box_stl(0.06, 0.06, 0.5));
  const LoadedModel longer = load_robot_model_spherizing(urdf, "", cache.options());
  EXPECT_FALSE(longer.from_cache);
  EXPECT_NE(longer.cache_entry, first.cache_entry);
  EXPECT_GT(longer.model->sphere_count(), first.model->sphere_count());
  robot.write("boxy.urdf", replace_once(kVendorUrdf, "0.2 0.2 0.1", "0.3 0.3 0.1"));
  EXPECT_FALSE(load_robot_model_spherizing(urdf, "", cache.options()).from_cache);
  EXPECT_EQ(cache.entries(), 3u);

  // A damaged entry is made again, not trusted.
  const LoadedModel before = load_robot_model_spherizing(urdf, "", cache.options());
  ASSERT_TRUE(before.from_cache);
  std::ofstream(before.cache_entry + "/robot.urdf") << "<robot";
  const LoadedModel repaired = load_robot_model_spherizing(urdf, "", cache.options());
  EXPECT_FALSE(repaired.from_cache);
  EXPECT_EQ(repaired.model->sphere_count(), before.model->sphere_count());
}

TEST(SpherizeOnLoad, AGivenSrdfIsUsedAndKeysTheEntry) {
  TempDir robot;
  robot.write("meshes/arm.stl", box_stl(0.06, 0.06, 0.3));
  const std::string urdf = robot.write("boxy.urdf", kVendorUrdf);
  const CacheDir cache;
  const std::string srdf = robot.write("boxy.srdf", "<robot name=\"boxy\"/>");  // check all
  const LoadedModel checked = load_robot_model_spherizing(urdf, srdf, cache.options());
  EXPECT_EQ(checked.model->self_pairs.size(), 1u);  // base-arm, as the SRDF says
  EXPECT_FALSE(fs::exists(checked.cache_entry + "/robot.srdf"));
  const LoadedModel generated = load_robot_model_spherizing(urdf, "", cache.options());
  EXPECT_NE(generated.cache_entry, checked.cache_entry);
  EXPECT_TRUE(generated.model->self_pairs.empty());
}

TEST(SpherizeOnLoad, SphereUrdfsLoadAsTheyAre) {
  const CacheDir cache;
  const LoadedModel m = load_robot_model_spherizing("config/robots/panda_vamp/panda_vamp.urdf",
                                                    "config/robots/panda_vamp/panda_vamp.srdf",
                                                    cache.options());
  EXPECT_FALSE(m.spherized);
  EXPECT_EQ(m.model->sphere_count(), 59u);
  EXPECT_EQ(cache.entries(), 0u);
}

TEST(SpherizeOnLoad, AMissingMeshNamesTheLink) {
  TempDir robot;
  const std::string urdf = robot.write("boxy.urdf", kVendorUrdf);
  const CacheDir cache;
  EXPECT_TRUE(armada_test::throws_error_mentioning(
      [&] { load_robot_model_spherizing(urdf, "", cache.options()); }, {"arm", "mesh"}));
  EXPECT_EQ(cache.entries(), 0u);  // no half-made entry left behind
}

// The claim itself: a scene naming a model of which only Kinova's URDF and meshes exist loads the
// Gen3 exactly as shipped (config/robots/gen3 was made by armada spherize --tolerance 20 --srdf
// from the same files), through ARMADA_SPHERE_CACHE_DIR.
TEST(SpherizeOnLoad, ASceneNamingOnlyAVendorUrdfGetsTheShippedGen3) {
  TempDir cell;
  const std::string root = fs::current_path().string();
  std::string urdf = read_text("config/robots/gen3/source/gen3_meshes.urdf");
  for (size_t at; (at = urdf.find("package://armada/")) != std::string::npos;)
    urdf.replace(at, std::string("package://armada/").size(), root + "/");
  cell.write("robots/kinova/kinova.urdf", urdf);
  const std::string scene_path = cell.write(
      "envs/cell.yaml",
      "name: cell\nrobots:\n- name: arm\n  model: kinova\n  base:\n    xyz: [0, 0, 0]\n"
      "    rpy: [0, 0, 0]\nobstacles: []\n");
  const CacheDir cache;
  ASSERT_EQ(setenv("ARMADA_SPHERE_CACHE_DIR", cache.dir.path().c_str(), 1), 0);
  const Scene scene = load_scene(scene_path);
  const Scene again = load_scene(scene_path);
  unsetenv("ARMADA_SPHERE_CACHE_DIR");
  EXPECT_EQ(cache.entries(), 1u);
  const RobotModel& made = *scene.robots()[0].model;
  const auto shipped = load_robot_model("config/robots/gen3/gen3.urdf",
                                        "config/robots/gen3/gen3.srdf");
  EXPECT_EQ(again.robots()[0].model->sphere_count(), made.sphere_count());
  ASSERT_EQ(made.links.size(), shipped->links.size());
  EXPECT_EQ(made.sphere_count(), shipped->sphere_count());
  for (size_t l = 0; l < made.links.size(); ++l) {
    ASSERT_EQ(made.links[l].spheres.size(), shipped->links[l].spheres.size()) << l;
    for (size_t s = 0; s < made.links[l].spheres.size(); ++s) {
      EXPECT_NEAR((made.links[l].spheres[s].center - shipped->links[l].spheres[s].center).norm(), 0,
                  1e-9);
      EXPECT_NEAR(made.links[l].spheres[s].radius, shipped->links[l].spheres[s].radius, 1e-9);
    }
  }
  EXPECT_EQ(made.self_pairs, shipped->self_pairs);
}

}  // namespace
}  // namespace armada
