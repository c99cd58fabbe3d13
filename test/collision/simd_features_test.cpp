// Every run-time feature of the SIMD checker, each in a situation whose answer follows from the
// kinematics alone (geometry is placed where the model's own double-precision FK puts a link or
// an attachment), so that ignoring the feature, a stale cache or a wrong contact name changes
// the answer. Validity is always asked of both kernels: valid(q) runs the single-configuration
// kernel (spheres in lanes), valid_batch(q, 1) and contacts() the batch kernel (configurations
// in lanes).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "armada/collision/simd_checker.hpp"
#include "armada/scene/scene_loader.hpp"
#include "armada/simd/vector.hpp"
#include "support/scene_helpers.hpp"

namespace armada {
namespace {

// ---------------------------------------------------------------------------------------------
// Helpers: scene geometry in double precision, straight from RobotModel.

Pose link_world(const Scene& scene, int r, const std::string& link, const double* q_robot) {
  const auto& sr = scene.robots()[r];
  return sr.base * sr.model->link_poses(q_robot)[sr.model->link_index(link)];
}

struct WorldSphere {
  Eigen::Vector3d centre;
  double radius;
  int link;
};

// Robot r's collision spheres in the world for its configuration q_robot.
std::vector<WorldSphere> world_spheres(const Scene& scene, int r, const double* q_robot) {
  const auto& sr = scene.robots()[r];
  const auto frames = sr.model->frame_poses(q_robot);
  std::vector<WorldSphere> out;
  for (size_t l = 0; l < sr.model->links.size(); ++l)
    for (const auto& s : sr.model->links[l].spheres)
      out.push_back(
          {sr.base * frames[sr.model->links[l].frame] * s.center, s.radius, static_cast<int>(l)});
  return out;
}

WorldSphere first_sphere_of(const Scene& scene, int r, const std::string& link,
                            const double* q_robot) {
  const int l = scene.robots()[r].model->link_index(link);
  for (const auto& s : world_spheres(scene, r, q_robot))
    if (s.link == l) return s;
  ADD_FAILURE() << "link " << link << " has no spheres";
  return {};
}

// Whether robots a and b (composite q) touch: link spheres only, honouring the link filters.
bool robots_touch(const Scene& scene, const double* q, int a, int b) {
  if (!scene.robot_pair_enabled(a, b)) return false;
  const auto sa = world_spheres(scene, a, q + scene.robots()[a].offset);
  const auto sb = world_spheres(scene, b, q + scene.robots()[b].offset);
  for (const auto& x : sa)
    for (const auto& y : sb)
      if (scene.link_pair_enabled(a, x.link, b, y.link) &&
          (x.centre - y.centre).norm() <= x.radius + y.radius)
        return true;
  return false;
}

Pose at(const Eigen::Vector3d& p) {
  return Pose(Eigen::Translation3d(p));
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

bool has_contact(const std::vector<Contact>& cs, ContactKind kind, const std::string& first,
                 const std::string& second) {
  return std::any_of(cs.begin(), cs.end(), [&](const Contact& c) {
    return c.kind == kind && c.first == first && c.second == second;
  });
}

std::string describe(const std::vector<Contact>& cs) {
  std::string s;
  for (const auto& c : cs)
    s += std::string(contact_kind_name(c.kind)) + " " + c.first + " " + c.second + "; ";
  return s.empty() ? "(none)" : s;
}

// "robot/link" -> (robot index, link name).
std::pair<int, std::string> split_link(const Scene& scene, const std::string& part) {
  const auto slash = part.find('/');
  return {scene.robot_index(part.substr(0, slash)), part.substr(slash + 1)};
}

// Validity from both kernels and from contacts(); all must agree with `expected`.
void expect_valid(SimdChecker& c, const std::vector<double>& q, bool expected,
                  const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(c.valid(q), expected) << "valid (single kernel)";
  EXPECT_EQ(c.valid_batch(q.data(), 1), expected) << "valid_batch (batch kernel)";
  const auto all = c.contacts(q.data(), true);
  EXPECT_EQ(all.empty(), expected) << "contacts: " << describe(all);
  EXPECT_EQ(c.contacts(q.data(), false).empty(), expected) << "first contact";
}

void expect_robot_valid(SimdChecker& c, int r, const std::vector<double>& q_robot, bool expected,
                        const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(c.robot_valid(r, q_robot.data()), expected) << "robot_valid (single kernel)";
  EXPECT_EQ(c.robot_valid_batch(r, q_robot.data(), 1), expected) << "robot_valid_batch";
}

// A named pose perturbed by normal noise, clamped to the joint limits.
std::vector<double> perturbed(const Scene& scene, std::vector<double> q, double sigma,
                              std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0.0, sigma);
  for (const auto& r : scene.robots())
    for (int j = 0; j < r.model->dof(); ++j) {
      double& v = q[r.offset + j];
      v = std::clamp(v + noise(rng), r.model->joints[j].lower, r.model->joints[j].upper);
    }
  return q;
}

// ---------------------------------------------------------------------------------------------
// Attachments.

class SimdAttachments : public ::testing::Test {
 protected:
  SimdAttachments() : checker(load_scene("panda_two_rod")) {
    q = named_pose(scene(), "panda_two_rod", "ready_pose");
  }
  Scene& scene() { return checker.scene(); }
  // A point beside panda0's rod near its tip, `gap` off its curved surface (plus probe radius).
  Eigen::Vector3d beside_rod(double gap, double probe) {
    const Attachment& rod = scene().attachments()[scene().attachment_index("panda0_rod")];
    const Pose rod_world = link_world(scene(), 0, rod.link, q.data()) * rod.pose;
    return rod_world *
           Eigen::Vector3d(rod.shape.radius + probe + gap, 0, 0.5 * rod.shape.length - 0.03);
  }
  SimdChecker checker;
  std::vector<double> q;
};

TEST_F(SimdAttachments, RodOnAnObstacleCollidesAndDetachingFreesIt) {
  expect_valid(checker, q, true, "ready_pose");
  const Attachment rod = scene().attachments()[scene().attachment_index("panda0_rod")];
  ASSERT_EQ(rod.shape.type, ShapeType::kCylinder);

  scene().add_obstacle(sphere_obstacle("probe", beside_rod(-0.002, 0.01), 0.01));
  expect_valid(checker, q, false, "probe on the rod");
  const auto contacts = checker.contacts(q.data(), true);
  ASSERT_EQ(contacts.size(), 1u) << describe(contacts);
  EXPECT_EQ(contacts[0].kind, ContactKind::kEnvironment);
  EXPECT_EQ(contacts[0].first, "attachment:panda0_rod");
  EXPECT_EQ(contacts[0].second, "probe");
  expect_robot_valid(checker, 0, robot_part(scene(), q, 0), false, "robot 0 carries the rod");
  expect_robot_valid(checker, 1, robot_part(scene(), q, 1), true, "robot 1 is clear");

  // 5 cm away: clear even of the rod's conservative sphere cover.
  scene().move_obstacle("probe", at(beside_rod(0.05, 0.01)));
  expect_valid(checker, q, true, "probe moved off the rod");
  scene().move_obstacle("probe", at(beside_rod(-0.002, 0.01)));
  expect_valid(checker, q, false, "probe back on the rod");

  scene().detach("panda0_rod");
  expect_valid(checker, q, true, "rod detached");
  expect_robot_valid(checker, 0, robot_part(scene(), q, 0), true, "rod detached");

  // A new object attached at run time: the same rod under another name.
  Attachment spare = rod;
  spare.name = "spare";
  scene().attach(spare);
  expect_valid(checker, q, false, "spare rod attached");
  const auto now = checker.contacts(q.data(), true);
  EXPECT_TRUE(has_contact(now, ContactKind::kEnvironment, "attachment:spare", "probe"))
      << describe(now);
  scene().detach("spare");
  expect_valid(checker, q, true, "spare rod detached");
}

TEST(SimdAttachment, HeldBallAgainstAnotherRobot) {
  SimdChecker checker(load_scene("panda_two"));
  Scene& scene = checker.scene();
  const auto q = named_pose(scene, "panda_two", "ready");
  expect_valid(checker, q, true, "ready");
  const auto q0 = robot_part(scene, q, 0), q1 = robot_part(scene, q, 1);
  ASSERT_TRUE(checker.robot_valid_against(1, q1.data(), 1, q.data(), false));  // frozen cache

  // A ball held by panda0's base, sitting on panda1's elbow.
  const WorldSphere elbow = first_sphere_of(scene, 1, "panda_link4", q1.data());
  Attachment ball;
  ball.name = "ball";
  ball.robot = 0;
  ball.link = "panda_link0";
  ball.shape.type = ShapeType::kSphere;
  ball.shape.radius = 0.03;
  ball.pose = link_world(scene, 0, "panda_link0", q0.data()).inverse() * at(elbow.centre);
  scene.attach(ball);

  expect_valid(checker, q, false, "ball on panda1's elbow");
  const auto contacts = checker.contacts(q.data(), true);
  ASSERT_FALSE(contacts.empty());
  for (const auto& c : contacts) {
    EXPECT_EQ(c.kind, ContactKind::kRobot);
    EXPECT_EQ(c.first, "attachment:ball");
    EXPECT_TRUE(starts_with(c.second, "panda1/")) << c.second;
  }
  EXPECT_TRUE(has_contact(contacts, ContactKind::kRobot, "attachment:ball", "panda1/panda_link4"))
      << describe(contacts);
  EXPECT_EQ(checker.colliding_pairs(q.data(), 1, {{0, 1}, {1, 0}}), (std::vector<char>{1, 1}));
  expect_robot_valid(checker, 0, q0, true, "robot 0 alone");
  // The frozen robot 0 now carries the ball: the cache must see the new attachment.
  EXPECT_FALSE(checker.robot_valid_against(1, q1.data(), 1, q.data(), false));
  EXPECT_FALSE(checker.robot_valid_against(0, q0.data(), 1, q.data(), true));

  scene.set_robot_pair_enabled(0, 1, false);
  expect_valid(checker, q, true, "robot pair disabled");
  EXPECT_TRUE(checker.robot_valid_against(1, q1.data(), 1, q.data(), false));
}

// Robot spheres meet an attachment's exact shape, not its sphere cover: a box 2 mm clear of
// every sphere is free, though its cover (one sphere around the cube) reaches far beyond.
TEST(SimdAttachment, ExactBoxAgainstRobotSpheres) {
  SimdChecker checker(load_scene("panda_two"));
  Scene& scene = checker.scene();
  const auto q = named_pose(scene, "panda_two", "ready");
  const auto q0 = robot_part(scene, q, 0), q1 = robot_part(scene, q, 1);
  const WorldSphere elbow = first_sphere_of(scene, 1, "panda_link4", q1.data());
  // Box centre beside panda1's elbow sphere, rotated off the axes.
  const Eigen::Vector3d centre = elbow.centre + Eigen::Vector3d(0.0, 0.0, elbow.radius + 0.09);
  const Eigen::Matrix3d rot =
      Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 1, 0.3).normalized()).toRotationMatrix();
  Pose box_world = at(centre);
  box_world.linear() = rot;

