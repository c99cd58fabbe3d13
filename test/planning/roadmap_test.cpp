#include "armada/planning/roadmap.hpp"

#include <gtest/gtest.h>

#include <atomic>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include "armada/baseline/fcl_checker.hpp"
#include "armada/common/error.hpp"
#include "armada/collision/simd_checker.hpp"
#include "armada/scene/scene_loader.hpp"
#include "support/scene_helpers.hpp"
#include "support/temp_files.hpp"

namespace armada {
namespace {

using armada_test::TempDir;

RoadmapOptions small(int samples, std::uint64_t seed = 7) {
  RoadmapOptions o;
  o.samples = samples;
  o.seed = seed;
  return o;
}

double l1(const double* a, const double* b, int dof) {
  double d = 0;
  for (int j = 0; j < dof; ++j) d += std::abs(a[j] - b[j]);
  return d;
}

// Vertex i's own choice: its up to max_neighbors nearest others within the radius.
std::vector<int> own_choice(const Roadmap& rm, int i) {
  std::vector<std::pair<double, int>> near;
  for (int j = 0; j < rm.size(); ++j) {
    if (j == i) continue;
    const double d = l1(rm.vertex(i), rm.vertex(j), rm.dof);
    if (d <= rm.options.radius) near.emplace_back(d, j);
  }
  std::sort(near.begin(), near.end());
  near.resize(std::min<std::size_t>(near.size(), rm.options.max_neighbors));
  std::vector<int> out;
  for (const auto& p : near) out.push_back(p.second);
  std::sort(out.begin(), out.end());
  return out;
}

bool contains(const std::vector<int>& v, int x) {
  return std::binary_search(v.begin(), v.end(), x);
}

void expect_same(const Roadmap& a, const Roadmap& b) {
  EXPECT_EQ(a.robot, b.robot);
  EXPECT_EQ(a.dof, b.dof);
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.adjacency, b.adjacency);
  EXPECT_EQ(a.key, b.key);
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::string& path, const std::string& data) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(data.data(), static_cast<std::streamsize>(data.size()));
}

TEST(Roadmap, VerticesAndEdgesValidOnFcl) {
  SimdChecker simd(load_scene("panda_four"));
  FclChecker fcl(load_scene("panda_four"));
  const Roadmap rm = build_roadmap(simd, 1, small(300));
  ASSERT_EQ(rm.size(), 300);
  ASSERT_EQ(rm.dof, 7);
  ASSERT_GT(rm.edge_count(), 100u);
  const auto& joints = simd.scene().robots()[1].model->joints;
  int bad_vertices = 0, bad_edges = 0;
  for (int i = 0; i < rm.size(); ++i) {
    for (int j = 0; j < rm.dof; ++j) {
      EXPECT_GE(rm.vertex(i)[j], joints[j].lower);
      EXPECT_LE(rm.vertex(i)[j], joints[j].upper);
    }
    if (!fcl.robot_valid(1, rm.vertex(i))) ++bad_vertices;
    for (int n : rm.adjacency[i]) {
      EXPECT_TRUE(contains(rm.adjacency[n], i)) << "edge " << i << "-" << n << " one way only";
      EXPECT_LE(l1(rm.vertex(i), rm.vertex(n), rm.dof), rm.options.radius);
      if (n > i && !(fcl.robot_motion_valid(1, rm.vertex(i), rm.vertex(n)) &&
                     fcl.robot_motion_valid(1, rm.vertex(n), rm.vertex(i))))
        ++bad_edges;
    }
  }
  EXPECT_EQ(bad_vertices, 0);
  EXPECT_EQ(bad_edges, 0);
}

