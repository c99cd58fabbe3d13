// The mesh check: a pebble on the Panda's link mesh where VAMP's spheres leave the link out is
// invisible to both sphere checkers and a contact to the mesh check, which names the link and
// the obstacle; away from it the check measures a positive clearance; along a trajectory it
// stops at the first touching state.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "armada/baseline/fcl_checker.hpp"
#include "armada/baseline/mesh_check.hpp"
#include "armada/collision/simd_checker.hpp"
#include "armada/common/error.hpp"
#include "armada/model/solid.hpp"
#include "armada/scene/scene_loader.hpp"

namespace armada {
namespace {

using Eigen::Vector3d;

// A point of panda_link3's mesh (world frame, at q) at least 1 cm outside every sphere and
// 15 cm from joint 1's axis.
Vector3d uncovered_point(const Scene& scene, const std::vector<double>& q) {
  const RobotModel& model = *scene.robots()[0].model;
  const int link = model.link_index("panda_link3");
  const LinkInfo& info = model.links[link];
  const Pose world = scene.robots()[0].base * model.link_poses(q.data())[link];
  const TriangleMesh mesh = read_mesh_file(
      resolve_mesh_path(model.source, info.mesh, "test"), info.mesh_scale, info.mesh_origin);
  const auto solid = make_mesh_solid(mesh);
  std::mt19937_64 rng(4);
  const std::vector<Pose> frames = model.frame_poses(q.data());
  for (const Vector3d& p : solid->random_surface_points(5000, rng)) {
    const Vector3d w = world * p;
    double nearest = 1e9;
    for (const LinkInfo& l : model.links)
      for (const Sphere& s : l.spheres)
        nearest = std::min(nearest, (w - scene.robots()[0].base * (frames[l.frame] * s.center))
                                            .norm() - s.radius);
    // Far from joint 1's axis, so that turning it takes the link well away.
    const Vector3d in_base = scene.robots()[0].base.inverse() * w;
    if (nearest > 0.01 && std::hypot(in_base.x(), in_base.y()) > 0.15) return w;
  }
  ADD_FAILURE() << "VAMP's spheres cover panda_link3 here";
  return Vector3d::Zero();
}

TEST(MeshCheck, APebbleTheSpheresMissIsAContactForTheMeshes) {
  // panda_single's Panda alone: its obstacles taken out, so that only the pebble is near.
  Scene scene = load_scene("panda_single");
  const std::vector<double> q = load_poses("panda_single", scene).front().config;
  while (!scene.obstacles().empty()) scene.remove_obstacle(scene.obstacles().front().name);
  ASSERT_TRUE(SimdChecker(scene).valid(q.data()));
  const Vector3d pebble = uncovered_point(scene, q);
  Obstacle o;
  o.name = "pebble";
  o.shape.type = ShapeType::kSphere;
  o.shape.radius = 0.003;
  o.pose.translation() = pebble;
  scene.add_obstacle(o);

  SimdChecker simd(scene);
  FclChecker fcl(scene);
  ASSERT_TRUE(simd.valid(q.data()));
  ASSERT_TRUE(fcl.valid(q.data()));
  MeshChecker meshes(scene);
  Contact c{ContactKind::kSelf, "", ""};
  EXPECT_EQ(meshes.clearance(q.data(), &c), 0.0);
  EXPECT_EQ(c.kind, ContactKind::kEnvironment);
  EXPECT_EQ(c.first, "panda0/panda_link3");
  EXPECT_EQ(c.second, "pebble");

  // Joint 1 turns the arm away: free, with a clearance the meshes measure.
  std::vector<double> away = q;
  away[0] += away[0] > 0 ? -1.2 : 1.2;
  const double clear = meshes.clearance(away.data(), &c);
  EXPECT_GT(clear, 0.0);
  EXPECT_LT(clear, 1.0);

  // Along a trajectory from away to q: refused at the touching state, after the free ones.
  std::vector<std::vector<double>> states;
  for (int k = 0; k <= 10; ++k) {
    std::vector<double> s = away;
    s[0] = away[0] + (q[0] - away[0]) * k / 10.0;
    states.push_back(s);
  }
  const MeshCheckResult refused = meshes.check(states, 0.1, 0.05);
  EXPECT_FALSE(refused.collision_free);
  EXPECT_EQ(refused.nearest.second, "pebble");
  EXPECT_GT(refused.states, 10u) << contact_kind_name(refused.nearest.kind) << " "
                                 << refused.nearest.first << " " << refused.nearest.second;  // between samples too
  EXPECT_GT(refused.contact_time, 0.0);
  EXPECT_LE(refused.contact_time, 1.0);
  // Without the last states it passes, and its clearance is the smallest of its states'.
  states.resize(4);
  const MeshCheckResult free = meshes.check(states, 0.1, 0.05);
  EXPECT_TRUE(free.collision_free);
  EXPECT_GT(free.min_clearance, 0.0);
  EXPECT_LE(free.min_clearance, clear + 1e-12);
  EXPECT_EQ(free.links_without_mesh, 0u);
}

TEST(MeshCheck, LinksFixedToTheBaseAreNotCheckedAgainstWhatTheyStandOn) {
  // panda_two's arms stand on its table: their link0 meshes touch it.
  const Scene scene = load_scene("panda_two");
  MeshChecker meshes(scene);
  const std::vector<double> ready = {0, -0.5, 0, -1.5, 0, 1.0, 0, 0, -0.5, 0, -1.5, 0, 1.0, 0};
  Contact c{ContactKind::kSelf, "", ""};
  EXPECT_GT(meshes.clearance(ready.data(), &c), 0.0) << c.first << " " << c.second;
  EXPECT_THROW(meshes.check({ready}, 0.1, 0.0), armada::Error);
}

}  // namespace
}  // namespace armada
