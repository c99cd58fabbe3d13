// Composite RRT-Connect on both checkers: shipped scenes solved and re-validated by the other
// backend, request validation, time-outs, the stop flag and seed reproducibility.
#include "armada/planning/rrt_connect.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "armada/baseline/fcl_checker.hpp"
#include "armada/collision/simd_checker.hpp"
#include "armada/scene/scene_loader.hpp"
#include "support/plan_checks.hpp"
#include "support/scene_helpers.hpp"

namespace armada {
namespace {

const char* const kScenes[] = {"panda_two", "panda_two_rod", "panda_four", "panda_four_bins",
                               "panda_single"};

struct Instance {
  std::string start_name, goal_name;
  std::vector<double> start, goal;
};

// Consecutive pairs of the scene's named poses that both checkers find collision-free (the
// colliding poses of the files are skipped).
std::vector<Instance> instances(const std::string& env, CollisionChecker& a, CollisionChecker& b) {
  std::vector<NamedPose> free;
  for (const auto& p : load_poses(env, a.scene()))
    if (a.valid(p.config) && b.valid(p.config)) free.push_back(p);
  std::vector<Instance> out;
  for (std::size_t i = 0; i + 1 < free.size(); ++i)
    out.push_back({free[i].name, free[i + 1].name, free[i].config, free[i + 1].config});
  return out;
}

// Success, exact ends, and dense re-validation by `other` (and by the planning checker).
void expect_solved(const PlanOutcome& r, const Instance& inst, CollisionChecker& planned_with,
                   CollisionChecker& other, const std::string& label) {
  SCOPED_TRACE(label + ": " + inst.start_name + " -> " + inst.goal_name);
  expect_solved_with_exact_ends(r, inst.start, inst.goal, planned_with, other);
  if (::testing::Test::HasFatalFailure()) return;
  EXPECT_GT(r.stats.motion_checks, 0u);
  EXPECT_GE(r.stats.tree_nodes, 2u);
  EXPECT_GE(r.planning_time, 0.0);
}

class RrtConnectScenes : public ::testing::TestWithParam<const char*> {};

TEST_P(RrtConnectScenes, SimdPlansAreValidForFcl) {
  const std::string env = GetParam();
  SimdChecker simd(load_scene(env));
  FclChecker fcl(load_scene(env));
  discrete_for_bins(simd);
  discrete_for_bins(fcl);
  const auto list = instances(env, simd, fcl);
  ASSERT_GE(list.size(), 4u);
  RrtConnect rrt;
  for (std::size_t i = 0; i < list.size(); ++i) {
    PlanRequest req;
    req.start = list[i].start;
    req.goal = list[i].goal;
    req.time_budget = 10.0;
    req.seed = 1 + i;
    expect_solved(rrt.plan(simd, req), list[i], simd, fcl, env + " simd");
  }
}

TEST_P(RrtConnectScenes, FclPlansAreValidForSimd) {
  const std::string env = GetParam();
  SimdChecker simd(load_scene(env));
  FclChecker fcl(load_scene(env));
  discrete_for_bins(simd);
  discrete_for_bins(fcl);
  const auto list = instances(env, simd, fcl);
  ASSERT_GE(list.size(), 2u);
  RrtConnect rrt;
  for (std::size_t i = 0; i < 2; ++i) {
    PlanRequest req;
    req.start = list[i].start;
    req.goal = list[i].goal;
    req.time_budget = 20.0;
    req.seed = 1 + i;
    expect_solved(rrt.plan(fcl, req), list[i], fcl, simd, env + " fcl");
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, RrtConnectScenes, ::testing::ValuesIn(kScenes));

// ---- invalid requests ----

struct Fixture : ::testing::Test {
  SimdChecker simd{load_scene("panda_two")};
  std::vector<double> ready = named_pose(simd.scene(), "panda_two", "ready");
  std::vector<double> twist = named_pose(simd.scene(), "panda_two", "twist_left");
  std::vector<double> colliding = named_pose(simd.scene(), "panda_two", "mirror");
  PlanRequest request(std::vector<double> start, std::vector<double> goal) const {
    PlanRequest r;
    r.start = std::move(start);
    r.goal = std::move(goal);
    r.time_budget = 5.0;
    return r;
  }
  void expect_rejected(const PlanRequest& req, PlanStatus status,
                       const std::vector<std::string>& words) {
    RrtConnect rrt;
    const PlanOutcome r = rrt.plan(simd, req);
    EXPECT_EQ(r.status, status) << plan_status_name(r.status) << ": " << r.message;
    for (const auto& w : words)
      EXPECT_NE(r.message.find(w), std::string::npos) << "'" << w << "' not in: " << r.message;
    EXPECT_TRUE(r.path.empty());
    EXPECT_TRUE(r.trajectory.points.empty());
    std::string message;
    EXPECT_EQ(validate_request(simd, req, message), status);
    EXPECT_EQ(message, r.message);
  }
};

using RrtConnectRequests = Fixture;

TEST_F(RrtConnectRequests, ValidRequestPassesValidation) {
  std::string message;
  EXPECT_EQ(validate_request(simd, request(ready, twist), message), PlanStatus::kSuccess)
      << message;
}

// Where the time goes: validation, the search, sampling and the dense re-check; no roadmaps.
TEST_F(RrtConnectRequests, PartsFitInPlanningTime) {
  RrtConnect rrt;
  expect_parts_within_planning_time(rrt.plan(simd, request(ready, twist)), false);
}

TEST_F(RrtConnectRequests, StartInCollisionNamesThePair) {
  ASSERT_FALSE(simd.valid(colliding));
  const auto contacts = simd.contacts(colliding.data(), false);
  ASSERT_FALSE(contacts.empty());
  expect_rejected(request(colliding, ready), PlanStatus::kInvalidStart,
                  {"start", "collision", contacts.front().first, contacts.front().second});
  // The same on the FCL backend, with its own contact.
  FclChecker fcl(load_scene("panda_two"));
  const auto fcl_contacts = fcl.contacts(colliding.data(), false);
  ASSERT_FALSE(fcl_contacts.empty());
  RrtConnect rrt;
  const PlanOutcome r = rrt.plan(fcl, request(colliding, ready));
  EXPECT_EQ(r.status, PlanStatus::kInvalidStart) << r.message;
  EXPECT_NE(r.message.find(fcl_contacts.front().first), std::string::npos) << r.message;
  EXPECT_NE(r.message.find(fcl_contacts.front().second), std::string::npos) << r.message;
}

TEST_F(RrtConnectRequests, GoalInCollision) {
  const auto contacts = simd.contacts(colliding.data(), false);
  ASSERT_FALSE(contacts.empty());
  expect_rejected(request(ready, colliding), PlanStatus::kInvalidGoal,
                  {"goal", "collision", contacts.front().first, contacts.front().second});
  // A self-collision only goal: robot 1 folded.
  const auto folded = with_robot(simd.scene(), ready, 1, kFolded);
  ASSERT_FALSE(simd.valid(folded));
  expect_rejected(request(ready, folded), PlanStatus::kInvalidGoal, {"goal", "self", "panda1/"});
}

TEST_F(RrtConnectRequests, OutsideJointLimits) {
  const auto& joint = simd.scene().robots()[1].model->joints[3];
  auto bad = ready;
  bad[simd.scene().robots()[1].offset + 3] = joint.upper + 0.1;
  expect_rejected(request(bad, ready), PlanStatus::kInvalidStart,
                  {"start", "panda1/" + joint.name, "outside limits"});
  auto low = ready;
  low[0] = simd.scene().robots()[0].model->joints[0].lower - 0.01;
  expect_rejected(
      request(ready, low), PlanStatus::kInvalidGoal,
      {"goal", "panda0/" + simd.scene().robots()[0].model->joints[0].name, "outside limits"});
}

TEST_F(RrtConnectRequests, WrongDimension) {
  auto shorter = ready;
  shorter.pop_back();
  expect_rejected(request(shorter, ready), PlanStatus::kInvalidStart, {"start", "14", "13"});
  auto longer = ready;
  longer.push_back(0.0);
  expect_rejected(request(ready, longer), PlanStatus::kInvalidGoal, {"goal", "14", "15"});
  expect_rejected(request({}, ready), PlanStatus::kInvalidStart, {"start"});
}

TEST_F(RrtConnectRequests, NotANumber) {
  auto nan = ready;
  nan[9] = std::numeric_limits<double>::quiet_NaN();
  const std::string joint = "panda1/" + simd.scene().robots()[1].model->joints[2].name;
  expect_rejected(request(nan, ready), PlanStatus::kInvalidStart, {"start", joint, "finite"});
  expect_rejected(request(ready, nan), PlanStatus::kInvalidGoal, {"goal", joint, "finite"});
  auto inf = ready;
  inf[0] = std::numeric_limits<double>::infinity();
  expect_rejected(request(ready, inf), PlanStatus::kInvalidGoal, {"goal", "finite"});
}

TEST_F(RrtConnectRequests, NonPositiveBudgetDtOrVelocity) {
  for (double budget : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    auto req = request(ready, twist);
    req.time_budget = budget;
    expect_rejected(req, PlanStatus::kInvalidRequest, {"time budget"});
  }
  auto req = request(ready, twist);
  req.dt = 0;
  expect_rejected(req, PlanStatus::kInvalidRequest, {"dt"});
  req = request(ready, twist);
  req.max_velocity = -1;
  expect_rejected(req, PlanStatus::kInvalidRequest, {"velocity"});
  // The request is checked before the configurations.
  req = request(colliding, colliding);
  req.time_budget = 0;
  expect_rejected(req, PlanStatus::kInvalidRequest, {"time budget"});
}

// ---- time-outs ----

// panda0's link1 carries spheres 0.08 m off the joint-1 axis at shoulder height; they move with
// joint 1 only. A ball beside them blocks every configuration with |q1| < ~0.5 whatever the
// other joints do, so q1 = -1.2 and q1 = +1.2 lie in different components of free space.
struct Barrier : Fixture {
  std::vector<double> start, goal;
  void SetUp() override {
    simd.scene().add_obstacle(shoulder_barrier());
    start = ready;
    goal = ready;
    start[0] = -1.2;
    goal[0] = 1.2;
  }
};

TEST_F(Barrier, TheBarrierSeparatesStartFromGoal) {
  ASSERT_TRUE(simd.valid(start));
  ASSERT_TRUE(simd.valid(goal));
  ASSERT_FALSE(simd.motion_valid(start, goal));
  // Blocked band: any joint values elsewhere, q1 in [-0.4, 0.4] collides with the barrier.
  const std::vector<std::vector<double>> arms = {
      ready, twist, named_pose(simd.scene(), "panda_two", "coop_down")};
  for (const auto& arm : arms)
    for (double q1 = -0.4; q1 <= 0.4; q1 += 0.01) {
      auto q = arm;
      q[0] = q1;
      bool hits = false;
      for (const auto& c : simd.contacts(q.data(), true))
        hits |= c.second == "barrier" || c.first == "barrier";
      EXPECT_TRUE(hits) << "q1 = " << q1;
    }
}

TEST_F(Barrier, UnreachableGoalTimesOutWithStatistics) {
  auto req = request(start, goal);
  req.time_budget = 0.3;
  // A report at every poll of the clock (interval 0): planning ends at the first poll past the
  // budget, whatever the machine's load (no bound on seconds, which a busy machine may exceed).
  req.progress_interval = 0;
  std::vector<double> polls;
  req.progress = [&](double elapsed, const PlanStats&) { polls.push_back(elapsed); };
  RrtConnect rrt;
  const PlanOutcome r = rrt.plan(simd, req);
  EXPECT_EQ(r.status, PlanStatus::kTimedOut) << r.message;
  EXPECT_FALSE(r.message.empty());
  EXPECT_TRUE(r.path.empty());
  EXPECT_TRUE(r.trajectory.points.empty());
  EXPECT_GE(r.planning_time, 0.3);
  ASSERT_GE(polls.size(), 2u);
  EXPECT_GT(polls.back(), 0.3) << "planning ended before its budget";
  for (std::size_t i = 0; i + 1 < polls.size(); ++i)
    ASSERT_LE(polls[i], 0.3) << "poll " << i << " of " << polls.size() << " was past the budget "
                             << "and planning went on";
  EXPECT_GE(r.planning_time, polls.back());
  EXPECT_EQ(polls.size(), r.stats.iterations + 1);  // one poll per iteration, and the last
  EXPECT_GT(r.stats.iterations, 0u);
  EXPECT_GT(r.stats.tree_nodes, 2u);
  EXPECT_GT(r.stats.motion_checks, r.stats.iterations);
  EXPECT_EQ(r.stats.state_checks > 0, rrt.options().check_samples);
}

TEST_F(Barrier, ProgressIsReportedWhilePlanning) {
  // Four reports, then the stop flag (set from the fourth): counts, not seconds of a budget, so
  // that a loaded machine gets the same reports. The budget only guards against a hang.
  auto req = request(start, goal);
  req.time_budget = 60.0;
  req.progress_interval = 0.05;
  std::atomic<bool> stop{false};
  std::vector<std::pair<double, std::uint64_t>> reports;
  req.progress = [&](double elapsed, const PlanStats& stats) {
    reports.emplace_back(elapsed, stats.iterations);
    if (reports.size() == 4) stop = true;
  };
  const PlanOutcome r = RrtConnect().plan(simd, req, &stop);
  EXPECT_EQ(r.status, PlanStatus::kTimedOut);
  ASSERT_EQ(reports.size(), 4u);  // the stop is seen at the poll that reported
  for (std::size_t i = 1; i < reports.size(); ++i) {
    // Throttled: one report per progress_interval, not one per iteration.
    EXPECT_GE(reports[i].first - reports[i - 1].first, 0.05 - 1e-9);
    EXPECT_GT(reports[i].second, reports[i - 1].second) << "a report without an iteration";
  }
  EXPECT_EQ(reports.front().second, 0u);  // the first poll reports, before any iteration
  EXPECT_EQ(reports.back().second, r.stats.iterations);
  EXPECT_GE(r.planning_time, reports.back().first);
}

TEST_F(RrtConnectRequests, StopFlagEndsPlanning) {
  // ready -> twist_left needs more than the straight motion.
  ASSERT_FALSE(simd.motion_valid(ready, twist));
  std::atomic<bool> stop{true};
  auto req = request(ready, twist);
  req.time_budget = 10.0;
  req.progress_interval = 0;  // a report at every poll of the flag
  int polls = 0;
  req.progress = [&](double, const PlanStats&) { ++polls; };
  RrtConnect rrt;
  const PlanOutcome r = rrt.plan(simd, req, &stop);
  EXPECT_EQ(r.status, PlanStatus::kTimedOut) << r.message;
  EXPECT_TRUE(r.path.empty());
  // Ended at the first poll, before a single iteration.
  EXPECT_EQ(polls, 1);
  EXPECT_EQ(r.stats.iterations, 0u);
  req.progress = nullptr;
  // Without the flag the same request succeeds.
  stop = false;
  EXPECT_EQ(rrt.plan(simd, req, &stop).status, PlanStatus::kSuccess);
}

// ---- seeds ----

TEST(RrtConnectSeeds, SameSeedSamePathAndTrajectory) {
  SimdChecker simd(load_scene("panda_four_bins"));
  discrete_for_bins(simd);
  PlanRequest req;
  req.start = named_pose(simd.scene(), "panda_four_bins", "up");
  req.goal = named_pose(simd.scene(), "panda_four_bins", "four_bins_1");
  req.seed = 7;
  RrtConnect rrt;
  const PlanOutcome a = rrt.plan(simd, req);
  const PlanOutcome b = rrt.plan(simd, req);
  ASSERT_EQ(a.status, PlanStatus::kSuccess) << a.message;
  ASSERT_EQ(b.status, PlanStatus::kSuccess) << b.message;
  ASSERT_GT(a.path.size(), 2u);  // a real search, not the straight motion
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) EXPECT_EQ(a.path[i], b.path[i]) << i;
  ASSERT_EQ(a.trajectory.points.size(), b.trajectory.points.size());
  for (std::size_t i = 0; i < a.trajectory.points.size(); ++i)
    EXPECT_EQ(a.trajectory.points[i], b.trajectory.points[i]) << i;
  EXPECT_EQ(a.trajectory.dt, b.trajectory.dt);
  EXPECT_EQ(a.stats.iterations, b.stats.iterations);
  EXPECT_EQ(a.stats.tree_nodes, b.stats.tree_nodes);
  EXPECT_EQ(a.stats.state_checks, b.stats.state_checks);
  EXPECT_EQ(a.stats.motion_checks, b.stats.motion_checks);

  // Verified for this instance: seed 8 finds another path.
  req.seed = 8;
  const PlanOutcome c = rrt.plan(simd, req);
  ASSERT_EQ(c.status, PlanStatus::kSuccess) << c.message;
  EXPECT_NE(c.path, a.path);
}

}  // namespace
}  // namespace armada