// The cap is on each vertex's own choice (the reference's rule): every edge is one of its
// endpoints' max_neighbors nearest within the radius, and every such candidate whose motion is
// valid is an edge. Total degree may exceed the cap.
TEST(Roadmap, EdgesAreOwnChoicesCappedAtMaxNeighbors) {
  SimdChecker simd(load_scene("panda_four"));
  RoadmapOptions o = small(400);
  o.max_neighbors = 6;
  o.radius = 5.0;
  const Roadmap rm = build_roadmap(simd, 0, o);
  std::vector<std::vector<int>> choice(rm.size());
  for (int i = 0; i < rm.size(); ++i) {
    choice[i] = own_choice(rm, i);
    ASSERT_LE(choice[i].size(), 6u);
  }
  std::size_t max_degree = 0;
  for (int i = 0; i < rm.size(); ++i) {
    max_degree = std::max(max_degree, rm.adjacency[i].size());
    int own_edges = 0;
    for (int n : rm.adjacency[i]) {
      EXPECT_TRUE(contains(choice[i], n) || contains(choice[n], i))
          << "edge " << i << "-" << n << " chosen by neither endpoint";
      if (contains(choice[i], n)) ++own_edges;
    }
    EXPECT_LE(own_edges, o.max_neighbors);
    for (int n : choice[i]) {
      const bool ok =
          simd.robot_motion_valid(0, rm.vertex(std::min(i, n)), rm.vertex(std::max(i, n)));
      EXPECT_EQ(contains(rm.adjacency[i], n), ok) << "candidate " << i << "-" << n;
    }
  }
  std::cout << "[ roadmap  ] 400 vertices, " << rm.edge_count() << " edges, max degree "
            << max_degree << " (own choice capped at 6)\n";
}

TEST(Roadmap, SameSeedSameRoadmap) {
  SimdChecker simd(load_scene("panda_four"));
  const Roadmap a = build_roadmap(simd, 2, small(200, 11));
  const Roadmap b = build_roadmap(simd, 2, small(200, 11));
  expect_same(a, b);
  const Roadmap c = build_roadmap(simd, 2, small(200, 12));
  EXPECT_NE(a.vertices, c.vertices);
  EXPECT_NE(a.key, c.key);
}

TEST(Roadmap, RejectsBadArguments) {
  SimdChecker simd(load_scene("panda_four"));
  EXPECT_TRUE(armada_test::throws_error_mentioning([&] { build_roadmap(simd, 4, small(10)); },
                                                   {"roadmap", "robot"}));
  RoadmapOptions o = small(10);
  o.radius = -1;
  EXPECT_TRUE(armada_test::throws_error_mentioning([&] { build_roadmap(simd, 0, o); },
                                                   {"roadmap", "radius"}));
}

TEST(Roadmap, StopFlagInterruptsABuildAndNothingIsCached) {
  TempDir dir;
  SimdChecker simd(load_scene("panda_four"));
  std::atomic<bool> stop{true};
  EXPECT_THROW(build_roadmap(simd, 0, small(300), &stop), RoadmapInterrupted);
  EXPECT_THROW(load_or_build(simd, 0, small(300), dir.path(), nullptr, &stop), RoadmapInterrupted);
  EXPECT_FALSE(std::filesystem::exists(roadmap_cache_path(simd, 0, dir.path())));
  stop = false;
  EXPECT_EQ(build_roadmap(simd, 0, small(300), &stop).size(), 300);
}

TEST(Roadmap, CacheHitOnSecondCall) {
  TempDir dir;
  SimdChecker simd(load_scene("panda_four"));
  bool hit = true;
  const Roadmap first = load_or_build(simd, 0, small(150), dir.path(), &hit);
  EXPECT_FALSE(hit);
  ASSERT_FALSE(first.cache_file.empty()) << first.cache_message;
  EXPECT_TRUE(std::filesystem::exists(first.cache_file));
  const Roadmap second = load_or_build(simd, 0, small(150), dir.path(), &hit);
  EXPECT_TRUE(hit);
  expect_same(first, second);
  EXPECT_EQ(first.build_time, second.build_time);
  EXPECT_EQ(first.options.samples, second.options.samples);
  EXPECT_EQ(first.options.radius, second.options.radius);
  EXPECT_EQ(first.options.max_neighbors, second.options.max_neighbors);
  EXPECT_EQ(first.options.seed, second.options.seed);
  // A fresh checker on the same scene file hits too.
  SimdChecker again(load_scene("panda_four"));
  load_or_build(again, 0, small(150), dir.path(), &hit);
  EXPECT_TRUE(hit);
}

