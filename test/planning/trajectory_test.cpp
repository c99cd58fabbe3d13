// Time parametrization, makespan, dense re-validation and the CSV export.
#include "armada/planning/trajectory.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "armada/collision/simd_checker.hpp"
#include "armada/common/error.hpp"
#include "armada/planning/rrt_connect.hpp"
#include "armada/scene/scene_loader.hpp"
#include "support/scene_helpers.hpp"
#include "support/trajectory_checks.hpp"

namespace armada {
namespace {

void expect_velocity_bound(const Scene& scene, const Trajectory& t, double dt, double vmax) {
  EXPECT_LE(largest_step(scene, t), dt * vmax + 1e-9);
}

struct TrajectoryTest : ::testing::Test {
  Scene scene = load_scene("panda_two");
  std::vector<double> ready = named_pose(scene, "panda_two", "ready");
  std::vector<double> moved(std::vector<double> q, int index, double delta) const {
    q[index] += delta;
    return q;
  }
};

TEST_F(TrajectoryTest, TwoWaypointsSlowestRobotSetsTheDuration) {
  // Robot 0 moves 0.5 + 0.3 = 0.8 rad (L1), robot 1 moves 0.4: 0.8 s at 1 rad/s, 8 steps.
  auto goal = moved(moved(ready, 0, 0.5), 1, 0.3);
  goal = moved(goal, 7, -0.4);
  const Trajectory t = time_parametrize({ready, goal}, 0.1, 1.0, scene);
  EXPECT_DOUBLE_EQ(t.dt, 0.1);
  ASSERT_EQ(t.points.size(), 9u);
  EXPECT_EQ(t.points.front(), ready);
  EXPECT_EQ(t.points.back(), goal);
  EXPECT_NEAR(t.makespan(), 0.8, 1e-12);
  // Linear in between: both robots arrive together.
  for (std::size_t k = 0; k < t.points.size(); ++k) {
    const double f = static_cast<double>(k) / 8;
    EXPECT_NEAR(t.points[k][0], ready[0] + 0.5 * f, 1e-12) << k;
    EXPECT_NEAR(t.points[k][1], ready[1] + 0.3 * f, 1e-12) << k;
    EXPECT_NEAR(t.points[k][7], ready[7] - 0.4 * f, 1e-12) << k;
    EXPECT_EQ(t.points[k][3], ready[3]) << k;
  }
  expect_velocity_bound(scene, t, 0.1, 1.0);
  // Slower joints: twice the time.
  const Trajectory slow = time_parametrize({ready, goal}, 0.1, 0.5, scene);
  EXPECT_EQ(slow.points.size(), 17u);
  EXPECT_NEAR(slow.makespan(), 1.6, 1e-12);
  EXPECT_EQ(slow.points.back(), goal);
  expect_velocity_bound(scene, slow, 0.1, 0.5);
}

TEST_F(TrajectoryTest, DurationsRoundUpToWholeSteps) {
  // 0.75 s of motion at dt 0.1: 8 steps, the goal at 0.8 s.
  const auto goal = moved(ready, 2, 0.75);
  const Trajectory t = time_parametrize({ready, goal}, 0.1, 1.0, scene);
  ASSERT_EQ(t.points.size(), 9u);
  EXPECT_EQ(t.points.back(), goal);
  EXPECT_NEAR(t.makespan(), 0.8, 1e-12);
  expect_velocity_bound(scene, t, 0.1, 1.0);
}

TEST_F(TrajectoryTest, ThreeWaypointsOneRobotStopsEarlier) {
  // Segment 1: robot 0 moves 0.4, robot 1 moves 0.6 -> 0.6 s. Segment 2: only robot 0, 0.5 ->
  // 0.5 s. Robot 1 is done at 0.6 s, robot 0 at 1.1 s.
  const auto mid = moved(moved(ready, 0, 0.4), 8, 0.6);
  const auto goal = moved(mid, 4, -0.5);
  const Trajectory t = time_parametrize({ready, mid, goal}, 0.1, 1.0, scene);
  ASSERT_EQ(t.points.size(), 12u);
  EXPECT_EQ(t.points.front(), ready);
  EXPECT_EQ(t.points[6], mid);  // waypoints are samples
  EXPECT_EQ(t.points.back(), goal);
  EXPECT_NEAR(t.makespan(), 1.1, 1e-12);
  const auto robot1_goal = robot_part(scene, goal, 1);
  for (std::size_t k = 0; k < t.points.size(); ++k) {
    if (k < 6)
      EXPECT_NE(robot_part(scene, t.points[k], 1), robot1_goal) << k;
    else
      EXPECT_EQ(robot_part(scene, t.points[k], 1), robot1_goal) << k;
  }
  EXPECT_NE(t.points[10], goal);  // robot 0 still moves until the last sample
  // Robot 1 at full speed in segment 1 (0.1 rad per step), robot 0 at 0.4 / 0.6 of it.
  EXPECT_NEAR(t.points[3][8] - ready[8], 0.3, 1e-12);
  EXPECT_NEAR(t.points[3][0] - ready[0], 0.2, 1e-12);
  EXPECT_NEAR(t.points[8][4] - mid[4], -0.2, 1e-12);
  expect_velocity_bound(scene, t, 0.1, 1.0);

  // Reversed: robot 1 moves only in the last segment, so it sets the makespan, robot 0 is done
  // after the first segment's 0.5 s.
  const Trajectory back = time_parametrize({goal, mid, ready}, 0.1, 1.0, scene);
  ASSERT_EQ(back.points.size(), 12u);
  EXPECT_EQ(back.points[5], mid);
  EXPECT_EQ(back.points.back(), ready);
  EXPECT_NEAR(back.makespan(), 1.1, 1e-12);
}

TEST_F(TrajectoryTest, MakespanIgnoresTrailingStillSamples) {
  // The last waypoint repeated: nothing moves after 0.3 s.
  const auto goal = moved(ready, 5, 0.3);
  Trajectory t = time_parametrize({ready, goal, goal}, 0.1, 1.0, scene);
  EXPECT_EQ(t.points.back(), goal);
  EXPECT_NEAR(t.makespan(), 0.3, 1e-12);
  // Hand-made: still samples appended at the end do not count.
  t.points.push_back(goal);
  t.points.push_back(goal);
  EXPECT_NEAR(t.makespan(), 0.3, 1e-12);
  // Nothing moves at all.
  const Trajectory still = time_parametrize({ready}, 0.1, 1.0, scene);
  ASSERT_EQ(still.points.size(), 1u);
  EXPECT_EQ(still.points.front(), ready);
  EXPECT_EQ(still.makespan(), 0.0);
  EXPECT_EQ(Trajectory{}.makespan(), 0.0);
}

TEST_F(TrajectoryTest, TinyLastSegmentStillEndsAtTheGoal) {
  // A goal 1e-12 rad from the previous waypoint must still be the last sample, exactly.
  const auto mid = moved(ready, 0, 0.35);
  const auto goal = moved(mid, 1, 1e-12);
  const Trajectory t = time_parametrize({ready, mid, goal}, 0.1, 1.0, scene);
  ASSERT_FALSE(t.points.empty());
  EXPECT_EQ(t.points.back(), goal);
  const Trajectory direct = time_parametrize({mid, goal}, 0.1, 1.0, scene);
  ASSERT_FALSE(direct.points.empty());
  EXPECT_EQ(direct.points.front(), mid);
  EXPECT_EQ(direct.points.back(), goal);
}

TEST_F(TrajectoryTest, PlannedTrajectoriesRespectTheVelocityBound) {
  SimdChecker simd(load_scene("panda_four_bins"));
  discrete_for_bins(simd);
  RrtConnect rrt;
  for (double dt : {0.1, 0.05}) {
    for (double vmax : {1.0, 0.4}) {
      PlanRequest req;
      req.start = named_pose(simd.scene(), "panda_four_bins", "up");
      req.goal = named_pose(simd.scene(), "panda_four_bins", "three_bins_1");
      req.dt = dt;
      req.max_velocity = vmax;
      const PlanOutcome r = rrt.plan(simd, req);
      ASSERT_EQ(r.status, PlanStatus::kSuccess) << r.message;
      EXPECT_DOUBLE_EQ(r.trajectory.dt, dt);
      EXPECT_EQ(r.trajectory.points.front(), req.start);
      EXPECT_EQ(r.trajectory.points.back(), req.goal);
      expect_velocity_bound(simd.scene(), r.trajectory, dt, vmax);
      // Every waypoint of the path is a sample, in order.
      std::size_t k = 0;
      for (const auto& w : r.path) {
        while (k < r.trajectory.points.size() && r.trajectory.points[k] != w) ++k;
        EXPECT_LT(k, r.trajectory.points.size()) << "waypoint missing from the samples";
      }
      EXPECT_GT(r.trajectory.makespan(), 0.0);
      EXPECT_LE(r.trajectory.makespan(),
                static_cast<double>(r.trajectory.points.size() - 1) * dt + 1e-9);
    }
  }
}

TEST_F(TrajectoryTest, DenseValidationRejectsACollidingSampleOrMotion) {
  SimdChecker simd(load_scene("panda_two"));
  const auto mirror = named_pose(scene, "panda_two", "mirror");
  ASSERT_FALSE(simd.valid(mirror));
  Trajectory t;
  EXPECT_FALSE(trajectory_valid(simd, t));  // empty
  t.points = {ready};
  EXPECT_TRUE(trajectory_valid(simd, t));
  t.points = {mirror};
  EXPECT_FALSE(trajectory_valid(simd, t));
  t.points = {ready, ready, mirror};
  EXPECT_FALSE(trajectory_valid(simd, t));
  // Two valid samples whose motion passes through collision: a ball beside panda0's shoulder
  // blocks its joint 1 near 0 (see rrt_connect_test.cpp, Barrier).
  simd.scene().add_obstacle(shoulder_barrier());
  auto one_side = ready, other_side = ready;
  one_side[0] = -1.2;
  other_side[0] = 1.2;
  ASSERT_TRUE(simd.valid(one_side));
  ASSERT_TRUE(simd.valid(other_side));
  t.points = {one_side, other_side};
  EXPECT_FALSE(trajectory_valid(simd, t));
}

TEST_F(TrajectoryTest, CsvHasHeaderAndOneRowPerSample) {
  const auto mid = moved(moved(ready, 0, 0.4), 8, 0.6);
  const auto goal = moved(mid, 4, -0.5);
  const Trajectory t = time_parametrize({ready, mid, goal}, 0.1, 1.0, scene);
  const std::string csv = trajectory_csv(scene, t);
  std::istringstream in(csv);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  std::string header = "t";
  for (int r = 0; r < 2; ++r)
    for (int j = 1; j <= 7; ++j)
      header += ",panda" + std::to_string(r) + "_panda_joint" + std::to_string(j);
  EXPECT_EQ(line, header);
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    ASSERT_LT(rows, t.points.size());
    std::vector<double> values;
    std::istringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) values.push_back(std::stod(field));
    ASSERT_EQ(values.size(), 15u) << line;
    EXPECT_NEAR(values[0], static_cast<double>(rows) * 0.1, 1e-9) << line;
    for (int j = 0; j < 14; ++j)
      EXPECT_NEAR(values[j + 1], t.points[rows][j], 1e-9 * std::max(1.0, std::abs(values[j + 1])))
          << line;
    ++rows;
  }
  EXPECT_EQ(rows, t.points.size());
  EXPECT_EQ(csv.back(), '\n');
}

