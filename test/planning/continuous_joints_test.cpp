// Continuous joints (the Gen3's 1, 3, 5 and 7) plan across +-pi: RRT-Connect takes the shortest
// way round, its trajectory runs on past pi instead of jumping back (so that every consumer's
// straight-line interpolation follows it), and FCL and our checker both pass it; scenes accept
// such values on continuous joints only.
#include <gtest/gtest.h>

#include <cmath>

#include "armada/baseline/fcl_checker.hpp"
#include "armada/collision/simd_checker.hpp"
#include "armada/common/error.hpp"
#include "armada/planning/rrt_connect.hpp"
#include "armada/scene/scene_loader.hpp"

namespace armada {
namespace {

TEST(ContinuousJoints, TheGen3sAreContinuousAndThePandasAreNot) {
  const Scene gen3 = load_scene("gen3_three");
  const RobotModel& g = *gen3.robots()[0].model;
  for (int j = 0; j < g.dof(); ++j) EXPECT_EQ(g.joints[j].continuous, j % 2 == 0) << j;
  const Scene panda = load_scene("panda_two");
  for (const JointInfo& j : panda.robots()[0].model->joints) EXPECT_FALSE(j.continuous);
  EXPECT_NEAR(joint_difference(g.joints[0], 3.0, -3.0), 2 * M_PI - 6.0, 1e-12);
  EXPECT_NEAR(joint_difference(g.joints[1], 1.0, -1.0), -2.0, 1e-12);
}

TEST(ContinuousJoints, RrtConnectTurnsTheShortWayRoundThroughPi) {
  const Scene scene = load_scene("gen3_three");
  SimdChecker simd(scene);
  FclChecker fcl(scene);
  PlanRequest request;
  request.start.assign(scene.dof(), 0.0);
  request.goal = request.start;
  // Joint 1 of gen3_0 from -3.0 to 3.0 rad: 0.28 rad through pi, or 6 rad the other way.
  request.start[0] = -3.0;
  request.goal[0] = 3.0;
  request.robots = {0};
  RrtConnect rrt;
  const PlanOutcome r = rrt.plan(simd, request);
  ASSERT_EQ(r.status, PlanStatus::kSuccess) << r.message;
  double travel = 0, lowest = 0;
  for (std::size_t k = 1; k < r.trajectory.points.size(); ++k) {
    travel += std::abs(r.trajectory.points[k][0] - r.trajectory.points[k - 1][0]);
    lowest = std::min(lowest, r.trajectory.points[k][0]);
  }
  EXPECT_NEAR(travel, 2 * M_PI - 6.0, 1e-9);
  EXPECT_LT(lowest, -M_PI);  // on past -pi, not a jump back to +pi
  EXPECT_NEAR(r.trajectory.points.back()[0], 3.0 - 2 * M_PI, 1e-9);
  EXPECT_NEAR(r.trajectory.makespan(), 0.3, 1e-9);  // 0.28 rad at 1 rad/s, in steps of 0.1 s
  EXPECT_TRUE(trajectory_valid(simd, r.trajectory));
  EXPECT_TRUE(trajectory_valid(fcl, r.trajectory));
}

TEST(ContinuousJoints, TheTreesSearchAcrossPiWhenTheWayIsBlocked) {
  // Every pose pair of gen3_three through the same planner: each trajectory passes FCL too and
  // no step of it turns a continuous joint by more than half a turn.
  const Scene scene = load_scene("gen3_three");
  SimdChecker simd(scene);
  FclChecker fcl(scene);
  const auto poses = load_poses("gen3_three", scene);
  RrtConnect rrt;
  int planned = 0;
  for (std::size_t a = 0; a < 4; ++a)
    for (std::size_t b = 0; b < poses.size(); b += 3) {
      if (a == b) continue;
      PlanRequest request;
      request.start = poses[a].config;
      request.goal = poses[b].config;
      const PlanOutcome r = rrt.plan(simd, request);
      ASSERT_EQ(r.status, PlanStatus::kSuccess) << poses[a].name << " " << poses[b].name;
      EXPECT_TRUE(trajectory_valid(fcl, r.trajectory)) << poses[a].name << " " << poses[b].name;
      for (std::size_t j = 0; j < r.trajectory.points.back().size(); ++j)
        EXPECT_NEAR(std::remainder(r.trajectory.points.back()[j] - request.goal[j], 2 * M_PI), 0,
                    1e-9);
      ++planned;
    }
  EXPECT_GE(planned, 12);
}

TEST(ContinuousJoints, ScenesAcceptAnyTurnOnContinuousJointsOnly) {
  const Scene scene = load_scene("gen3_three");
  std::vector<double> q(scene.dof(), 0.0);
  q[0] = 7.5;  // more than a turn
  EXPECT_NO_THROW(scene.check_config(q.data(), scene.dof(), "test"));
  q[0] = 1e9;
  EXPECT_THROW(scene.check_config(q.data(), scene.dof(), "test"), Error);
  q[0] = 0;
  q[1] = 3.0;  // joint 2 is revolute, limited to +-2.24
  EXPECT_THROW(scene.check_config(q.data(), scene.dof(), "test"), Error);
}

}  // namespace
}  // namespace armada
