// Each shortcut strategy on its own, at chosen samples: it takes a change exactly when the change
// saves something and the FCL baseline finds the new states free, and the change has the shape
// the strategy promises. Retiming and the makespan lower bound.
#include "armada/shortcut/shortcut_strategies.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "armada/baseline/fcl_checker.hpp"
#include "armada/collision/motion.hpp"
#include "armada/collision/simd_checker.hpp"
#include "armada/scene/scene_loader.hpp"
#include "support/scene_helpers.hpp"
#include "support/trajectory_checks.hpp"

namespace armada {
namespace {

using States = std::vector<std::vector<double>>;

std::vector<double> lerp(const std::vector<double>& a, const std::vector<double>& b, double f) {
  std::vector<double> q(a.size());
  for (std::size_t j = 0; j < a.size(); ++j) q[j] = f >= 1 ? b[j] : a[j] + f * (b[j] - a[j]);
  return q;
}

double l1_distance(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (std::size_t j = 0; j < a.size(); ++j) d += std::abs(b[j] - a[j]);
  return d;
}

double robot_l1(const Scene& scene, int r, const std::vector<double>& a,
                const std::vector<double>& b) {
  return l1_distance(robot_part(scene, a, r), robot_part(scene, b, r));
}

void expect_states_near(const States& got, const States& want, const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t k = 0; k < got.size(); ++k)
    for (std::size_t j = 0; j < got[k].size(); ++j)
      ASSERT_NEAR(got[k][j], want[k][j], 1e-12) << what << ": sample " << k << ", joint " << j;
}

// Drops trailing samples equal to the last one, as the working trajectory does.
States trimmed(States s) {
  while (s.size() > 1 && s[s.size() - 2] == s.back()) s.pop_back();
  return s;
}

// Samples a..b of random attempts on an RRT trajectory, applying each accepted change so that
// later attempts see the shortened trajectory; counts how often each outcome happened.
struct Outcomes {
  int accepted = 0, rejected_as_colliding = 0, not_shorter = 0, disagreements = 0;

  // One attempt: `saves` whether the change would shorten anything, `free` whether FCL finds its
  // new states collision-free, `took` what the strategy did. True when the change was taken.
  bool record(bool saves, bool free, bool took, const States& before, const States& after) {
    if (!saves) {
      ++not_shorter;
      EXPECT_FALSE(took);
    } else if (took != free) {
      ++disagreements;
    }
    if (!took) {
      EXPECT_EQ(after, before);
      rejected_as_colliding += saves;
      return false;
    }
    ++accepted;
    return true;
  }
};

struct StrategyTest : ::testing::TestWithParam<const char*> {
  Scene scene = load_scene(GetParam());
  SimdChecker simd{scene};
  FclChecker fcl{scene};
  std::mt19937_64 rng{7};
  StrategyTest() {
    discrete_for_bins(simd);
    discrete_for_bins(fcl);
  }

  void pick(int steps, int& a, int& b) {
    std::uniform_int_distribution<int> d(0, steps);
    do {
      a = d(rng);
      b = d(rng);
      if (a > b) std::swap(a, b);
    } while (b - a < 2);
  }
  int robot() { return std::uniform_int_distribution<int>(0, scene.robot_count() - 1)(rng); }

