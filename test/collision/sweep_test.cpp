// The sweep bounds (collision/sweep.hpp) against brute force: along random straight motions, no
// point of a body, followed by dense forward kinematics, travels further than the bound, nor
// leaves the ball the certified check inflates it by around a part's middle.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "armada/collision/sweep.hpp"
#include "armada/scene/scene_loader.hpp"
#include "support/scene_helpers.hpp"
#include "support/temp_files.hpp"
#include "support/toy_robot.hpp"

namespace armada {
namespace {

// Points of a body in its FK frame: each sphere's centre and the six ends of its axes.
std::vector<Eigen::Vector3d> link_points(const LinkInfo& link) {
  std::vector<Eigen::Vector3d> out;
  for (const Sphere& s : link.spheres) {
    out.push_back(s.center);
    for (int k = 0; k < 3; ++k)
      for (const double sign : {-1.0, 1.0})
        out.push_back(s.center + sign * s.radius * Eigen::Vector3d::Unit(k));
  }
  return out;
}

// The corners of the box around a shape (which hold its extreme points), in its own frame.
std::vector<Eigen::Vector3d> shape_points(const Shape& s) {
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  switch (s.type) {
    case ShapeType::kBox:
      half = 0.5 * s.size;
      break;
    case ShapeType::kSphere:
      half.setConstant(s.radius);
      break;
    case ShapeType::kCylinder:
      half = Eigen::Vector3d(s.radius, s.radius, 0.5 * s.length);
      break;
    case ShapeType::kCapsule:
      half = Eigen::Vector3d(s.radius, s.radius, 0.5 * s.length + s.radius);
      break;
  }
  std::vector<Eigen::Vector3d> out;
  for (int c = 0; c < 8; ++c)
    out.emplace_back((c & 1 ? 1 : -1) * half.x(), (c & 2 ? 1 : -1) * half.y(),
                     (c & 4 ? 1 : -1) * half.z());
  return out;
}

std::vector<double> lerp(const std::vector<double>& a, const std::vector<double>& b, double t) {
  std::vector<double> q(a.size());
  for (size_t j = 0; j < a.size(); ++j) q[j] = a[j] + t * (b[j] - a[j]);
  return q;
}

constexpr int kDense = 2000;

// Over the motion a -> b of `model`: for points fixed in FK frame `frame` (at `local`), the
// largest path length seen by dense FK, and the largest distance from the point's position at
// a part's middle within the part, relative to the part's half width (parts of 1/8 of the line).
struct Seen {
  double path = 0, spread = 0;
};
Seen dense_travel(const RobotModel& model, const std::vector<double>& a,
                  const std::vector<double>& b, int frame, const Pose& local,
                  const std::vector<Eigen::Vector3d>& points) {
  std::vector<std::vector<Eigen::Vector3d>> at(kDense + 1);
  for (int k = 0; k <= kDense; ++k) {
    const Pose f = model.frame_poses(lerp(a, b, static_cast<double>(k) / kDense).data())[frame];
    for (const auto& p : points) at[k].push_back(f * (local * p));
  }
  Seen s;
  for (size_t p = 0; p < points.size(); ++p) {
    double path = 0;
    for (int k = 0; k < kDense; ++k) path += (at[k + 1][p] - at[k][p]).norm();
    s.path = std::max(s.path, path);
    const int part = kDense / 8;  // half width 1/16 of the line
    for (int m = part / 2; m < kDense; m += part)
      for (int k = m - part / 2; k <= m + part / 2; ++k)
        s.spread = std::max(s.spread, (at[k][p] - at[m][p]).norm() * 16.0);
  }
  return s;
}

void expect_links_within_bound(const Scene& scene, int robot, int trials, std::uint64_t seed) {
  const RobotModel& model = *scene.robots()[robot].model;
  const SweepRates rates = sweep_rates(scene);
  std::mt19937_64 rng(seed);
  for (int trial = 0; trial < trials; ++trial) {
    const auto a = random_robot_config(model, rng), b = random_robot_config(model, rng);
    BodyMargins travel;
    sweep_travel(scene, rates, a.data(), b.data(), robot, travel);
    for (size_t l = 0; l < model.links.size(); ++l) {
      const LinkInfo& link = model.links[l];
      if (link.spheres.empty()) continue;
      const Seen s = dense_travel(model, a, b, link.frame, Pose::Identity(), link_points(link));
      const double bound = travel.link[robot][l];
      EXPECT_LE(s.path, bound * (1 + 1e-9) + 1e-12) << model.name << " " << link.name;
      EXPECT_LE(s.spread, bound * (1 + 1e-9) + 1e-12) << model.name << " " << link.name;
    }
  }
}

TEST(SweepBounds, NoPandaSpherePointTravelsFurtherThanTheBound) {
  expect_links_within_bound(load_scene("panda_single"), 0, 40, 3);
}

TEST(SweepBounds, NoToyRobotPointTravelsFurtherThanTheBound) {
  // Tilted and negative axes, a prismatic joint, a branch and a fixed tip.
  armada_test::TempDir dir;
  auto model = load_robot_model(dir.write("toy.urdf", armada_test::kToyUrdf),
                                dir.write("toy.srdf", armada_test::kToyEmptySrdf));
  const Scene scene("toy", {SceneRobot{"toy", model, Pose::Identity(), 0}}, {}, {});
  expect_links_within_bound(scene, 0, 60, 5);
  // The prismatic joint moves everything beyond it by exactly its own travel: rate 1.
  const auto rates = link_sweep_rates(*model);
  int slide = -1;
  for (int j = 0; j < model->dof(); ++j)
    if (model->joints[j].type == JointType::kPrismatic) slide = j;
  ASSERT_GE(slide, 0);
  EXPECT_EQ(rates[model->link_index("slider") * model->dof() + slide], 1.0);
  EXPECT_EQ(rates[model->link_index("side") * model->dof() + slide], 0.0);  // other branch
}

TEST(SweepBounds, NoAttachedObjectPointTravelsFurtherThanTheBound) {
  const Scene scene = load_scene("panda_two_rod");
  ASSERT_FALSE(scene.attachments().empty());
  const SweepRates rates = sweep_rates(scene);
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<double> a, b;
    for (const auto& r : scene.robots()) {
      const auto qa = random_robot_config(*r.model, rng), qb = random_robot_config(*r.model, rng);
      a.insert(a.end(), qa.begin(), qa.end());
      b.insert(b.end(), qb.begin(), qb.end());
    }
    BodyMargins travel;
    sweep_travel(scene, rates, a.data(), b.data(), -1, travel);
    for (size_t i = 0; i < scene.attachments().size(); ++i) {
      const Attachment& att = scene.attachments()[i];
      const SceneRobot& r = scene.robots()[att.robot];
      const LinkInfo& link = r.model->links[r.model->link_index(att.link)];
      const Seen s = dense_travel(*r.model, robot_part(scene, a, att.robot),
                                  robot_part(scene, b, att.robot), link.frame,
                                  link.frame_to_link * att.pose, shape_points(att.shape));
      EXPECT_GT(s.path, 0);
      EXPECT_LE(s.path, travel.attachment[i] * (1 + 1e-9)) << att.name;
      EXPECT_LE(s.spread, travel.attachment[i] * (1 + 1e-9)) << att.name;
    }
  }
}

TEST(SweepBounds, OnlyTheMovingRobotTravels) {
  const Scene scene = load_scene("panda_two");
  const SweepRates rates = sweep_rates(scene);
  std::vector<double> a(scene.dof(), 0.0), b = a;
  b[scene.robots()[1].offset + 2] = 0.5;  // robot 1's third joint only
  BodyMargins travel;
  sweep_travel(scene, rates, a.data(), b.data(), -1, travel);
  for (double t : travel.link[0]) EXPECT_EQ(t, 0.0);
  EXPECT_GT(largest(travel), 0.0);
  // Links before the joint do not move with it.
  const RobotModel& m = *scene.robots()[1].model;
  EXPECT_EQ(travel.link[1][m.link_index("panda_link1")], 0.0);
  EXPECT_GT(travel.link[1][m.link_index("panda_hand")], 0.0);
}

}  // namespace
}  // namespace armada