namespace armada {
namespace {

// A path whose edges all pass the certified motion check but whose sampled trajectory grazes
// the cage within kFinestMargin (found by the single-arm benchmark: the trajectory's samples
// split an edge at other points, and one piece is refused). The planner drops that path and
// searches again, so the trajectory it returns passes the same re-check the shortcutter and the
// TPG run.
TEST(RrtConnectRecheck, APathWhoseTrajectoryFailsTheRecheckIsSearchedAgain) {
  const Scene scene = load_scene("panda_cage");
  SimdChecker simd(scene);
  RrtConnect::Options o;
  std::string error;
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"balance", "1"}, {"check_samples", "0"}, {"goal_bias", "0"}, {"sampler", "halton"}})
    ASSERT_TRUE(o.set(key, value, error)) << error;
  PlanRequest req;
  req.start = named_pose(scene, "panda_cage", "inside_high_right");
  req.goal = named_pose(scene, "panda_cage", "behind");
  req.seed = 33;
  const PlanOutcome r = RrtConnect(o).plan(simd, req);
  ASSERT_EQ(r.status, PlanStatus::kSuccess) << r.message;
  EXPECT_EQ(r.stats.refused_paths, 1u);
  EXPECT_TRUE(trajectory_valid(simd, r.trajectory));
}

}  // namespace
}  // namespace armada