// The baseline can search the roadmap our checker built (RoadmapOptions::builder): the same file
// and graph; without that roadmap cached it is refused, never built under our name.
TEST(Roadmap, AnotherBackendsRoadmapIsLoadedNotBuilt) {
  TempDir dir;
  SimdChecker simd(load_scene("panda_four"));
  FclChecker fcl(load_scene("panda_four"));
  RoadmapOptions borrowed = small(150);
  borrowed.builder = simd.backend_name();
  EXPECT_THROW(load_or_build(fcl, 0, borrowed, dir.path()), Error);
  EXPECT_FALSE(std::filesystem::exists(roadmap_cache_path(fcl, 0, dir.path(), "simd")));
  const Roadmap ours = load_or_build(simd, 0, small(150), dir.path());
  bool hit = false;
  const Roadmap theirs = load_or_build(fcl, 0, borrowed, dir.path(), &hit);
  EXPECT_TRUE(hit);
  expect_same(ours, theirs);
  EXPECT_EQ(theirs.cache_file, ours.cache_file);
  EXPECT_FALSE(std::filesystem::exists(roadmap_cache_path(fcl, 0, dir.path())));
}

// After each change that affects robot 0, the cache misses once (rebuild + overwrite), then hits.
// Changes that only affect other robots keep hitting.
TEST(Roadmap, CacheMissesExactlyWhenRobotAffected) {
  TempDir dir;
  SimdChecker simd(load_scene("panda_four"));
  Scene& s = simd.scene();
  RoadmapOptions o = small(60);
  bool hit = false;
  load_or_build(simd, 0, o, dir.path(), &hit);
  ASSERT_FALSE(hit);
  auto expect_miss_then_hit = [&](const std::string& what) {
    bool h = true;
    const Roadmap rm = load_or_build(simd, 0, o, dir.path(), &h);
    EXPECT_FALSE(h) << what << " should invalidate robot 0's roadmap";
    EXPECT_FALSE(rm.cache_file.empty()) << what << ": " << rm.cache_message;
    load_or_build(simd, 0, o, dir.path(), &h);
    EXPECT_TRUE(h) << what << ": rebuilt roadmap not cached";
  };
  auto expect_hit = [&](const std::string& what) {
    bool h = false;
    load_or_build(simd, 0, o, dir.path(), &h);
    EXPECT_TRUE(h) << what << " should not invalidate robot 0's roadmap";
  };

  Pose base = s.robots()[0].base;
  base.translation().x() += 0.01;
  s.set_base(0, base);
  expect_miss_then_hit("moving robot 0's base");

  Pose other = s.robots()[1].base;
  other.translation().y() += 0.05;
  s.set_base(1, other);
  expect_hit("moving robot 1's base");

  Obstacle box;
  box.name = "probe_box";
  box.shape.type = ShapeType::kBox;
  box.shape.size = Eigen::Vector3d(0.1, 0.1, 0.1);
  box.pose.translation() = Eigen::Vector3d(0, 0, 1.2);
  s.add_obstacle(box);
  expect_miss_then_hit("adding an obstacle");

  Pose moved = box.pose;
  moved.translation().z() += 0.01;
  s.move_obstacle("probe_box", moved);
  expect_miss_then_hit("moving an obstacle");

  s.set_robot_obstacle_enabled(1, "probe_box", false);
  expect_hit("disabling an obstacle for robot 1");
  s.set_robot_obstacle_enabled(0, "probe_box", false);
  expect_miss_then_hit("disabling an obstacle for robot 0");
  s.move_obstacle("probe_box", box.pose);
  expect_hit("moving an obstacle robot 0 ignores");

  Attachment att;
  att.name = "probe_tool";
  att.robot = 1;
  att.link = "panda_hand";
  att.shape.type = ShapeType::kSphere;
  att.shape.radius = 0.03;
  att.pose.translation() = Eigen::Vector3d(0, 0, 0.1);
  s.attach(att);
  expect_hit("attaching to robot 1");
  att.name = "probe_tool0";
  att.robot = 0;
  s.attach(att);
  expect_miss_then_hit("attaching to robot 0");
  s.set_allowed_contact("probe_tool0", "panda_link7", true);
  expect_miss_then_hit("allowing an attachment contact");

  s.set_link_pair_enabled(0, "panda_link1", 1, "panda_link1", false);
  expect_hit("a robot 0 - robot 1 link-pair filter");
  s.set_robot_pair_enabled(0, 1, false);
  expect_hit("a robot-pair filter");
  s.set_link_pair_enabled(0, "panda_link2", 0, "panda_link5", false);
  expect_miss_then_hit("a robot 0 self link-pair filter");
  s.set_link_pair_enabled(2, "panda_link2", 2, "panda_link5", false);
  expect_hit("robot 2's self link-pair filter");

  s.detach("probe_tool0");
  expect_miss_then_hit("detaching from robot 0");

  o.seed = 8;
  expect_miss_then_hit("another seed");
  o.radius = 3.5;
  expect_miss_then_hit("another radius");
  o.max_neighbors = 10;
  expect_miss_then_hit("another neighbour cap");
  o.samples = 61;
  expect_miss_then_hit("another sample count");
  simd.set_resolution(0.05);
  expect_miss_then_hit("another resolution");
  simd.set_sweep_step(0.02);
  expect_miss_then_hit("another sweep step");
  simd.scene().set_padding(0.01);
  expect_miss_then_hit("another padding");
  // Each motion mode keeps its own file: switching back finds the certified roadmap again.
  const std::string certified = roadmap_cache_path(simd, 0, dir.path());
  simd.set_discrete(true);
  EXPECT_NE(roadmap_cache_path(simd, 0, dir.path()), certified);
  expect_miss_then_hit("discrete motion checks");
  simd.set_discrete(false);
  expect_hit("back to certified motion checks");

  // The other backend never reuses this one's roadmap.
  FclChecker fcl{Scene(s)};
  fcl.set_resolution(0.05);
  EXPECT_NE(roadmap_cache_key(fcl, 0, o), roadmap_cache_key(simd, 0, o));
}

