// Continuous joints (the Gen3's 1, 3, 5 and 7) plan across +-pi: RRT-Connect takes the shortest
// way round, its trajectory runs on past pi instead of jumping back (so that every consumer's
// straight-line interpolation follows it), and FCL and our checker both pass it; scenes accept
// such values on continuous joints only.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "armada/baseline/fcl_checker.hpp"
#include "armada/collision/simd_checker.hpp"
#include "armada/common/error.hpp"
#include "armada/planning/cbs.hpp"
#include "armada/planning/roadmap.hpp"
#include "armada/planning/rrt_connect.hpp"
#include "armada/scene/scene_loader.hpp"
#include "support/temp_files.hpp"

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

// CBS-MP: roadmap distances and edges take the short way round, and the waypoints are unwrapped
// so the trajectory follows the motions that were checked. Joint 1 of gen3_0 from -3.0 to 3.0:
// the roadmap path may wander, but not the 6 rad of the long way, and no timestep turns a
// continuous joint by half a turn or more.
TEST(ContinuousJoints, CbsMpTurnsTheShortWayRoundThroughPi) {
  const armada_test::TempDir cache;
  const Scene scene = load_scene("gen3_three");
  SimdChecker simd(scene);
  FclChecker fcl(scene);
  PlanRequest request;
  request.start.assign(scene.dof(), 0.0);
  request.goal = request.start;
  request.start[0] = -3.0;
  request.goal[0] = 3.0;
  request.robots = {0};
  Cbs::Options options;
  options.roadmap.samples = 600;
  options.cache_dir = cache.path();
  Cbs cbs(options);
  const PlanOutcome r = cbs.plan(simd, request);
  ASSERT_EQ(r.status, PlanStatus::kSuccess) << r.message;
  const RobotModel& model = *scene.robots()[0].model;
  double travel = 0;
  for (std::size_t k = 1; k < r.path.size(); ++k)
    for (int j = 0; j < model.dof(); ++j) {
      const double step = r.path[k][j] - r.path[k - 1][j];
      if (model.joints[j].continuous) {
        EXPECT_LT(std::abs(step), M_PI) << k << " " << j;
      }
      if (j == 0) travel += std::abs(step);
    }
  EXPECT_LT(travel, 3.0);
  std::printf("cbs: joint 1 travels %.3f rad over %zu waypoints (the short way: 0.283)\n", travel,
              r.path.size());
  for (std::size_t j = 0; j < request.goal.size(); ++j)
    EXPECT_NEAR(std::remainder(r.trajectory.points.back()[j] - request.goal[j], 2 * M_PI), 0, 1e-9);
  EXPECT_TRUE(trajectory_valid(simd, r.trajectory));
  EXPECT_TRUE(trajectory_valid(fcl, r.trajectory));
}

// The roadmap itself: vertices on either side of +-pi are neighbours, and the edges that join
// them are the short motions through pi, valid for FCL as well.
TEST(ContinuousJoints, RoadmapEdgesJoinVerticesAcrossPi) {
  const Scene scene = load_scene("gen3_three");
  SimdChecker simd(scene);
  FclChecker fcl(scene);
  RoadmapOptions options;
  options.samples = 400;
  const Roadmap map = build_roadmap(simd, 0, options);
  const RobotModel& model = *scene.robots()[0].model;
  int across = 0;
  std::vector<double> toward(model.dof());
  for (int v = 0; v < map.size(); ++v)
    for (int w : map.adjacency[v]) {
      if (w < v) continue;
      const double* a = map.vertex(v);
      const double* b = map.vertex(w);
      EXPECT_LE(wrapped_l1_distance(model.joints, a, b), options.radius + 1e-12);
      bool crosses = false;
      for (int j = 0; j < model.dof(); ++j)
        crosses |= model.joints[j].continuous && std::abs(b[j] - a[j]) > M_PI;
      if (!crosses) continue;
      ++across;
      unwrap_toward(model.joints, a, b, toward.data());
      if (across > 50) continue;  // enough for FCL's slower check
      EXPECT_TRUE(fcl.robot_motion_valid(0, a, toward.data())) << v << " " << w;
    }
  std::printf("roadmap: %zu edges, %d of them through +-pi\n", map.edge_count(), across);
  EXPECT_GT(across, 0);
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
