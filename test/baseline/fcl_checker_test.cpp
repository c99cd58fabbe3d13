// The FCL baseline against situations whose answer follows from the kinematics alone: geometry
// is placed where the model's own FK says a link or attachment is, so a wrong transform, filter,
// contact name or stale cache changes the answer.
#include "armada/baseline/fcl_checker.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "armada/scene/scene_loader.hpp"
#include "support/scene_helpers.hpp"

namespace armada {
namespace {

Pose link_world(const Scene& scene, int r, const std::string& link, const std::vector<double>& q) {
  const auto& sr = scene.robots()[r];
  return sr.base * sr.model->link_poses(q.data() + sr.offset)[sr.model->link_index(link)];
}

struct WorldSphere {
  Eigen::Vector3d centre;
  double radius;
};

// Robot r's collision spheres in the world, straight from the model.
std::vector<WorldSphere> world_spheres(const Scene& scene, int r, const std::vector<double>& q) {
  const auto& sr = scene.robots()[r];
  const auto frames = sr.model->frame_poses(q.data() + sr.offset);
  std::vector<WorldSphere> out;
  for (const auto& link : sr.model->links)
    for (const auto& s : link.spheres)
      out.push_back({sr.base * frames[link.frame] * s.center, s.radius});
  return out;
}

WorldSphere first_sphere_of(const Scene& scene, int r, const std::string& link,
                            const std::vector<double>& q) {
  const auto& sr = scene.robots()[r];
  const auto& info = sr.model->links[sr.model->link_index(link)];
  const auto frames = sr.model->frame_poses(q.data() + sr.offset);
  return {sr.base * frames[info.frame] * info.spheres.at(0).center, info.spheres.at(0).radius};
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

bool has_contact(const std::vector<Contact>& cs, ContactKind kind, const std::string& first,
                 const std::string& second) {
  return std::any_of(cs.begin(), cs.end(), [&](const Contact& c) {
    return c.kind == kind && starts_with(c.first, first) && starts_with(c.second, second);
  });
}

bool mentions(const std::vector<Contact>& cs, const std::string& part) {
  return std::any_of(cs.begin(), cs.end(),
                     [&](const Contact& c) { return c.first == part || c.second == part; });
}

// "robot/link" -> (robot index, link name).
std::pair<int, std::string> split_link(const Scene& scene, const std::string& part) {
  const auto slash = part.find('/');
  return {scene.robot_index(part.substr(0, slash)), part.substr(slash + 1)};
}

TEST(FclChecker, NamedReadyPosesAreFree) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"panda_four", {"ready", "up", "down", "center"}},
      {"panda_two", {"ready", "coop_up", "tiled_down"}},
      {"panda_two_rod", {"ready_pose", "left_up"}},
      {"panda_four_bins", {"ready_pose", "up"}}};
  for (const auto& [file, names] : cases) {
    FclChecker checker(load_scene(file));
    for (const auto& name : names) {
      SCOPED_TRACE(file + " " + name);
      const auto q = named_pose(checker.scene(), file, name);
      EXPECT_TRUE(checker.valid(q));
      EXPECT_TRUE(checker.contacts(q.data(), true).empty());
      EXPECT_GT(checker.clearance(q), 0.0);
      for (int r = 0; r < checker.scene().robot_count(); ++r)
        EXPECT_TRUE(checker.robot_valid(r, robot_part(checker.scene(), q, r).data()));
    }
  }
}