  // Spheres the box may hit: panda1's, and panda0's except link0 (the box hangs on it).
  std::vector<WorldSphere> spheres = world_spheres(scene, 1, q1.data());
  for (const auto& s : world_spheres(scene, 0, q0.data()))
    if (s.link != scene.robots()[0].model->link_index("panda_link0")) spheres.push_back(s);
  auto gap = [&](double half) {
    double g = std::numeric_limits<double>::infinity();
    for (const auto& s : spheres) {
      const Eigen::Vector3d local = rot.transpose() * (s.centre - centre);
      const Eigen::Vector3d out = (local.cwiseAbs().array() - half).max(0.0).matrix();
      g = std::min(g, out.norm() - s.radius);
    }
    return g;
  };
  // The cube's half size at which its gap is `target`, by bisection (the gap shrinks as it grows).
  auto half_for = [&](double target) {
    double lo = 0.0, hi = 0.3;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (gap(mid) > target ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  const Pose to_link0 = link_world(scene, 0, "panda_link0", q0.data()).inverse();
  for (const double target : {0.002, -0.002}) {
    const double half = half_for(target);
    ASSERT_GT(half, 0.01);
    ASSERT_NEAR(gap(half), target, 1e-9);
    Attachment box;
    box.name = "box";
    box.robot = 0;
    box.link = "panda_link0";
    box.shape.type = ShapeType::kBox;
    box.shape.size = Eigen::Vector3d::Constant(2 * half);
    box.pose = to_link0 * box_world;
    scene.attach(box);
    const double excess = SimdChecker::cover_shape(box.shape).excess;
    ASSERT_GT(excess, 0.01) << "the cover must reach well beyond the 2 mm gap";
    expect_valid(checker, q, target > 0, target > 0 ? "box 2 mm clear" : "box 2 mm into a sphere");
    EXPECT_EQ(checker.colliding_pairs(q.data(), 1, {{0, 1}})[0] != 0 ||
                  !checker.robot_valid(0, q0.data()),
              target < 0);
    scene.detach("box");
  }
}

// ---------------------------------------------------------------------------------------------
// Allowed contacts.

TEST(SimdAllowedContacts, RodTouchingItsOwnHand) {
  SimdChecker checker(load_scene("panda_two_rod"));
  Scene& scene = checker.scene();
  const auto q = named_pose(scene, "panda_two_rod", "ready_pose");
  const std::vector<std::string> allowed = {"panda_hand", "panda_leftfinger", "panda_rightfinger"};
  // As shipped, the 15 mm rod clears its hand by 12 mm and the fingers by 25 mm (the model's
  // spheres), so its allowed contacts never matter: nothing collides even with none allowed.
  for (const auto& link : allowed) scene.set_allowed_contact("panda0_rod", link, false);
  expect_valid(checker, q, true, "shipped rod, no contact allowed");
  scene.detach("panda0_rod");
  // A 45 mm rod in the same place reaches into the hand and both fingers.
  Attachment fat = load_scene("panda_two_rod").attachments()[0];
  ASSERT_EQ(fat.name, "panda0_rod");
  fat.shape.radius = 0.045;
  scene.attach(fat);
  expect_valid(checker, q, true, "thick rod touching only allowed links");

  for (const auto& link : allowed) scene.set_allowed_contact("panda0_rod", link, false);
  expect_valid(checker, q, false, "no contact allowed");
  const auto contacts = checker.contacts(q.data(), true);
  ASSERT_EQ(contacts.size(), 3u) << describe(contacts);
  std::set<std::string> touched;
  for (const auto& c : contacts) {
    EXPECT_EQ(c.kind, ContactKind::kSelf) << describe(contacts);
    EXPECT_EQ(c.second, "attachment:panda0_rod");
    const auto [r, link] = split_link(scene, c.first);
    EXPECT_EQ(r, 0) << c.first;
    EXPECT_TRUE(std::find(allowed.begin(), allowed.end(), link) != allowed.end()) << c.first;
    touched.insert(link);
  }
  expect_robot_valid(checker, 0, robot_part(scene, q, 0), false, "robot 0 self collision");
  expect_robot_valid(checker, 1, robot_part(scene, q, 1), true, "robot 1 untouched");

  for (const auto& link : allowed) scene.set_allowed_contact("panda0_rod", link, true);
  expect_valid(checker, q, true, "contacts allowed again");
  expect_robot_valid(checker, 0, robot_part(scene, q, 0), true, "allowed again");

  // Removing just one of them brings back exactly that contact.
  const std::string one = *touched.begin();
  scene.set_allowed_contact("panda0_rod", one, false);
  expect_valid(checker, q, false, "one contact disallowed");
  const auto single = checker.contacts(q.data(), true);
  ASSERT_EQ(single.size(), 1u) << describe(single);
  EXPECT_EQ(single[0].first, "panda0/" + one);
  EXPECT_EQ(single[0].second, "attachment:panda0_rod");
  scene.set_allowed_contact("panda0_rod", one, true);
  expect_valid(checker, q, true, "allowed again");
}

// The reverse: a held block that reaches into links it may not touch collides; allowing those
// links makes it valid, and disallowing one brings that contact back.
TEST(SimdAllowedContacts, AllowingTheTouchedLinksClearsTheBlock) {
  SimdChecker checker(load_scene("panda_two"));
  Scene& scene = checker.scene();
  const auto q = named_pose(scene, "panda_two", "ready");
  expect_valid(checker, q, true, "ready");
  Attachment block;
  block.name = "block";
  block.robot = 1;
  block.link = "panda_hand";
  block.shape.type = ShapeType::kBox;
  block.shape.size = Eigen::Vector3d(0.06, 0.06, 0.16);
  scene.attach(block);

  expect_valid(checker, q, false, "block in the hand");
  const auto contacts = checker.contacts(q.data(), true);
  ASSERT_FALSE(contacts.empty());
  for (const auto& c : contacts) {
    EXPECT_EQ(c.kind, ContactKind::kSelf);
    EXPECT_TRUE(starts_with(c.first, "panda1/")) << c.first;
    EXPECT_NE(c.first, "panda1/panda_hand") << "its own link is always allowed";
    EXPECT_EQ(c.second, "attachment:block");
  }
  for (const auto& c : contacts)
    scene.set_allowed_contact("block", split_link(scene, c.first).second, true);
  expect_valid(checker, q, true, "touched links allowed");
  expect_robot_valid(checker, 1, robot_part(scene, q, 1), true, "touched links allowed");

  const std::string link = split_link(scene, contacts[0].first).second;
  scene.set_allowed_contact("block", link, false);
  expect_valid(checker, q, false, "one link disallowed again");
  const auto again = checker.contacts(q.data(), true);
  ASSERT_EQ(again.size(), 1u) << describe(again);
  EXPECT_EQ(again[0].first, "panda1/" + link);
}

// ---------------------------------------------------------------------------------------------
// Pair filters.

TEST(SimdFilters, SelfLinkPairs) {
  SimdChecker checker(load_scene("panda_two"));
  Scene& scene = checker.scene();
  const auto q = with_robot(scene, named_pose(scene, "panda_two", "ready"), 0, kFolded);
  expect_valid(checker, q, false, "folded");
  expect_robot_valid(checker, 0, kFolded, false, "folded");
  const auto contacts = checker.contacts(q.data(), true);
  ASSERT_FALSE(contacts.empty());
  for (const auto& c : contacts) {
    EXPECT_EQ(c.kind, ContactKind::kSelf);
    EXPECT_TRUE(starts_with(c.first, "panda0/") && starts_with(c.second, "panda0/"))
        << c.first << " " << c.second;
  }
  for (const auto& c : contacts)
    scene.set_link_pair_enabled(0, split_link(scene, c.first).second, 0,
                                split_link(scene, c.second).second, false);
  expect_valid(checker, q, true, "reported self pairs disabled");
  expect_robot_valid(checker, 0, kFolded, true, "reported self pairs disabled");
  EXPECT_TRUE(checker.robot_valid_against(0, kFolded.data(), 1, q.data(), true));

  const auto [ra, la] = split_link(scene, contacts[0].first);
  const auto [rb, lb] = split_link(scene, contacts[0].second);
  scene.set_link_pair_enabled(rb, lb, ra, la, true);  // either order names the pair
  expect_valid(checker, q, false, "one pair re-enabled");
  expect_robot_valid(checker, 0, kFolded, false, "one pair re-enabled");
  const auto one = checker.contacts(q.data(), true);
  ASSERT_EQ(one.size(), 1u) << describe(one);
  EXPECT_EQ(one[0].first, contacts[0].first);
  EXPECT_EQ(one[0].second, contacts[0].second);
}

TEST(SimdFilters, InterRobotLinkPairs) {
  SimdChecker checker(load_scene("panda_two"));
  Scene& scene = checker.scene();
  const auto ready = named_pose(scene, "panda_two", "ready");
  const auto q = with_robot(scene, with_robot(scene, ready, 0, kReach), 1, kReach);
  expect_valid(checker, q, false, "reaching");
  const auto contacts = checker.contacts(q.data(), true);
  ASSERT_FALSE(contacts.empty());
  for (const auto& c : contacts) EXPECT_EQ(c.kind, ContactKind::kRobot) << c.first;
  for (const auto& c : contacts) {
    const auto [ra, la] = split_link(scene, c.first);
    const auto [rb, lb] = split_link(scene, c.second);
    scene.set_link_pair_enabled(ra, la, rb, lb, false);
  }
  expect_valid(checker, q, true, "reported link pairs disabled");
  EXPECT_EQ(checker.colliding_pairs(q.data(), 1, {{0, 1}}), std::vector<char>{0});
  EXPECT_TRUE(checker.robot_valid_against(0, kReach.data(), 1, q.data(), false));
  EXPECT_FALSE(robots_touch(scene, q.data(), 0, 1));

  const auto [ra, la] = split_link(scene, contacts.back().first);
  const auto [rb, lb] = split_link(scene, contacts.back().second);
  scene.set_link_pair_enabled(ra, la, rb, lb, true);
  expect_valid(checker, q, false, "one pair re-enabled");
  EXPECT_EQ(checker.colliding_pairs(q.data(), 1, {{0, 1}}), std::vector<char>{1});
  EXPECT_FALSE(checker.robot_valid_against(0, kReach.data(), 1, q.data(), false));
  EXPECT_FALSE(checker.robot_valid_against(1, kReach.data(), 1, q.data(), false));
  const auto one = checker.contacts(q.data(), true);
  ASSERT_EQ(one.size(), 1u) << describe(one);
  EXPECT_EQ(one[0].first, contacts.back().first);
  EXPECT_EQ(one[0].second, contacts.back().second);
}

TEST(SimdFilters, RobotPair) {
  SimdChecker checker(load_scene("panda_two"));
  Scene& scene = checker.scene();
  const auto ready = named_pose(scene, "panda_two", "ready");
  const auto q = with_robot(scene, with_robot(scene, ready, 0, kReach), 1, kReach);
  expect_valid(checker, q, false, "reaching");
  EXPECT_FALSE(checker.robot_valid_against(0, kReach.data(), 1, q.data(), false));

  scene.set_robot_pair_enabled(1, 0, false);
  expect_valid(checker, q, true, "robot pair disabled");
  EXPECT_EQ(checker.colliding_pairs(q.data(), 1, {{0, 1}}), std::vector<char>{0});
  EXPECT_TRUE(checker.robot_valid_against(0, kReach.data(), 1, q.data(), false));
  EXPECT_TRUE(checker.robot_valid_against(1, kReach.data(), 1, q.data(), true));
  EXPECT_TRUE(checker.motion_valid(ready, q));

  scene.set_robot_pair_enabled(0, 1, true);
  expect_valid(checker, q, false, "robot pair re-enabled");
  EXPECT_EQ(checker.colliding_pairs(q.data(), 1, {{0, 1}}), std::vector<char>{1});
  EXPECT_FALSE(checker.robot_valid_against(0, kReach.data(), 1, q.data(), false));
  EXPECT_FALSE(checker.motion_valid(ready, q));
}

TEST(SimdFilters, RobotObstacle) {
  SimdChecker checker(load_scene("panda_four"));
  Scene& scene = checker.scene();
  const auto q = named_pose(scene, "panda_four", "ready");
  expect_valid(checker, q, true, "ready");
  const auto q2 = robot_part(scene, q, 2);
  const WorldSphere elbow = first_sphere_of(scene, 2, "panda_link4", q2.data());
  scene.add_obstacle(sphere_obstacle("probe", elbow.centre, 0.03));
  expect_valid(checker, q, false, "probe on panda2's elbow");
  const auto contacts = checker.contacts(q.data(), true);
  EXPECT_TRUE(has_contact(contacts, ContactKind::kEnvironment, "panda2/panda_link4", "probe"))
      << describe(contacts);
  for (const auto& c : contacts) {
    EXPECT_EQ(c.kind, ContactKind::kEnvironment);
    EXPECT_TRUE(starts_with(c.first, "panda2/")) << c.first;
    EXPECT_EQ(c.second, "probe");
  }
  expect_robot_valid(checker, 2, q2, false, "probe on panda2");

  scene.set_robot_obstacle_enabled(2, "probe", false);
  expect_valid(checker, q, true, "panda2-probe disabled");
  expect_robot_valid(checker, 2, q2, true, "panda2-probe disabled");
  EXPECT_TRUE(checker.robot_valid_against(2, q2.data(), 1, q.data(), true));
  scene.set_robot_obstacle_enabled(0, "probe", false);  // the wrong robot changes nothing
  expect_valid(checker, q, true, "panda0-probe disabled too");
  scene.set_robot_obstacle_enabled(2, "probe", true);
  expect_valid(checker, q, false, "panda2-probe re-enabled");
  expect_robot_valid(checker, 2, q2, false, "panda2-probe re-enabled");
  EXPECT_FALSE(checker.robot_valid_against(2, q2.data(), 1, q.data(), true));
}

TEST_F(SimdAttachments, DisabledRobotObstacleExemptsTheAttachments) {
  scene().add_obstacle(sphere_obstacle("probe", beside_rod(-0.002, 0.01), 0.01));
  expect_valid(checker, q, false, "probe on the rod");
  scene().set_robot_obstacle_enabled(1, "probe", false);  // the other robot: no change
  expect_valid(checker, q, false, "panda1-probe disabled");
  scene().set_robot_obstacle_enabled(0, "probe", false);
  expect_valid(checker, q, true, "panda0-probe disabled");
  expect_robot_valid(checker, 0, robot_part(scene(), q, 0), true, "panda0-probe disabled");
  scene().set_robot_obstacle_enabled(0, "probe", true);
  expect_valid(checker, q, false, "panda0-probe re-enabled");
}

// ---------------------------------------------------------------------------------------------
// Bases.

TEST(SimdBase, MovedBaseIsHonoured) {
  SimdChecker checker(load_scene("panda_two"));
  Scene& scene = checker.scene();
  const auto q = named_pose(scene, "panda_two", "ready");
  const auto q0 = robot_part(scene, q, 0), q1 = robot_part(scene, q, 1);
  expect_valid(checker, q, true, "ready");
  ASSERT_TRUE(checker.robot_valid_against(0, q0.data(), 1, q.data(), false));  // frozen cache
  const Pose home = scene.robots()[1].base;

  scene.set_base(1, scene.robots()[0].base);  // both arms in one place
  expect_valid(checker, q, false, "panda1 on panda0's base");
  const auto first = checker.contacts(q.data(), false);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].kind, ContactKind::kRobot);
  EXPECT_EQ(checker.colliding_pairs(q.data(), 1, {{0, 1}}), std::vector<char>{1});
  EXPECT_FALSE(checker.robot_valid_against(0, q0.data(), 1, q.data(), false))
      << "the frozen panda1 must move with its base";
  EXPECT_FALSE(checker.robot_valid_against(1, q1.data(), 1, q.data(), false));
  expect_robot_valid(checker, 1, q1, true, "alone, the base pose does not matter here");