  bool fcl_states_free(const States& states) {
    for (const auto& q : states)
      if (!fcl.valid(q)) return false;
    return true;
  }
  // What FCL makes of a candidate: `path` is the unchanged state before it, then its new
  // states. Discrete: the new states; certified: the motions through them too.
  bool fcl_free(const States& path) {
    if (fcl.discrete()) return fcl_states_free(States(path.begin() + 1, path.end()));
    std::vector<double> flat;
    for (const auto& q : path) flat.insert(flat.end(), q.begin(), q.end());
    return fcl.path_valid(flat.data(), path.size());
  }
  // 150 attempts at random samples a < b (and a random robot) on a working copy of `initial`,
  // each change applied when taken; then what every strategy must show: changes taken and
  // refused, near-contact disagreements with FCL rare, and a valid, not longer result.
  using Attempt = std::function<void(WorkingTrajectory& w, const States& before, int a, int b,
                                     int robot, Outcomes& o)>;
  void attempt_many(const Trajectory& initial, const Attempt& attempt) {
    constexpr int kAttempts = 150;
    WorkingTrajectory w(scene, initial, 1.0);
    Outcomes o;
    for (int i = 0; i < kAttempts && w.steps() >= 2; ++i) {
      int a, b;
      pick(w.steps(), a, b);
      const int r = robot();
      attempt(w, w.to_trajectory().points, a, b, r, o);
    }
    EXPECT_GT(o.accepted, 0);
    EXPECT_GT(o.rejected_as_colliding, 0);
    EXPECT_LE(o.disagreements, kAttempts / 100) << "SIMD and FCL disagree too often";
    expect_valid_shortcut(initial, w.to_trajectory(), simd, fcl);
  }
};

TEST_P(StrategyTest, CompositeTakesExactlyTheFreeStraightSegmentsThatSaveSteps) {
  const Trajectory initial =
      planned_trajectory(simd, scene.name() == "panda_two_rod" ? "left_up" : "up",
                         scene.name() == "panda_two_rod" ? "twist_right" : "four_bins_2", 3);
  attempt_many(initial, [&](WorkingTrajectory& w, const States& before, int a, int b, int,
                            Outcomes& o) {
    const int n = motion_state_count(scene, before[a].data(), before[b].data(), 0.1);
    States line;
    for (int k = 1; k <= n; ++k) line.push_back(lerp(before[a], before[b], double(k) / n));
    const bool saves = n < b - a;
    States path{before[a]};
    path.insert(path.end(), line.begin(), line.end());
    const bool free = saves && fcl_free(path);
    const bool took = try_composite(simd, w, a, b);
    const States after = w.to_trajectory().points;
    if (!o.record(saves, free, took, before, after)) return;
    States want(before.begin(), before.begin() + a + 1);
    want.insert(want.end(), line.begin(), line.end());
    want.insert(want.end(), before.begin() + b + 1, before.end());
    expect_states_near(after, want, "composite a=" + std::to_string(a) + " b=" + std::to_string(b));
  });
}

TEST_P(StrategyTest, PrioritizedMovesOneRobotStraightAndTheRestOfItsTrajectoryEarlier) {
  const Trajectory initial =
      planned_trajectory(simd, scene.name() == "panda_two_rod" ? "twist_left" : "three_bins_1",
                         scene.name() == "panda_two_rod" ? "coop_up" : "red_green", 5);
  attempt_many(
      initial, [&](WorkingTrajectory& w, const States& before, int a, int b, int r, Outcomes& o) {
        const int steps = static_cast<int>(before.size()) - 1;
        const auto ra = robot_part(scene, before[a], r), rb = robot_part(scene, before[b], r);
        const int n = std::max(1, static_cast<int>(std::ceil(l1_distance(ra, rb) / 0.1 - 1e-9)));
        const int saved = b - a - n;
        States want(before.begin(), before.begin() + a + 1);
        for (int t = a + 1; t <= steps; ++t) {
          const auto mine = t <= a + n ? lerp(ra, rb, double(t - a) / n)
                                       : robot_part(scene, before[std::min(t + saved, steps)], r);
          want.push_back(with_robot(scene, before[t], r, mine));
        }
        const bool saves = saved > 0;
        const bool free = saves && fcl_free(States(want.begin() + a, want.end()));
        const bool took = try_prioritized(simd, w, r, a, b);
        const States after = w.to_trajectory().points;
        if (!o.record(saves, free, took, before, after)) return;
        expect_states_near(after, trimmed(want), "prioritized robot " + std::to_string(r));
      });
}

TEST_P(StrategyTest, PathStraightensOneRobotKeepingItsTimingThenRetimes) {
  const Trajectory initial =
      planned_trajectory(simd, scene.name() == "panda_two_rod" ? "left_push" : "purple_yellow_1",
                         scene.name() == "panda_two_rod" ? "tiled_down" : "blue", 9);
  int retimed = 0;
  attempt_many(
      initial, [&](WorkingTrajectory& w, const States& before, int a, int b, int r, Outcomes& o) {
        double travelled = 0;
        for (int t = a; t < b; ++t) travelled += robot_l1(scene, r, before[t], before[t + 1]);
        const auto ra = robot_part(scene, before[a], r), rb = robot_part(scene, before[b], r);
        States want = before;
        for (int t = a + 1; t < b; ++t)
          want[t] = with_robot(scene, before[t], r, lerp(ra, rb, double(t - a) / (b - a)));
        const bool shorter = l1_distance(ra, rb) < travelled - 1e-9;
        const bool free = shorter && fcl.robot_motion_valid(r, ra.data(), rb.data()) &&
                          fcl_free(States(want.begin() + a, want.begin() + b + 1));
        const bool took = try_path(simd, w, r, a, b);
        const States after = w.to_trajectory().points;
        if (!o.record(shorter, free, took, before, after)) return;
        if (after.size() == before.size())
          expect_states_near(after, want, "path robot " + std::to_string(r));
        else
          ++retimed;
        EXPECT_LE(after.size(), before.size());
      });
  EXPECT_GT(retimed, 0) << "no path shortcut led to a shorter retimed trajectory";
}

INSTANTIATE_TEST_SUITE_P(Scenes, StrategyTest,
                         ::testing::Values("panda_two_rod", "panda_four_bins"));

struct RetimeTest : ::testing::Test {
  Scene scene = load_scene("panda_two");
  SimdChecker simd{scene};
  FclChecker fcl{scene};
  std::vector<double> ready = named_pose(scene, "panda_two", "ready");
  std::vector<double> goal = [&] {
    auto q = ready;
    q[0] += 0.8;  // panda0 turns 0.8 rad, panda1 0.3 rad
    q[7] -= 0.3;
    return q;
  }();
};

TEST_F(RetimeTest, SlowTrajectoryIsResampledAtTheVelocityLimitOnTheSamePath) {
  // Planned at half the speed limit: 16 steps where 8 suffice.
  const Trajectory slow = time_parametrize({ready, goal}, 0.1, 0.5, scene);
  ASSERT_EQ(slow.points.size(), 17u);
  WorkingTrajectory w(scene, slow, 1.0);
  EXPECT_EQ(makespan_lower_bound(scene, w), 8);
  ASSERT_TRUE(retime(simd, w));
  const Trajectory fast = w.to_trajectory();
  ASSERT_EQ(fast.points.size(), 9u);
  for (std::size_t k = 0; k < fast.points.size(); ++k)
    expect_states_near({fast.points[k]}, {lerp(ready, goal, k / 8.0)}, "retimed");
  expect_valid_shortcut(slow, fast, simd, fcl);
  // Already at the limit: nothing to remove.
  EXPECT_FALSE(retime(simd, w));
  EXPECT_EQ(w.steps(), 8);
}

TEST_F(RetimeTest, RetimingKeepsCoordinationWhereOnlyOneRobotWasSlow) {
  // panda1 waits while panda0 turns, then panda0 waits while panda1 turns: already at the limit
  // in every step, so retiming must not change it.
  auto mid = ready;
  mid[0] = goal[0];
  const Trajectory t = time_parametrize({ready, mid, goal}, 0.1, 1.0, scene);
  WorkingTrajectory w(scene, t, 1.0);
  EXPECT_FALSE(retime(simd, w));
  EXPECT_EQ(w.to_trajectory().points, t.points);
}

TEST_F(RetimeTest, WorkingTrajectoryTrimsTrailingStillSamples) {
  Trajectory t = time_parametrize({ready, goal}, 0.1, 1.0, scene);
  t.points.push_back(goal);
  t.points.push_back(goal);
  WorkingTrajectory w(scene, t, 1.0);
  EXPECT_EQ(w.steps(), 8);
  EXPECT_NEAR(w.makespan(), 0.8, 1e-12);
}

}  // namespace
}  // namespace armada