TEST(FclChecker, ArmsReachingIntoEachOtherAreARobotContact) {
  FclChecker checker(load_scene("panda_two"));
  const Scene& scene = checker.scene();
  const auto ready = named_pose(scene, "panda_two", "ready");
  const auto q = with_robot(scene, with_robot(scene, ready, 0, kReach), 1, kReach);

  EXPECT_FALSE(checker.valid(q));
  const auto first = checker.contacts(q.data(), false);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].kind, ContactKind::kRobot);
  EXPECT_TRUE(starts_with(first[0].first, "panda0/")) << first[0].first;
  EXPECT_TRUE(starts_with(first[0].second, "panda1/")) << first[0].second;
  const auto all = checker.contacts(q.data(), true);
  EXPECT_GT(all.size(), 1u);
  for (const auto& c : all) EXPECT_EQ(c.kind, ContactKind::kRobot) << c.first << " " << c.second;
  EXPECT_TRUE(has_contact(all, first[0].kind, first[0].first, first[0].second));
  EXPECT_LT(checker.clearance(q), 0.0);
  // Each arm alone is fine.
  EXPECT_TRUE(checker.robot_valid(0, kReach.data()));
  EXPECT_TRUE(checker.robot_valid(1, kReach.data()));

  checker.scene().set_robot_pair_enabled(0, 1, false);
  EXPECT_TRUE(checker.valid(q));
  EXPECT_GT(checker.clearance(q), 0.0);
  checker.scene().set_robot_pair_enabled(0, 1, true);
  EXPECT_FALSE(checker.valid(q));
}

TEST(FclChecker, DisablingTheReportedLinkPairsClearsTheContacts) {
  for (const bool self : {false, true}) {
    SCOPED_TRACE(self ? "self" : "robot-robot");
    FclChecker checker(load_scene("panda_two"));
    Scene& scene = checker.scene();
    auto q = named_pose(scene, "panda_two", "ready");
    q = self ? with_robot(scene, q, 0, kFolded)
             : with_robot(scene, with_robot(scene, q, 0, kReach), 1, kReach);
    const auto contacts = checker.contacts(q.data(), true);
    ASSERT_FALSE(contacts.empty());
    for (const auto& c : contacts) {
      EXPECT_EQ(c.kind, self ? ContactKind::kSelf : ContactKind::kRobot);
      const auto [ra, la] = split_link(scene, c.first);
      const auto [rb, lb] = split_link(scene, c.second);
      if (self) {
        EXPECT_TRUE(ra == 0 && rb == 0) << c.first << " " << c.second;
      }
      scene.set_link_pair_enabled(ra, la, rb, lb, false);
    }
    EXPECT_TRUE(checker.valid(q));
    EXPECT_EQ(checker.robot_valid(0, kFolded.data()), self);
  }
}

TEST(FclChecker, ObstacleOnAnArmIsFoundFilteredAndForgotten) {
  FclChecker checker(load_scene("panda_four"));
  Scene& scene = checker.scene();
  const auto q = named_pose(scene, "panda_four", "ready");
  ASSERT_TRUE(checker.valid(q));  // caches built before the scene changes

  const WorldSphere elbow = first_sphere_of(scene, 2, "panda_link4", q);
  scene.add_obstacle(sphere_obstacle("probe", elbow.centre, 0.03));
  EXPECT_FALSE(checker.valid(q));
  const auto contacts = checker.contacts(q.data(), true);
  EXPECT_TRUE(has_contact(contacts, ContactKind::kEnvironment, "panda2/", "probe"));
  for (const auto& c : contacts) EXPECT_EQ(c.second, "probe") << c.first;
  EXPECT_FALSE(checker.robot_valid(2, robot_part(scene, q, 2).data()));
  EXPECT_TRUE(checker.robot_valid(0, robot_part(scene, q, 0).data()));
  const auto q2 = robot_part(scene, q, 2);
  EXPECT_FALSE(checker.robot_valid_against(2, q2.data(), 1, q.data(), true));
  EXPECT_TRUE(checker.robot_valid_against(2, q2.data(), 1, q.data(), false));
  EXPECT_LT(checker.clearance(q), 0.0);

  scene.set_robot_obstacle_enabled(2, "probe", false);
  EXPECT_TRUE(checker.valid(q));
  scene.set_robot_obstacle_enabled(0, "probe", false);  // the wrong robot changes nothing
  scene.set_robot_obstacle_enabled(2, "probe", true);
  EXPECT_FALSE(checker.valid(q));

  Pose away = Pose::Identity();
  away.translation() = Eigen::Vector3d(0, 0, 3);
  scene.move_obstacle("probe", away);
  EXPECT_TRUE(checker.valid(q));
  scene.move_obstacle("probe", Pose(Eigen::Translation3d(elbow.centre)));
  EXPECT_FALSE(checker.valid(q));
  scene.remove_obstacle("probe");
  EXPECT_TRUE(checker.valid(q));
  EXPECT_TRUE(checker.contacts(q.data(), true).empty());
}