TEST_F(TrajectoryTest, CsvReadsBackWhatItWrote) {
  const Trajectory t =
      time_parametrize({ready, moved(ready, 0, 0.35), moved(ready, 9, -0.2)}, 0.1, 1.0, scene);
  const Trajectory back = trajectory_from_csv(scene, trajectory_csv(scene, t), "t.csv");
  EXPECT_NEAR(back.dt, 0.1, 1e-12);
  ASSERT_EQ(back.points.size(), t.points.size());
  for (std::size_t k = 0; k < t.points.size(); ++k)
    for (std::size_t j = 0; j < t.points[k].size(); ++j)
      EXPECT_NEAR(back.points[k][j], t.points[k][j], 1e-9);
}

TEST_F(TrajectoryTest, CsvErrorsNameTheFileAndTheLine) {
  const Trajectory t = time_parametrize({ready, moved(ready, 0, 0.35)}, 0.1, 1.0, scene);
  const std::string good = trajectory_csv(scene, t);
  std::vector<std::string> lines;
  std::istringstream in(good);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_GE(lines.size(), 3u);
  const std::string header = lines[0] + "\n";
  const std::string row = lines[1] + "\n";  // t = 0
  ASSERT_EQ(row.substr(0, 2), "0,");
  auto message = [&](const std::string& text) {
    try {
      trajectory_from_csv(scene, text, "in.csv");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("").find("in.csv: is empty"), std::string::npos);
  EXPECT_NE(message(header).find("no samples"), std::string::npos);
  EXPECT_NE(message("t,a,b\n0,1,2\n").find("in.csv: header"), std::string::npos);
  EXPECT_NE(message(header + "0,1,2\n").find("line 2"), std::string::npos);
  std::string bad_number = good;
  bad_number.replace(bad_number.rfind(',') + 1, std::string::npos, "nan\n");
  EXPECT_NE(message(bad_number).find("not a finite number"), std::string::npos);
  EXPECT_NE(message(header + row + "0.1" + row.substr(1) + "0.25" + row.substr(1))
                .find("line 4: t is not on the uniform grid"),
            std::string::npos);
  EXPECT_EQ(message(good), "no error");
}

}  // namespace
}  // namespace armada
