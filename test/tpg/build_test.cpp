// Construction on hand-made trajectories whose correct edges are known, the refusals, and the
// agreement of the two methods.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include "armada/baseline/fcl_checker.hpp"
#include "armada/collision/simd_checker.hpp"
#include "armada/scene/scene_loader.hpp"
#include "armada/tpg/build.hpp"
#include "support/scene_helpers.hpp"
#include "support/tpg_checks.hpp"
#include "support/trajectory_checks.hpp"

namespace armada {
namespace {

// panda_two, both arms turned away from the middle of the cell except where one reaches into
// it: the two reaches collide, a reach and a turned-away arm do not, even along the motions.
const std::vector<double> kAway = {1.5, -0.5, 0, -2.0, 0, 1.5, 0};
const std::vector<double> kMiddle = {0, 0.4, 0, -2.2, 0, 1.5, 0};

struct Crossing {
  Scene scene = load_scene("panda_two");

  std::vector<double> state(bool reach0, bool reach1) const {
    std::vector<double> q(scene.dof());
    q = with_robot(scene, q, 0, reach0 ? kMiddle : kAway);
    return with_robot(scene, q, 1, reach1 ? kMiddle : kAway);
  }
  // panda0 reaches out and back, then panda1 does.
  Trajectory trajectory() const {
    Trajectory t;
    t.dt = 0.1;
    t.points = {state(false, false), state(true, false), state(false, false),
                state(false, true), state(false, false)};
    return t;
  }
};

TEST(TpgBuild, CrossingGetsTheOneKnownEdge) {
  const Crossing c;
  SimdChecker simd(c.scene);
  FclChecker fcl(c.scene);
  test::ReferenceChecker ref(c.scene);
  ASSERT_FALSE(simd.valid(c.state(true, true))) << "premise: the reaches collide";
  ASSERT_TRUE(trajectory_valid(simd, c.trajectory()));
  for (CollisionChecker* checker : {static_cast<CollisionChecker*>(&simd),
                                    static_cast<CollisionChecker*>(&fcl)})
    for (const TpgMethod method : {TpgMethod::kPointwise, TpgMethod::kTransit})
      for (const int group : {1, 2, 8}) {
        SCOPED_TRACE(std::string(checker->backend_name()) + " " + tpg_method_name(method) +
                     " k=" + std::to_string(group));
        TpgBuildOptions o;
        o.method = method;
        o.group = group;
        const TpgBuildOutcome b = build_tpg({checker}, c.trajectory(), o);
        ASSERT_EQ(b.status, TpgBuildStatus::kSuccess) << b.message;
        // panda0's nodes: ready, reach, ready (it is done at step 2); panda1's all five.
        EXPECT_EQ(b.stats.nodes, (std::vector<int>{3, 5}));
        // panda1 may not reach node 2 (from where it reaches out) before panda0 is back.
        ASSERT_EQ(b.graph.edges.size(), 1u);
        EXPECT_EQ(b.graph.edges[0], (TpgEdge{0, 2, 1, 2}));
        EXPECT_NEAR(b.stats.makespan, 0.5, 1e-9);
        EXPECT_NEAR(b.stats.trajectory_makespan, 0.4, 1e-9);
        expect_invariant(ref, b.graph);
      }
}

TEST(TpgBuild, WithoutTheEdgeTheInvariantFails) {
  // The invariant check itself must catch a missing order: the crossing's graph with its edge
  // removed lets the two reaches co-occur.
  const Crossing c;
  SimdChecker simd(c.scene);
  test::ReferenceChecker ref(c.scene);
  TpgBuildOutcome b = build_tpg({&simd}, c.trajectory(), {});
  ASSERT_EQ(b.status, TpgBuildStatus::kSuccess) << b.message;
  b.graph.edges.clear();
  ::testing::TestPartResultArray failures;
  {
    ::testing::ScopedFakeTestPartResultReporter reporter(
        ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &failures);
    expect_invariant(ref, b.graph);
  }
  EXPECT_GT(failures.size(), 0);
  // And an execution that lets panda1 go first meets panda0.
  double worst = INFINITY;
  for (std::uint64_t seed = 0; seed < 300 && worst >= 0; ++seed)
    worst = std::min(worst, random_execution_clearance(ref, b.graph, seed));
  EXPECT_LT(worst, 0);
}

TEST(TpgBuild, RefusesTargetConflictsCollisionsAndBadSamples) {
  const Crossing c;
  SimdChecker simd(c.scene);
  Trajectory t = c.trajectory();
  t.points.push_back(c.state(true, true));
  TpgBuildOutcome b = build_tpg({&simd}, t, {});
  EXPECT_EQ(b.status, TpgBuildStatus::kTargetConflict);
  EXPECT_NE(b.message.find("target conflict: panda0 and panda1"), std::string::npos) << b.message;

  t = c.trajectory();
  t.points.insert(t.points.begin() + 1, c.state(true, true));
  b = build_tpg({&simd}, t, {});
  EXPECT_EQ(b.status, TpgBuildStatus::kCollision);
  EXPECT_NE(b.message.find("sample 1"), std::string::npos) << b.message;

  t = c.trajectory();
  t.points[2].pop_back();
  b = build_tpg({&simd}, t, {});
  EXPECT_EQ(b.status, TpgBuildStatus::kInvalidTrajectory);
  EXPECT_NE(b.message.find("sample 2 has 13 values"), std::string::npos) << b.message;

  t = c.trajectory();
  t.dt = 0;
  EXPECT_EQ(build_tpg({&simd}, t, {}).status, TpgBuildStatus::kInvalidTrajectory);
  EXPECT_EQ(build_tpg({&simd}, Trajectory{}, {}).status, TpgBuildStatus::kInvalidTrajectory);
  t = c.trajectory();
  t.points.resize(kMaxTpgSamples + 1, t.points.back());
  b = build_tpg({&simd}, t, {});
  EXPECT_EQ(b.status, TpgBuildStatus::kInvalidTrajectory);
  EXPECT_NE(b.message.find("at most 4096"), std::string::npos) << b.message;
  TpgBuildOptions zero;
  zero.group = 0;
  EXPECT_EQ(build_tpg({&simd}, c.trajectory(), zero).status, TpgBuildStatus::kInvalidTrajectory);
}

TEST(TpgBuild, TransitWithGroupsOfOneReachesLikePointwise) {
  const Scene scene = load_scene("panda_four");
  SimdChecker simd(scene);
  const Trajectory t = planned_trajectory(simd, "ready", "back", 5);
  ASSERT_FALSE(::testing::Test::HasFatalFailure());
  TpgBuildOptions pointwise, transit;
  pointwise.method = TpgMethod::kPointwise;
  transit.group = 1;
  const TpgBuildOutcome p = build_tpg({&simd}, t, pointwise);
  const TpgBuildOutcome g = build_tpg({&simd}, t, transit);
  ASSERT_EQ(p.status, TpgBuildStatus::kSuccess) << p.message;
  ASSERT_EQ(g.status, TpgBuildStatus::kSuccess) << g.message;
  const TpgReach rp(p.graph), rg(g.graph);
  for (int s = 0; s < p.graph.robot_count(); ++s)
    for (int n = 0; n < p.graph.node_count(s); ++n)
      for (int r = 0; r < p.graph.robot_count(); ++r)
        ASSERT_EQ(rp.first(s, n, r), rg.first(s, n, r)) << s << " " << n << " " << r;
  EXPECT_EQ(p.stats.makespan, g.stats.makespan);
}

TEST(TpgBuild, ThreadsDoNotChangeTheGraph) {
  const Scene scene = load_scene("panda_four");
  SimdChecker a(scene), b(scene), c(scene);
  FclChecker f1(scene), f2(scene);
  const Trajectory t = planned_trajectory(a, "ready", "back", 5);
  ASSERT_FALSE(::testing::Test::HasFatalFailure());
  TpgBuildOptions o;
  o.group = 16;
  const TpgBuildOutcome one = build_tpg({&a}, t, o);
  const TpgBuildOutcome three = build_tpg({&a, &b, &c}, t, o);
  const TpgBuildOutcome fcl = build_tpg({&f1, &f2}, t, o);
  ASSERT_EQ(one.status, TpgBuildStatus::kSuccess) << one.message;
  EXPECT_EQ(three.graph.edges, one.graph.edges);
  EXPECT_EQ(three.stats.checks, one.stats.checks);
  EXPECT_EQ(three.stats.threads, 3);
  // FCL answers exactly where ours rounds in single precision: near contact they may differ,
  // but both graphs satisfy the invariant (invariant_test.cpp); here they see the same count
  // of nodes.
  EXPECT_EQ(fcl.stats.nodes, one.stats.nodes);
}

}  // namespace
}  // namespace armada