TEST(FclChecker, AttachmentIsItsExactCylinder) {
  FclChecker checker(load_scene("panda_two_rod"));
  Scene& scene = checker.scene();
  const auto q = named_pose(scene, "panda_two_rod", "ready_pose");
  ASSERT_TRUE(checker.valid(q));
  const Attachment& rod = scene.attachments()[scene.attachment_index("panda0_rod")];
  ASSERT_EQ(rod.shape.type, ShapeType::kCylinder);
  const Pose rod_world = link_world(scene, 0, rod.link, q) * rod.pose;
  // Near the rod's tip, on its side: well away from the hand.
  const double along = 0.5 * rod.shape.length - 0.03, probe = 0.01;
  const auto side = [&](double gap) {
    return rod_world * Eigen::Vector3d(rod.shape.radius + probe + gap, 0, along);
  };

  scene.add_obstacle(sphere_obstacle("probe", side(-0.002), probe));
  const auto contacts = checker.contacts(q.data(), true);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].kind, ContactKind::kEnvironment);
  EXPECT_EQ(contacts[0].first, "attachment:panda0_rod");
  EXPECT_EQ(contacts[0].second, "probe");
  EXPECT_FALSE(checker.robot_valid(0, robot_part(scene, q, 0).data()));
  EXPECT_NEAR(checker.clearance(q), -0.002, 1e-6);

  // 2 mm off the curved surface is free: no sphere cover, no padding.
  scene.move_obstacle("probe", Pose(Eigen::Translation3d(side(0.002))));
  EXPECT_TRUE(checker.valid(q));
  EXPECT_NEAR(checker.clearance(q), 0.002, 1e-6);

  // Beyond the flat end face, not beside the curved surface.
  const Eigen::Vector3d beyond_end =
      rod_world * Eigen::Vector3d(0, 0, 0.5 * rod.shape.length + probe + 0.002);
  scene.move_obstacle("probe", Pose(Eigen::Translation3d(beyond_end)));
  EXPECT_TRUE(checker.valid(q));

  scene.move_obstacle("probe", Pose(Eigen::Translation3d(side(-0.002))));
  scene.detach("panda0_rod");
  EXPECT_TRUE(checker.valid(q));
}

TEST(FclChecker, AttachmentAgainstAnotherRobot) {
  FclChecker checker(load_scene("panda_two"));
  Scene& scene = checker.scene();
  const auto q = named_pose(scene, "panda_two", "ready");
  ASSERT_TRUE(checker.valid(q));
  // A ball held by panda0's base, sitting on panda1's elbow.
  const WorldSphere elbow = first_sphere_of(scene, 1, "panda_link4", q);
  Attachment ball;
  ball.name = "ball";
  ball.robot = 0;
  ball.link = "panda_link0";
  ball.shape.type = ShapeType::kSphere;
  ball.shape.radius = 0.03;
  ball.pose =
      link_world(scene, 0, "panda_link0", q).inverse() * Pose(Eigen::Translation3d(elbow.centre));
  scene.attach(ball);

  const auto contacts = checker.contacts(q.data(), true);
  EXPECT_TRUE(has_contact(contacts, ContactKind::kRobot, "attachment:ball", "panda1/"));
  for (const auto& c : contacts) EXPECT_EQ(c.first, "attachment:ball") << c.second;
  EXPECT_EQ(checker.colliding_pairs(q.data(), 1, {{0, 1}}), std::vector<char>{1});
  EXPECT_TRUE(checker.robot_valid(0, robot_part(scene, q, 0).data()));
  scene.set_robot_pair_enabled(0, 1, false);
  EXPECT_TRUE(checker.valid(q));
}