  // Lowered into the table: the environment, not the other arm.
  Pose sunk = home;
  sunk.translation().z() -= 0.1;
  sunk.translation().y() += 0.3;
  scene.set_base(1, sunk);
  expect_valid(checker, q, false, "panda1 sunk into the table");
  const auto contacts = checker.contacts(q.data(), true);
  ASSERT_FALSE(contacts.empty());
  for (const auto& c : contacts) {
    EXPECT_EQ(c.kind, ContactKind::kEnvironment) << c.first;
    EXPECT_TRUE(starts_with(c.first, "panda1/")) << c.first;
    EXPECT_TRUE(starts_with(c.second, "table_segment_")) << c.second;
  }
  expect_robot_valid(checker, 1, q1, false, "sunk");
  expect_robot_valid(checker, 0, q0, true, "panda0 untouched");
  EXPECT_TRUE(checker.robot_valid_against(0, q0.data(), 1, q.data(), false));

  scene.set_base(1, home);
  expect_valid(checker, q, true, "home again");
  expect_robot_valid(checker, 1, q1, true, "home again");
  EXPECT_TRUE(checker.robot_valid_against(0, q0.data(), 1, q.data(), false));
}

// An obstacle out of the arm's reach (culled from its cache) comes into reach with the base.
TEST(SimdBase, BaseMovedOntoAnObstacleOutOfReach) {
  SimdChecker checker(load_scene("panda_two"));
  Scene& scene = checker.scene();
  const auto q = named_pose(scene, "panda_two", "ready");
  const auto q1 = robot_part(scene, q, 1);
  const Eigen::Vector3d shift(0.0, 3.0, 0.5);
  const WorldSphere elbow = first_sphere_of(scene, 1, "panda_link4", q1.data());
  scene.add_obstacle(sphere_obstacle("far_ball", elbow.centre + shift, 0.02));
  expect_valid(checker, q, true, "ball 3 m away");
  expect_robot_valid(checker, 1, q1, true, "ball 3 m away");

  const Pose home = scene.robots()[1].base;
  Pose moved = home;
  moved.translation() += shift;
  scene.set_base(1, moved);
  expect_valid(checker, q, false, "base moved under the ball");
  expect_robot_valid(checker, 1, q1, false, "base moved under the ball");
  EXPECT_TRUE(has_contact(checker.contacts(q.data(), true), ContactKind::kEnvironment,
                          "panda1/panda_link4", "far_ball"));
  scene.set_base(1, home);
  expect_valid(checker, q, true, "home again");
}