namespace armada {
namespace {

// The single-arm benchmark's scenes (a cage open on one side, a shelf, a table): twelve named
// poses that both checkers find collision-free, and RRT-Connect with its default options
// reaching each of them from `ready`, every trajectory re-validated by FCL.
class SingleArmScenes : public ::testing::TestWithParam<const char*> {};

TEST_P(SingleArmScenes, TwelveFreePosesAllReachedFromReady) {
  const std::string env = GetParam();
  const Scene scene = load_scene(env);
  SimdChecker simd(scene);
  FclChecker fcl(scene);
  const auto poses = load_poses(env, scene);
  ASSERT_EQ(poses.size(), 12u);
  for (const auto& p : poses) {
    EXPECT_TRUE(simd.valid(p.config)) << p.name;
    EXPECT_TRUE(fcl.valid(p.config)) << p.name;
  }
  ASSERT_FALSE(::testing::Test::HasFailure());
  ASSERT_EQ(poses.front().name, "ready");
  RrtConnect rrt;
  for (std::size_t i = 1; i < poses.size(); ++i) {
    SCOPED_TRACE(env + ": ready -> " + poses[i].name);
    PlanRequest req;
    req.start = poses.front().config;
    req.goal = poses[i].config;
    req.seed = i;
    expect_solved_with_exact_ends(rrt.plan(simd, req), req.start, req.goal, simd, fcl);
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, SingleArmScenes,
                         ::testing::Values("panda_cage", "panda_shelf", "panda_table"));

}  // namespace
}  // namespace armada