TEST(Roadmap, CorruptedOrTruncatedFileIsRebuilt) {
  TempDir dir;
  SimdChecker simd(load_scene("panda_four"));
  const RoadmapOptions o = small(40);
  const Roadmap original = load_or_build(simd, 3, o, dir.path());
  ASSERT_FALSE(original.cache_file.empty()) << original.cache_message;
  const std::string path = original.cache_file;
  const std::string good = read_bytes(path);
  ASSERT_GT(good.size(), 100u);

  // Every single flipped byte (header, key, sizes, payload) and every truncation is rejected.
  int accepted = 0;
  for (std::size_t at = 0; at < good.size(); at += (at < 64 ? 1 : 13)) {
    std::string bad = good;
    bad[at] = static_cast<char>(bad[at] ^ 0x5a);
    write_bytes(path, bad);
    Roadmap out;
    std::string error;
    if (load_roadmap(path, original.key, out, error)) ++accepted;
  }
  for (std::size_t len :
       {std::size_t{0}, std::size_t{3}, std::size_t{20}, good.size() / 2, good.size() - 1}) {
    write_bytes(path, good.substr(0, len));
    Roadmap out;
    std::string error;
    EXPECT_FALSE(load_roadmap(path, original.key, out, error)) << "truncated to " << len;
    EXPECT_FALSE(error.empty());
  }
  write_bytes(path, good + "x");
  {
    Roadmap out;
    std::string error;
    EXPECT_FALSE(load_roadmap(path, original.key, out, error)) << "a trailing byte";
  }
  EXPECT_EQ(accepted, 0);

  // load_or_build rebuilds over a corrupted file, and the rewritten file hits again.
  std::string bad = good;
  bad[good.size() - 5] = static_cast<char>(bad[good.size() - 5] ^ 1);
  write_bytes(path, bad);
  bool hit = true;
  const Roadmap rebuilt = load_or_build(simd, 3, o, dir.path(), &hit);
  EXPECT_FALSE(hit);
  expect_same(original, rebuilt);
  EXPECT_NE(rebuilt.cache_message.find("checksum"), std::string::npos) << rebuilt.cache_message;
  write_bytes(path, good.substr(0, good.size() / 3));
  load_or_build(simd, 3, o, dir.path(), &hit);
  EXPECT_FALSE(hit);
  load_or_build(simd, 3, o, dir.path(), &hit);
  EXPECT_TRUE(hit);

  // A valid file with another key is ignored.
  Roadmap out;
  std::string error;
  EXPECT_FALSE(load_roadmap(path, roadmap_cache_key(simd, 3, small(41)), out, error));
  EXPECT_NE(error.find("another"), std::string::npos) << error;
}