// ---------------------------------------------------------------------------------------------
// Obstacles.

TEST(SimdObstacles, AddMoveRemoveAreHonouredByEveryQuery) {
  SimdChecker checker(load_scene("panda_four"));
  Scene& scene = checker.scene();
  const auto q = named_pose(scene, "panda_four", "ready");
  const auto q2 = robot_part(scene, q, 2);
  expect_valid(checker, q, true, "ready");
  EXPECT_TRUE(checker.motion_valid(q, q));

  const WorldSphere elbow = first_sphere_of(scene, 2, "panda_link4", q2.data());
  scene.add_obstacle(sphere_obstacle("probe", Eigen::Vector3d(0, 0, 3), 0.03));
  expect_valid(checker, q, true, "probe far above");
  expect_robot_valid(checker, 2, q2, true, "probe far above");

  auto expect_all = [&](bool free, const std::string& what) {
    SCOPED_TRACE(what);
    expect_valid(checker, q, free, what);
    expect_robot_valid(checker, 2, q2, free, what);
    EXPECT_EQ(checker.robot_valid_against(2, q2.data(), 1, q.data(), true), free);
    EXPECT_TRUE(checker.robot_valid_against(2, q2.data(), 1, q.data(), false));
    // A zero-length edge checks its end state.
    EXPECT_EQ(checker.motion_valid(q, q), free);
    EXPECT_EQ(checker.robot_motion_valid(2, q2.data(), q2.data()), free);
    const auto contacts = checker.contacts(q.data(), true);
    EXPECT_EQ(has_contact(contacts, ContactKind::kEnvironment, "panda2/panda_link4", "probe"),
              !free)
        << describe(contacts);
    for (const auto& c : contacts) EXPECT_EQ(c.second, "probe") << c.first;
    EXPECT_TRUE(checker.robot_valid(0, robot_part(scene, q, 0).data()));
  };
  scene.move_obstacle("probe", at(elbow.centre));
  expect_all(false, "probe moved onto panda2's elbow");
  scene.move_obstacle("probe", at(Eigen::Vector3d(0, 0, 3)));
  expect_all(true, "probe moved away");
  scene.move_obstacle("probe", at(elbow.centre));
  expect_all(false, "probe moved back");
  scene.remove_obstacle("probe");
  expect_all(true, "probe removed");
  scene.add_obstacle(sphere_obstacle("probe", elbow.centre, 0.01));
  expect_all(false, "probe added again");
  scene.remove_obstacle("probe");
  expect_all(true, "probe removed again");
}

