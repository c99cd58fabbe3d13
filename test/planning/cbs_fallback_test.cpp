// CBS-MP's start/goal fallback: when an arm's start and goal do not join on its roadmap (one
// connects to no vertex, or they land in different components), a single-arm RRT-Connect path
// joins them; the plan is re-validated densely by FCL, the disk cache stays the plain roadmap,
// and ends no search can join time out within the budget.
#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

#include "armada/baseline/fcl_checker.hpp"
#include "armada/collision/simd_checker.hpp"
#include "armada/planning/cbs.hpp"
#include "armada/planning/roadmap.hpp"
#include "armada/scene/scene_loader.hpp"
#include "support/plan_checks.hpp"
#include "support/scene_helpers.hpp"
#include "support/temp_files.hpp"

namespace armada {
namespace {

using armada_test::TempDir;

// How one arm's start and goal sit on its roadmap when only connect_vertex joins them.
enum class Ends { kJoined, kStartUnconnected, kGoalUnconnected, kApart };

std::ostream& operator<<(std::ostream& out, Ends e) {
  const char* names[] = {"joined", "start unconnected", "goal unconnected", "apart"};
  return out << names[static_cast<int>(e)];
}

Ends ends_on(Roadmap map, CollisionChecker& checker, const std::vector<double>& start,
             const std::vector<double>& goal) {
  const int s = connect_vertex(map, checker, start.data());
  const int g = connect_vertex(map, checker, goal.data());
  if (s < 0) return Ends::kStartUnconnected;
  if (g < 0) return Ends::kGoalUnconnected;
  return connected(map, s, g) ? Ends::kJoined : Ends::kApart;
}

Cbs::Options options_with_cache(const std::string& dir) {
  Cbs::Options o;
  o.roadmap.samples = 600;  // small enough that panda3 of panda_four_bins misses some poses
  o.cache_dir = dir;
  return o;
}

struct FallbackCase {
  const char *start, *goal;
  int robot;  // the arm whose roadmap does not join start and goal
  Ends ends;
};

std::ostream& operator<<(std::ostream& out, const FallbackCase& c) {
  return out << c.start << " -> " << c.goal;
}

class CbsFallback : public ::testing::TestWithParam<FallbackCase> {};

TEST_P(CbsFallback, RrtConnectJoinsTheEnds) {
  const FallbackCase& c = GetParam();
  SimdChecker simd(load_scene("panda_four_bins"));
  FclChecker fcl(load_scene("panda_four_bins"));
  discrete_for_bins(simd);
  discrete_for_bins(fcl);
  const Scene& scene = simd.scene();
  PlanRequest req;
  req.start = named_pose(scene, "panda_four_bins", c.start);
  req.goal = named_pose(scene, "panda_four_bins", c.goal);
  req.time_budget = 20.0;
  req.seed = 4;
  TempDir cache;
  const Cbs::Options options = options_with_cache(cache.path());

  // The premise: without the fallback this arm's roadmap cannot serve the request.
  const Roadmap plain = build_roadmap(simd, c.robot, options.roadmap);
  ASSERT_EQ(ends_on(plain, simd, robot_part(scene, req.start, c.robot),
                    robot_part(scene, req.goal, c.robot)),
            c.ends);

  Cbs cbs(options);
  const PlanOutcome r = cbs.plan(simd, req);
  expect_solved_with_exact_ends(r, req.start, req.goal, simd, fcl);
  if (HasFatalFailure()) return;
  EXPECT_NE(r.message.find("RRT-Connect joined start and goal of " + scene.robots()[c.robot].name),
            std::string::npos)
      << r.message;

  // Reproducible from the request seed.
  EXPECT_EQ(Cbs(options).plan(simd, req).path, r.path);

  // The cache holds the plain roadmap: the request's vertices and edges stayed in its copy.
  Roadmap cached;
  std::string error;
  ASSERT_TRUE(
      load_roadmap(roadmap_cache_path(simd, c.robot, cache.path()), plain.key, cached, error))
      << error;
  EXPECT_EQ(cached.vertices, plain.vertices);
  EXPECT_EQ(cached.adjacency, plain.adjacency);
}

INSTANTIATE_TEST_SUITE_P(Cbs, CbsFallback,
                         ::testing::Values(FallbackCase{"up", "four_bins_1", 3, Ends::kApart},
                                           FallbackCase{"three_bins_2", "three_bins_3", 3,
                                                        Ends::kGoalUnconnected}));

// panda0's q1 = -1.2 and q1 = +1.2 lie in different components of free space (a ball beside
// link1 blocks |q1| < ~0.5; see rrt_connect_test.cpp): no roadmap and no RRT-Connect can join
// them, so the fallback runs until the budget is spent and the plan times out at its first
// check of the clock past the budget.
TEST(CbsFallbackLimits, UnjoinableEndsTimeOutWithinTheBudget) {
  SimdChecker simd(load_scene("panda_two"));
  simd.scene().add_obstacle(shoulder_barrier());
  PlanRequest req;
  req.start = named_pose(simd.scene(), "panda_two", "ready");
  req.goal = req.start;
  req.start[0] = -1.2;
  req.goal[0] = 1.2;
  ASSERT_TRUE(simd.valid(req.start));
  ASSERT_TRUE(simd.valid(req.goal));
  req.time_budget = 0.3;
  // A report at every poll of the deadline (interval 0): planning ends at the first poll past
  // it, whatever the machine's load (no bound on seconds, which a busy machine may exceed).
  req.progress_interval = 0;
  std::vector<double> polls;
  req.progress = [&](double elapsed, const PlanStats&) { polls.push_back(elapsed); };
  TempDir cache;
  Cbs cbs(options_with_cache(cache.path()));
  const PlanOutcome r = cbs.plan(simd, req);
  EXPECT_EQ(r.status, PlanStatus::kTimedOut) << r.message;
  EXPECT_NE(r.message.find("panda0"), std::string::npos) << r.message;
  EXPECT_TRUE(r.path.empty());
  EXPECT_GE(r.planning_time, 0.3);
  ASSERT_GE(polls.size(), 2u);
  EXPECT_GE(polls.back(), 0.3) << "planning ended before its budget";
  // The deadline counts from the end of the roadmap loads; the reported seconds from the start
  // minus the loads, so they may run ahead of it by the set-up between the two, which is no
  // more than the first poll's.
  for (std::size_t i = 0; i + 1 < polls.size(); ++i)
    ASSERT_LE(polls[i], 0.3 + polls.front() + 1e-9)
        << "poll " << i << " of " << polls.size() << " was past the deadline and planning went on";
  EXPECT_GE(r.planning_time, polls.back());
  EXPECT_GT(r.stats.motion_checks, 0u);
}

}  // namespace
}  // namespace armada