TEST(FclChecker, AllowedContactsAreHonoured) {
  FclChecker checker(load_scene("panda_two"));
  Scene& scene = checker.scene();
  const auto q = named_pose(scene, "panda_two", "ready");
  ASSERT_TRUE(checker.valid(q));
  // A block held in the hand, big enough to swallow the fingers and reach into link7.
  Attachment block;
  block.name = "block";
  block.robot = 1;
  block.link = "panda_hand";
  block.shape.type = ShapeType::kBox;
  block.shape.size = Eigen::Vector3d(0.06, 0.06, 0.16);
  scene.attach(block);

  auto contacts = checker.contacts(q.data(), true);
  ASSERT_FALSE(contacts.empty());
  EXPECT_FALSE(mentions(contacts, "panda1/panda_hand"));  // its own link is always allowed
  for (const auto& c : contacts) {
    EXPECT_EQ(c.kind, ContactKind::kSelf);
    EXPECT_TRUE(starts_with(c.first, "panda1/")) << c.first;
    EXPECT_EQ(c.second, "attachment:block");
  }
  for (const auto& c : contacts)
    scene.set_allowed_contact("block", split_link(scene, c.first).second, true);
  EXPECT_TRUE(checker.valid(q));

  const std::string link = split_link(scene, contacts[0].first).second;
  scene.set_allowed_contact("block", link, false);
  contacts = checker.contacts(q.data(), true);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].first, "panda1/" + link);
}

TEST(FclChecker, MovedBaseIsHonoured) {
  FclChecker checker(load_scene("panda_two"));
  Scene& scene = checker.scene();
  const auto q = named_pose(scene, "panda_two", "ready");
  ASSERT_TRUE(checker.valid(q));
  const Pose home = scene.robots()[1].base;

  scene.set_base(1, scene.robots()[0].base);  // both arms in one place
  EXPECT_FALSE(checker.valid(q));
  const auto first = checker.contacts(q.data(), false);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].kind, ContactKind::kRobot);

  // Lowered into the table: the environment, not the other arm.
  Pose sunk = home;
  sunk.translation().z() -= 0.1;
  sunk.translation().y() += 0.3;
  scene.set_base(1, sunk);
  const auto contacts = checker.contacts(q.data(), true);
  ASSERT_FALSE(contacts.empty());
  for (const auto& c : contacts) EXPECT_EQ(c.kind, ContactKind::kEnvironment) << c.first;
  EXPECT_TRUE(has_contact(contacts, ContactKind::kEnvironment, "panda1/panda_link0", "table"));

  scene.set_base(1, home);
  EXPECT_TRUE(checker.valid(q));
}

// panda0's joint 1 swings its hand through a small ball placed on the way.
class FclMotion : public ::testing::Test {
 protected:
  FclMotion() : checker(load_scene("panda_two")) {
    a = named_pose(scene(), "panda_two", "ready");
    b = a;
    mid = a;
    b[0] += 1.6;
    mid[0] += 0.6;
    const WorldSphere hand = first_sphere_of(scene(), 0, "panda_hand", mid);
    scene().add_obstacle(sphere_obstacle("ball", hand.centre, 0.02));
  }
  Scene& scene() { return checker.scene(); }
  FclChecker checker;
  std::vector<double> a, b, mid;
};