// Each obstacle shape, tilted, on a link: found by both kernels, then lifted away.
TEST(SimdObstacles, EveryShapeOnALink) {
  SimdChecker checker(load_scene("panda_two"));
  Scene& scene = checker.scene();
  const auto q = named_pose(scene, "panda_two", "ready");
  const auto q0 = robot_part(scene, q, 0);
  const WorldSphere s = first_sphere_of(scene, 0, "panda_link3", q0.data());
  Pose pose = at(s.centre);
  pose.linear() =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, -1, 0.5).normalized()).toRotationMatrix();
  const Pose lifted = at(Eigen::Vector3d(0, 0, 1.5)) * pose;
  for (const ShapeType type :
       {ShapeType::kSphere, ShapeType::kBox, ShapeType::kCylinder, ShapeType::kCapsule}) {
    SCOPED_TRACE(shape_name(type));
    Obstacle o;
    o.name = std::string("thing_") + shape_name(type);
    o.shape.type = type;
    o.shape.radius = 0.01;
    o.shape.length = 0.04;
    o.shape.size = Eigen::Vector3d(0.01, 0.02, 0.03);
    o.pose = pose;
    scene.add_obstacle(o);
    expect_valid(checker, q, false, "on panda0's link3");
    EXPECT_TRUE(has_contact(checker.contacts(q.data(), true), ContactKind::kEnvironment,
                            "panda0/panda_link3", o.name));
    expect_robot_valid(checker, 0, q0, false, "on panda0's link3");
    scene.move_obstacle(o.name, lifted);
    expect_valid(checker, q, true, "lifted 1.5 m");
    scene.remove_obstacle(o.name);
  }
}

// Parts fixed to the base (link0, and what hangs on it) never move: obstacles touching them
// must still be found, named, filtered and forgotten like any other.
TEST(SimdObstacles, BaseFixedPartsAndTheirAttachments) {
  SimdChecker checker(load_scene("panda_two"));
  Scene& scene = checker.scene();
  const auto q = named_pose(scene, "panda_two", "ready");
  const auto q1 = robot_part(scene, q, 1);
  const WorldSphere base = first_sphere_of(scene, 1, "panda_link0", q1.data());
  const Eigen::Vector3d beside = base.centre + Eigen::Vector3d(0, -(base.radius + 0.02), 0);
  scene.add_obstacle(sphere_obstacle("post", beside, 0.021));
  expect_valid(checker, q, false, "post touching panda1's link0");
  expect_robot_valid(checker, 1, q1, false, "post touching panda1's link0");
  EXPECT_TRUE(has_contact(checker.contacts(q.data(), true), ContactKind::kEnvironment,
                          "panda1/panda_link0", "post"));
  EXPECT_FALSE(checker.robot_valid_against(1, q1.data(), 1, q.data(), true));
  EXPECT_FALSE(checker.motion_valid(q, q));
  scene.set_robot_obstacle_enabled(1, "post", false);
  expect_valid(checker, q, true, "panda1-post disabled");
  scene.set_robot_obstacle_enabled(1, "post", true);
  expect_valid(checker, q, false, "panda1-post re-enabled");
  scene.move_obstacle("post", at(base.centre + Eigen::Vector3d(0, -(base.radius + 0.05), 0)));
  expect_valid(checker, q, true, "post moved 3 cm away");
  expect_robot_valid(checker, 1, q1, true, "post moved 3 cm away");

  // The base moves onto the post: the fixed parts' contacts follow the base.
  const Pose home = scene.robots()[1].base;
  Pose shifted = home;
  shifted.translation().y() -= 0.03;
  scene.set_base(1, shifted);
  expect_valid(checker, q, false, "base shifted onto the post");
  scene.set_base(1, home);
  expect_valid(checker, q, true, "base home");

  // A ball hung on link0, 2.5 cm above the post's centre (radii 1 and 2.1 cm): its contacts too
  // are decided once per change.
  Attachment ball;
  ball.name = "ball";
  ball.robot = 1;
  ball.link = "panda_link0";
  ball.shape.type = ShapeType::kSphere;
  ball.shape.radius = 0.01;
  ball.pose = link_world(scene, 1, "panda_link0", q1.data()).inverse() *
              at(base.centre + Eigen::Vector3d(0, -(base.radius + 0.05), 0.025));
  scene.attach(ball);
  expect_valid(checker, q, false, "ball hung into the post");
  EXPECT_TRUE(has_contact(checker.contacts(q.data(), true), ContactKind::kEnvironment,
                          "attachment:ball", "post"));
  scene.detach("ball");
  expect_valid(checker, q, true, "ball detached");
  scene.remove_obstacle("post");
  expect_valid(checker, q, true, "post removed");
}

// ---------------------------------------------------------------------------------------------
// (c) colliding_pairs.

TEST(SimdQueries, CollidingPairsPerConfiguration) {
  SimdChecker checker(load_scene("panda_four"));
  const Scene& scene = checker.scene();
  const int n = scene.robot_count();
  std::vector<RobotPair> pairs;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) pairs.push_back({a, b});
  pairs.push_back({3, 1});  // reversed
  pairs.push_back({2, 2});  // a robot with itself: never a robot-robot contact

  // Named poses interleaved with random and perturbed configurations: a batch mixing colliding
  // and free configurations, longer than two registers.
  std::mt19937_64 rng(42);
  const auto poses = load_poses("panda_four", scene);
  std::vector<std::vector<double>> configs;
  const size_t count = 4 * static_cast<size_t>(checker.lanes()) + 5;
  for (size_t c = 0; configs.size() < count; ++c) {
    const auto& named = poses[c % poses.size()].config;
    configs.push_back(c % 4 == 0   ? named
                      : c % 4 == 1 ? perturbed(scene, named, 0.4, rng)
                                   : random_config(scene, rng));
  }
  std::vector<double> batch;
  for (const auto& c : configs) batch.insert(batch.end(), c.begin(), c.end());

  std::vector<char> expected;
  int hits = 0, misses = 0;
  for (const auto& c : configs)
    for (const auto& p : pairs) {
      const bool hit = p.a != p.b && robots_touch(scene, c.data(), p.a, p.b);
      expected.push_back(hit);
      (hit ? hits : misses)++;
    }
  std::printf("[colliding_pairs] %zu configurations: %d colliding pairs, %d free\n", count, hits,
              misses);
  ASSERT_GT(hits, 5);
  ASSERT_GT(misses, 5);
  const size_t np = pairs.size();
  for (const size_t k :
       {count, static_cast<size_t>(checker.lanes()) + 1, static_cast<size_t>(checker.lanes()),
        static_cast<size_t>(3), static_cast<size_t>(1)}) {
    SCOPED_TRACE("count " + std::to_string(k));
    const auto got = checker.colliding_pairs(batch.data(), k, pairs);
    ASSERT_EQ(got.size(), k * np);
    for (size_t c = 0; c < k; ++c)
      for (size_t p = 0; p < np; ++p)
        EXPECT_EQ(got[c * np + p] != 0, expected[c * np + p] != 0)
            << "configuration " << c << ", pair " << pairs[p].a << "-" << pairs[p].b;
  }
  // The same batch from an offset: configurations land in other lanes.
  const auto shifted = checker.colliding_pairs(batch.data() + 3 * scene.dof(), count - 3, pairs);
  for (size_t c = 0; c + 3 < count; ++c)
    for (size_t p = 0; p < np; ++p)
      EXPECT_EQ(shifted[c * np + p] != 0, expected[(c + 3) * np + p] != 0) << c << " " << p;

  // A disabled robot pair reports nothing; the others are unchanged.
  checker.scene().set_robot_pair_enabled(0, 1, false);
  const auto filtered = checker.colliding_pairs(batch.data(), count, pairs);
  for (size_t c = 0; c < count; ++c)
    for (size_t p = 0; p < np; ++p) {
      const bool off = (pairs[p].a == 0 && pairs[p].b == 1);
      EXPECT_EQ(filtered[c * np + p] != 0, !off && expected[c * np + p] != 0) << c << " " << p;
    }
}

