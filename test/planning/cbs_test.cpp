// CBS-MP: shipped scenes solved on the SIMD checker and re-validated densely by FCL, conflict
// resolution on swapping arms, seed reproducibility, request validation, the roadmap cache kept
// clean of starts and goals.
#include "armada/planning/cbs.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <filesystem>

#include <string>
#include <vector>

#include "armada/baseline/fcl_checker.hpp"
#include "armada/collision/simd_checker.hpp"
#include "armada/scene/scene_loader.hpp"
#include "support/plan_checks.hpp"
#include "support/scene_helpers.hpp"
#include "support/temp_files.hpp"

namespace armada {
namespace {

// A temporary roadmap cache shared by the tests of this binary, removed when it exits.
const std::string& cache_dir() {
  static const armada_test::TempDir dir;
  return dir.path();
}

Cbs::Options small_options(int samples = 600) {
  Cbs::Options o;
  o.roadmap.samples = samples;
  o.cache_dir = cache_dir();
  return o;
}

struct Instance {
  std::string name;
  std::vector<double> start, goal;
};

// Consecutive pairs of the scene's named poses that both checkers find collision-free.
std::vector<Instance> instances(const std::string& env, CollisionChecker& a, CollisionChecker& b,
                                std::size_t count) {
  std::vector<NamedPose> free;
  for (const auto& p : load_poses(env, a.scene()))
    if (a.valid(p.config) && b.valid(p.config)) free.push_back(p);
  std::vector<Instance> out;
  for (std::size_t i = 0; i + 1 < free.size() && out.size() < count; ++i)
    out.push_back({free[i].name + " -> " + free[i + 1].name, free[i].config, free[i + 1].config});
  return out;
}

void expect_solved(const PlanOutcome& r, const Instance& inst, CollisionChecker& planned_with,
                   CollisionChecker& other) {
  SCOPED_TRACE(inst.name);
  expect_solved_with_exact_ends(r, inst.start, inst.goal, planned_with, other);
  if (::testing::Test::HasFatalFailure()) return;
  EXPECT_GE(r.stats.ct_expansions, 1u);
  EXPECT_GT(r.stats.low_level_expansions, 0u);
  EXPECT_GE(r.planning_time, 0.0);
  EXPECT_GE(r.stats.roadmap_time, 0.0);
}

class CbsScenes : public ::testing::TestWithParam<const char*> {};

TEST_P(CbsScenes, SimdPlansAreValidForFcl) {
  const std::string env = GetParam();
  SimdChecker simd(load_scene(env));
  FclChecker fcl(load_scene(env));
  discrete_for_bins(simd);
  discrete_for_bins(fcl);
  const auto list = instances(env, simd, fcl, 3);
  ASSERT_GE(list.size(), 3u);
  Cbs cbs(small_options());
  for (std::size_t i = 0; i < list.size(); ++i) {
    PlanRequest req;
    req.start = list[i].start;
    req.goal = list[i].goal;
    req.time_budget = 10.0;
    req.seed = 1 + i;
    expect_solved(cbs.plan(simd, req), list[i], simd, fcl);
  }
}

// The same planner on the FCL baseline (smaller roadmaps: FCL builds them slowly), its plans
// re-checked by the SIMD checker.
TEST_P(CbsScenes, FclPlansAreValidForSimd) {
  const std::string env = GetParam();
  SimdChecker simd(load_scene(env));
  FclChecker fcl(load_scene(env));
  discrete_for_bins(simd);
  discrete_for_bins(fcl);
  const auto list = instances(env, simd, fcl, 2);
  ASSERT_GE(list.size(), 2u);
  Cbs cbs(small_options(300));
  for (std::size_t i = 0; i < list.size(); ++i) {
    PlanRequest req;
    req.start = list[i].start;
    req.goal = list[i].goal;
    // panda_two's twist_left -> twist_right takes 156 CT expansions: about 7 s on FCL with
    // discrete motion checks, about 25 s certified.
    req.time_budget = 60.0;
    req.seed = 1 + i;
    expect_solved(cbs.plan(fcl, req), list[i], fcl, simd);
  }
}

INSTANTIATE_TEST_SUITE_P(Cbs, CbsScenes,
                         ::testing::Values("panda_two", "panda_two_rod", "panda_four",
                                           "panda_four_bins", "panda_single"));

// Pairs of named poses whose independent roadmap paths collide: CBS must resolve the conflicts
// (more than one CT expansion) and still return a plan FCL accepts densely.
TEST(CbsConflicts, ConflictingSoloPathsAreResolved) {
  SimdChecker simd(load_scene("panda_two"));
  FclChecker fcl(load_scene("panda_two"));
  std::vector<NamedPose> free;
  for (const auto& p : load_poses("panda_two", simd.scene()))
    if (simd.valid(p.config) && fcl.valid(p.config)) free.push_back(p);
  ASSERT_GE(free.size(), 4u);
  Cbs cbs(small_options());
  int resolved = 0, planned = 0;
  for (std::size_t i = 0; i < free.size() && resolved < 3; ++i)
    for (std::size_t j = 0; j < free.size() && resolved < 3; ++j) {
      if (i == j) continue;
      const Instance inst{free[i].name + " -> " + free[j].name, free[i].config, free[j].config};
      PlanRequest req;
      req.start = inst.start;
      req.goal = inst.goal;
      req.time_budget = 20.0;
      // Progress on every poll: the constraint-tree expansions reported so far.
      req.progress_interval = 0;
      std::uint64_t reports = 0, reported_ct = 0;
      req.progress = [&](double, const PlanStats& stats) {
        ++reports;
        reported_ct = std::max(reported_ct, stats.ct_expansions);
      };
      const PlanOutcome r = cbs.plan(simd, req);
      ++planned;
      ASSERT_EQ(r.status, PlanStatus::kSuccess) << inst.name << ": " << r.message;
      if (r.stats.ct_expansions < 2) continue;  // the root was conflict-free
      ++resolved;
      EXPECT_GT(reports, 0u);
      EXPECT_GE(reported_ct, 1u) << "progress did not follow the constraint tree";
      EXPECT_LE(reported_ct, r.stats.ct_expansions);
      EXPECT_GT(r.stats.tree_nodes, 1u);
      expect_solved(r, inst, simd, fcl);
    }
  EXPECT_EQ(resolved, 3) << "only " << resolved << " of " << planned
                         << " instances needed conflict resolution";
}

TEST(CbsDeterminism, SameSeedSameResult) {
  SimdChecker simd(load_scene("panda_two"));
  const Scene& scene = simd.scene();
  PlanRequest req;
  req.start = named_pose(scene, "panda_two", "twist_left");
  req.goal = named_pose(scene, "panda_two", "twist_right");
  req.time_budget = 20.0;
  req.seed = 7;
  Cbs first(small_options()), second(small_options());
  const PlanOutcome a = first.plan(simd, req);
  const PlanOutcome b = second.plan(simd, req);
  ASSERT_EQ(a.status, PlanStatus::kSuccess) << a.message;
  ASSERT_EQ(b.status, PlanStatus::kSuccess) << b.message;
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.stats.ct_expansions, b.stats.ct_expansions);
  EXPECT_EQ(a.stats.low_level_expansions, b.stats.low_level_expansions);
  // The second call on the same planner reuses its roadmaps, unpolluted by start and goal.
  const PlanOutcome c = first.plan(simd, req);
  ASSERT_EQ(c.status, PlanStatus::kSuccess) << c.message;
  EXPECT_EQ(a.path, c.path);
  // Nor by another request's ends in between: its vertices and edges are taken out again.
  PlanRequest other = req;
  other.start = named_pose(scene, "panda_two", "ready");
  ASSERT_EQ(first.plan(simd, other).status, PlanStatus::kSuccess);
  const PlanOutcome d = first.plan(simd, req);
  ASSERT_EQ(d.status, PlanStatus::kSuccess) << d.message;
  EXPECT_EQ(a.path, d.path);
  EXPECT_EQ(a.stats.low_level_expansions, d.stats.low_level_expansions);
  // The first call loaded or built the roadmaps (not planning time); the second found them in
  // memory, so everything it did, the per-request copy included, is planning time.
  EXPECT_GT(a.stats.roadmap_time, 0.0);
  EXPECT_EQ(c.stats.roadmap_time, 0.0);
}

// Where the time goes: validation, the per-request roadmap preparation, the search, sampling
// and the dense re-check, with and without a roadmap load in the same request.
TEST(CbsTimes, PartsFitInPlanningTime) {
  SimdChecker simd(load_scene("panda_two"));
  PlanRequest req;
  req.start = named_pose(simd.scene(), "panda_two", "twist_left");
  req.goal = named_pose(simd.scene(), "panda_two", "twist_right");
  req.time_budget = 20.0;
  Cbs cbs(small_options());
  const PlanOutcome loaded = cbs.plan(simd, req);
  EXPECT_GT(loaded.stats.roadmap_time, 0.0);
  expect_parts_within_planning_time(loaded, true);
  const PlanOutcome in_memory = cbs.plan(simd, req);
  EXPECT_EQ(in_memory.stats.roadmap_time, 0.0);
  expect_parts_within_planning_time(in_memory, true);
}

TEST(CbsRequests, InvalidStartAndGoal) {
  SimdChecker simd(load_scene("panda_two"));
  const Scene& scene = simd.scene();
  const auto ready = named_pose(scene, "panda_two", "ready");
  const auto reach = with_robot(scene, with_robot(scene, ready, 0, kReach), 1, kReach);
  ASSERT_FALSE(simd.valid(reach));
  Cbs cbs(small_options());
  PlanRequest req;
  req.start = reach;
  req.goal = ready;
  EXPECT_EQ(cbs.plan(simd, req).status, PlanStatus::kInvalidStart);
  req.start = ready;
  req.goal = reach;
  EXPECT_EQ(cbs.plan(simd, req).status, PlanStatus::kInvalidGoal);
  req.goal = with_robot(scene, ready, 1, kFolded);
  EXPECT_EQ(cbs.plan(simd, req).status, PlanStatus::kInvalidGoal);
}

TEST(CbsRequests, StopFlagEndsARoadmapBuild) {
  SimdChecker simd(load_scene("panda_two"));
  armada_test::TempDir empty;  // no cached roadmaps: the request must build them
  Cbs::Options options = small_options();
  options.roadmap.samples = 5000;
  options.cache_dir = empty.path();
  Cbs cbs(options);
  PlanRequest req;
  req.start = named_pose(simd.scene(), "panda_two", "ready");
  req.goal = named_pose(simd.scene(), "panda_two", "twist_left");
  std::atomic<bool> stop{true};
  const PlanOutcome r = cbs.plan(simd, req, &stop);
  EXPECT_EQ(r.status, PlanStatus::kTimedOut);
  EXPECT_NE(r.message.find("building roadmaps"), std::string::npos) << r.message;
  EXPECT_TRUE(std::filesystem::is_empty(empty.path())) << "a stopped build must cache nothing";
}

TEST(CbsRequests, TinyBudgetTimesOutOrSolves) {
  SimdChecker simd(load_scene("panda_two"));
  const Scene& scene = simd.scene();
  PlanRequest req;
  req.start = named_pose(scene, "panda_two", "twist_left");
  req.goal = named_pose(scene, "panda_two", "twist_right");
  req.time_budget = 1e-6;
  Cbs cbs(small_options());
  const PlanOutcome r = cbs.plan(simd, req);
  EXPECT_TRUE(r.status == PlanStatus::kTimedOut || r.status == PlanStatus::kSuccess)
      << plan_status_name(r.status) << ": " << r.message;
  if (r.status == PlanStatus::kTimedOut) {
    EXPECT_FALSE(r.message.empty());
  }
}

}  // namespace
}  // namespace armada

namespace armada {
namespace {

// On 600-vertex roadmaps of panda_two_rod, twist_left -> right_push ties many constraint-tree
// nodes on makespan: best-first (suboptimality 1) expands over 1600 nodes in 3 s without a plan.
// The default focal search finds one within twice the least makespan in a few dozen.
TEST(CbsFocal, ThePlanWhereBestFirstStallsIsFoundInFewExpansions) {
  const Scene scene = load_scene("panda_two_rod");
  SimdChecker simd(scene);
  FclChecker fcl(scene);
  Cbs::Options o = small_options(600);
  ASSERT_EQ(o.suboptimality, 2.0);
  PlanRequest req;
  req.start = named_pose(scene, "panda_two_rod", "twist_left");
  req.goal = named_pose(scene, "panda_two_rod", "right_push");
  req.time_budget = 30;
  const PlanOutcome r = Cbs(o).plan(simd, req);
  expect_solved_with_exact_ends(r, req.start, req.goal, simd, fcl);
  EXPECT_LE(r.stats.ct_expansions, 100u);
}

}  // namespace
}  // namespace armada
