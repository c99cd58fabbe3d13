// Sphere models from meshes and shapes: covers contain the surface and stick out no farther than
// the tolerance (measured independently, FCL for the mesh distance), the shipped sphere models
// cover their robots' meshes, the SRDF generator disables every adjacent pair, and bad input is
// refused naming the link and element.
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "armada/common/error.hpp"
#include "armada/model/spherize.hpp"
#include "armada/model/urdf_spherize.hpp"
#include "support/temp_files.hpp"

namespace armada {
namespace {

using armada_test::read_text;
using armada_test::TempDir;
using armada_test::throws_error_mentioning;
using Eigen::Vector3d;

// Points on a sphere, as the coverage report samples them (a Fibonacci lattice).
std::vector<Vector3d> sphere_points(const Sphere& s, int n) {
  std::vector<Vector3d> out;
  for (int k = 0; k < n; ++k) {
    const double z = 1 - (2 * k + 1.0) / n, a = k * M_PI * (3 - std::sqrt(5.0));
    const double rho = std::sqrt(1 - z * z);
    out.push_back(s.center + s.radius * Vector3d(rho * std::cos(a), rho * std::sin(a), z));
  }
  return out;
}

TriangleMesh box_mesh(const Vector3d& half, bool inward) {
  std::vector<Vector3d> v;
  for (int c = 0; c < 8; ++c)
    v.emplace_back(c & 1 ? half.x() : -half.x(), c & 2 ? half.y() : -half.y(),
                   c & 4 ? half.z() : -half.z());
  std::vector<std::array<int, 3>> t = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6},
                                       {0, 1, 4}, {1, 5, 4}, {2, 6, 3}, {3, 6, 7},
                                       {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  if (inward)
    for (auto& f : t) std::swap(f[1], f[2]);
  return clean_mesh(v, t);
}

double exact_box_distance(const Vector3d& half, const Vector3d& p) {
  const Vector3d q = p.cwiseAbs() - half;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

TEST(MeshSolid, SignedDistanceOfAClosedBoxMeshIsTheBoxs) {
  const Vector3d half(0.05, 0.03, 0.02);
  TriangleMesh mesh = box_mesh(half, false);
  EXPECT_EQ(mesh.open_edges, 0u);
  const auto solid = make_mesh_solid(std::move(mesh));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  int inside = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vector3d p(u(rng), u(rng), u(rng));
    const double exact = exact_box_distance(half, p);
    // Exact outside; inside, and within a voxel of the surface, an upper bound.
    if (exact > 0.003) {
      EXPECT_NEAR(solid->signed_distance(p), exact, 1e-12);
    } else {
      EXPECT_GE(solid->signed_distance(p), exact - 1e-12);
      if (exact < -0.003) {
        EXPECT_NEAR(solid->signed_distance(p), exact, 1e-12);
        ++inside;
      }
    }
  }
  EXPECT_GT(inside, 5);
}

TEST(MeshSolid, AHollowShellCountsAsFilled) {
  // A CAD cover: an outer box and, facing inward, an inner one 1 cm smaller all round.
  TriangleMesh outer = box_mesh({0.05, 0.05, 0.05}, false);
  TriangleMesh inner = box_mesh({0.04, 0.04, 0.04}, true);
  std::vector<Vector3d> v = outer.vertices;
  std::vector<std::array<int, 3>> t = outer.triangles;
  for (const auto& f : inner.triangles) t.push_back({f[0] + 8, f[1] + 8, f[2] + 8});
  v.insert(v.end(), inner.vertices.begin(), inner.vertices.end());
  const auto solid = make_mesh_solid(clean_mesh(v, t));
  // The cavity's centre is 5 cm deep: the depth is to the outer wall, not the inner one.
  EXPECT_NEAR(solid->signed_distance(Vector3d::Zero()), -0.05, 1e-12);
  EXPECT_NEAR(solid->signed_distance({0, 0, 0.035}), -0.015, 1e-12);
  EXPECT_NEAR(solid->signed_distance({0, 0, 0.08}), 0.03, 1e-12);
}

TEST(Spherize, ACubeGetsOneSphereAboutItsCentreWhenTheToleranceAllows) {
  // The smallest sphere holding a cube of side a is the circumsphere, radius a sqrt(3) / 2;
  // it sticks out by (sqrt(3) - 1) a / 2 = 36.6 mm for a = 10 cm.
  const auto cube = make_box_solid({0.1, 0.1, 0.1}, Pose::Identity());
  SpherizeOptions options;
  options.tolerance = 0.05;
  const SphereCover cover = cover_with_spheres(*cube, options);
  ASSERT_EQ(cover.spheres.size(), 1u);
  EXPECT_LT(cover.spheres[0].center.norm(), 0.01);
  EXPECT_GE(cover.spheres[0].radius, 0.1 * std::sqrt(3.0) / 2);
  EXPECT_LT(cover.spheres[0].radius, 0.1 * std::sqrt(3.0) / 2 + 0.012);
  const CoverQuality q = measure_cover(*cube, cover.spheres, 20000, 7);
  EXPECT_EQ(q.uncovered_points, 0u);
  EXPECT_LE(q.max_protrusion, options.tolerance);
}

TEST(Spherize, ACylinderIsCoveredAndNoSphereReachesFartherThanTheTolerance) {
  const double radius = 0.04, length = 0.25, tolerance = 0.01;
  const Pose pose = pose_from_xyz_rpy({0.1, 0, 0.2}, {0.3, 0.5, 0});
  const auto cylinder = make_cylinder_solid(radius, length, pose);
  SpherizeOptions options;
  options.tolerance = tolerance;
  const SphereCover cover = cover_with_spheres(*cylinder, options);
  const CoverQuality q = measure_cover(*cylinder, cover.spheres, 20000, 11);
  EXPECT_EQ(q.uncovered_points, 0u);
  EXPECT_GT(q.median_protrusion, 0.5 * tolerance);  // the spheres use what they are allowed
  // The exact distance outside a cylinder, written out here, not the solid's.
  double worst = 0;
  for (const Sphere& s : cover.spheres)
    for (const Vector3d& p : sphere_points(s, 500)) {
      const Vector3d l = pose.inverse() * p;
      const double radial = std::max(0.0, std::hypot(l.x(), l.y()) - radius);
      const double axial = std::max(0.0, std::abs(l.z()) - length / 2);
      worst = std::max(worst, std::hypot(radial, axial));
    }
  EXPECT_LE(worst, tolerance + 1e-9);
  EXPECT_GT(worst, 0.9 * tolerance);
  // More spheres when less may stick out.
  options.tolerance = 0.02;
  EXPECT_LT(cover_with_spheres(*cylinder, options).spheres.size(), cover.spheres.size());
}

TEST(Spherize, MaxSpheresRaisesTheToleranceUntilTheCoverFits) {
  const auto cylinder = make_cylinder_solid(0.04, 0.25, Pose::Identity());
  SpherizeOptions options;
  options.tolerance = 0.005;
  options.max_spheres = 10;
  const SphereCover cover = cover_with_spheres(*cylinder, options);
  EXPECT_LE(cover.spheres.size(), 10u);
  EXPECT_GT(cover.tolerance, 0.005);
  EXPECT_EQ(measure_cover(*cylinder, cover.spheres, 5000, 2).uncovered_points, 0u);
}

// Each shipped sphere model against its robot's collision meshes (the source URDF's).
void expect_model_contains_meshes(const std::string& robot, const std::string& source,
                                  double tolerance) {
  const auto model = load_robot_model("config/robots/" + robot + "/" + robot + ".urdf",
                                      "config/robots/" + robot + "/" + robot + ".srdf");
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(read_text(source));
  ASSERT_TRUE(urdf);
  int meshes = 0;
  for (const LinkInfo& link : model->links) {
    const auto l = urdf->getLink(link.name);
    ASSERT_TRUE(l) << link.name;
    if (!l->collision || !l->collision->geometry) continue;
    ASSERT_EQ(l->collision->geometry->type, urdf::Geometry::MESH) << link.name;
    std::string file = static_cast<const urdf::Mesh&>(*l->collision->geometry).filename;
    const std::string prefix = "package://armada/";
    ASSERT_EQ(file.rfind(prefix, 0), 0u) << file;
    file = file.substr(prefix.size());
    const auto& o = l->collision->origin;
    Pose origin = Pose::Identity();
    origin.linear() = Eigen::Quaterniond(o.rotation.w, o.rotation.x, o.rotation.y, o.rotation.z)
                          .toRotationMatrix();
    origin.translation() = Vector3d(o.position.x, o.position.y, o.position.z);
    TriangleMesh mesh = read_mesh_file(file, Vector3d::Ones(), link.frame_to_link * origin);
    // FCL's distance from a point to the mesh surface, for the points a sphere reaches outside.
    auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    bvh->beginModel();
    for (const auto& t : mesh.triangles)
      bvh->addTriangle(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
    bvh->endModel();
    const fcl::CollisionObjectd mesh_object(bvh);
    const auto solid = make_mesh_solid(std::move(mesh));
    const CoverQuality q = measure_cover(*solid, link.spheres, 5000, 5);
    EXPECT_EQ(q.uncovered_points, 0u) << robot << " " << link.name;
    double worst = 0;
    for (const Sphere& s : link.spheres)
      for (const Vector3d& p : sphere_points(s, 64)) {
        const double ours = solid->signed_distance(p);
        if (ours <= 0) continue;
        fcl::CollisionObjectd point(std::make_shared<fcl::Sphered>(1e-9));
        point.setTranslation(p);
        point.computeAABB();
        fcl::DistanceRequestd request;
        request.enable_nearest_points = false;
        fcl::DistanceResultd result;
        const double theirs = fcl::distance(&point, &mesh_object, request, result) + 1e-9;
        EXPECT_NEAR(ours, theirs, 1e-6) << robot << " " << link.name;
        worst = std::max(worst, theirs);
      }
    // Spheres are written rounded up by a micrometre.
    EXPECT_LE(worst, tolerance + 2e-6) << robot << " " << link.name;
    ++meshes;
  }
  EXPECT_GE(meshes, 7) << robot;
}

TEST(ShippedSphereModels, Gen3SpheresContainItsMeshes) {
  expect_model_contains_meshes("gen3", "config/robots/gen3/source/gen3_meshes.urdf", 0.02);
}

TEST(ShippedSphereModels, PandaSpheresContainItsMeshes) {
  expect_model_contains_meshes("panda", "config/robots/panda/source/panda_meshes.urdf", 0.02);
}

TEST(Spherize, AUrdfSphereIsKeptAndOtherElementsSurvive) {
  TempDir dir;
  const std::string in = dir.write("in/r.urdf", R"(<?xml version="1.0"?>
<robot name="r">
  <link name="base"><visual><geometry><mesh filename="meshes/b.stl"/></geometry></visual>
    <collision><origin xyz="0.1 0 0"/><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <link name="arm"><collision><origin xyz="0 0 0.1"/><geometry><box size="0.04 0.04 0.2"/>
    </geometry></collision></link>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
</robot>)");
  SpherizeOptions options;
  options.tolerance = 0.01;
  const SpherizedUrdf out = spherize_urdf(in, dir.path() + "/out/r.urdf", options, 2000);
  ASSERT_EQ(out.links.size(), 2u);
  EXPECT_EQ(out.links[0].geometry, "spheres");
  ASSERT_EQ(out.links[0].spheres.size(), 1u);
  EXPECT_EQ(out.links[0].spheres[0].center, Vector3d(0.1, 0, 0));
  EXPECT_EQ(out.links[0].spheres[0].radius, 0.05);
  EXPECT_EQ(out.links[1].geometry, "box");
  EXPECT_EQ(out.links[1].quality.uncovered_points, 0u);
  // The visual's relative mesh still resolves from the written file's folder.
  EXPECT_NE(out.xml.find("filename=\"../in/meshes/b.stl\""), std::string::npos) << out.xml;
  EXPECT_NE(out.xml.find("<limit lower=\"-1\""), std::string::npos);
  // What the loader reads back is what was covered.
  const std::string written = dir.write("out/r.urdf", out.xml);
  const auto model = load_robot_model(written, "");
  EXPECT_EQ(model->sphere_count(), 1 + out.links[1].spheres.size());
  ASSERT_EQ(out.adjacent.size(), 1u);
  EXPECT_EQ(out.adjacent[0], std::make_pair(std::string("base"), std::string("arm")));
}

TEST(Spherize, SrdfDisablesEveryAdjacentPairAndFindsNeverAndAlways) {
  // A chain a -j1- b -fixed- gap -j2- c -j3- d, and e on c by j4. j1 swings c down onto a; d is
  // too far from a and b ever to touch them; e's sphere, as large as b's, sits 2 cm from it on
  // the axis of j4, so whatever j2 and j4 do their surfaces cross.
  TempDir dir;
  const std::string in = dir.write("r.urdf", R"(<robot name="r">
  <link name="a"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <link name="b"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <link name="gap"/>
  <link name="c"><collision><origin xyz="0 0 0.25"/><geometry><sphere radius="0.05"/>
    </geometry></collision></link>
  <link name="d"><collision><origin xyz="0.5 0 0"/><geometry><sphere radius="0.05"/>
    </geometry></collision></link>
  <link name="e"><collision><origin xyz="0 0.02 0"/><geometry><sphere radius="0.05"/>
    </geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0 0 0.3"/>
    <axis xyz="1 0 0"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
  <joint name="f" type="fixed"><parent link="b"/><child link="gap"/></joint>
  <joint name="j2" type="revolute"><parent link="gap"/><child link="c"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
  <joint name="j3" type="revolute"><parent link="c"/><child link="d"/><origin xyz="0 0 0.6"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
  <joint name="j4" type="revolute"><parent link="c"/><child link="e"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
</robot>)");
  const SpherizedUrdf out = spherize_urdf(in, in, SpherizeOptions{}, 100);
  using Pair = std::pair<std::string, std::string>;
  const std::set<Pair> adjacent(out.adjacent.begin(), out.adjacent.end());
  // Through the geometry-less link "gap" too.
  EXPECT_EQ(adjacent, (std::set<Pair>{{"a", "b"}, {"b", "c"}, {"c", "d"}, {"c", "e"}}));
  const auto model = load_robot_model(in, "");
  ASSERT_EQ(model->self_pairs.size(), 10u);
  const auto pairs = disabled_collision_pairs(*model, out.links, out.adjacent, 1000, 1);
  std::map<Pair, std::string> reason;
  for (const auto& p : pairs) reason[{p.link1, p.link2}] = p.reason;
  EXPECT_EQ(reason, (std::map<Pair, std::string>{{{"a", "b"}, "Adjacent"},
                                                 {{"b", "c"}, "Adjacent"},
                                                 {{"c", "d"}, "Adjacent"},
                                                 {{"c", "e"}, "Adjacent"},
                                                 {{"a", "d"}, "Never"},
                                                 {{"a", "e"}, "Never"},
                                                 {{"b", "d"}, "Never"},
                                                 {{"d", "e"}, "Never"},
                                                 {{"b", "e"}, "Always"}}));
  // The SRDF text loads, and leaves the one pair that can touch or not: a and c.
  const std::string srdf = dir.write("r.srdf", srdf_text("r", pairs, 1000));
  const auto checked = load_robot_model(in, srdf);
  ASSERT_EQ(checked->self_pairs.size(), 1u);
  EXPECT_EQ(checked->links[checked->self_pairs[0].first].name, "a");
  EXPECT_EQ(checked->links[checked->self_pairs[0].second].name, "c");
}

TEST(ShippedSphereModels, Gen3SrdfDisablesEveryAdjacentPair) {
  const std::string srdf = read_text("config/robots/gen3/gen3.srdf");
  const urdf::ModelInterfaceSharedPtr urdf =
      urdf::parseURDF(read_text("config/robots/gen3/gen3.urdf"));
  ASSERT_TRUE(urdf);
  int checked = 0;
  for (const auto& [name, joint] : urdf->joints_) {
    const auto parent = urdf->getLink(joint->parent_link_name);
    const auto child = urdf->getLink(joint->child_link_name);
    if (parent->collision_array.empty() || child->collision_array.empty()) continue;
    const std::string pair = "link1=\"" + parent->name + "\" link2=\"" + child->name + "\"";
    EXPECT_NE(srdf.find(pair + " reason=\"Adjacent\""), std::string::npos) << pair;
    ++checked;
  }
  EXPECT_EQ(checked, 7);
}

TEST(Spherize, BadInputIsRefusedNamingTheLinkAndElement) {
  TempDir dir;
  auto urdf_with = [&](const std::string& collision) {
    return dir.write("r.urdf", "<robot name=\"r\"><link name=\"arm\"><collision>" + collision +
                                   "</collision></link></robot>");
  };
  const std::string out = dir.path() + "/o.urdf";
  const SpherizeOptions o;
  EXPECT_TRUE(throws_error_mentioning(
      [&] {
        spherize_urdf(urdf_with("<geometry><mesh filename=\"none.stl\"/></geometry>"), out, o, 10);
      },
      {"link 'arm'", "<mesh>", "cannot open"}));
  dir.write("junk.stl", "solid nothing useful\n garbage\n");
  EXPECT_TRUE(throws_error_mentioning(
      [&] {
        spherize_urdf(urdf_with("<geometry><mesh filename=\"junk.stl\"/></geometry>"), out, o, 10);
      },
      {"link 'arm'", "<mesh>"}));
  EXPECT_TRUE(throws_error_mentioning(
      [&] { spherize_urdf(urdf_with("<geometry><cone radius=\"1\"/></geometry>"), out, o, 10); },
      {"link 'arm'", "unsupported shape <cone>"}));
  EXPECT_TRUE(throws_error_mentioning(
      [&] { spherize_urdf(urdf_with("<geometry><box size=\"1 -1 1\"/></geometry>"), out, o, 10); },
      {"link 'arm'", "<box> size"}));
  EXPECT_TRUE(throws_error_mentioning(
      [&] {
        spherize_urdf(urdf_with("<geometry><box size=\"1e300 1 1\"/></geometry>"), out, o, 10);
      },
      {"link 'arm'", "<box> size"}));
  EXPECT_TRUE(throws_error_mentioning(
      [&] {
        spherize_urdf(urdf_with("<geometry><cylinder radius=\"0.1\"/></geometry>"), out, o, 10);
      },
      {"link 'arm'", "<cylinder> length"}));
  EXPECT_TRUE(throws_error_mentioning(
      [&] {
        spherize_urdf(
            urdf_with("<origin xyz=\"nan 0 0\"/><geometry><sphere radius=\"1\"/></geometry>"), out,
            o, 10);
      },
      {"link 'arm'", "<origin> xyz"}));
  SpherizeOptions bad;
  bad.tolerance = 0;
  EXPECT_TRUE(throws_error_mentioning(
      [&] { cover_with_spheres(*make_sphere_solid(0.1, Vector3d::Zero()), bad); }, {"tolerance"}));
  // A surface far too large for the tolerance is refused before any work.
  SpherizeOptions fine;
  fine.tolerance = 1e-4;
  EXPECT_TRUE(throws_error_mentioning(
      [&] {
        cover_with_spheres(*make_box_solid({50, 50, 50}, Pose::Identity()), fine);
      },
      {"too large"}));
}

}  // namespace
}  // namespace armada