TEST(Roadmap, UnwritableCacheDirStillBuilds) {
  TempDir dir;
  const std::string blocker = dir.write("blocker", "a file, not a directory");
  SimdChecker simd(load_scene("panda_four"));
  bool hit = true;
  const Roadmap rm = load_or_build(simd, 0, small(30), blocker + "/roadmaps", &hit);
  EXPECT_FALSE(hit);
  EXPECT_EQ(rm.size(), 30);
  EXPECT_TRUE(rm.cache_file.empty());
  EXPECT_NE(rm.cache_message.find("nothing cached"), std::string::npos) << rm.cache_message;
}

TEST(Roadmap, DefaultCacheDirFromEnvironmentIsCreated) {
  TempDir dir;
  const char* old = std::getenv("ARMADA_CACHE_DIR");
  const std::string saved = old ? old : "";
  const std::string target = dir.path() + "/nested/roadmaps";
  setenv("ARMADA_CACHE_DIR", target.c_str(), 1);
  EXPECT_EQ(default_roadmap_cache_dir(), target);
  SimdChecker simd(load_scene("panda_four"));
  bool hit = true;
  const Roadmap rm = load_or_build(simd, 0, small(30), "", &hit);
  EXPECT_FALSE(hit);
  EXPECT_EQ(rm.cache_file.rfind(target, 0), 0u) << rm.cache_file << " " << rm.cache_message;
  load_or_build(simd, 0, small(30), "", &hit);
  EXPECT_TRUE(hit);
  if (old)
    setenv("ARMADA_CACHE_DIR", saved.c_str(), 1);
  else
    unsetenv("ARMADA_CACHE_DIR");
}

TEST(Roadmap, ConnectsStartAndGoalPoses) {
  SimdChecker simd(load_scene("panda_four"));
  const Scene& scene = simd.scene();
  Roadmap rm = build_roadmap(simd, 0, small(500));
  const std::size_t base_size = rm.size();
  int connected = 0;
  for (const char* name : {"ready", "up", "front", "back"}) {
    const auto q = robot_part(scene, named_pose(scene, "panda_four", name), 0);
    ASSERT_TRUE(simd.robot_valid(0, q.data())) << name;
    const int v = connect_vertex(rm, simd, q.data());
    ASSERT_GE(v, 0) << name << " did not connect";
    ++connected;
    EXPECT_EQ(v, rm.size() - 1);
    EXPECT_EQ(std::vector<double>(rm.vertex(v), rm.vertex(v) + rm.dof), q);
    const auto& adj = rm.adjacency[v];
    EXPECT_GE(adj.size(), 1u);
    EXPECT_LE(adj.size(), 25u);
    for (int n : adj) {
      EXPECT_TRUE(contains(rm.adjacency[n], v));
      EXPECT_LE(l1(rm.vertex(n), q.data(), rm.dof), rm.options.radius);
      EXPECT_TRUE(simd.robot_motion_valid(0, rm.vertex(n), q.data())) << name << " edge to " << n;
    }
  }
  EXPECT_EQ(rm.size(), static_cast<int>(base_size) + connected);
  // A colliding configuration is refused and leaves the roadmap as it was.
  ASSERT_FALSE(simd.robot_valid(0, kFolded.data()));
  EXPECT_EQ(connect_vertex(rm, simd, kFolded.data()), -1);
  EXPECT_EQ(rm.size(), static_cast<int>(base_size) + connected);
}

// Build time of the paper-size roadmap (5000 samples) per arm of panda_four. Disabled by
// default; run with --gtest_also_run_disabled_tests --gtest_filter='*PaperSize*'.
TEST(Roadmap, DISABLED_PaperSizeBuildTime) {
  SimdChecker simd(load_scene("panda_four"));
  for (int r = 0; r < simd.scene().robot_count(); ++r) {
    const Roadmap rm = build_roadmap(simd, r, RoadmapOptions{});
    std::cout << "[ roadmap  ] panda_four robot " << r << ": " << rm.size() << " vertices, "
              << rm.edge_count() << " edges, " << rm.build_time << " s\n";
  }
}

}  // namespace
}  // namespace armada