// ---------------------------------------------------------------------------------------------
// (d) robot_valid_against.

TEST(SimdQueries, RobotValidAgainstFrozenOthers) {
  SimdChecker checker(load_scene("panda_four"));
  const Scene& scene = checker.scene();
  const int moving = 2;
  std::mt19937_64 rng(7);
  const auto ready = named_pose(scene, "panda_four", "ready");
  // Frozen `others`: a few composite configurations, some differing in one robot only.
  std::vector<std::vector<double>> others = {ready, named_pose(scene, "panda_four", "overlap"),
                                             named_pose(scene, "panda_four", "pile_up")};
  others.push_back(with_robot(scene, ready, 3, robot_part(scene, others[1], 3)));
  others.push_back(with_robot(scene, ready, 1, robot_part(scene, others[2], 1)));
  for (int i = 0; i < 3; ++i) others.push_back(perturbed(scene, ready, 0.5, rng));

  // Moving-robot configurations: its named joints, perturbed ones and random ones.
  std::vector<std::vector<double>> mine;
  for (const auto& p : load_poses("panda_four", scene))
    mine.push_back(robot_part(scene, p.config, moving));
  while (mine.size() < 2 * static_cast<size_t>(checker.lanes()) + 3)
    mine.push_back(random_robot_config(*scene.robots()[moving].model, rng));
  const int dof = scene.robots()[moving].model->dof();

  auto robot_robot_free = [&](const std::vector<double>& o, const std::vector<double>& m) {
    const auto composite = with_robot(scene, o, moving, m);
    for (int r = 0; r < scene.robot_count(); ++r)
      if (r != moving && robots_touch(scene, composite.data(), moving, r)) return false;
    return true;
  };

  int frees = 0, hits = 0;
  // Twice through, in an order that changes `others` between every call: the frozen cache must
  // follow.
  for (int round = 0; round < 2; ++round)
    for (size_t oi = 0; oi < others.size(); ++oi) {
      const auto& o = others[round == 0 ? oi : others.size() - 1 - oi];
      // The moving robot's own entries in `others` are ignored: fill them with something else.
      const auto o_garbage = with_robot(scene, o, moving, kFolded);
      bool all_free = true;
      std::vector<double> flat;
      for (size_t m = 0; m < mine.size(); ++m) {
        SCOPED_TRACE("others " + std::to_string(oi) + ", config " + std::to_string(m));
        const bool want = robot_robot_free(o, mine[m]);
        all_free = all_free && want;
        (want ? frees : hits)++;
        EXPECT_EQ(checker.robot_valid_against(moving, mine[m].data(), 1, o_garbage.data(), false),
                  want);
        const bool self_env = checker.robot_valid(moving, mine[m].data());
        EXPECT_EQ(checker.robot_valid_against(moving, mine[m].data(), 1, o.data(), true),
                  want && self_env);
        flat.insert(flat.end(), mine[m].begin(), mine[m].end());
      }
      EXPECT_EQ(checker.robot_valid_against(moving, flat.data(), mine.size(), o.data(), false),
                all_free);
      // The free ones together, in lanes.
      std::vector<double> free_flat;
      for (size_t m = 0; m < mine.size(); ++m)
        if (robot_robot_free(o, mine[m]))
          free_flat.insert(free_flat.end(), mine[m].begin(), mine[m].end());
      if (!free_flat.empty()) {
        EXPECT_TRUE(checker.robot_valid_against(moving, free_flat.data(), free_flat.size() / dof,
                                                o.data(), false));
      }
    }
  EXPECT_GT(frees, 10);
  EXPECT_GT(hits, 10);
}

TEST(SimdQueries, RobotValidAgainstPandaTwo) {
  SimdChecker checker(load_scene("panda_two"));
  const Scene& scene = checker.scene();
  const auto ready = named_pose(scene, "panda_two", "ready");
  const auto reach = with_robot(scene, with_robot(scene, ready, 0, kReach), 1, kReach);
  const auto ready0 = robot_part(scene, ready, 0);
  std::vector<double> mine = ready0;
  mine.insert(mine.end(), kReach.begin(), kReach.end());

  EXPECT_TRUE(checker.robot_valid_against(0, ready0.data(), 1, ready.data(), false));
  EXPECT_FALSE(checker.robot_valid_against(0, mine.data(), 2, ready.data(), false));
  EXPECT_FALSE(checker.robot_valid_against(0, ready0.data(), 1, reach.data(), false));
  EXPECT_TRUE(checker.robot_valid_against(0, ready0.data(), 1, ready.data(), false));
  EXPECT_FALSE(checker.robot_valid_against(0, ready0.data(), 1, reach.data(), true));
  EXPECT_TRUE(checker.robot_valid_batch(0, mine.data(), 2));  // alone, both are fine

  const auto others = with_robot(scene, ready, 0, kFolded);  // own entries ignored
  EXPECT_TRUE(checker.robot_valid_against(0, ready0.data(), 1, others.data(), true));
  EXPECT_FALSE(checker.robot_valid_against(0, kFolded.data(), 1, ready.data(), true));
  EXPECT_TRUE(checker.robot_valid_against(0, kFolded.data(), 1, ready.data(), false));
}

// ---------------------------------------------------------------------------------------------
// contacts() naming.

