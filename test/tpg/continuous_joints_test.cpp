// TPG shortcutting takes the short way round on continuous joints: a Gen3 that turns joint 1 the
// long way (6 rad from -3.0 to 3.0) ends up turning through -pi, its later nodes moved by the
// same whole turn, and the invariant holds on the result.
#include <gtest/gtest.h>

#include <cmath>

#include "armada/collision/simd_checker.hpp"
#include "armada/scene/scene_loader.hpp"
#include "armada/tpg/build.hpp"
#include "armada/tpg/tpg_shortcut.hpp"
#include "support/reference_checker.hpp"
#include "support/tpg_checks.hpp"

namespace armada {
namespace {

TEST(ContinuousTpgShortcut, TheLongWayRoundBecomesTheShortOne) {
  const Scene scene = load_scene("gen3_three");
  SimdChecker simd(scene);
  test::ReferenceChecker ref(scene);
  Trajectory t;
  t.dt = 0.1;
  std::vector<double> q(scene.dof(), 0.0);
  const int second = scene.robots()[1].offset;
  for (int k = 0; k <= 60; ++k) {
    q[0] = -3.0 + 0.1 * k;                     // gen3_0, joint 1: the long way
    q[second + 1] = 0.5 * std::min(k, 5) / 5;  // gen3_1, joint 2: a short move at the start
    t.points.push_back(q);
  }
  const TpgBuildOutcome built = build_tpg({&simd}, t, TpgBuildOptions{});
  ASSERT_EQ(built.status, TpgBuildStatus::kSuccess) << built.message;
  Tpg graph = built.graph;
  TpgShortcutOptions options;
  options.max_attempts = 3000;
  options.time_budget = 120;  // attempts end it
  const TpgShortcutStats stats = shortcut_tpg(simd, graph, options);
  EXPECT_NEAR(stats.makespan_before, 6.0, 1e-9);
  EXPECT_LE(stats.makespan_after, 1.0);
  const auto& nodes = graph.nodes[0];
  for (std::size_t k = 1; k < nodes.size(); ++k)
    EXPECT_LE(std::abs(nodes[k][0] - nodes[k - 1][0]), 0.1 + 1e-9) << k;
  EXPECT_NEAR(std::remainder(nodes.back()[0] - 3.0, 2 * M_PI), 0, 1e-9);
  EXPECT_GT(expect_invariant(ref, graph), 0u);
}

}  // namespace
}  // namespace armada
