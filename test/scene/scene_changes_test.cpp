// Scene layer, changes: every mutation bumps the right version counter and changes what the
// filter queries return; every bad input throws armada::Error and leaves the scene as it was.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "armada/common/error.hpp"
#include "armada/model/robot_model.hpp"
#include "armada/scene/scene.hpp"
#include "support/temp_files.hpp"

namespace armada {
namespace {

using armada_test::throws_error_mentioning;

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

std::shared_ptr<const RobotModel> panda() {
  static const auto model =
      load_robot_model("config/robots/panda_vamp/panda_vamp.urdf", "config/robots/panda_vamp/panda_vamp.srdf");
  return model;
}

Shape box(double x, double y, double z) {
  Shape s;
  s.type = ShapeType::kBox;
  s.size = {x, y, z};
  return s;
}
Shape sphere(double r) {
  Shape s;
  s.type = ShapeType::kSphere;
  s.radius = r;
  return s;
}
Shape rodlike(ShapeType type, double r, double len) {
  Shape s;
  s.type = type;
  s.radius = r;
  s.length = len;
  return s;
}
Pose at(double x, double y, double z, double yaw = 0) {
  return pose_from_xyz_rpy({x, y, z}, {0, 0, yaw});
}
Obstacle obstacle(const std::string& name, const Shape& shape, const Pose& pose) {
  Obstacle o;
  o.name = name;
  o.shape = shape;
  o.pose = pose;
  return o;
}
Attachment attachment(const std::string& name, int robot, const std::string& link,
                      const Shape& shape, const Pose& pose, std::vector<std::string> allowed = {}) {
  Attachment a;
  a.name = name;
  a.robot = robot;
  a.link = link;
  a.shape = shape;
  a.pose = pose;
  a.allowed_contacts = std::move(allowed);
  return a;
}
SceneRobot robot(const std::string& name, const Pose& base) {
  SceneRobot r;
  r.name = name;
  r.model = panda();
  r.base = base;
  return r;
}

// Two Pandas facing each other, two obstacles, a rod in the right robot's hand.
Scene two_robot_scene() {
  return Scene("changes", {robot("left", at(0.4, 0, 0.1, M_PI)), robot("right", at(-0.4, 0, 0.1))},
               {obstacle("wall", box(0.1, 2, 1), at(0, 0, 0.5)),
                obstacle("ball", sphere(0.1), at(0, 0.5, 0.5))},
               {attachment("rod", 1, "panda_link8", rodlike(ShapeType::kCylinder, 0.01, 0.3),
                           at(0, 0, 0.1), {"panda_hand"})});
}

Pose with_nan_translation() {
  Pose p = at(0, 0, 0);
  p.translation().y() = kNaN;
  return p;
}
Pose with_inf_rotation() {
  Pose p = at(0, 0, 0);
  p.linear()(1, 2) = kInf;
  return p;
}

// ---------------------------------------------------------------------------------------------
// Everything observable about a scene, to prove a failed change left it untouched.

bool same_shape(const Shape& a, const Shape& b) {
  return a.type == b.type && a.size == b.size && a.radius == b.radius && a.length == b.length;
}
bool same_obstacle(const Obstacle& a, const Obstacle& b) {
  return a.name == b.name && same_shape(a.shape, b.shape) && a.pose.matrix() == b.pose.matrix();
}
bool same_attachment(const Attachment& a, const Attachment& b) {
  return a.name == b.name && a.robot == b.robot && a.link == b.link &&
         same_shape(a.shape, b.shape) && a.pose.matrix() == b.pose.matrix() &&
         a.allowed_contacts == b.allowed_contacts;
}

struct Snapshot {
  SceneVersions versions;
  std::vector<Obstacle> obstacles;
  std::vector<Attachment> attachments;
  std::vector<Pose> bases;
  std::vector<char> link_pairs, robot_pairs, robot_obstacles, may_touch;
};

Snapshot snapshot(const Scene& s) {
  Snapshot out;
  out.versions = s.versions();
  out.obstacles = s.obstacles();
  out.attachments = s.attachments();
  for (const auto& r : s.robots()) out.bases.push_back(r.base);
  const int n = s.robot_count();
  for (int ra = 0; ra < n; ++ra)
    for (int rb = 0; rb < n; ++rb) {
      if (ra != rb) out.robot_pairs.push_back(s.robot_pair_enabled(ra, rb));
      const int la_n = static_cast<int>(s.robots()[ra].model->links.size());
      const int lb_n = static_cast<int>(s.robots()[rb].model->links.size());
      for (int la = 0; la < la_n; ++la)
        for (int lb = 0; lb < lb_n; ++lb)
          if (ra != rb || la != lb) out.link_pairs.push_back(s.link_pair_enabled(ra, la, rb, lb));
    }
  for (int r = 0; r < n; ++r)
    for (int o = 0; o < static_cast<int>(s.obstacles().size()); ++o)
      out.robot_obstacles.push_back(s.robot_obstacle_enabled(r, o));
  for (int a = 0; a < static_cast<int>(s.attachments().size()); ++a) {
    const int links = static_cast<int>(s.robots()[s.attachments()[a].robot].model->links.size());
    for (int l = 0; l < links; ++l) out.may_touch.push_back(s.attachment_may_touch(a, l));
  }
  return out;
}

int differences(const std::vector<char>& a, const std::vector<char>& b) {
  if (a.size() != b.size()) return -1;
  int n = 0;
  for (size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
  return n;
}

::testing::AssertionResult unchanged(const Snapshot& before, const Scene& s) {
  const Snapshot now = snapshot(s);
  std::ostringstream why;
  const auto& v0 = before.versions;
  const auto& v1 = now.versions;
  if (v0.obstacles != v1.obstacles || v0.attachments != v1.attachments ||
      v0.filters != v1.filters || v0.bases != v1.bases)
    why << "versions changed; ";
  if (before.obstacles.size() != now.obstacles.size())
    why << "obstacle count changed; ";
  else
    for (size_t i = 0; i < now.obstacles.size(); ++i)
      if (!same_obstacle(before.obstacles[i], now.obstacles[i]))
        why << "obstacle " << i << " changed; ";
  if (before.attachments.size() != now.attachments.size())
    why << "attachment count changed; ";
  else
    for (size_t i = 0; i < now.attachments.size(); ++i)
      if (!same_attachment(before.attachments[i], now.attachments[i]))
        why << "attachment " << i << " changed; ";
  for (size_t i = 0; i < now.bases.size(); ++i)
    if (before.bases[i].matrix() != now.bases[i].matrix()) why << "base " << i << " changed; ";
  if (before.link_pairs != now.link_pairs) why << "link pair filters changed; ";
  if (before.robot_pairs != now.robot_pairs) why << "robot pair filters changed; ";
  if (before.robot_obstacles != now.robot_obstacles) why << "robot-obstacle filters changed; ";
  if (before.may_touch != now.may_touch) why << "allowed contacts changed; ";
  if (why.str().empty()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << why.str();
}

// Which counters moved: exactly `bumped` (names: obstacles, attachments, filters, base0, base1...)
// must have increased and every other one must be unchanged.
::testing::AssertionResult bumped_only(const SceneVersions& before, const SceneVersions& after,
                                       const std::vector<std::string>& bumped) {
  auto expected = [&](const std::string& name) {
    for (const auto& b : bumped)
      if (b == name) return true;
    return false;
  };
  std::ostringstream why;
  auto check = [&](const std::string& name, std::uint64_t b, std::uint64_t a) {
    if (expected(name) && !(a > b)) why << name << " not bumped (" << b << " -> " << a << "); ";
    if (!expected(name) && a != b) why << name << " changed (" << b << " -> " << a << "); ";
  };
  check("obstacles", before.obstacles, after.obstacles);
  check("attachments", before.attachments, after.attachments);
  check("filters", before.filters, after.filters);
  if (before.bases.size() != after.bases.size())
    return ::testing::AssertionFailure() << "bases resized";
  for (size_t i = 0; i < before.bases.size(); ++i)
    check("base" + std::to_string(i), before.bases[i], after.bases[i]);
  if (why.str().empty()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << why.str();
}

class SceneChanges : public ::testing::Test {
 protected:
  Scene scene = two_robot_scene();
  int link(const std::string& name) const { return panda()->link_index(name); }
  // Expects `f` to throw armada::Error (source "scene", naming `mentions`) and change nothing.
  template <class F>
  void expect_rejected(F&& f, std::vector<std::string> mentions) {
    const Snapshot before = snapshot(scene);
    mentions.insert(mentions.begin(), "scene");
    EXPECT_TRUE(throws_error_mentioning(f, mentions));
    EXPECT_TRUE(unchanged(before, scene));
  }
};

// ---------------------------------------------------------------------------------------------

TEST_F(SceneChanges, ConstructedScene) {
  EXPECT_EQ(scene.name(), "changes");
  ASSERT_EQ(scene.robot_count(), 2);
  EXPECT_EQ(scene.dof(), 14);
  EXPECT_EQ(scene.robots()[0].offset, 0);
  EXPECT_EQ(scene.robots()[1].offset, 7);
  EXPECT_EQ(scene.robot_index("right"), 1);
  EXPECT_EQ(scene.robot_index("middle"), -1);
  EXPECT_EQ(scene.obstacle_index("ball"), 1);
  EXPECT_EQ(scene.obstacle_index("ghost"), -1);
  EXPECT_EQ(scene.attachment_index("rod"), 0);
  EXPECT_EQ(scene.attachment_index("cup"), -1);
  EXPECT_EQ(scene.versions().bases.size(), 2u);
  EXPECT_TRUE(scene.robot_pair_enabled(0, 1));
  EXPECT_TRUE(scene.robot_pair_enabled(1, 0));
  EXPECT_FALSE(scene.robot_pair_enabled(0, 0));
  for (int r = 0; r < 2; ++r)
    for (int o = 0; o < 2; ++o) EXPECT_TRUE(scene.robot_obstacle_enabled(r, o));
  EXPECT_EQ(std::string(shape_name(ShapeType::kCapsule)), "capsule");
}

TEST(SceneConstruction, RejectsBadInput) {
  EXPECT_TRUE(throws_error_mentioning([] { Scene("s", {}, {}, {}); }, {"scene", "robots"}));
  SceneRobot no_model;
  no_model.name = "empty";
  EXPECT_TRUE(throws_error_mentioning([&] { Scene("s", {no_model}, {}, {}); },
                                      {"scene", "robots[0].model"}));
  EXPECT_TRUE(throws_error_mentioning(
      [] {
        Scene("s", {robot("a", at(0, 0, 0)), robot("a", at(1, 0, 0))}, {}, {});
      },
      {"scene", "robots[1].name", "'a'"}));
  EXPECT_TRUE(throws_error_mentioning(
      [] {
        Scene("s", {robot("a", at(0, 0, 0)), robot("b", with_nan_translation())}, {}, {});
      },
      {"scene", "robots[1].base"}));
  EXPECT_TRUE(throws_error_mentioning(
      [] {
        Scene("s", {robot("a", at(0, 0, 0))},
              {obstacle("x", sphere(1), at(0, 0, 0)), obstacle("x", sphere(1), at(1, 0, 0))}, {});
      },
      {"scene", "obstacle 'x'"}));
  EXPECT_TRUE(throws_error_mentioning(
      [] {
        Scene("s", {robot("a", at(0, 0, 0))}, {},
              {attachment("cup", 1, "panda_hand", sphere(0.02), at(0, 0, 0))});
      },
      {"scene", "attachment 'cup'", "out of range"}));
}

TEST_F(SceneChanges, SetBase) {
  const Snapshot before = snapshot(scene);
  const Pose moved = at(0.1, 0.2, 0.3, 0.4);
  scene.set_base(1, moved);
  EXPECT_TRUE(bumped_only(before.versions, scene.versions(), {"base1"}));
  EXPECT_EQ(scene.robots()[1].base.matrix(), moved.matrix());
  EXPECT_EQ(scene.robots()[0].base.matrix(), before.bases[0].matrix());
  const Snapshot second = snapshot(scene);
  scene.set_base(0, moved);
  EXPECT_TRUE(bumped_only(second.versions, scene.versions(), {"base0"}));

  expect_rejected([&] { scene.set_base(2, moved); }, {"2"});
  expect_rejected([&] { scene.set_base(-1, moved); }, {"-1"});
  expect_rejected([&] { scene.set_base(0, with_nan_translation()); }, {"base"});
  expect_rejected([&] { scene.set_base(1, with_inf_rotation()); }, {"base"});
}

TEST_F(SceneChanges, AddObstacle) {
  const Snapshot before = snapshot(scene);
  const Obstacle crate = obstacle("crate", box(0.3, 0.2, 0.1), at(0.5, 0.5, 0.2, 0.7));
  scene.add_obstacle(crate);
  EXPECT_TRUE(bumped_only(before.versions, scene.versions(), {"obstacles"}));
  ASSERT_EQ(scene.obstacles().size(), 3u);
  ASSERT_EQ(scene.obstacle_index("crate"), 2);
  EXPECT_TRUE(same_obstacle(scene.obstacles()[2], crate));
  EXPECT_TRUE(same_obstacle(scene.obstacles()[0], before.obstacles[0]));
  EXPECT_TRUE(scene.robot_obstacle_enabled(0, 2));
  EXPECT_TRUE(scene.robot_obstacle_enabled(1, 2));
  scene.add_obstacle(obstacle("pipe", rodlike(ShapeType::kCylinder, 0.05, 1), at(0, 0, 1)));
  scene.add_obstacle(obstacle("pill", rodlike(ShapeType::kCapsule, 0.05, 0.2), at(0, 0, 1)));
  EXPECT_EQ(scene.obstacles().size(), 5u);

  expect_rejected([&] { scene.add_obstacle(obstacle("wall", sphere(0.1), at(0, 0, 0))); },
                  {"obstacle 'wall'"});
  expect_rejected([&] { scene.add_obstacle(obstacle("", sphere(0.1), at(0, 0, 0))); }, {"name"});
  expect_rejected([&] { scene.add_obstacle(obstacle("n", sphere(0.1), with_nan_translation())); },
                  {"obstacle 'n'", "pose"});
  expect_rejected([&] { scene.add_obstacle(obstacle("n", sphere(0.1), with_inf_rotation())); },
                  {"obstacle 'n'", "pose"});
  expect_rejected([&] { scene.add_obstacle(obstacle("n", sphere(-0.1), at(0, 0, 0))); },
                  {"obstacle 'n'", "radius"});
  expect_rejected([&] { scene.add_obstacle(obstacle("n", sphere(kNaN), at(0, 0, 0))); },
                  {"obstacle 'n'", "radius"});
  expect_rejected([&] { scene.add_obstacle(obstacle("n", box(0.1, 0, 0.1), at(0, 0, 0))); },
                  {"obstacle 'n'", "size"});
  expect_rejected([&] { scene.add_obstacle(obstacle("n", box(0.1, 0.1, kInf), at(0, 0, 0))); },
                  {"obstacle 'n'", "size"});
  expect_rejected(
      [&] {
        scene.add_obstacle(obstacle("n", rodlike(ShapeType::kCylinder, 0.1, kInf), at(0, 0, 0)));
      },
      {"obstacle 'n'", "length"});
  expect_rejected(
      [&] {
        scene.add_obstacle(obstacle("n", rodlike(ShapeType::kCapsule, -1, 0.2), at(0, 0, 0)));
      },
      {"obstacle 'n'", "radius"});
}

// Positions and sizes beyond the workspace bound: float32 at 1e8 m resolves metres, and a
// checker would report contacts wrong (README, "Scenes"). Refused everywhere, the scene kept.
TEST_F(SceneChanges, RefusesPositionsAndSizesBeyondTheWorkspace) {
  const double far = 2 * kWorkspaceBound;
  expect_rejected([&] { scene.add_obstacle(obstacle("n", sphere(0.1), at(far, 0, 0))); },
                  {"obstacle 'n'", "pose", "1e4"});
  expect_rejected([&] { scene.add_obstacle(obstacle("n", sphere(3e7), at(0, 0, 0))); },
                  {"obstacle 'n'", "radius", "1e4"});
  expect_rejected([&] { scene.add_obstacle(obstacle("n", box(0.1, far, 0.1), at(0, 0, 0))); },
                  {"obstacle 'n'", "size"});
  expect_rejected(
      [&] {
        scene.add_obstacle(obstacle("n", rodlike(ShapeType::kCylinder, 0.1, far), at(0, 0, 0)));
      },
      {"obstacle 'n'", "length"});
  expect_rejected([&] { scene.move_obstacle("ball", at(0, -far, 0)); }, {"ball", "pose"});
  expect_rejected([&] { scene.set_base(0, at(1e8 + 3.9, 0, 0)); }, {"base", "1e4"});
  expect_rejected(
      [&] {
        scene.attach(attachment("far", 0, "panda_hand", sphere(0.01), at(0, 0, far)));
      },
      {"attachment 'far'", "pose"});
  // At the bound itself, still accepted.
  scene.add_obstacle(obstacle("edge", sphere(0.1), at(kWorkspaceBound, 0, 0)));
  EXPECT_EQ(scene.obstacle_index("edge"), 2);
  EXPECT_TRUE(throws_error_mentioning(
      [&] {
        Scene("far", {robot("left", at(0, far, 0))}, {}, {});
      },
      {"robots[0].base", "1e4"}));
}

// Names that could mean two things are refused: a robot's name (set_collision_pair would
// toggle the robot pair), a "/" (robot/link parts), "attachment:" (attached objects in
// contacts), and names of more than 256 characters.
TEST_F(SceneChanges, RefusesAmbiguousNames) {
  for (const std::string& bad : std::vector<std::string>{"left", "left/panda_hand", "attachment:x",
                                                      std::string(257, 'n')}) {
    SCOPED_TRACE(bad.substr(0, 20));
    expect_rejected([&] { scene.add_obstacle(obstacle(bad, sphere(0.1), at(0, 0, 1))); },
                    {"obstacle.name"});
    expect_rejected(
        [&] { scene.attach(attachment(bad, 0, "panda_hand", sphere(0.01), at(0, 0, 0.1))); },
        {"attachment.name"});
  }
  scene.add_obstacle(obstacle(std::string(256, 'n'), sphere(0.1), at(0, 0, 1)));
  EXPECT_EQ(scene.obstacles().size(), 3u);
}

TEST_F(SceneChanges, MoveObstacle) {
  const Snapshot before = snapshot(scene);
  const Pose target = at(1, 2, 3, 0.5);
  scene.move_obstacle("ball", target);
  EXPECT_TRUE(bumped_only(before.versions, scene.versions(), {"obstacles"}));
  EXPECT_EQ(scene.obstacle_index("ball"), 1);
  EXPECT_EQ(scene.obstacles()[1].pose.matrix(), target.matrix());
  EXPECT_TRUE(same_shape(scene.obstacles()[1].shape, before.obstacles[1].shape));
  EXPECT_TRUE(same_obstacle(scene.obstacles()[0], before.obstacles[0]));

  expect_rejected([&] { scene.move_obstacle("ghost", target); }, {"ghost"});
  expect_rejected([&] { scene.move_obstacle("ball", with_nan_translation()); }, {"ball", "pose"});
  expect_rejected([&] { scene.move_obstacle("wall", with_inf_rotation()); }, {"wall", "pose"});
}

TEST_F(SceneChanges, RemoveObstacle) {
  const Snapshot before = snapshot(scene);
  scene.remove_obstacle("wall");
  EXPECT_TRUE(bumped_only(before.versions, scene.versions(), {"obstacles"}));
  ASSERT_EQ(scene.obstacles().size(), 1u);
  EXPECT_EQ(scene.obstacle_index("wall"), -1);
  EXPECT_EQ(scene.obstacle_index("ball"), 0);
  EXPECT_TRUE(same_obstacle(scene.obstacles()[0], before.obstacles[1]));

  expect_rejected([&] { scene.remove_obstacle("wall"); }, {"wall"});
  expect_rejected([&] { scene.remove_obstacle(""); }, {"obstacle"});
}

TEST_F(SceneChanges, Attach) {
  const Snapshot before = snapshot(scene);
  const Attachment cup = attachment("cup", 0, "panda_hand", sphere(0.04), at(0, 0, 0.1),
                                    {"panda_leftfinger", "panda_rightfinger"});
  scene.attach(cup);
  EXPECT_TRUE(bumped_only(before.versions, scene.versions(), {"attachments"}));
  ASSERT_EQ(scene.attachment_index("cup"), 1);
  EXPECT_TRUE(same_attachment(scene.attachments()[1], cup));
  EXPECT_TRUE(same_attachment(scene.attachments()[0], before.attachments[0]));
  EXPECT_TRUE(scene.attachment_may_touch(1, link("panda_hand")));  // the link it hangs on
  EXPECT_TRUE(scene.attachment_may_touch(1, link("panda_leftfinger")));
  EXPECT_TRUE(scene.attachment_may_touch(1, link("panda_rightfinger")));
  EXPECT_FALSE(scene.attachment_may_touch(1, link("panda_link7")));
  EXPECT_FALSE(scene.attachment_may_touch(1, link("panda_link0")));

  const Shape s = sphere(0.02);
  expect_rejected([&] { scene.attach(attachment("rod", 0, "panda_hand", s, at(0, 0, 0))); },
                  {"attachment 'rod'"});
  expect_rejected([&] { scene.attach(attachment("", 0, "panda_hand", s, at(0, 0, 0))); }, {"name"});
  expect_rejected([&] { scene.attach(attachment("n", 0, "panda_palm", s, at(0, 0, 0))); },
                  {"attachment 'n'", "panda_palm", "left"});
  expect_rejected([&] { scene.attach(attachment("n", 2, "panda_hand", s, at(0, 0, 0))); },
                  {"attachment 'n'", "2"});
  expect_rejected([&] { scene.attach(attachment("n", -1, "panda_hand", s, at(0, 0, 0))); },
                  {"attachment 'n'", "-1"});
  expect_rejected(
      [&] { scene.attach(attachment("n", 1, "panda_hand", s, at(0, 0, 0), {"panda_thumb"})); },
      {"attachment 'n'", "allowed_contacts", "panda_thumb"});
  expect_rejected(
      [&] { scene.attach(attachment("n", 1, "panda_hand", s, with_nan_translation())); },
      {"attachment 'n'", "pose"});
  expect_rejected([&] { scene.attach(attachment("n", 1, "panda_hand", sphere(0), at(0, 0, 0))); },
                  {"attachment 'n'", "radius"});
  expect_rejected(
      [&] {
        scene.attach(attachment("n", 1, "panda_hand", rodlike(ShapeType::kCylinder, 0.01, kNaN),
                                at(0, 0, 0)));
      },
      {"attachment 'n'", "length"});
}

TEST_F(SceneChanges, Detach) {
  const Snapshot before = snapshot(scene);
  scene.detach("rod");
  EXPECT_TRUE(bumped_only(before.versions, scene.versions(), {"attachments"}));
  EXPECT_TRUE(scene.attachments().empty());
  EXPECT_EQ(scene.attachment_index("rod"), -1);

  expect_rejected([&] { scene.detach("rod"); }, {"rod"});
  expect_rejected([&] { scene.detach("cup"); }, {"cup"});
}

TEST_F(SceneChanges, SetAllowedContact) {
  const int rod = scene.attachment_index("rod");
  EXPECT_TRUE(scene.attachment_may_touch(rod, link("panda_link8")));
  EXPECT_TRUE(scene.attachment_may_touch(rod, link("panda_hand")));
  EXPECT_FALSE(scene.attachment_may_touch(rod, link("panda_link7")));

  Snapshot before = snapshot(scene);
  scene.set_allowed_contact("rod", "panda_link7", true);
  EXPECT_TRUE(bumped_only(before.versions, scene.versions(), {"attachments"}));
  EXPECT_TRUE(scene.attachment_may_touch(rod, link("panda_link7")));
  EXPECT_EQ(differences(before.may_touch, snapshot(scene).may_touch), 1);

  before = snapshot(scene);
  scene.set_allowed_contact("rod", "panda_hand", false);
  EXPECT_TRUE(bumped_only(before.versions, scene.versions(), {"attachments"}));
  EXPECT_FALSE(scene.attachment_may_touch(rod, link("panda_hand")));
  EXPECT_TRUE(scene.attachment_may_touch(rod, link("panda_link7")));

  // The link it hangs on is always allowed: disallowing it is refused with the reason rather
  // than answered as if it took effect.
  expect_rejected([&] { scene.set_allowed_contact("rod", "panda_link8", false); },
                  {"panda_link8", "holds the object"});
  EXPECT_TRUE(scene.attachment_may_touch(rod, link("panda_link8")));
  scene.set_allowed_contact("rod", "panda_link8", true);  // allowing it again is harmless

  expect_rejected([&] { scene.set_allowed_contact("cup", "panda_hand", true); }, {"cup"});
  expect_rejected([&] { scene.set_allowed_contact("rod", "panda_thumb", true); },
                  {"rod", "panda_thumb"});
}

TEST_F(SceneChanges, EnableSrdfDisabledSelfPair) {
  const int l1 = link("panda_link1"), l2 = link("panda_link2");
  ASSERT_FALSE(scene.link_pair_enabled(0, l1, 0, l2));  // "Adjacent" in the SRDF
  ASSERT_FALSE(scene.link_pair_enabled(1, l1, 1, l2));
  Snapshot before = snapshot(scene);
  scene.set_link_pair_enabled(0, "panda_link1", 0, "panda_link2", true);
  EXPECT_TRUE(bumped_only(before.versions, scene.versions(), {"filters"}));
  EXPECT_TRUE(scene.link_pair_enabled(0, l1, 0, l2));
  EXPECT_TRUE(scene.link_pair_enabled(0, l2, 0, l1));
  EXPECT_FALSE(scene.link_pair_enabled(1, l1, 1, l2));                       // only robot 0
  EXPECT_EQ(differences(before.link_pairs, snapshot(scene).link_pairs), 2);  // both orders

  before = snapshot(scene);
  scene.set_link_pair_enabled(0, "panda_link2", 0, "panda_link1", false);  // swapped arguments
  EXPECT_TRUE(bumped_only(before.versions, scene.versions(), {"filters"}));
  EXPECT_FALSE(scene.link_pair_enabled(0, l1, 0, l2));
  EXPECT_FALSE(scene.link_pair_enabled(0, l2, 0, l1));
}

TEST_F(SceneChanges, DisableSelfPair) {
  const int l0 = link("panda_link0"), l5 = link("panda_link5");
  ASSERT_TRUE(scene.link_pair_enabled(1, l0, 1, l5));
  const Snapshot before = snapshot(scene);
  scene.set_link_pair_enabled(1, "panda_link5", 1, "panda_link0", false);
  EXPECT_TRUE(bumped_only(before.versions, scene.versions(), {"filters"}));
  EXPECT_FALSE(scene.link_pair_enabled(1, l0, 1, l5));
  EXPECT_FALSE(scene.link_pair_enabled(1, l5, 1, l0));
  EXPECT_TRUE(scene.link_pair_enabled(0, l0, 0, l5));
  EXPECT_EQ(differences(before.link_pairs, snapshot(scene).link_pairs), 2);
  // Setting the value it already has keeps it.
  scene.set_link_pair_enabled(1, "panda_link0", 1, "panda_link5", false);
  EXPECT_FALSE(scene.link_pair_enabled(1, l0, 1, l5));
  scene.set_link_pair_enabled(1, "panda_link0", 1, "panda_link5", true);
  EXPECT_TRUE(scene.link_pair_enabled(1, l0, 1, l5));
  EXPECT_EQ(snapshot(scene).link_pairs, before.link_pairs);
}

TEST_F(SceneChanges, InterRobotPair) {
  const int hand = link("panda_hand"), l8 = link("panda_link8");
  ASSERT_TRUE(scene.link_pair_enabled(0, hand, 1, l8));
  Snapshot before = snapshot(scene);
  scene.set_link_pair_enabled(0, "panda_hand", 1, "panda_link8", false);
  EXPECT_TRUE(bumped_only(before.versions, scene.versions(), {"filters"}));
  EXPECT_FALSE(scene.link_pair_enabled(0, hand, 1, l8));
  EXPECT_FALSE(scene.link_pair_enabled(1, l8, 0, hand));
  EXPECT_TRUE(scene.link_pair_enabled(0, l8, 1, hand));  // the mirrored pair is another pair
  EXPECT_TRUE(scene.link_pair_enabled(0, hand, 1, hand));
  EXPECT_EQ(differences(before.link_pairs, snapshot(scene).link_pairs), 2);
  // The same link on two robots is a valid pair.
  before = snapshot(scene);
  scene.set_link_pair_enabled(1, "panda_hand", 0, "panda_hand", false);
  EXPECT_TRUE(bumped_only(before.versions, scene.versions(), {"filters"}));
  EXPECT_FALSE(scene.link_pair_enabled(0, hand, 1, hand));
  scene.set_link_pair_enabled(1, "panda_link8", 0, "panda_hand", true);
  EXPECT_TRUE(scene.link_pair_enabled(0, hand, 1, l8));
}

TEST_F(SceneChanges, LinkPairBadInput) {
  expect_rejected([&] { scene.set_link_pair_enabled(2, "panda_hand", 0, "panda_hand", false); },
                  {"link_a", "2"});
  expect_rejected([&] { scene.set_link_pair_enabled(0, "panda_hand", -1, "panda_hand", false); },
                  {"link_b", "-1"});
  expect_rejected([&] { scene.set_link_pair_enabled(0, "panda_palm", 1, "panda_hand", false); },
                  {"panda_palm"});
  expect_rejected([&] { scene.set_link_pair_enabled(0, "panda_hand", 1, "panda_palm", true); },
                  {"panda_palm"});
  expect_rejected([&] { scene.set_link_pair_enabled(1, "panda_hand", 1, "panda_hand", true); },
                  {"'right/panda_hand' cannot pair with itself"});
}

TEST_F(SceneChanges, RobotPair) {
  Scene three("three", {robot("a", at(0, 0, 0)), robot("b", at(1, 0, 0)), robot("c", at(2, 0, 0))},
              {}, {});
  Snapshot before = snapshot(three);
  three.set_robot_pair_enabled(2, 0, false);
  EXPECT_TRUE(bumped_only(before.versions, three.versions(), {"filters"}));
  EXPECT_FALSE(three.robot_pair_enabled(0, 2));
  EXPECT_FALSE(three.robot_pair_enabled(2, 0));
  EXPECT_TRUE(three.robot_pair_enabled(0, 1));
  EXPECT_TRUE(three.robot_pair_enabled(1, 2));
  before = snapshot(three);
  three.set_robot_pair_enabled(0, 2, true);
  EXPECT_TRUE(bumped_only(before.versions, three.versions(), {"filters"}));
  EXPECT_TRUE(three.robot_pair_enabled(2, 0));

  before = snapshot(scene);
  scene.set_robot_pair_enabled(0, 1, false);
  EXPECT_TRUE(bumped_only(before.versions, scene.versions(), {"filters"}));
  EXPECT_FALSE(scene.robot_pair_enabled(1, 0));
  expect_rejected([&] { scene.set_robot_pair_enabled(1, 1, true); },
                  {"robot pair", "'right' cannot pair with itself"});
  expect_rejected([&] { scene.set_robot_pair_enabled(0, 2, true); },
                  {"robot pair", "index 2 out of range"});
  expect_rejected([&] { scene.set_robot_pair_enabled(-1, 0, true); },
                  {"robot pair", "index -1 out of range"});
}

TEST_F(SceneChanges, RobotObstacle) {
  const int ball = scene.obstacle_index("ball"), wall = scene.obstacle_index("wall");
  Snapshot before = snapshot(scene);
  scene.set_robot_obstacle_enabled(0, "ball", false);
  EXPECT_TRUE(bumped_only(before.versions, scene.versions(), {"filters"}));
  EXPECT_FALSE(scene.robot_obstacle_enabled(0, ball));
  EXPECT_TRUE(scene.robot_obstacle_enabled(1, ball));
  EXPECT_TRUE(scene.robot_obstacle_enabled(0, wall));
  EXPECT_EQ(differences(before.robot_obstacles, snapshot(scene).robot_obstacles), 1);

  // The filter follows the obstacle when an earlier one is removed.
  scene.remove_obstacle("wall");
  ASSERT_EQ(scene.obstacle_index("ball"), 0);
  EXPECT_FALSE(scene.robot_obstacle_enabled(0, 0));
  EXPECT_TRUE(scene.robot_obstacle_enabled(1, 0));

  before = snapshot(scene);
  scene.set_robot_obstacle_enabled(0, "ball", true);
  EXPECT_TRUE(bumped_only(before.versions, scene.versions(), {"filters"}));
  EXPECT_TRUE(scene.robot_obstacle_enabled(0, 0));

  expect_rejected([&] { scene.set_robot_obstacle_enabled(2, "ball", false); }, {"2"});
  expect_rejected([&] { scene.set_robot_obstacle_enabled(-1, "ball", false); }, {"-1"});
  expect_rejected([&] { scene.set_robot_obstacle_enabled(0, "wall", false); }, {"wall"});
}

// The overrides name every change from the defaults, and replaying them on the scene as
// loaded gives back the same filters.
TEST_F(SceneChanges, FilterOverridesRestoreTheFilters) {
  const Scene loaded = scene;
  EXPECT_TRUE(scene.filter_overrides().empty());
  scene.set_robot_pair_enabled(1, 0, false);
  scene.set_link_pair_enabled(0, "panda_link1", 0, "panda_link2", true);  // SRDF-disabled
  scene.set_link_pair_enabled(1, "panda_hand", 0, "panda_link8", false);
  scene.set_robot_obstacle_enabled(1, "ball", false);
  const auto overrides = scene.filter_overrides();
  ASSERT_EQ(overrides.size(), 4u);
  EXPECT_EQ(overrides[0].first, "left");
  EXPECT_EQ(overrides[0].second, "right");
  EXPECT_FALSE(overrides[0].enabled);
  EXPECT_EQ(overrides[1].first, "left/panda_link1");
  EXPECT_EQ(overrides[1].second, "left/panda_link2");
  EXPECT_TRUE(overrides[1].enabled);
  EXPECT_EQ(overrides[2].first, "left/panda_link8");
  EXPECT_EQ(overrides[2].second, "right/panda_hand");
  EXPECT_FALSE(overrides[2].enabled);
  EXPECT_EQ(overrides[3].first, "right");
  EXPECT_EQ(overrides[3].second, "ball");
  EXPECT_FALSE(overrides[3].enabled);

  Scene replayed = loaded;
  for (const auto& o : overrides) {
    const auto slash_a = o.first.find('/'), slash_b = o.second.find('/');
    const int ra = replayed.robot_index(o.first.substr(0, slash_a));
    if (slash_a != std::string::npos)
      replayed.set_link_pair_enabled(ra, o.first.substr(slash_a + 1),
                                     replayed.robot_index(o.second.substr(0, slash_b)),
                                     o.second.substr(slash_b + 1), o.enabled);
    else if (replayed.robot_index(o.second) >= 0)
      replayed.set_robot_pair_enabled(ra, replayed.robot_index(o.second), o.enabled);
    else
      replayed.set_robot_obstacle_enabled(ra, o.second, o.enabled);
  }
  const Snapshot want = snapshot(scene), got = snapshot(replayed);
  EXPECT_EQ(got.link_pairs, want.link_pairs);
  EXPECT_EQ(got.robot_obstacles, want.robot_obstacles);
  EXPECT_EQ(got.robot_pairs, want.robot_pairs);
}

TEST_F(SceneChanges, CheckConfig) {
  std::vector<double> q(14, 0.0);
  EXPECT_NO_THROW(scene.check_config(q.data(), 14, "request"));
  // Exactly at the limits is fine.
  for (int r = 0; r < 2; ++r)
    for (int j = 0; j < 7; ++j)
      q[7 * r + j] = r == 0 ? panda()->joints[j].lower : panda()->joints[j].upper;
  EXPECT_NO_THROW(scene.check_config(q.data(), 14, "request"));

  q.assign(14, 0.0);
  EXPECT_TRUE(throws_error_mentioning([&] { scene.check_config(q.data(), 13, "request"); },
                                      {"request", "14", "13"}));
  EXPECT_TRUE(throws_error_mentioning([&] { scene.check_config(q.data(), 7, "request"); },
                                      {"request", "14", "7"}));
  q[9] = kNaN;
  EXPECT_TRUE(throws_error_mentioning([&] { scene.check_config(q.data(), 14, "request"); },
                                      {"request", "right/panda_joint3", "finite"}));
  q[9] = 0;
  q[0] = kInf;
  EXPECT_TRUE(throws_error_mentioning([&] { scene.check_config(q.data(), 14, "request"); },
                                      {"left/panda_joint1"}));
  q[0] = 0;
  q[3] = 0.1;  // joint 4 upper limit is 0.0873
  EXPECT_TRUE(throws_error_mentioning([&] { scene.check_config(q.data(), 14, "goal"); },
                                      {"goal", "left/panda_joint4", "limits"}));
  q[3] = 0;
  q[12] = -0.1;  // joint 6 lower limit is -0.0873
  EXPECT_TRUE(throws_error_mentioning([&] { scene.check_config(q.data(), 14, "goal"); },
                                      {"goal", "right/panda_joint6", "limits"}));
  q[12] = 0;
  q[8] = 1.9;  // joint 2 is +-1.8326
  EXPECT_TRUE(throws_error_mentioning([&] { scene.check_config(q.data(), 14, "goal"); },
                                      {"right/panda_joint2"}));
}

}  // namespace
}  // namespace armada
