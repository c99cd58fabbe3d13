// The shortcutting loop: its invariants on every shipped scene with both backends, each method,
// the stop flag, progress callbacks, convergence and the rejection of bad input.
#include "armada/shortcut/shortcutter.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <limits>
#include <string>
#include <vector>

#include "armada/baseline/fcl_checker.hpp"
#include "armada/collision/simd_checker.hpp"
#include "armada/scene/scene_loader.hpp"
#include "support/scene_helpers.hpp"
#include "support/trajectory_checks.hpp"

namespace armada {
namespace {

struct Case {
  const char* scene;
  const char* start;
  const char* goal;
};
const Case kCases[] = {
    {"panda_two", "twist_left", "coop_up"},
    {"panda_two_rod", "left_up", "twist_right"},
    {"panda_four", "ready", "back"},
    {"panda_four_bins", "up", "four_bins_2"},
};

void expect_log_consistent(const ShortcutOutcome& r, double initial_makespan) {
  ASSERT_GE(r.log.size(), 2u);
  EXPECT_NEAR(r.log.front().makespan, initial_makespan, 1e-9);
  EXPECT_NEAR(r.log.back().makespan, r.trajectory.makespan(), 1e-9);
  EXPECT_NEAR(r.log.back().path_length, path_length(r.trajectory), 1e-6);
  for (std::size_t i = 1; i < r.log.size(); ++i) {
    EXPECT_GE(r.log[i].time, r.log[i - 1].time);
    EXPECT_LE(r.log[i].makespan, r.log[i - 1].makespan + 1e-9) << "makespan grew at log " << i;
    for (int s = 0; s < kShortcutStrategies; ++s)
      EXPECT_LE(r.log[i].accepted[s], r.log[i].tried[s]);
  }
}

class ShortcutScenes : public ::testing::TestWithParam<Case> {};

TEST_P(ShortcutScenes, DtsShortensAndStaysValidForBothBackends) {
  const Case c = GetParam();
  SimdChecker simd(load_scene(c.scene));
  FclChecker fcl(load_scene(c.scene));
  discrete_for_bins(simd);
  discrete_for_bins(fcl);
  const Trajectory initial = planned_trajectory(simd, c.start, c.goal, 11);
  ASSERT_FALSE(HasFailure());
  for (bool ours : {true, false}) {
    SCOPED_TRACE(ours ? "simd" : "fcl");
    CollisionChecker& used = ours ? static_cast<CollisionChecker&>(simd) : fcl;
    CollisionChecker& other = ours ? static_cast<CollisionChecker&>(fcl) : simd;
    ShortcutOptions options;
    options.time_budget = ours ? 0.2 : 0.5;
    const ShortcutOutcome r = shortcut_trajectory(used, initial, options);
    ASSERT_EQ(r.status, ShortcutStatus::kSuccess) << r.message;
    expect_valid_shortcut(initial, r.trajectory, used, other);
    expect_log_consistent(r, initial.makespan());
    EXPECT_LT(r.trajectory.makespan(), initial.makespan() - 1e-9)
        << "an RRT trajectory should get shorter";
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShortcutScenes, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.scene); });

struct ShortcutTest : ::testing::Test {
  Scene scene = load_scene("panda_two_rod");
  SimdChecker simd{scene};
  FclChecker fcl{scene};
  Trajectory initial = planned_trajectory(simd, "left_up", "twist_right", 3);
};

TEST_F(ShortcutTest, EachMethodUsesOnlyItsStrategiesAndEachHelps) {
  for (auto method : {ShortcutMethod::kComposite, ShortcutMethod::kPrioritized,
                      ShortcutMethod::kPath, ShortcutMethod::kRoundRobin}) {
    SCOPED_TRACE(shortcut_method_name(method));
    ShortcutOptions options;
    options.method = method;
    options.time_budget = 0.1;
    const ShortcutOutcome r = shortcut_trajectory(simd, initial, options);
    ASSERT_EQ(r.status, ShortcutStatus::kSuccess) << r.message;
    expect_valid_shortcut(initial, r.trajectory, simd, fcl);
    const auto& last = r.log.back();
    for (int s = 0; s < kShortcutStrategies; ++s) {
      const auto strategy = static_cast<ShortcutStrategy>(s);
      const bool used = method == ShortcutMethod::kRoundRobin ||
                        static_cast<int>(method) - 1 == static_cast<int>(strategy);
      if (used) {
        EXPECT_GT(last.tried[s], 0u) << shortcut_strategy_name(strategy);
        EXPECT_GT(last.accepted[s], 0u) << shortcut_strategy_name(strategy);
      } else {
        EXPECT_EQ(last.tried[s], 0u) << shortcut_strategy_name(strategy);
      }
    }
    EXPECT_LT(r.trajectory.makespan(), initial.makespan() - 1e-9);
  }
}

TEST_F(ShortcutTest, ParseMethodNames) {
  ShortcutMethod m = ShortcutMethod::kPath;
  for (const char* name : {"dts", "composite", "prioritized", "path", "rr"}) {
    ASSERT_TRUE(parse_shortcut_method(name, m)) << name;
    EXPECT_EQ(std::string(shortcut_method_name(m)), name);
  }
  EXPECT_FALSE(parse_shortcut_method("thompson", m));
}

TEST_F(ShortcutTest, SameSeedMakesTheSameChangesOnEitherBackend) {
  // Strategy rewards count checked states, not seconds, so the changes a seed makes do not
  // depend on the machine's load or the backend; only how many fit in the budget does.
  SimdChecker simd4(load_scene("panda_four"));
  FclChecker fcl4(load_scene("panda_four"));
  const Trajectory start = planned_trajectory(simd4, "ready", "back", 2);
  ShortcutOptions options;
  options.seed = 9;
  options.time_budget = 0.05;
  const ShortcutOutcome a = shortcut_trajectory(simd4, start, options);
  const ShortcutOutcome b = shortcut_trajectory(simd4, start, options);
  options.time_budget = 0.5;
  const ShortcutOutcome c = shortcut_trajectory(fcl4, start, options);
  for (const ShortcutOutcome* other : {&b, &c}) {
    // The log minus its last entry (which only marks the end) is a prefix of the other's.
    const std::size_t n = std::min(a.log.size(), other->log.size()) - 1;
    ASSERT_GE(n, 2u);
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_NEAR(a.log[i].makespan, other->log[i].makespan, 1e-9) << "change " << i;
      EXPECT_NEAR(a.log[i].path_length, other->log[i].path_length, 1e-9) << "change " << i;
    }
  }
}