TEST(SimdQueries, ContactNamesAndKinds) {
  EXPECT_STREQ(contact_kind_name(ContactKind::kSelf), "self");
  EXPECT_STREQ(contact_kind_name(ContactKind::kEnvironment), "env");
  EXPECT_STREQ(contact_kind_name(ContactKind::kRobot), "robot");

  SimdChecker checker(load_scene("panda_two_rod"));
  Scene& scene = checker.scene();
  const auto ready = named_pose(scene, "panda_two_rod", "ready_pose");
  const auto q = with_robot(scene, with_robot(scene, ready, 0, kReach), 1, kReach);
  const auto all = checker.contacts(q.data(), true);
  ASSERT_FALSE(all.empty());
  const std::set<std::string> links = {
      "panda_link0",      "panda_link1",       "panda_link2",      "panda_link3", "panda_link4",
      "panda_link5",      "panda_link6",       "panda_link7",      "panda_link8", "panda_hand",
      "panda_leftfinger", "panda_rightfinger", "panda_grasptarget"};
  auto is_link = [&](const std::string& part, const std::string& robot) {
    return starts_with(part, robot + "/") && links.count(part.substr(robot.size() + 1)) == 1;
  };
  for (const auto& c : all) {
    SCOPED_TRACE(describe({c}));
    if (c.kind == ContactKind::kRobot) {
      EXPECT_TRUE(is_link(c.first, "panda0") || c.first == "attachment:panda0_rod");
      EXPECT_TRUE(is_link(c.second, "panda1") || c.second == "attachment:panda1_rod");
    } else if (c.kind == ContactKind::kSelf) {
      const bool robot0 = is_link(c.first, "panda0");
      EXPECT_TRUE(robot0 || is_link(c.first, "panda1"));
      EXPECT_TRUE(is_link(c.second, robot0 ? "panda0" : "panda1") ||
                  c.second == (robot0 ? "attachment:panda0_rod" : "attachment:panda1_rod"));
    } else {
      EXPECT_TRUE(starts_with(c.second, "table_segment_"));
    }
  }
  const auto first = checker.contacts(q.data(), false);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_TRUE(has_contact(all, first[0].kind, first[0].first, first[0].second));

  // Environment contacts name the obstacle; attachments are "attachment:NAME".
  const auto q1 = robot_part(scene, ready, 1);
  const WorldSphere elbow = first_sphere_of(scene, 1, "panda_link4", q1.data());
  scene.add_obstacle(sphere_obstacle("elbow ball", elbow.centre, 0.01));
  const Attachment& rod = scene.attachments()[scene.attachment_index("panda0_rod")];
  const Pose rod_world = link_world(scene, 0, rod.link, ready.data()) * rod.pose;
  scene.add_obstacle(sphere_obstacle("rod ball", rod_world * Eigen::Vector3d(0, 0, 0.22), 0.01));
  const auto env = checker.contacts(ready.data(), true);
  EXPECT_TRUE(has_contact(env, ContactKind::kEnvironment, "panda1/panda_link4", "elbow ball"))
      << describe(env);
  EXPECT_TRUE(has_contact(env, ContactKind::kEnvironment, "attachment:panda0_rod", "rod ball"))
      << describe(env);
  for (const auto& c : env) EXPECT_EQ(c.kind, ContactKind::kEnvironment) << describe({c});
  const auto env_first = checker.contacts(ready.data(), false);
  ASSERT_EQ(env_first.size(), 1u);
  EXPECT_TRUE(has_contact(env, env_first[0].kind, env_first[0].first, env_first[0].second));

  // Self: robot 0 folded; both parts are robot 0's.
  scene.remove_obstacle("elbow ball");
  scene.remove_obstacle("rod ball");
  scene.detach("panda0_rod");
  const auto folded = with_robot(scene, ready, 0, kFolded);
  const auto self = checker.contacts(folded.data(), true);
  ASSERT_FALSE(self.empty());
  for (const auto& c : self) {
    EXPECT_EQ(c.kind, ContactKind::kSelf) << describe({c});
    EXPECT_TRUE(is_link(c.first, "panda0") && is_link(c.second, "panda0")) << describe({c});
  }
}

// ---------------------------------------------------------------------------------------------
// valid(q) (single-configuration kernel) against valid_batch (batch kernel).

void expect_kernels_agree(SimdChecker& checker, const std::string& poses_file, int configs,
                          std::uint64_t seed) {
  const Scene& scene = checker.scene();
  const int dof = scene.dof();
  std::mt19937_64 rng(seed);
  std::vector<std::vector<double>> named;
  if (!poses_file.empty())
    for (const auto& p : load_poses(poses_file, scene)) named.push_back(p.config);
  if (named.empty()) named.push_back(std::vector<double>(dof, 0.0));
  // Half uniformly random, half near the named poses (mostly valid with several robots).
  std::vector<double> qs;
  qs.reserve(static_cast<size_t>(configs) * dof);
  for (int i = 0; i < configs; ++i) {
    const auto q = i % 2 ? random_config(scene, rng)
                         : perturbed(scene, named[(i / 2) % named.size()], i % 4 ? 0.3 : 0.1, rng);
    qs.insert(qs.end(), q.begin(), q.end());
  }
  std::vector<char> single(configs);
  int mismatches = 0, valid_count = 0;
  for (int i = 0; i < configs; ++i) {
    const double* q = qs.data() + static_cast<size_t>(i) * dof;
    single[i] = checker.valid(q);
    const bool batch = checker.valid_batch(q, 1);
    valid_count += single[i];
    if (single[i] != batch && ++mismatches <= 5)
      ADD_FAILURE() << scene.name() << " configuration " << i << ": valid " << bool(single[i])
                    << ", valid_batch " << batch << ", contacts "
                    << describe(checker.contacts(q, true));
  }
  EXPECT_EQ(mismatches, 0) << scene.name();
  EXPECT_GT(valid_count, configs / 20) << scene.name() << ": too few valid samples";
  EXPECT_LT(valid_count, configs - configs / 20) << scene.name() << ": too few invalid samples";
  int group_mismatches = 0;
  for (int i = 0; i + 8 <= configs; i += 8) {
    const bool all =
        std::all_of(single.begin() + i, single.begin() + i + 8, [](char v) { return v; });
    if (checker.valid_batch(qs.data() + static_cast<size_t>(i) * dof, 8) != all) ++group_mismatches;
  }
  EXPECT_EQ(group_mismatches, 0) << scene.name();
  // Groups that are all valid (the batch must not stop early on a false hit).
  std::vector<double> valid_qs;
  for (int i = 0; i < configs && valid_qs.size() < 200u * dof; ++i)
    if (single[i])
      valid_qs.insert(valid_qs.end(), qs.begin() + static_cast<size_t>(i) * dof,
                      qs.begin() + static_cast<size_t>(i + 1) * dof);
  EXPECT_TRUE(checker.valid_batch(valid_qs.data(), valid_qs.size() / dof)) << scene.name();

  // One robot alone: robot_valid (single kernel) against robot_valid_batch.
  int robot_mismatches = 0;
  for (int i = 0; i < configs / 4; ++i)
    for (int r = 0; r < scene.robot_count(); ++r) {
      const double* q = qs.data() + static_cast<size_t>(i) * dof + scene.robots()[r].offset;
      if (checker.robot_valid(r, q) != checker.robot_valid_batch(r, q, 1)) ++robot_mismatches;
    }
  EXPECT_EQ(robot_mismatches, 0) << scene.name();
}

TEST(SimdKernels, SingleAgreesWithBatchOnShippedScenes) {
  for (const std::string name :
       {"panda_single", "panda_two", "panda_two_rod", "panda_four", "panda_four_bins"}) {
    SCOPED_TRACE(name);
    SimdChecker checker(load_scene(name));
    expect_kernels_agree(checker, name == "panda_single" ? "" : name, 20000, 1234);
  }
}

// Obstacles of every shape (the shipped scenes have only boxes and spheres) and attachments of
// every shape, tilted, around two arms.
TEST(SimdKernels, SingleAgreesWithBatchOnEveryShape) {
  SimdChecker checker(load_scene("panda_two"));
  Scene& scene = checker.scene();
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const ShapeType types[] = {ShapeType::kSphere, ShapeType::kBox, ShapeType::kCylinder,
                             ShapeType::kCapsule};
  for (int i = 0; i < 8; ++i) {
    Obstacle o;
    o.name = "thing" + std::to_string(i);
    o.shape.type = types[i % 4];
    o.shape.radius = 0.02 + 0.01 * (i % 3);
    o.shape.length = 0.06 + 0.03 * (i % 2);
    o.shape.size = Eigen::Vector3d(0.04, 0.06, 0.1);
    o.pose = at(Eigen::Vector3d(0.8 * u(rng), 0.6 * u(rng), 0.55 + 0.35 * u(rng)));
    o.pose.linear() =
        Eigen::AngleAxisd(3 * u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized())
            .toRotationMatrix();
    scene.add_obstacle(o);
  }
  // Per robot: one shape held between the fingers, one strapped to the side of link3.
  for (int r = 0; r < 2; ++r)
    for (int k = 0; k < 2; ++k) {
      Attachment a;
      a.name = "held" + std::to_string(r) + "_" + std::to_string(k);
      a.robot = r;
      a.link = k == 0 ? "panda_hand" : "panda_link3";
      a.shape.type = types[2 * k + r];
      a.shape.radius = 0.02;
      a.shape.length = 0.08;
      a.shape.size = Eigen::Vector3d(0.03, 0.04, 0.05);
      a.pose = at(k == 0 ? Eigen::Vector3d(0.0, 0.0, 0.12) : Eigen::Vector3d(0.12, 0.0, 0.0));
      a.pose.linear() =
          Eigen::AngleAxisd(0.5 + k + r, Eigen::Vector3d(1, 0, 1).normalized()).toRotationMatrix();
      if (k == 0)
        a.allowed_contacts = {"panda_leftfinger", "panda_rightfinger", "panda_link7",
                              "panda_link8"};
      else
        a.allowed_contacts = {"panda_link2", "panda_link4"};
      scene.attach(a);
    }
  expect_kernels_agree(checker, "panda_two", 20000, 4321);
}

