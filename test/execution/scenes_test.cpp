// Execution of planned trajectories on every shipped scene: RRT-Connect and CBS-MP, shortcut,
// turned into TPGs, each run under 100 heavy-delay seeds by the executor on simulated
// controllers. Zero contacts by the full check on every tick, no deadlock, every arm at its goal,
// every edge's order kept. The same seeds played by the clock (the naive baseline) do collide,
// which shows the delays are real.
#include <gtest/gtest.h>

#include "armada/collision/simd_checker.hpp"
#include "armada/execution/simulation.hpp"
#include "armada/scene/scene_loader.hpp"
#include "armada/tpg/build.hpp"
#include "support/scene_helpers.hpp"
#include "support/temp_files.hpp"
#include "support/trajectory_checks.hpp"

namespace armada {
namespace {

const ShippedRequest kRequests[] = {
    {"panda_single", "pose_00", "pose_05"},
    {"panda_two", "ready", "twist_left"},
    {"panda_two_rod", "left_up", "twist_right"},
    {"panda_four", "ready", "back"},
    {"panda_four_bins", "ready_pose", "blue"},
};

constexpr int kSeeds = 100;

const std::string& cache_dir() {
  static const armada_test::TempDir dir;
  return dir.path();
}

Tpg planned_graph(CollisionChecker& checker, const ShippedRequest& r, bool cbs) {
  const Trajectory t = planned_and_shortcut(checker, r, cbs, cache_dir());
  const TpgBuildOutcome b = build_tpg({&checker}, t, {});
  EXPECT_EQ(b.status, TpgBuildStatus::kSuccess) << b.message;
  return b.graph;
}

class Execution : public ::testing::TestWithParam<ShippedRequest> {};

TEST_P(Execution, TpgRunsAreSafeUnderDelaysWhereTheClockReplayIsNot) {
  const ShippedRequest& r = GetParam();
  const Scene scene = load_scene(r.scene);
  SimdChecker checker(scene);
  const DelayModel heavy = parse_delay_model("heavy");
  for (const bool cbs : {false, true}) {
    if (cbs && scene.robot_count() == 1) continue;  // CBS-MP is for teams
    SCOPED_TRACE(cbs ? "cbs" : "rrt");
    const Tpg graph = planned_graph(checker, r, cbs);
    if (::testing::Test::HasFailure()) return;
    std::size_t naive_contacts = 0;
    for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
      SCOPED_TRACE(seed);
      SimulationOptions o;
      const ExecutionResult e = simulate_tpg_execution(checker, graph, heavy, seed, o);
      ASSERT_EQ(e.status, ExecutionStatus::kSucceeded) << e.message;
      ASSERT_EQ(e.contact_ticks, 0u) << e.contacts[0].contact.first << " - "
                                     << e.contacts[0].contact.second << " at "
                                     << e.contacts[0].time;
      for (const TpgEdge& edge : graph.edges)
        ASSERT_GE(e.reached_at[edge.to_robot][edge.to_node],
                  e.reached_at[edge.from_robot][edge.from_node]);
      const std::size_t last = e.log_times.size() - 1;
      for (int robot = 0; robot < scene.robot_count(); ++robot)
        for (int j = 0; j < 7; ++j)
          ASSERT_NEAR(e.log_states[last * scene.dof() + scene.robots()[robot].offset + j],
                      graph.nodes[robot].back()[j], 1e-3);
      o.log = false;
      const ExecutionResult naive = simulate_naive_execution(checker, graph, heavy, seed, o);
      ASSERT_NE(naive.status, ExecutionStatus::kTimedOut) << naive.message;
      naive_contacts += naive.contact_ticks > 0;
    }
    // The delays are real: without the graph's waits the same runs collide.
    if (scene.robot_count() > 1) {
      EXPECT_GT(naive_contacts, 0u);
    }
    std::cout << "[          ] " << r.scene << (cbs ? " cbs: " : " rrt: ") << graph.edges.size()
              << " edges; naive replay collided in " << naive_contacts << " of " << kSeeds
              << " runs\n";
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, Execution, ::testing::ValuesIn(kRequests),
                         [](const auto& info) { return std::string(info.param.scene); });

}  // namespace
}  // namespace armada