// max_iterations: exactly that many iterations whatever the time budget, and on either backend
// the same trajectory (bench assembly --work-equal rests on this).
TEST_F(ShortcutTest, MaxIterationsFixesTheWorkOnEitherBackend) {
  ShortcutOptions options;
  options.seed = 4;
  options.time_budget = 0;  // would stop at once; the iterations decide instead
  options.max_iterations = 40;
  const ShortcutOutcome a = shortcut_trajectory(simd, initial, options);
  const ShortcutOutcome b = shortcut_trajectory(fcl, initial, options);
  ASSERT_EQ(a.status, ShortcutStatus::kSuccess);
  ASSERT_EQ(b.status, ShortcutStatus::kSuccess);
  EXPECT_EQ(a.iterations, 40u);
  EXPECT_EQ(b.iterations, 40u);
  EXPECT_LT(a.trajectory.makespan(), initial.makespan());
  ASSERT_EQ(a.trajectory.points.size(), b.trajectory.points.size());
  for (std::size_t k = 0; k < a.trajectory.points.size(); ++k)
    for (std::size_t j = 0; j < a.trajectory.points[k].size(); ++j)
      EXPECT_NEAR(a.trajectory.points[k][j], b.trajectory.points[k][j], 1e-12) << k;
  options.max_iterations = 0;  // the budget again: none
  EXPECT_EQ(shortcut_trajectory(simd, initial, options).iterations, 0u);
}

TEST_F(ShortcutTest, StopFlagEndsAHugeBudgetWithTheBestSoFar) {
  // The flag is set from the progress callback once a change shortened the trajectory (a
  // callback at every iteration): set while shortcutting runs, whatever the machine's speed.
  std::atomic<bool> stop{false};
  ShortcutOptions options;
  options.time_budget = 600;  // would run for minutes if the flag were not seen
  options.feedback_interval = 0;
  const double before = initial.makespan();
  const ShortcutOutcome r =
      shortcut_trajectory(simd, initial, options, &stop, [&](const ShortcutProgress& p) {
        if (p.makespan < before - 1e-9) stop = true;
      });
  EXPECT_EQ(r.status, ShortcutStatus::kPreempted) << r.message;
  EXPECT_LT(r.trajectory.makespan(), before - 1e-9) << "not the best so far";
  expect_log_consistent(r, before);
  expect_valid_shortcut(initial, r.trajectory, simd, fcl);
}

