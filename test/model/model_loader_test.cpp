// Model layer: the shipped Panda (joints, limits, spheres, SRDF pairs, fixed-joint folding), the
// double-precision FK against hand-derived numbers and an independent urdfdom-based reference,
// and armada::Error messages for malformed URDF / SRDF input.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "armada/common/error.hpp"
#include "armada/model/robot_model.hpp"
#include "support/temp_files.hpp"
#include "support/moving_fingers.hpp"
#include "support/toy_robot.hpp"

namespace armada {
namespace {

using armada_test::read_text;
using armada_test::replace_once;
using armada_test::TempDir;
using armada_test::throws_error_mentioning;

const std::string kPandaUrdf = "config/robots/panda_vamp/panda_vamp.urdf";
const std::string kPandaSrdf = "config/robots/panda_vamp/panda_vamp.srdf";

std::shared_ptr<const RobotModel> panda() {
  static const auto model = load_robot_model(kPandaUrdf, kPandaSrdf);
  return model;
}

::testing::AssertionResult poses_near(const Pose& actual, const Pose& expected, double tol) {
  const double err = (actual.matrix() - expected.matrix()).cwiseAbs().maxCoeff();
  if (err <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max |difference| " << err << "\nactual:\n"
                                       << actual.matrix() << "\nexpected:\n"
                                       << expected.matrix();
}

::testing::AssertionResult vectors_near(const Eigen::Vector3d& actual,
                                        const Eigen::Vector3d& expected, double tol) {
  const double err = (actual - expected).cwiseAbs().maxCoeff();
  if (err <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "actual (" << actual.transpose() << "), expected ("
                                       << expected.transpose() << "), max |difference| " << err;
}

// ---------------------------------------------------------------------------------------------
// Independent reference FK: walk parent joints straight from the urdfdom model, rotating about
// the URDF axis as written (no axis-to-z folding, no fixed-joint folding).

Pose urdf_pose(const urdf::Pose& p) {
  Pose out = Pose::Identity();
  out.linear() =
      Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  out.translation() << p.position.x, p.position.y, p.position.z;
  return out;
}

// A joint's value: its own, or for a <mimic> joint its master's (followed through) mapped.
double reference_joint_value(const urdf::ModelInterface& m, const urdf::Joint& j,
                             const std::map<std::string, double>& q) {
  if (!j.mimic) return q.at(j.name);
  const urdf::JointConstSharedPtr master = m.getJoint(j.mimic->joint_name);
  if (!master) throw std::runtime_error("reference FK: unknown master of " + j.name);
  return j.mimic->multiplier * reference_joint_value(m, *master, q) + j.mimic->offset;
}

Pose reference_link_pose(const urdf::ModelInterface& m, const std::string& link,
                         const std::map<std::string, double>& q) {
  Pose out = Pose::Identity();
  urdf::LinkConstSharedPtr l = m.getLink(link);
  if (!l) throw std::runtime_error("reference FK: unknown link " + link);
  while (const urdf::JointSharedPtr j = l->parent_joint) {
    Pose motion = Pose::Identity();
    const Eigen::Vector3d axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z).normalized();
    switch (j->type) {
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
        motion.linear() =
            Eigen::AngleAxisd(reference_joint_value(m, *j, q), axis).toRotationMatrix();
        break;
      case urdf::Joint::PRISMATIC:
        motion.translation() = reference_joint_value(m, *j, q) * axis;
        break;
      case urdf::Joint::FIXED:
        break;
      default:
        throw std::runtime_error("reference FK: unsupported joint " + j->name);
    }
    out = urdf_pose(j->parent_to_joint_origin_transform) * motion * out;
    l = m.getLink(j->parent_link_name);
  }
  return out;
}

// Compares every link pose and every sphere centre of `model` with the reference at `q`.
void expect_matches_reference(const RobotModel& model, const std::string& urdf_path,
                              const std::vector<double>& q) {
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(read_text(urdf_path));
  ASSERT_TRUE(urdf);
  ASSERT_EQ(q.size(), model.joints.size());
  std::map<std::string, double> by_name;
  for (size_t j = 0; j < q.size(); ++j) by_name[model.joints[j].name] = q[j];

  const std::vector<Pose> links = model.link_poses(q.data());
  const std::vector<Pose> frames = model.frame_poses(q.data());
  ASSERT_EQ(links.size(), model.links.size());
  ASSERT_EQ(frames.size(), model.steps.size() + 1);
  for (size_t i = 0; i < model.links.size(); ++i) {
    const LinkInfo& info = model.links[i];
    SCOPED_TRACE("link " + info.name);
    const Pose ref = reference_link_pose(*urdf, info.name, by_name);
    EXPECT_TRUE(poses_near(links[i], ref, 1e-9));
    EXPECT_TRUE(poses_near(frames[info.frame] * info.frame_to_link, ref, 1e-9));
    const auto& collisions = urdf->getLink(info.name)->collision_array;
    ASSERT_EQ(info.spheres.size(), collisions.size());
    for (size_t s = 0; s < collisions.size(); ++s) {
      const Eigen::Vector3d ref_centre = ref * urdf_pose(collisions[s]->origin).translation();
      EXPECT_TRUE(vectors_near(frames[info.frame] * info.spheres[s].center, ref_centre, 1e-9))
          << "sphere " << s;
      EXPECT_DOUBLE_EQ(info.spheres[s].radius,
                       std::static_pointer_cast<urdf::Sphere>(collisions[s]->geometry)->radius);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// The shipped Panda.

TEST(PandaModel, JointsInOrderWithUrdfLimits) {
  const auto m = panda();
  struct Expected {
    const char* name;
    double lower, upper, velocity;
  };
  const std::vector<Expected> expected = {
      {"panda_joint1", -2.9671, 2.9671, 2.3925}, {"panda_joint2", -1.8326, 1.8326, 2.3925},
      {"panda_joint3", -2.9671, 2.9671, 2.3925}, {"panda_joint4", -3.1416, 0.0873, 2.3925},
      {"panda_joint5", -2.9671, 2.9671, 2.8710}, {"panda_joint6", -0.0873, 3.8223, 2.8710},
      {"panda_joint7", -2.9671, 2.9671, 2.8710}};
  EXPECT_EQ(m->name, "panda_vamp");
  EXPECT_EQ(m->source, kPandaUrdf);
  ASSERT_EQ(m->dof(), 7);
  ASSERT_EQ(m->joints.size(), expected.size());
  ASSERT_EQ(m->steps.size(), expected.size());
  for (size_t j = 0; j < expected.size(); ++j) {
    SCOPED_TRACE(expected[j].name);
    EXPECT_EQ(m->joints[j].name, expected[j].name);
    EXPECT_EQ(m->joints[j].type, JointType::kRevolute);
    EXPECT_EQ(m->steps[j].type, JointType::kRevolute);
    EXPECT_DOUBLE_EQ(m->joints[j].lower, expected[j].lower);
    EXPECT_DOUBLE_EQ(m->joints[j].upper, expected[j].upper);
    EXPECT_DOUBLE_EQ(m->joints[j].max_velocity, expected[j].velocity);
    // A serial chain: joint j hangs on the frame of joint j-1.
    EXPECT_EQ(m->steps[j].parent_frame, static_cast<int>(j));
  }
}

TEST(PandaModel, AccelerationLimitsFromJointLimitsYaml) {
  const auto m = panda();
  const std::vector<double> expected = {15, 7.5, 10, 12.5, 15, 20, 20};
  for (size_t j = 0; j < expected.size(); ++j)
    EXPECT_DOUBLE_EQ(m->joints[j].max_acceleration, expected[j]) << m->joints[j].name;
}

TEST(PandaModel, SpheresPerLink) {
  const auto m = panda();
  const std::map<std::string, size_t> expected = {
      {"panda_link0", 1},      {"panda_link1", 4},      {"panda_link2", 4},
      {"panda_link3", 4},      {"panda_link4", 4},      {"panda_link5", 12},
      {"panda_link6", 3},      {"panda_link7", 5},      {"panda_link8", 0},
      {"panda_hand", 18},      {"panda_leftfinger", 2}, {"panda_rightfinger", 2},
      {"panda_grasptarget", 0}};
  EXPECT_EQ(m->links.size(), expected.size());
  for (const auto& [name, count] : expected) {
    const int i = m->link_index(name);
    ASSERT_GE(i, 0) << name;
    EXPECT_EQ(m->links[i].spheres.size(), count) << name;
    for (const auto& s : m->links[i].spheres) {
      EXPECT_GT(s.radius, 0) << name;
      EXPECT_TRUE(s.center.allFinite()) << name;
    }
  }
  EXPECT_EQ(m->sphere_count(), 59u);
  EXPECT_EQ(m->link_index("no_such_link"), -1);
  // Spot checks against the URDF: link0's sphere (r 0.08 at z 0.05 in the base frame) and the
  // first hand sphere (r 0.05 at (0, -0.075, 0.01) in the hand frame).
  const auto& s0 = m->links[m->link_index("panda_link0")].spheres[0];
  EXPECT_DOUBLE_EQ(s0.radius, 0.08);
  EXPECT_TRUE(vectors_near(s0.center, Eigen::Vector3d(0, 0, 0.05), 1e-12));
  const auto& hand = m->links[m->link_index("panda_hand")];
  EXPECT_TRUE(vectors_near(hand.frame_to_link.inverse() * hand.spheres[0].center,
                           Eigen::Vector3d(0, -0.075, 0.01), 1e-12));
}

TEST(PandaModel, SelfPairsAfterSrdf) {
  const auto m = panda();
  // 11 sphere-carrying links give 55 pairs; the SRDF disables 34 of them.
  EXPECT_EQ(m->self_pairs.size(), 21u);
  std::set<std::pair<int, int>> seen;
  for (const auto& [a, b] : m->self_pairs) {
    EXPECT_LT(a, b);
    ASSERT_GE(a, 0);
    ASSERT_LT(b, static_cast<int>(m->links.size()));
    EXPECT_FALSE(m->links[a].spheres.empty()) << m->links[a].name;
    EXPECT_FALSE(m->links[b].spheres.empty()) << m->links[b].name;
    EXPECT_TRUE(seen.insert({a, b}).second) << "duplicate pair";
  }
  auto has = [&](const std::string& x, const std::string& y) {
    const int a = m->link_index(x), b = m->link_index(y);
    return seen.count({std::min(a, b), std::max(a, b)}) > 0;
  };
  // Disabled in the SRDF (first, middle and last blocks).
  EXPECT_FALSE(has("panda_link0", "panda_link1"));
  EXPECT_FALSE(has("panda_link2", "panda_link6"));
  EXPECT_FALSE(has("panda_hand", "panda_leftfinger"));
  EXPECT_FALSE(has("panda_leftfinger", "panda_rightfinger"));
  EXPECT_FALSE(has("panda_link7", "panda_rightfinger"));
  // Not mentioned: checked.
  EXPECT_TRUE(has("panda_link0", "panda_link5"));
  EXPECT_TRUE(has("panda_link0", "panda_hand"));
  EXPECT_TRUE(has("panda_link5", "panda_hand"));
  EXPECT_TRUE(has("panda_link1", "panda_leftfinger"));
  EXPECT_TRUE(has("panda_link2", "panda_link5"));
  // Sphere-less links never appear.
  EXPECT_FALSE(has("panda_link8", "panda_link0"));
  EXPECT_FALSE(has("panda_grasptarget", "panda_link1"));
}

TEST(PandaModel, FixedJointsAreFoldedIntoFrameSeven) {
  const auto m = panda();
  for (const char* name : {"panda_link8", "panda_hand", "panda_leftfinger", "panda_rightfinger",
                           "panda_grasptarget"}) {
    const int i = m->link_index(name);
    ASSERT_GE(i, 0) << name;
    EXPECT_EQ(m->links[i].frame, 7) << name;
  }
  for (int k = 0; k <= 7; ++k) {
    const int i = m->link_index("panda_link" + std::to_string(k));
    ASSERT_GE(i, 0);
    EXPECT_EQ(m->links[i].frame, k);
  }
  for (const auto& j : m->joints) {
    EXPECT_NE(j.name, "panda_joint8");
    EXPECT_NE(j.name, "panda_hand_joint");
    EXPECT_NE(j.name, "panda_finger_joint1");
  }
  // Moving joints 1..6 moves link8 rigidly with link7; joint 7 turns link8 about its own z.
  std::vector<double> q = {0.3, -0.4, 0.5, -1.2, 0.7, 1.1, -0.9};
  const auto poses = m->link_poses(q.data());
  const Pose l7 = poses[m->link_index("panda_link7")];
  const Pose l8 = poses[m->link_index("panda_link8")];
  const Pose expected_l7_to_l8 = pose_from_xyz_rpy({0, 0, 0.107}, {0, 0, 0});
  EXPECT_TRUE(poses_near(l7.inverse() * l8, expected_l7_to_l8, 1e-9));
  const Pose hand = poses[m->link_index("panda_hand")];
  EXPECT_TRUE(
      poses_near(l8.inverse() * hand, pose_from_xyz_rpy({0, 0, 0}, {0, 0, -0.785398163397}), 1e-9));
  const Pose left = poses[m->link_index("panda_leftfinger")];
  EXPECT_TRUE(
      poses_near(hand.inverse() * left, pose_from_xyz_rpy({0, 0.065, 0.0584}, {0, 0, 0}), 1e-9));
  const Pose target = poses[m->link_index("panda_grasptarget")];
  EXPECT_TRUE(
      poses_near(hand.inverse() * target, pose_from_xyz_rpy({0, 0, 0.105}, {0, 0, 0}), 1e-9));
}

// Hand derivation from the URDF joint origins at q = 0 (all axes are local z):
//   J1 (0, 0, 0.333)                        link1 at (0, 0, 0.333), R = I
//   J2 rpy (-pi/2, 0, 0)                    link2 at (0, 0, 0.333), R = Rx(-pi/2)
//   J3 xyz (0, -0.316, 0), rpy (pi/2, 0, 0) Rx(-pi/2) maps -y to +z: link3 at (0, 0, 0.649), R = I
//   J4 xyz (0.0825, 0, 0), rpy (pi/2, 0, 0) link4 at (0.0825, 0, 0.649), R = Rx(pi/2)
//   J5 xyz (-0.0825, 0.384, 0), rpy (-pi/2) Rx(pi/2) maps +y to +z: link5 at (0, 0, 1.033), R = I
//   J6 rpy (pi/2, 0, 0)                     link6 at (0, 0, 1.033), R = Rx(pi/2)
//   J7 xyz (0.088, 0, 0), rpy (pi/2, 0, 0)  link7 at (0.088, 0, 1.033), R = Rx(pi)
//   J8 xyz (0, 0, 0.107), fixed             Rx(pi) maps +z to -z: link8 at (0.088, 0, 0.926)
//   grasptarget: 0.105 further along link8's z (hand joint only turns about z): (0.088, 0, 0.821)
TEST(PandaModel, ForwardKinematicsAtZero) {
  const auto m = panda();
  const std::vector<double> q(7, 0.0);
  const auto poses = m->link_poses(q.data());
  ASSERT_EQ(poses.size(), m->links.size());
  Pose l8 = Pose::Identity();
  l8.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();  // Rx(pi)
  l8.translation() << 0.088, 0, 0.926;
  EXPECT_TRUE(poses_near(poses[m->link_index("panda_link8")], l8, 1e-9));
  EXPECT_TRUE(poses_near(poses[m->link_index("panda_link0")], Pose::Identity(), 1e-12));
  EXPECT_TRUE(vectors_near(poses[m->link_index("panda_link1")].translation(), {0, 0, 0.333}, 1e-9));
  EXPECT_TRUE(vectors_near(poses[m->link_index("panda_link3")].translation(), {0, 0, 0.649}, 1e-9));
  EXPECT_TRUE(
      vectors_near(poses[m->link_index("panda_link4")].translation(), {0.0825, 0, 0.649}, 1e-9));
  EXPECT_TRUE(vectors_near(poses[m->link_index("panda_link5")].translation(), {0, 0, 1.033}, 1e-9));
  EXPECT_TRUE(
      vectors_near(poses[m->link_index("panda_link7")].translation(), {0.088, 0, 1.033}, 1e-9));
  EXPECT_TRUE(vectors_near(poses[m->link_index("panda_grasptarget")].translation(),
                           {0.088, 0, 0.821}, 1e-9));
  // The hand hangs 45 degrees about z below link8.
  Pose hand = l8;
  hand.linear() = l8.linear() * Eigen::AngleAxisd(-M_PI / 4, Eigen::Vector3d::UnitZ());
  EXPECT_TRUE(poses_near(poses[m->link_index("panda_hand")], hand, 1e-9));
}

TEST(PandaModel, ForwardKinematicsSingleJointMotions) {
  const auto m = panda();
  const int l8 = m->link_index("panda_link8");
  // Joint 1 turns about world z: (0.088, 0, 0.926) -> (0, 0.088, 0.926).
  std::vector<double> q(7, 0.0);
  q[0] = M_PI / 2;
  EXPECT_TRUE(vectors_near(m->link_poses(q.data())[l8].translation(), {0, 0.088, 0.926}, 1e-9));
  // Joint 2 turns about world +y through (0, 0, 0.333): offset (0.088, 0, 0.593) -> (0.593, 0,
  // -0.088), so link8 ends at (0.593, 0, 0.245).
  q.assign(7, 0.0);
  q[1] = M_PI / 2;
  EXPECT_TRUE(vectors_near(m->link_poses(q.data())[l8].translation(), {0.593, 0, 0.245}, 1e-9));
  // Joint 7's axis passes through link8: its origin stays, its x axis turns.
  q.assign(7, 0.0);
  q[6] = 1.0;
  const Pose p = m->link_poses(q.data())[l8];
  EXPECT_TRUE(vectors_near(p.translation(), {0.088, 0, 0.926}, 1e-9));
  EXPECT_GT((p.linear().col(0) - Eigen::Vector3d::UnitX()).norm(), 0.5);
}

TEST(PandaModel, MatchesReferenceForwardKinematics) {
  const auto m = panda();
  std::mt19937 rng(12345);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> q;
    for (const auto& j : m->joints)
      q.push_back(std::uniform_real_distribution<>(j.lower, j.upper)(rng));
    SCOPED_TRACE("trial " + std::to_string(trial));
    expect_matches_reference(*m, kPandaUrdf, q);
  }
}

// ---------------------------------------------------------------------------------------------
// The toy robot (support/toy_robot.hpp).

const char* const kEmptySrdf = armada_test::kToyEmptySrdf;
using armada_test::kToyUrdf;

TEST(ToyModel, JointKindsAxesAndBranches) {
  TempDir dir;
  const std::string urdf = dir.write("toy.urdf", kToyUrdf);
  const auto m = load_robot_model(urdf, dir.write("toy.srdf", kEmptySrdf));
  ASSERT_EQ(m->dof(), 4);
  std::map<std::string, JointInfo> joints;
  for (const auto& j : m->joints) joints[j.name] = j;
  ASSERT_EQ(joints.size(), 4u);
  EXPECT_EQ(joints.at("a_shoulder").type, JointType::kRevolute);
  EXPECT_DOUBLE_EQ(joints.at("a_shoulder").lower, -1);
  EXPECT_DOUBLE_EQ(joints.at("a_shoulder").upper, 2);
  EXPECT_DOUBLE_EQ(joints.at("a_shoulder").max_velocity, 1.5);
  EXPECT_EQ(joints.at("b_slide").type, JointType::kPrismatic);
  EXPECT_DOUBLE_EQ(joints.at("b_slide").upper, 0.3);
  EXPECT_EQ(joints.at("c_wrist").type, JointType::kRevolute);
  EXPECT_DOUBLE_EQ(joints.at("c_wrist").lower, -M_PI);
  EXPECT_DOUBLE_EQ(joints.at("c_wrist").upper, M_PI);
  EXPECT_TRUE(joints.at("c_wrist").continuous);
  EXPECT_FALSE(joints.at("a_shoulder").continuous);
  EXPECT_FALSE(joints.at("b_slide").continuous);
  EXPECT_EQ(joints.at("e_side").type, JointType::kRevolute);
  // Seven moving joints, three of them mimic ones: seven FK steps for four degrees of freedom.
  ASSERT_EQ(m->steps.size(), 7u);
  std::map<std::string, FkStep> steps;
  for (const auto& st : m->steps) steps[st.name] = st;
  for (const auto& [name, joint] : joints) {
    SCOPED_TRACE(name);
    EXPECT_FALSE(steps.at(name).mimic);
    EXPECT_EQ(steps.at(name).type, joint.type);
    EXPECT_EQ(m->joints[steps.at(name).joint].name, name);
    EXPECT_EQ(steps.at(name).multiplier, 1.0);
  }
  auto driver = [&](const std::string& step) { return m->joints[steps.at(step).joint].name; };
  EXPECT_TRUE(steps.at("f_finger").mimic);
  EXPECT_EQ(steps.at("f_finger").type, JointType::kPrismatic);
  EXPECT_EQ(driver("f_finger"), "b_slide");
  EXPECT_DOUBLE_EQ(steps.at("f_finger").multiplier, -1.5);
  EXPECT_DOUBLE_EQ(steps.at("f_finger").offset, 0.5);
  EXPECT_EQ(driver("a0_twin"), "e_side");  // a master later in the tree
  // A mimic of a mimic: -2 (0.5 q - 0.1) + 0.3 = -q + 0.5, driven by e_side.
  EXPECT_EQ(driver("h_chain"), "e_side");
  EXPECT_DOUBLE_EQ(steps.at("h_chain").multiplier, -1.0);
  EXPECT_DOUBLE_EQ(steps.at("h_chain").offset, 0.5);
  EXPECT_TRUE(m->has_mimic_joints());
  EXPECT_EQ(m->links.size(), 9u);
  EXPECT_EQ(m->sphere_count(), 10u);
  EXPECT_EQ(m->self_pairs.size(), 36u);  // 9 sphere links, empty SRDF
  EXPECT_EQ(m->links[m->link_index("tip")].frame, m->links[m->link_index("wrist")].frame);

  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> q;
    for (const auto& j : m->joints)
      q.push_back(std::uniform_real_distribution<>(j.lower, j.upper)(rng));
    SCOPED_TRACE("trial " + std::to_string(trial));
    expect_matches_reference(*m, urdf, q);
  }
}

// ---------------------------------------------------------------------------------------------
// Malformed input: armada::Error naming the file and the field.

class MalformedModel : public ::testing::Test {
 protected:
  std::string urdf_text = read_text(kPandaUrdf);
  std::string srdf_text = read_text(kPandaSrdf);
  TempDir dir;

  // Loads the (edited) URDF text with the shipped SRDF; returns the URDF path via `path`.
  ::testing::AssertionResult urdf_fails(const std::string& text,
                                        std::vector<std::string> mentions) {
    const std::string path = dir.write("robot.urdf", text);
    mentions.insert(mentions.begin(), path);
    return throws_error_mentioning([&] { load_robot_model(path, kPandaSrdf); }, mentions);
  }
  ::testing::AssertionResult srdf_fails(const std::string& text,
                                        std::vector<std::string> mentions) {
    const std::string path = dir.write("robot.srdf", text);
    mentions.insert(mentions.begin(), path);
    return throws_error_mentioning([&] { load_robot_model(kPandaUrdf, path); }, mentions);
  }
};

TEST_F(MalformedModel, UneditedCopiesLoad) {
  const std::string urdf = dir.write("robot.urdf", urdf_text);
  const std::string srdf = dir.write("robot.srdf", srdf_text);
  EXPECT_NO_THROW(load_robot_model(urdf, srdf));
}

TEST_F(MalformedModel, WithoutJointLimitsYamlTheDefaultAcceleration) {
  const std::string urdf = dir.write("robot.urdf", urdf_text);
  const auto m = load_robot_model(urdf, kPandaSrdf);
  for (const JointInfo& j : m->joints) EXPECT_DOUBLE_EQ(j.max_acceleration, kDefaultMaxAcceleration);
}

TEST_F(MalformedModel, JointLimitsYamlLowersVelocityOnly) {
  const std::string urdf = dir.write("robot.urdf", urdf_text);
  dir.write("joint_limits.yaml",
            "joint_limits:\n"
            "  panda_joint1: {max_velocity: 1.0, max_acceleration: 4.0}\n"
            "  panda_joint2: {max_velocity: 2.0, has_acceleration_limits: false,"
            " max_acceleration: 9}\n"
            "  panda_joint3: {max_velocity: 9.0}\n");
  const auto m = load_robot_model(urdf, kPandaSrdf);
  EXPECT_DOUBLE_EQ(m->joints[0].max_velocity, 1.0);
  EXPECT_DOUBLE_EQ(m->joints[0].max_acceleration, 4.0);
  EXPECT_DOUBLE_EQ(m->joints[1].max_velocity, 2.0);
  EXPECT_DOUBLE_EQ(m->joints[1].max_acceleration, kDefaultMaxAcceleration);
  EXPECT_DOUBLE_EQ(m->joints[2].max_velocity, 2.3925);  // only ever lowered
}

TEST_F(MalformedModel, JointLimitsYamlErrorsNameTheField) {
  const std::string urdf = dir.write("robot.urdf", urdf_text);
  auto fails = [&](const std::string& text, std::vector<std::string> mentions) {
    const std::string path = dir.write("joint_limits.yaml", text);
    mentions.insert(mentions.begin(), path);
    return throws_error_mentioning([&] { load_robot_model(urdf, kPandaSrdf); }, mentions);
  };
  EXPECT_TRUE(fails("joint_limits:\n  elbow: {max_acceleration: 1}\n", {"joint_limits.elbow"}));
  EXPECT_TRUE(fails("joint_limits:\n  panda_joint3: {max_acceleration: -1}\n",
                    {"panda_joint3.max_acceleration", "positive"}));
  EXPECT_TRUE(fails("joint_limits:\n  panda_joint3: {max_acceleration: 1e300}\n",
                    {"panda_joint3.max_acceleration"}));
  EXPECT_TRUE(fails("joint_limits:\n  panda_joint3: {max_acceleration: fast}\n",
                    {"panda_joint3.max_acceleration", "number"}));
  EXPECT_TRUE(fails("joint_limits: [1, 2]\n", {"joint_limits", "mapping"}));
  EXPECT_TRUE(fails("joint_limits: {a: [\n", {"YAML"}));
  EXPECT_TRUE(fails("joint_limits:\n  [1, 2]: {max_acceleration: 1}\n", {"joint names"}));
}

TEST_F(MalformedModel, MissingUrdfFile) {
  const std::string path = dir.path() + "/missing.urdf";
  EXPECT_TRUE(throws_error_mentioning([&] { load_robot_model(path, kPandaSrdf); }, {path, "URDF"}));
}

TEST_F(MalformedModel, MissingSrdfFile) {
  const std::string path = dir.path() + "/missing.srdf";
  EXPECT_TRUE(throws_error_mentioning([&] { load_robot_model(kPandaUrdf, path); }, {path, "SRDF"}));
}

TEST_F(MalformedModel, UrdfBadXml) {
  EXPECT_TRUE(urdf_fails(urdf_text.substr(0, urdf_text.size() / 2), {"XML"}));
  EXPECT_TRUE(urdf_fails(replace_once(urdf_text, "</link>", "</lnk>"), {"XML"}));
}

TEST_F(MalformedModel, UrdfWithoutRobotRoot) {
  EXPECT_TRUE(urdf_fails("<?xml version=\"1.0\"?>\n<robut name=\"x\"/>\n", {"<robot>"}));
}

TEST_F(MalformedModel, BoxCollisionNamesTheLink) {
  const std::string edited = replace_once(urdf_text, "<sphere radius=\"0.08\"></sphere>",
                                          "<box size=\"0.1 0.1 0.1\"></box>");
  EXPECT_TRUE(urdf_fails(edited, {"panda_link0", "<collision>", "sphere"}));
}

TEST_F(MalformedModel, MeshCollisionNamesTheLink) {
  // The first sphere of link5 (r 0.06 at (0, 0.055, 0)) becomes a mesh.
  const std::string from =
      "<sphere radius=\"0.06\"></sphere>\n\t\t\t</geometry>\n\t\t\t<origin xyz=\"0.0 0.055 0.0\"";
  const std::string to =
      "<mesh filename=\"link5.obj\"></mesh>\n\t\t\t</geometry>\n\t\t\t<origin xyz=\"0.0 0.055 "
      "0.0\"";
  EXPECT_TRUE(urdf_fails(replace_once(urdf_text, from, to), {"panda_link5", "<collision>"}));
}

TEST_F(MalformedModel, NonPositiveSphereRadiusNamesTheLink) {
  const std::string edited = replace_once(urdf_text, "<sphere radius=\"0.06\">",
                                          "<sphere radius=\"-0.06\">");  // link1's first sphere
  EXPECT_TRUE(urdf_fails(edited, {"panda_link1", "radius"}));
}

TEST_F(MalformedModel, FloatingJointNamesTheJoint) {
  const std::string edited =
      replace_once(urdf_text, "<joint name=\"panda_joint3\" type=\"revolute\">",
                   "<joint name=\"panda_joint3\" type=\"floating\">");
  EXPECT_TRUE(urdf_fails(edited, {"panda_joint3", "type"}));
}

TEST_F(MalformedModel, PlanarJointNamesTheJoint) {
  const std::string edited =
      replace_once(urdf_text, "<joint name=\"panda_joint5\" type=\"revolute\">",
                   "<joint name=\"panda_joint5\" type=\"planar\">");
  EXPECT_TRUE(urdf_fails(edited, {"panda_joint5", "type"}));
}

// A mimic joint whose master is not a moving joint, a cycle of mimic joints and a mimic of a
// continuous joint are refused naming the mimic joint.
TEST_F(MalformedModel, MimicOfAFixedJointNamesBoth) {
  const std::string edited = replace_once(
      urdf_text, "<joint name=\"panda_finger_joint2\" type=\"fixed\">",
      "<joint name=\"panda_finger_joint2\" type=\"prismatic\">"
      "<limit effort=\"20\" lower=\"0\" upper=\"0.04\" velocity=\"0.2\"></limit>");
  EXPECT_TRUE(urdf_fails(edited, {"panda_finger_joint2", "mimic", "panda_finger_joint1"}));
}

TEST_F(MalformedModel, MimicCycleNamesTheJoint) {
  TempDir toy;
  std::string edited = replace_once(kToyUrdf, "<mimic joint=\"e_side\" multiplier=\"0.5\"",
                                    "<mimic joint=\"h_chain\" multiplier=\"0.5\"");
  const std::string path = toy.write("toy.urdf", edited);
  EXPECT_TRUE(throws_error_mentioning(
      [&] { load_robot_model(path, toy.write("toy.srdf", kEmptySrdf)); }, {path, "cycle"}));
}

TEST_F(MalformedModel, MimicOfAContinuousJointNamesBoth) {
  TempDir toy;
  std::string edited = replace_once(kToyUrdf, "<mimic joint=\"b_slide\"",
                                    "<mimic joint=\"c_wrist\"");
  const std::string path = toy.write("toy.urdf", edited);
  EXPECT_TRUE(throws_error_mentioning(
      [&] { load_robot_model(path, toy.write("toy.srdf", kEmptySrdf)); },
      {path, "f_finger", "mimic", "c_wrist", "continuous"}));
}

TEST_F(MalformedModel, MimicOfAnUnknownJointNamesBoth) {
  TempDir toy;
  std::string edited = replace_once(kToyUrdf, "<mimic joint=\"b_slide\"",
                                    "<mimic joint=\"no_such_joint\"");
  const std::string path = toy.write("toy.urdf", edited);
  EXPECT_TRUE(throws_error_mentioning(
      [&] { load_robot_model(path, toy.write("toy.srdf", kEmptySrdf)); },
      {path, "f_finger", "no_such_joint"}));
}

TEST_F(MalformedModel, MimicWithAHugeMultiplierIsRefused) {
  TempDir toy;
  std::string edited = replace_once(kToyUrdf, "multiplier=\"-1.5\"", "multiplier=\"1e300\"");
  const std::string path = toy.write("toy.urdf", edited);
  EXPECT_TRUE(throws_error_mentioning(
      [&] { load_robot_model(path, toy.write("toy.srdf", kEmptySrdf)); },
      {path, "f_finger", "multiplier"}));
}

// Franka's own URDF moves both fingers, the second through <mimic>: one degree of freedom more,
// and the right finger where the left one's value puts it.
TEST(MimicJoints, PandaFingersFollowTheirMaster) {
  TempDir dir;
  const std::string urdf = armada_test::write_panda_with_moving_fingers(dir);
  const auto m = load_robot_model(urdf, dir.path() + "/panda_moving_fingers.srdf");
  ASSERT_EQ(m->dof(), 8);
  EXPECT_EQ(m->joints[7].name, "panda_finger_joint1");
  ASSERT_EQ(m->steps.size(), 9u);
  const Pose hand0 = m->link_poses(std::vector<double>(8, 0.0).data())[m->link_index("panda_hand")];
  std::vector<double> q(8, 0.0);
  for (double open : {0.0, 0.01, 0.04}) {
    q[7] = open;
    const auto links = m->link_poses(q.data());
    const Pose hand = links[m->link_index("panda_hand")];
    const Eigen::Vector3d left =
        hand.inverse() * links[m->link_index("panda_leftfinger")].translation();
    const Eigen::Vector3d right =
        hand.inverse() * links[m->link_index("panda_rightfinger")].translation();
    EXPECT_TRUE(poses_near(hand, hand0, 1e-12));
    EXPECT_NEAR(left.y(), 0.025 + open, 1e-12);
    EXPECT_NEAR(right.y(), -0.025 - open, 1e-12);
  }
  std::mt19937 rng(3);
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<double> qr;
    for (const auto& j : m->joints)
      qr.push_back(std::uniform_real_distribution<>(j.lower, j.upper)(rng));
    SCOPED_TRACE("trial " + std::to_string(trial));
    expect_matches_reference(*m, urdf, qr);
  }
}

TEST_F(MalformedModel, MissingLimitsNameTheJoint) {
  const std::string edited = replace_once(
      urdf_text,
      "<limit effort=\"87\" lower=\"-1.8326\" upper=\"1.8326\" velocity=\"2.3925\"></limit>", "");
  EXPECT_TRUE(urdf_fails(edited, {"panda_joint2", "limit"}));
}

TEST_F(MalformedModel, PrismaticWithoutLimitsNamesTheJoint) {
  const std::string edited = replace_once(
      kToyUrdf, "<limit lower=\"0\" upper=\"0.3\" velocity=\"0.5\" effort=\"1\"/>", "");
  const std::string path = dir.write("toy.urdf", edited);
  const std::string srdf = dir.write("toy.srdf", kEmptySrdf);
  EXPECT_TRUE(
      throws_error_mentioning([&] { load_robot_model(path, srdf); }, {path, "b_slide", "limit"}));
}

TEST_F(MalformedModel, InvertedLimitsNameTheJoint) {
  const std::string edited = replace_once(urdf_text, "lower=\"-3.1416\" upper=\"0.0873\"",
                                          "lower=\"0.5\" upper=\"0.0873\"");
  EXPECT_TRUE(urdf_fails(edited, {"panda_joint4", "limit"}));
}

TEST_F(MalformedModel, ZeroAxisNamesTheJoint) {
  // panda_joint6's axis (the sixth "0 0 1" axis element).
  std::string edited = urdf_text;
  size_t at = 0;
  for (int k = 0; k < 6; ++k) {
    at = edited.find("<axis xyz=\"0 0 1\">", at);
    ASSERT_NE(at, std::string::npos);
    if (k < 5) ++at;
  }
  edited.replace(at, std::string("<axis xyz=\"0 0 1\">").size(), "<axis xyz=\"0 0 0\">");
  EXPECT_TRUE(urdf_fails(edited, {"panda_joint6", "axis"}));
}

TEST_F(MalformedModel, RobotWithoutMovableJoint) {
  const char* text = R"(<?xml version="1.0"?>
<robot name="rock">
  <link name="only"><collision><geometry><sphere radius="0.1"/></geometry></collision></link>
</robot>
)";
  EXPECT_TRUE(urdf_fails(text, {"joint"}));
}

// A <link> without a name whose <collision> is not a sphere must still give armada::Error
// naming the file, not undefined behaviour from appending a null attribute to a std::string.
// Run in a forked child so a crash fails this test instead of the whole binary.
TEST_F(MalformedModel, NamelessLinkWithBoxCollisionIsAnArmadaError) {
  const std::string edited =
      replace_once(replace_once(urdf_text, "<link name=\"panda_link0\">", "<link>"),
                   "<sphere radius=\"0.08\"></sphere>", "<box size=\"0.1 0.1 0.1\"></box>");
  const std::string path = dir.write("robot.urdf", edited);
  EXPECT_EXIT(
      {
        int code = 3;
        try {
          load_robot_model(path, kPandaSrdf);
          code = 1;
        } catch (const Error& e) {
          code = std::string(e.what()).find(path) != std::string::npos ? 0 : 2;
        } catch (...) {
          code = 4;
        }
        std::exit(code);
      },
      ::testing::ExitedWithCode(0), "")
      << "exit 1: no error, 2: message misses the file, 4: not an armada::Error, signal: crash";
}

TEST_F(MalformedModel, SrdfBadXml) {
  EXPECT_TRUE(srdf_fails(srdf_text.substr(0, srdf_text.size() / 2), {"XML"}));
}

TEST_F(MalformedModel, SrdfUnknownLinkNamesTheLink) {
  const std::string bad2 =
      replace_once(srdf_text, "<disable_collisions link1=\"panda_link0\" link2=\"panda_link1\"",
                   "<disable_collisions link1=\"panda_link0\" link2=\"panda_link99\"");
  EXPECT_TRUE(srdf_fails(bad2, {"disable_collisions", "link2", "panda_link99"}));
  const std::string bad1 =
      replace_once(srdf_text, "<disable_collisions link1=\"panda_hand\" link2=\"panda_link7\"",
                   "<disable_collisions link1=\"panda_palm\" link2=\"panda_link7\"");
  EXPECT_TRUE(srdf_fails(bad1, {"disable_collisions", "link1", "panda_palm"}));
}

TEST_F(MalformedModel, SrdfMissingAttribute) {
  const std::string edited =
      replace_once(srdf_text, "<disable_collisions link1=\"panda_link0\" link2=\"panda_link1\"",
                   "<disable_collisions link1=\"panda_link0\"");
  EXPECT_TRUE(srdf_fails(edited, {"disable_collisions", "link2"}));
}

}  // namespace
}  // namespace armada
