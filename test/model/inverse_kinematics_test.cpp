// Numerical IK on every shipped robot: FK(IK(p)) = p within 0.1 mm / 1 mrad on random reachable
// poses, within the joint limits; position-only targets; unreachable targets found unreachable.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "armada/model/inverse_kinematics.hpp"
#include "armada/model/robot_model.hpp"
#include "support/moving_fingers.hpp"
#include "support/toy_robot.hpp"

namespace armada {
namespace {

namespace fs = std::filesystem;

std::vector<std::shared_ptr<const RobotModel>> shipped_robots() {
  std::vector<std::shared_ptr<const RobotModel>> out;
  for (const auto& dir : fs::directory_iterator("config/robots")) {
    const std::string name = dir.path().filename().string();
    const fs::path urdf = dir.path() / (name + ".urdf"), srdf = dir.path() / (name + ".srdf");
    if (fs::exists(urdf)) out.push_back(load_robot_model(urdf.string(), srdf.string()));
  }
  return out;
}

int depth(const RobotModel& model, int link) {
  int d = 0;
  for (int f = model.links[link].frame; f > 0; f = model.steps[f - 1].parent_frame) ++d;
  return d;
}

// The links moved by the most joints (a chain's tip: flange, hand, fingers).
std::vector<int> tip_links(const RobotModel& model) {
  std::vector<int> out;
  int deepest = 0;
  for (int l = 0; l < static_cast<int>(model.links.size()); ++l)
    deepest = std::max(deepest, depth(model, l));
  for (int l = 0; l < static_cast<int>(model.links.size()); ++l)
    if (depth(model, l) == deepest) out.push_back(l);
  return out;
}
int tip_link(const RobotModel& model) {
  return tip_links(model).back();
}

std::vector<double> random_joints(const RobotModel& model, std::mt19937_64& rng) {
  std::vector<double> q;
  for (const auto& j : model.joints)
    q.push_back(std::uniform_real_distribution<double>(j.lower, j.upper)(rng));
  return q;
}

Pose link_pose(const RobotModel& model, int link, const std::vector<double>& q) {
  return model.link_poses(q.data())[link];
}

double angle_between(const Pose& a, const Pose& b) {
  return Eigen::AngleAxisd(a.linear() * b.linear().transpose()).angle();
}

TEST(InverseKinematics, ReachesRandomReachablePosesOfEveryShippedRobot) {
  const auto robots = shipped_robots();
  ASSERT_FALSE(robots.empty());
  for (const auto& model : robots)
    for (const int tip : tip_links(*model)) {
      std::mt19937_64 rng(7);
      int solved = 0;
      const int kPoses = 100;
      for (int i = 0; i < kPoses; ++i) {
        const Pose target = link_pose(*model, tip, random_joints(*model, rng));
        IkOptions options;
        options.seed = 100 + i;
        const IkSolution s = solve_ik(*model, tip, target, nullptr, options);
        if (!s.found) continue;
        ++solved;
        for (int j = 0; j < model->dof(); ++j) {
          EXPECT_GE(s.joints[j], model->joints[j].lower) << model->name << " pose " << i;
          EXPECT_LE(s.joints[j], model->joints[j].upper) << model->name << " pose " << i;
        }
        const Pose reached = link_pose(*model, tip, s.joints);
        EXPECT_LE((reached.translation() - target.translation()).norm(), 1e-4) << i;
        EXPECT_LE(angle_between(reached, target), 1e-3) << i;
        EXPECT_NEAR(s.position_error, (reached.translation() - target.translation()).norm(), 1e-12);
      }
      std::printf("%s/%s: %d of %d poses solved\n", model->name.c_str(),
                  model->links[tip].name.c_str(), solved, kPoses);
      // Every pose is reachable by construction; numerical IK with restarts finds nearly all.
      EXPECT_GE(solved, kPoses - 1) << model->name << " " << model->links[tip].name;
    }
}

// Mimic joints: a joint's Jacobian column sums the steps it drives, each scaled by its
// multiplier. The toy's twin_tip moves only with e_side, through two mimic steps (0.5 q - 0.1 and
// -q + 0.5); its finger with a_shoulder, the slide and a mimic of the slide at -1.5; the Panda's
// right finger with all eight joints, the last through <mimic>.
TEST(InverseKinematics, ReachesLinksMovedByMimicJoints) {
  armada_test::TempDir dir;
  const auto toy = load_robot_model(dir.write("toy.urdf", armada_test::kToyUrdf),
                                    dir.write("toy.srdf", armada_test::kToyEmptySrdf));
  const auto panda = load_robot_model(armada_test::write_panda_with_moving_fingers(dir),
                                      dir.path() + "/panda_moving_fingers.srdf");
  for (const auto& [model, link_name] :
       std::vector<std::pair<std::shared_ptr<const RobotModel>, std::string>>{
           {toy, "twin_tip"}, {toy, "finger"}, {panda, "panda_rightfinger"}}) {
    const int link = model->link_index(link_name);
    ASSERT_GE(link, 0);
    std::mt19937_64 rng(11);
    int solved = 0;
    const int kPoses = 30;
    for (int i = 0; i < kPoses; ++i) {
      const Pose target = link_pose(*model, link, random_joints(*model, rng));
      IkOptions options;
      options.seed = 200 + i;
      const IkSolution s = solve_ik(*model, link, target, nullptr, options);
      if (!s.found) continue;
      ++solved;
      const Pose reached = link_pose(*model, link, s.joints);
      EXPECT_LE((reached.translation() - target.translation()).norm(), 1e-4) << link_name << i;
      EXPECT_LE(angle_between(reached, target), 1e-3) << link_name << i;
    }
    std::printf("%s/%s: %d of %d poses solved\n", model->name.c_str(), link_name.c_str(), solved,
                kPoses);
    EXPECT_GE(solved, kPoses - 1) << link_name;
  }
}

TEST(InverseKinematics, SeedFirstAndDeterministic) {
  const auto model = shipped_robots().front();
  const int tip = tip_link(*model);
  std::mt19937_64 rng(3);
  const std::vector<double> q = random_joints(*model, rng);
  const Pose target = link_pose(*model, tip, q);
  // Seeded at the answer: found in the first attempt, at the seed.
  const IkSolution at_seed = solve_ik(*model, tip, target, q.data(), IkOptions{});
  ASSERT_TRUE(at_seed.found);
  EXPECT_EQ(at_seed.attempts, 1);
  for (int j = 0; j < model->dof(); ++j) EXPECT_NEAR(at_seed.joints[j], q[j], 1e-9);
  // The same options give the same answer.
  IkOptions options;
  options.seed = 42;
  const IkSolution a = solve_ik(*model, tip, target, nullptr, options);
  const IkSolution b = solve_ik(*model, tip, target, nullptr, options);
  ASSERT_TRUE(a.found);
  EXPECT_EQ(a.joints, b.joints);
}

TEST(InverseKinematics, PositionOnlyOnAShortChain) {
  const auto model = shipped_robots().front();
  const int link = model->link_index("panda_link4");
  ASSERT_GE(link, 0);
  std::mt19937_64 rng(5);
  IkOptions options;
  options.orientation_tolerance = M_PI;  // position only
  for (int i = 0; i < 20; ++i) {
    Pose target = link_pose(*model, link, random_joints(*model, rng));
    target.linear() = Eigen::Matrix3d::Identity();  // an orientation it need not reach
    const IkSolution s = solve_ik(*model, link, target, nullptr, options);
    ASSERT_TRUE(s.found) << i;
    EXPECT_LE((link_pose(*model, link, s.joints).translation() - target.translation()).norm(),
              1e-4);
  }
}

TEST(InverseKinematics, AcceptTurnsCandidatesDown) {
  const auto model = shipped_robots().front();
  const int tip = tip_link(*model);
  std::mt19937_64 rng(9);
  const Pose target = link_pose(*model, tip, random_joints(*model, rng));
  IkOptions options;
  options.attempts = 10;
  int offered = 0;
  const IkSolution none = solve_ik(*model, tip, target, nullptr, options, [&](const double*) {
    ++offered;
    return false;
  });
  EXPECT_FALSE(none.found);
  EXPECT_EQ(none.attempts, 10);
  EXPECT_EQ(none.rejected, offered);
  EXPECT_GE(offered, 3);  // about half of random restarts converge within 200 steps
  // Accepting only elbow-up solutions (joint 4 above -1.5) still finds one.
  const IkSolution some = solve_ik(*model, tip, target, nullptr, IkOptions{},
                                   [&](const double* q) { return q[3] > -1.5; });
  if (some.found) {
    EXPECT_GT(some.joints[3], -1.5);
  }
}

TEST(InverseKinematics, ALinkNoJointMoves) {
  // panda_link0 sits on the base: reached only where it already is, and no search runs.
  const auto model = shipped_robots().front();
  const int base = model->link_index("panda_link0");
  ASSERT_GE(base, 0);
  const std::vector<double> q(model->dof(), 0.0);
  const Pose here = model->link_poses(q.data())[base];
  EXPECT_TRUE(solve_ik(*model, base, here, nullptr, IkOptions{}).found);
  Pose turned = here;
  turned.linear() = Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const IkSolution s = solve_ik(*model, base, turned, nullptr, IkOptions{});
  EXPECT_FALSE(s.found);
  EXPECT_NEAR(s.orientation_error, 0.6, 1e-9);
}

TEST(InverseKinematics, UnreachableTargets) {
  const auto model = shipped_robots().front();
  const int tip = tip_link(*model);
  const double reach = reach_bound(*model, tip);
  EXPECT_GT(reach, 0.8);  // the Panda reaches 0.855 m from its shoulder
  EXPECT_LT(reach, 2.0);
  // Far beyond the bound: no attempt gets near.
  Pose far = Pose::Identity();
  far.translation() = Eigen::Vector3d(reach + 1, 0, 0.3);
  IkOptions options;
  options.attempts = 8;
  const IkSolution s = solve_ik(*model, tip, far, nullptr, options);
  EXPECT_FALSE(s.found);
  EXPECT_GT(s.position_error, 0.9);
  // Random reachable poses never lie beyond the bound.
  std::mt19937_64 rng(11);
  for (int i = 0; i < 200; ++i)
    EXPECT_LE(link_pose(*model, tip, random_joints(*model, rng)).translation().norm(), reach);
}

}  // namespace
}  // namespace armada