TEST_F(ShortcutTest, StopFlagSetBeforehandReturnsTheInput) {
  std::atomic<bool> stop{true};
  const ShortcutOutcome r = shortcut_trajectory(simd, initial, ShortcutOptions{}, &stop);
  EXPECT_EQ(r.status, ShortcutStatus::kPreempted);
  EXPECT_EQ(r.trajectory.points, initial.points);
  for (int s = 0; s < kShortcutStrategies; ++s) EXPECT_EQ(r.log.back().tried[s], 0u);
}

TEST_F(ShortcutTest, ProgressCallbackReportsWhileRunningAndAtTheEnd) {
  // Runs until three callbacks came while running and one of them saw a shorter trajectory,
  // then stops (the flag, set from the callback): counts, not a budget's worth of seconds.
  std::vector<ShortcutProgress> seen;
  std::atomic<bool> stop{false};
  ShortcutOptions options;
  options.time_budget = 600;  // only a guard
  options.feedback_interval = 0.01;
  const ShortcutOutcome r =
      shortcut_trajectory(simd, initial, options, &stop, [&](const ShortcutProgress& p) {
        seen.push_back(p);
        if (seen.size() >= 3 && p.makespan < initial.makespan() - 1e-9) stop = true;
      });
  ASSERT_GE(seen.size(), 4u);  // three or more while running, one at the end
  // Throttled to feedback_interval while running.
  for (std::size_t i = 1; i + 1 < seen.size(); ++i)
    EXPECT_GE(seen[i].time - seen[i - 1].time, 0.01 - 1e-9) << "callback " << i;
  EXPECT_GE(seen.back().time, seen[seen.size() - 2].time);
  EXPECT_NEAR(seen.back().time, r.log.back().time, 1e-12);
  EXPECT_NEAR(seen.back().makespan, r.trajectory.makespan(), 1e-9);
  EXPECT_LT(seen.back().makespan, initial.makespan());
}

TEST_F(ShortcutTest, StraightLineIsAlreadyOptimalAndReturnsAtOnce) {
  const Trajectory straight =
      time_parametrize({initial.points.front(), initial.points.front()}, 0.1, 1.0, scene);
  auto goal = initial.points.front();
  goal[0] += 0.35;
  ASSERT_TRUE(simd.motion_valid(initial.points.front(), goal));
  const Trajectory line = time_parametrize({initial.points.front(), goal}, 0.1, 1.0, scene);
  ShortcutOptions options;
  options.time_budget = 600;  // would run for minutes if it did not notice
  for (const Trajectory* t : {&straight, &line}) {
    const ShortcutOutcome r = shortcut_trajectory(simd, *t, options);
    ASSERT_EQ(r.status, ShortcutStatus::kSuccess) << r.message;
    EXPECT_EQ(r.trajectory.points, t->points);
    for (int s = 0; s < kShortcutStrategies; ++s) EXPECT_EQ(r.log.back().tried[s], 0u);
  }
}

TEST_F(ShortcutTest, BadInputIsRejectedWithAMessageNamingTheProblem) {
  auto rejected = [&](Trajectory t, ShortcutOptions o, const std::string& expected) {
    const ShortcutOutcome r = shortcut_trajectory(simd, t, o);
    EXPECT_EQ(r.status, ShortcutStatus::kInvalidInput) << expected;
    EXPECT_NE(r.message.find(expected), std::string::npos) << r.message;
    EXPECT_EQ(r.trajectory.points.size(), t.points.size());
  };
  const ShortcutOptions o;
  rejected(Trajectory{}, o, "trajectory: has no samples");
  Trajectory t = initial;
  t.points[2].pop_back();
  rejected(t, o, "sample 2 has 13 values");
  t = initial;
  t.points[3][4] = std::numeric_limits<double>::quiet_NaN();
  rejected(t, o, "sample 3 has a non-finite value");
  t = initial;
  t.points.erase(t.points.begin() + 1, t.points.begin() + 4);
  rejected(t, o, "more than max_velocity * dt");
  t = initial;
  t.dt = 0;
  rejected(t, o, "trajectory.dt");
  ShortcutOptions bad = o;
  bad.time_budget = -1;
  rejected(initial, bad, "time_budget");
  bad = o;
  bad.max_velocity = std::numeric_limits<double>::infinity();
  rejected(initial, bad, "max_velocity");
  // A sample in collision: both arms folded onto the rod.
  t = initial;
  const std::vector<double> folded = with_robot(scene, t.points[1], 0, kFolded);
  ASSERT_FALSE(simd.valid(folded));
  t.points = {folded};
  rejected(t, o, "sample 0 (t = 0 s) is in collision: self panda0/");
}

}  // namespace
}  // namespace armada