TEST_F(FclMotion, MotionThroughACollidingStateFails) {
  ASSERT_TRUE(checker.valid(a));
  ASSERT_TRUE(checker.valid(b));
  ASSERT_FALSE(checker.valid(mid));
  EXPECT_FALSE(checker.motion_valid(a, b));
  EXPECT_FALSE(checker.motion_valid(b, a));
  EXPECT_FALSE(checker.robot_motion_valid(0, a.data(), b.data()));
  EXPECT_TRUE(checker.robot_motion_valid(1, a.data() + 7, b.data() + 7));

  auto near = a;
  near[0] += 0.05;
  EXPECT_TRUE(checker.motion_valid(a, near));
  EXPECT_TRUE(checker.robot_motion_valid(0, a.data(), near.data()));
  EXPECT_TRUE(checker.motion_valid(a, a));  // a zero-length edge checks its end, a itself

  scene().remove_obstacle("ball");
  EXPECT_TRUE(checker.motion_valid(a, b));
}

TEST_F(FclMotion, DiscreteStartIsNotCheckedAndEndIs) {
  ASSERT_TRUE(checker.valid(b));
  checker.set_discrete(true);
  // The ball blocks joint 1 offsets of about 0.4 to 0.9; in steps of 0.5 from the colliding
  // `mid` (+0.6) the edge checks only +1.1 and +1.6.
  checker.set_resolution(0.5);
  EXPECT_TRUE(checker.motion_valid(mid, b));
  EXPECT_TRUE(checker.robot_motion_valid(0, mid.data(), b.data()));
  EXPECT_FALSE(checker.motion_valid(b, mid));
  EXPECT_FALSE(checker.robot_motion_valid(0, b.data(), mid.data()));
  // An edge longer than the ball but sampled too coarsely to hit it is reported free.
  checker.set_resolution(10.0);
  EXPECT_TRUE(checker.motion_valid(a, b));
  // Certified, the whole line counts, its start included.
  checker.set_discrete(false);
  EXPECT_FALSE(checker.motion_valid(a, b));
  EXPECT_FALSE(checker.motion_valid(mid, b));
  EXPECT_FALSE(checker.robot_motion_valid(0, mid.data(), b.data()));
}

TEST(FclChecker, CollidingPairsAndRobotValidAgainst) {
  FclChecker checker(load_scene("panda_two"));
  const Scene& scene = checker.scene();
  const auto ready = named_pose(scene, "panda_two", "ready");
  const auto reach = with_robot(scene, with_robot(scene, ready, 0, kReach), 1, kReach);
  std::vector<double> batch = ready;
  batch.insert(batch.end(), reach.begin(), reach.end());

  const std::vector<RobotPair> pairs = {{0, 1}, {1, 0}, {0, 0}};
  EXPECT_EQ(checker.colliding_pairs(batch.data(), 2, pairs), (std::vector<char>{0, 0, 0, 1, 1, 0}));
  EXPECT_TRUE(checker.valid_batch(ready.data(), 1));
  EXPECT_FALSE(checker.valid_batch(batch.data(), 2));

  const auto ready0 = robot_part(scene, ready, 0);
  std::vector<double> mine = ready0;
  mine.insert(mine.end(), kReach.begin(), kReach.end());
  EXPECT_TRUE(checker.robot_valid_against(0, ready0.data(), 1, ready.data(), false));
  EXPECT_FALSE(checker.robot_valid_against(0, mine.data(), 2, ready.data(), false));
  EXPECT_FALSE(checker.robot_valid_against(0, ready0.data(), 1, reach.data(), false));
  EXPECT_TRUE(checker.robot_valid_batch(0, mine.data(), 2));  // alone, both are fine

  // The moving robot's own entries in `others` are ignored.
  const auto others = with_robot(scene, ready, 0, kFolded);
  EXPECT_TRUE(checker.robot_valid_against(0, ready0.data(), 1, others.data(), true));
  const auto folded_batch = std::vector<double>(kFolded);
  EXPECT_FALSE(checker.robot_valid_against(0, folded_batch.data(), 1, ready.data(), true));
  EXPECT_TRUE(checker.robot_valid_against(0, folded_batch.data(), 1, ready.data(), false));
}