// ---------------------------------------------------------------------------------------------
// A scene assigned wholesale through scene() (as the FCL baseline's SceneReplacedWholesaleIsRebuilt
// does): the new scene's version counters may equal the old one's, so counters alone cannot
// tell that everything changed.

// Same robots, same number of obstacles (so equal version counters), different obstacles.
TEST(SimdScene, ReplacedWholesaleWithEqualVersionsIsRebuilt) {
  SimdChecker checker(load_scene("panda_two"));
  const auto q = named_pose(checker.scene(), "panda_two", "ready");
  expect_valid(checker, q, true, "panda_two ready");
  const Scene old = load_scene("panda_two");
  const WorldSphere elbow = first_sphere_of(old, 1, "panda_link4", robot_part(old, q, 1).data());
  std::vector<Obstacle> balls;
  for (size_t i = 0; i < old.obstacles().size(); ++i)
    balls.push_back(sphere_obstacle("ball" + std::to_string(i),
                                    elbow.centre + Eigen::Vector3d(0, 0, 0.01 * i), 0.03));
  checker.scene() = Scene("balls", old.robots(), balls, {});
  ASSERT_EQ(checker.scene().versions().obstacles, old.versions().obstacles);
  expect_valid(checker, q, false, "replaced by balls on panda1's elbow");
}

// A scene with more robots: the checker must grow with it. Run in a child process, as a stale
// checker writes past its buffers.
TEST(SimdSceneDeathTest, ReplacedWholesaleByMoreRobotsIsRebuilt) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        SimdChecker checker(load_scene("panda_two"));
        const bool ok2 = checker.valid(named_pose(checker.scene(), "panda_two", "ready"));
        checker.scene() = load_scene("panda_four");
        const Scene& scene = checker.scene();
        const auto ready = named_pose(scene, "panda_four", "ready");
        // Only panda2 collides (with itself): a checker that kept two robots misses it.
        const auto folded = with_robot(scene, ready, 2, kFolded);
        const bool ok = ok2 && checker.valid(ready) && checker.valid_batch(ready.data(), 1) &&
                        !checker.valid(folded) && !checker.valid_batch(folded.data(), 1);
        std::exit(ok ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
}

// ---------------------------------------------------------------------------------------------
// motion_valid.

// panda0's joint 1 swings its hand through a small ball placed on the way.
class SimdMotion : public ::testing::Test {
 protected:
  SimdMotion() : checker(load_scene("panda_two")) {
    a = named_pose(scene(), "panda_two", "ready");
    b = a;
    mid = a;
    b[0] += 1.6;
    mid[0] += 0.6;
    const WorldSphere hand = first_sphere_of(scene(), 0, "panda_hand", mid.data());
    scene().add_obstacle(sphere_obstacle("ball", hand.centre, 0.02));
  }
  Scene& scene() { return checker.scene(); }
  SimdChecker checker;
  std::vector<double> a, b, mid;
};

TEST_F(SimdMotion, MotionThroughACollidingStateFails) {
  expect_valid(checker, a, true, "a");
  expect_valid(checker, b, true, "b");
  expect_valid(checker, mid, false, "mid");
  EXPECT_FALSE(checker.motion_valid(a, b));
  EXPECT_FALSE(checker.motion_valid(b, a));
  EXPECT_FALSE(checker.robot_motion_valid(0, a.data(), b.data()));
  EXPECT_TRUE(checker.robot_motion_valid(1, a.data() + 7, b.data() + 7));

  auto near = a;
  near[0] += 0.05;
  EXPECT_TRUE(checker.motion_valid(a, near));
  EXPECT_TRUE(checker.robot_motion_valid(0, a.data(), near.data()));

  scene().remove_obstacle("ball");
  EXPECT_TRUE(checker.motion_valid(a, b));
  EXPECT_TRUE(checker.robot_motion_valid(0, a.data(), b.data()));
  scene().add_obstacle(
      sphere_obstacle("ball", first_sphere_of(scene(), 0, "panda_hand", mid.data()).centre, 0.02));
  EXPECT_FALSE(checker.motion_valid(a, b));
}

TEST_F(SimdMotion, DiscreteStartIsNotCheckedAndEndIs) {
  checker.set_discrete(true);
  // A zero-length edge checks its end, which is its start.
  EXPECT_TRUE(checker.motion_valid(a, a));
  EXPECT_FALSE(checker.motion_valid(mid, mid));
  EXPECT_FALSE(checker.robot_motion_valid(0, mid.data(), mid.data()));
  // Ending in the ball fails.
  EXPECT_FALSE(checker.motion_valid(a, mid));
  EXPECT_FALSE(checker.robot_motion_valid(0, a.data(), mid.data()));
  // The ball blocks joint 1 offsets of about 0.4 to 0.9; in steps of 0.5 from the colliding
  // `mid` (+0.6) the edge checks only +1.1 and +1.6.
  checker.set_resolution(0.5);
  ASSERT_TRUE(checker.valid(b));
  auto step = mid;
  step[0] += 0.5;
  ASSERT_TRUE(checker.valid(step));
  EXPECT_TRUE(checker.motion_valid(mid, b));
  EXPECT_TRUE(checker.robot_motion_valid(0, mid.data(), b.data()));
  EXPECT_FALSE(checker.motion_valid(b, mid));
  EXPECT_FALSE(checker.robot_motion_valid(0, b.data(), mid.data()));
  // An edge sampled too coarsely to hit the ball is reported free: only its end is checked.
  checker.set_resolution(10.0);
  EXPECT_TRUE(checker.motion_valid(a, b));
  EXPECT_FALSE(checker.motion_valid(a, mid));
  // Certified, the whole line counts, its start included.
  checker.set_discrete(false);
  EXPECT_FALSE(checker.motion_valid(a, b));
  EXPECT_FALSE(checker.motion_valid(mid, b));
  EXPECT_FALSE(checker.robot_motion_valid(0, mid.data(), b.data()));
}

// Long edges: more states than lanes, so the rake takes several passes.
TEST_F(SimdMotion, LongEdgesCheckEveryState) {
  checker.set_discrete(true);
  checker.set_resolution(0.01);  // 160 states from a to b
  EXPECT_FALSE(checker.motion_valid(a, b));
  EXPECT_FALSE(checker.robot_motion_valid(0, a.data(), b.data()));
  // Just the states before the ball: free.
  auto up_to = a;
  up_to[0] += 0.25;
  EXPECT_TRUE(checker.motion_valid(a, up_to));
  EXPECT_TRUE(checker.robot_motion_valid(0, a.data(), up_to.data()));
  // A thin ball hit by only a few consecutive states of a fine edge is still found.
  scene().remove_obstacle("ball");
  const WorldSphere hand = first_sphere_of(scene(), 0, "panda_hand", mid.data());
  scene().add_obstacle(sphere_obstacle("dot", hand.centre, 0.001));
  EXPECT_FALSE(checker.motion_valid(a, b));
  EXPECT_FALSE(checker.robot_motion_valid(0, a.data(), b.data()));
  // Robot 1 moving too does not change robot 0's states being checked.
  auto b2 = b;
  b2[7] += 0.3;
  EXPECT_FALSE(checker.motion_valid(a, b2));
}

}  // namespace
}  // namespace armada
