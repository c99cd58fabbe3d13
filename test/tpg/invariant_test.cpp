// The safety invariant on graphs of planned trajectories: RRT-Connect and CBS-MP, shortcut, on
// every shipped scene with more than one arm; both methods on our checker, transit on FCL; then
// after TPG shortcutting; and executions under random delays (100 seeds per scene) that never
// bring two arms into contact. The reference checker (double precision) is the judge.
#include <gtest/gtest.h>

#include "armada/baseline/fcl_checker.hpp"
#include "armada/collision/simd_checker.hpp"
#include "armada/scene/scene_loader.hpp"
#include "armada/tpg/build.hpp"
#include "armada/tpg/tpg_shortcut.hpp"
#include "support/scene_helpers.hpp"
#include "support/temp_files.hpp"
#include "support/trajectory_checks.hpp"
#include "support/tpg_checks.hpp"

namespace armada {
namespace {

const ShippedRequest kRequests[] = {
    {"panda_two", "ready", "twist_left"},
    {"panda_two_rod", "left_up", "twist_right"},
    {"panda_four", "ready", "back"},
    {"panda_four_bins", "ready_pose", "blue"},
};

const std::string& cache_dir() {
  static const armada_test::TempDir dir;
  return dir.path();
}

class TpgInvariant : public ::testing::TestWithParam<ShippedRequest> {};

TEST_P(TpgInvariant, HoldsForEveryMethodBackendAndAfterShortcutting) {
  const ShippedRequest& r = GetParam();
  const Scene scene = load_scene(r.scene);
  SimdChecker simd(scene);
  FclChecker fcl_a(scene), fcl_b(scene);
  test::ReferenceChecker ref(scene);
  bool executed = false;
  for (const bool cbs : {false, true}) {
    SCOPED_TRACE(cbs ? "cbs" : "rrt");
    const Trajectory t = planned_and_shortcut(simd, r, cbs, cache_dir());
    if (::testing::Test::HasFailure()) return;
    struct Build {
      const char* name;
      std::vector<CollisionChecker*> checkers;
      TpgMethod method;
    };
    std::vector<Build> builds = {{"simd transit", {&simd}, TpgMethod::kTransit},
                                 {"simd pointwise", {&simd}, TpgMethod::kPointwise}};
    if (!cbs) builds.push_back({"fcl transit", {&fcl_a, &fcl_b}, TpgMethod::kTransit});
    for (const Build& b : builds) {
      SCOPED_TRACE(b.name);
      TpgBuildOptions o;
      o.method = b.method;
      o.group = simd.lanes();
      const TpgBuildOutcome out = build_tpg(b.checkers, t, o);
      ASSERT_EQ(out.status, TpgBuildStatus::kSuccess) << out.message;
      EXPECT_TRUE(tpg_acyclic(out.graph));
      EXPECT_GE(out.stats.makespan, out.stats.trajectory_makespan - 1e-9);
      EXPECT_GT(expect_invariant(ref, out.graph), 0u) << "nothing was near enough to sample";
      if (b.method != TpgMethod::kTransit || b.checkers[0] != &simd) continue;
      Tpg g = out.graph;
      TpgShortcutOptions so;
      so.time_budget = 1e9;
      so.max_attempts = 300;
      so.seed = 5;
      const TpgShortcutStats s = shortcut_tpg(simd, g, so);
      EXPECT_LE(s.makespan_after, s.makespan_before + 1e-9);
      EXPECT_NEAR(s.makespan_before, out.stats.makespan, 1e-9);
      EXPECT_NEAR(tpg_makespan(g), s.makespan_after, 1e-9);
      expect_invariant(ref, g);
      if (executed) continue;
      executed = true;
      // Executions of the shortcut graph under random delays.
      double worst = INFINITY;
      std::size_t ticks = 0, total = 0;
      for (std::uint64_t seed = 0; seed < 100; ++seed) {
        worst = std::min(worst, random_execution_clearance(ref, g, seed, &ticks));
        total += ticks;
      }
      EXPECT_GE(worst, -kTpgRounding) << "an execution brought two arms into contact";
      EXPECT_GT(total, 100u * static_cast<std::size_t>(tpg_makespan(g) / g.dt));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, TpgInvariant, ::testing::ValuesIn(kRequests),
                         [](const auto& info) { return std::string(info.param.scene); });

}  // namespace
}  // namespace armada