TEST(FclChecker, CollidingPairsAgreeWithContacts) {
  FclChecker checker(load_scene("panda_four"));
  const Scene& scene = checker.scene();
  const int n = scene.robot_count();
  std::vector<RobotPair> pairs;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) pairs.push_back({a, b});

  const auto ready = named_pose(scene, "panda_four", "ready");
  EXPECT_EQ(checker.colliding_pairs(ready.data(), 1, pairs), std::vector<char>(pairs.size(), 0));
  const auto overlap = named_pose(scene, "panda_four", "overlap");
  std::set<std::pair<int, int>> touching;
  for (const auto& c : checker.contacts(overlap.data(), true))
    if (c.kind == ContactKind::kRobot)
      touching.insert({split_link(scene, c.first).first, split_link(scene, c.second).first});
  ASSERT_FALSE(touching.empty());
  const auto hit = checker.colliding_pairs(overlap.data(), 1, pairs);
  for (size_t p = 0; p < pairs.size(); ++p)
    EXPECT_EQ(hit[p] != 0, touching.count({pairs[p].a, pairs[p].b}) == 1) << p;
}

// One arm, its self pairs off and one ball: clearance is a plain sphere-distance minimum.
TEST(FclChecker, ClearanceAndTouchingMatchSphereGeometry) {
  const Scene loaded = load_scene("panda_two");
  SceneRobot arm = loaded.robots()[0];
  FclChecker checker(Scene("one_arm", {arm}, {}, {}));
  Scene& scene = checker.scene();
  const auto& model = *arm.model;
  for (const auto& [la, lb] : model.self_pairs)
    scene.set_link_pair_enabled(0, model.links[la].name, 0, model.links[lb].name, false);
  const std::vector<double> q = kFolded;
  EXPECT_EQ(checker.clearance(q), std::numeric_limits<double>::infinity());
  EXPECT_TRUE(checker.valid(q));

  const auto spheres = world_spheres(scene, 0, q);
  const auto nearest = [&](const Eigen::Vector3d& p, double radius) {
    double d = std::numeric_limits<double>::infinity();
    for (const auto& s : spheres) d = std::min(d, (s.centre - p).norm() - s.radius - radius);
    return d;
  };
  const Eigen::Vector3d outside(0.3, -0.2, 0.9), inside = spheres[20].centre;
  for (const Eigen::Vector3d& p : {outside, inside}) {
    scene.add_obstacle(sphere_obstacle("ball", p, 0.05));
    EXPECT_NEAR(checker.clearance(q), nearest(p, 0.05), 1e-9);
    EXPECT_EQ(checker.valid(q), nearest(p, 0.05) > 0);
    scene.remove_obstacle("ball");
  }
  ASSERT_GT(nearest(outside, 0.05), 0.01);

  // Touching counts as contact, in double precision.
  const double gap = nearest(outside, 0.0);
  scene.add_obstacle(sphere_obstacle("ball", outside, gap - 1e-7));
  EXPECT_TRUE(checker.valid(q));
  scene.remove_obstacle("ball");
  scene.add_obstacle(sphere_obstacle("ball", outside, gap + 1e-7));
  EXPECT_FALSE(checker.valid(q));
}

TEST(FclChecker, SceneReplacedWholesaleIsRebuilt) {
  FclChecker checker(load_scene("panda_two"));
  const auto q2 = named_pose(checker.scene(), "panda_two", "ready");
  ASSERT_TRUE(checker.valid(q2));
  checker.scene() = load_scene("panda_four");
  const auto q4 = named_pose(checker.scene(), "panda_four", "overlap");
  EXPECT_FALSE(checker.valid(q4));
  EXPECT_TRUE(checker.valid(named_pose(checker.scene(), "panda_four", "ready")));
}

}  // namespace
}  // namespace armada
