// What a controller follows is the straight line between samples, not the samples: planned and
// shortcut trajectories (RRT-Connect and CBS-MP, then DTS) on every shipped scene are free at
// 20 points between every two consecutive samples, by the independent double-precision
// reference checker. In the paper's discrete mode the same requests do pass through collision
// between samples (panda_two_rod), which is what certified motion checks exist for.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "armada/collision/simd_checker.hpp"
#include "armada/planning/cbs.hpp"
#include "armada/planning/rrt_connect.hpp"
#include "armada/scene/scene_loader.hpp"
#include "armada/shortcut/shortcutter.hpp"
#include "support/reference_checker.hpp"
#include "support/scene_helpers.hpp"
#include "support/temp_files.hpp"

namespace armada {
namespace {

constexpr int kBetween = 20;
// Float rounding of the SIMD kernels (single precision) near contact.
constexpr double kRounding = 1e-6;

// The smallest reference clearance at kBetween points strictly between consecutive samples.
double clearance_between(test::ReferenceChecker& ref, const Trajectory& t) {
  double worst = INFINITY;
  std::vector<double> q;
  for (std::size_t k = 0; k + 1 < t.points.size(); ++k) {
    const auto &a = t.points[k], &b = t.points[k + 1];
    q.resize(a.size());
    for (int i = 1; i <= kBetween; ++i) {
      const double f = static_cast<double>(i) / (kBetween + 1);
      for (std::size_t j = 0; j < a.size(); ++j) q[j] = a[j] + f * (b[j] - a[j]);
      worst = std::min(worst, ref.signed_clearance(q.data()));
    }
  }
  return worst;
}

struct Request {
  const char* scene;
  const char* start;
  const char* goal;
};

// Poses of each shipped scene; panda_four_bins' are the ones outside the bins (its bin poses
// clear the walls by 28 um to 0.3 mm, README "Between samples").
const Request kRequests[] = {
    {"panda_two", "ready", "twist_left"},          {"panda_two", "twist_left", "coop_up"},
    {"panda_two_rod", "left_up", "twist_right"},   {"panda_two_rod", "ready_pose", "twist_left"},
    {"panda_four", "ready", "back"},               {"panda_four", "up", "down"},
    {"panda_four_bins", "ready_pose", "blue"},     {"panda_four_bins", "blue", "up"},
    {"panda_single", "pose_00", "pose_05"},        {"panda_single", "pose_03", "pose_07"},
};

PlanRequest request_of(const Scene& scene, const Request& r, std::uint64_t seed) {
  PlanRequest req;
  req.start = named_pose(scene, r.scene, r.start);
  req.goal = named_pose(scene, r.scene, r.goal);
  req.time_budget = 20;
  req.seed = seed;
  return req;
}

// RRT-Connect, and CBS-MP on small roadmaps cached in a scratch directory.
struct BothPlanners {
  armada_test::TempDir cache;
  RrtConnect rrt;
  Cbs cbs{[this] {
    Cbs::Options o;
    o.roadmap.samples = 600;
    o.cache_dir = cache.path();
    return o;
  }()};
};

class BetweenSamples : public ::testing::TestWithParam<Request> {};

TEST_P(BetweenSamples, PlannedAndShortcutTrajectoriesAreFreeAllAlong) {
  const Request& r = GetParam();
  const Scene scene = load_scene(r.scene);
  SimdChecker simd(scene);
  test::ReferenceChecker ref(scene);
  BothPlanners planners;
  RrtConnect& rrt = planners.rrt;
  Cbs& cbs = planners.cbs;
  for (Planner* planner : {static_cast<Planner*>(&rrt), static_cast<Planner*>(&cbs)}) {
    const bool is_rrt = planner == &rrt;
    SCOPED_TRACE(std::string(is_rrt ? "rrt " : "cbs ") + r.start + " -> " + r.goal);
    const PlanOutcome plan = planner->plan(simd, request_of(scene, r, 3));
    ASSERT_EQ(plan.status, PlanStatus::kSuccess) << plan.message;
    EXPECT_GE(clearance_between(ref, plan.trajectory), -kRounding) << "planned";
    ShortcutOptions options;
    options.time_budget = 0.2;
    const ShortcutOutcome s = shortcut_trajectory(simd, plan.trajectory, options);
    ASSERT_EQ(s.status, ShortcutStatus::kSuccess) << s.message;
    EXPECT_GE(clearance_between(ref, s.trajectory), -kRounding) << "shortcut";
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, BetweenSamples, ::testing::ValuesIn(kRequests),
                         [](const auto& info) {
                           return std::string(info.param.scene) + "_" + info.param.start + "_" +
                                  info.param.goal;
                         });

// Many requests per scene: ordered pairs of its valid named poses in file order, both planners
// (2 s each; what does not plan in time is counted, not failed), each then shortcut with DTS.
// Three pairs per scene by default, 100 (or all there are) with ARMADA_FULL_TESTS=1.
class BetweenSamplesMany : public ::testing::TestWithParam<const char*> {};

TEST_P(BetweenSamplesMany, EveryReturnedTrajectoryIsFreeAllAlong) {
  const char* full = std::getenv("ARMADA_FULL_TESTS");
  const int wanted = full && std::string(full) == "1" ? 100 : 3;
  const Scene scene = load_scene(GetParam());
  SimdChecker simd(scene);
  test::ReferenceChecker ref(scene);
  std::vector<NamedPose> poses;
  for (const NamedPose& p : load_poses(GetParam(), scene))
    if (simd.valid(p.config)) poses.push_back(p);
  BothPlanners planners;
  RrtConnect& rrt = planners.rrt;
  Cbs& cbs = planners.cbs;
  int requests = 0, returned = 0, crossing = 0;
  double worst = INFINITY;
  for (std::size_t i = 0; i < poses.size() && requests < wanted; ++i)
    for (std::size_t j = 0; j < poses.size() && requests < wanted; ++j) {
      if (i == j) continue;
      ++requests;
      for (Planner* planner : {static_cast<Planner*>(&rrt), static_cast<Planner*>(&cbs)}) {
        PlanRequest req;
        req.start = poses[i].config;
        req.goal = poses[j].config;
        req.time_budget = 2;
        req.seed = requests;
        const PlanOutcome plan = planner->plan(simd, req);
        if (plan.status != PlanStatus::kSuccess) continue;
        ShortcutOptions options;
        options.time_budget = 0.2;
        options.seed = requests;
        const ShortcutOutcome s = shortcut_trajectory(simd, plan.trajectory, options);
        ASSERT_EQ(s.status, ShortcutStatus::kSuccess) << s.message;
        for (const Trajectory* t : {&plan.trajectory, &s.trajectory}) {
          const double c = clearance_between(ref, *t);
          ++returned;
          crossing += c < -kRounding;
          worst = std::min(worst, c);
        }
      }
    }
  std::printf("between samples, %s: %d requests, %d trajectories returned, %d through collision, "
              "smallest clearance between samples %.3g m\n",
              GetParam(), requests, returned, crossing, worst);
  const int pairs = static_cast<int>(poses.size() * (poses.size() - 1));
  EXPECT_EQ(requests, std::min(wanted, pairs));  // panda_two has 90 ordered pairs
  EXPECT_GE(pairs, 3);
  EXPECT_GT(returned, 0);
  EXPECT_EQ(crossing, 0) << "smallest clearance " << worst;
}

INSTANTIATE_TEST_SUITE_P(Shipped, BetweenSamplesMany,
                         ::testing::Values("panda_two", "panda_two_rod", "panda_four",
                                           "panda_four_bins", "panda_single"),
                         [](const auto& info) { return std::string(info.param); });

// The premise: with the paper's discrete checks, trajectories on panda_two_rod cut through
// collision between their samples (at least one of these requests does).
TEST(BetweenSamplesPremise, DiscreteTrajectoriesPassThroughCollision) {
  const Scene scene = load_scene("panda_two_rod");
  SimdChecker simd(scene);
  simd.set_discrete(true);
  test::ReferenceChecker ref(scene);
  double worst = INFINITY;
  for (const auto& [start, goal] : {std::pair<const char*, const char*>{"left_up", "twist_right"},
                                    {"ready_pose", "twist_left"},
                                    {"twist_left", "coop_up"},
                                    {"left_push", "tiled_down"}}) {
    const PlanOutcome plan = RrtConnect().plan(
        simd, request_of(scene, {"panda_two_rod", start, goal}, 3));
    ASSERT_EQ(plan.status, PlanStatus::kSuccess) << plan.message;
    ShortcutOptions options;
    options.time_budget = 0.2;
    const ShortcutOutcome s = shortcut_trajectory(simd, plan.trajectory, options);
    ASSERT_EQ(s.status, ShortcutStatus::kSuccess) << s.message;
    worst = std::min(worst, clearance_between(ref, s.trajectory));
  }
  EXPECT_LT(worst, -kRounding) << "no discrete trajectory passed through collision";
}

}  // namespace
}  // namespace armada
