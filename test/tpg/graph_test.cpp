// The graph's own rules: reachability, acyclicity, transitive reduction, earliest schedule and
// the structural checks of validate_tpg.
#include <gtest/gtest.h>

#include <random>

#include "armada/common/error.hpp"
#include "armada/tpg/graph.hpp"
#include "support/temp_files.hpp"

namespace armada {
namespace {

Tpg chains(const std::vector<int>& counts) {
  Tpg g;
  g.dt = 0.1;
  for (int n : counts) g.nodes.emplace_back(n, std::vector<double>{0.0});
  return g;
}

// A random DAG: edges from an earlier to a later tick of random per-node ticks.
Tpg random_dag(std::mt19937_64& rng) {
  Tpg g = chains({12, 9, 15});
  std::uniform_int_distribution<int> robot(0, 2);
  for (int k = 0; k < 60; ++k) {
    const int i = robot(rng), j = robot(rng);
    if (i == j) continue;
    const int a = std::uniform_int_distribution<int>(0, g.node_count(i) - 1)(rng);
    const int b = std::uniform_int_distribution<int>(1, g.node_count(j) - 1)(rng);
    if (a < b) g.edges.push_back({i, a, j, b});  // node index as tick: acyclic
  }
  return g;
}

bool same_reachability(const Tpg& x, const Tpg& y) {
  const TpgReach rx(x), ry(y);
  for (int s = 0; s < x.robot_count(); ++s)
    for (int c = 0; c < x.node_count(s); ++c)
      for (int r = 0; r < x.robot_count(); ++r)
        if (rx.first(s, c, r) != ry.first(s, c, r)) return false;
  return true;
}

TEST(TpgGraph, ReachabilityFollowsChainsAndEdges) {
  Tpg g = chains({4, 4});
  g.edges.push_back({0, 1, 1, 2});
  const TpgReach r(g);
  EXPECT_TRUE(r.reaches(0, 0, 0, 3));
  EXPECT_FALSE(r.reaches(0, 2, 0, 1));
  EXPECT_EQ(r.first(0, 1, 1), 2);
  EXPECT_EQ(r.first(0, 0, 1), 2);
  EXPECT_EQ(r.first(0, 2, 1), 4);  // none
  EXPECT_EQ(r.first(1, 0, 0), 4);
  // (0, 0) and (1, 3): robot 1 reaches 2 only after robot 0 reached 1, so not together.
  EXPECT_FALSE(r.can_co_occur(0, 0, 1, 3));
  EXPECT_TRUE(r.can_co_occur(0, 1, 1, 3));
  EXPECT_TRUE(r.can_co_occur(0, 3, 1, 0));
}

TEST(TpgGraph, AddRefusesAnEdgeThatClosesACycle) {
  Tpg g = chains({4, 4});
  g.edges.push_back({0, 1, 1, 2});
  TpgReach r(g);
  EXPECT_FALSE(r.add({1, 2, 0, 1}));
  EXPECT_FALSE(r.add({1, 3, 0, 1}));
  EXPECT_TRUE(r.add({1, 1, 0, 3}));
  EXPECT_TRUE(r.reaches(1, 0, 0, 3));
  g.edges.push_back({1, 2, 0, 1});
  EXPECT_FALSE(tpg_acyclic(g));
  EXPECT_THROW(TpgReach{g}, Error);
  EXPECT_THROW(earliest_ticks(g), Error);
}

TEST(TpgGraph, IncrementalReachMatchesRebuilt) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Tpg full = random_dag(rng);
    Tpg grown = chains({12, 9, 15});
    TpgReach r(grown);
    for (const TpgEdge& e : full.edges) ASSERT_TRUE(r.add(e));
    const TpgReach rebuilt(full);
    for (int s = 0; s < 3; ++s)
      for (int c = 0; c < full.node_count(s); ++c)
        for (int o = 0; o < 3; ++o) ASSERT_EQ(r.first(s, c, o), rebuilt.first(s, c, o));
  }
}

TEST(TpgGraph, ReductionKeepsReachabilityAndLeavesNoImpliedEdge) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const Tpg g = random_dag(rng);
    Tpg reduced = g;
    reduce_transitively(reduced);
    EXPECT_LE(reduced.edges.size(), g.edges.size());
    EXPECT_TRUE(same_reachability(g, reduced));
    // Minimal: dropping any kept edge loses some reachability.
    for (std::size_t k = 0; k < reduced.edges.size(); ++k) {
      Tpg less = reduced;
      less.edges.erase(less.edges.begin() + k);
      EXPECT_FALSE(same_reachability(reduced, less)) << "edge " << k << " is implied";
    }
  }
}

TEST(TpgGraph, ReductionDropsDuplicatesAndChainImpliedEdges) {
  Tpg g = chains({5, 5});
  g.edges = {{0, 1, 1, 3}, {0, 1, 1, 3}, {0, 2, 1, 3}, {0, 1, 1, 4}, {0, 0, 1, 2}};
  reduce_transitively(g);
  // (0,2)->(1,3) implies (0,1)->(1,3) and (0,1)->(1,4); (0,0)->(1,2) stays.
  ASSERT_EQ(g.edges.size(), 2u);
  EXPECT_EQ(g.edges[0], (TpgEdge{0, 0, 1, 2}));
  EXPECT_EQ(g.edges[1], (TpgEdge{0, 2, 1, 3}));
}

TEST(TpgGraph, EarliestScheduleWaitsOneStepAfterTheLastSource) {
  Tpg g = chains({3, 5});
  g.edges.push_back({0, 2, 1, 2});
  const auto t = earliest_ticks(g);
  EXPECT_EQ(t[0], (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(t[1], (std::vector<int>{0, 1, 3, 4, 5}));
  EXPECT_NEAR(tpg_makespan(g), 0.5, 1e-12);
  EXPECT_NEAR(tpg_makespan(chains({3, 5})), 0.4, 1e-12);
  EXPECT_NEAR(tpg_makespan(chains({1, 1})), 0.0, 1e-12);
}

TEST(TpgGraph, ValidationNamesTheBrokenRule) {
  const auto broken = [](auto edit, const std::string& part) {
    Tpg g = chains({3, 3});
    edit(g);
    return armada_test::throws_error_mentioning([&] { validate_tpg(g, {1, 1}, "graph.json"); },
                                                {"graph.json", part});
  };
  EXPECT_TRUE(broken([](Tpg& g) { g.dt = -1; }, "dt"));
  EXPECT_TRUE(broken([](Tpg& g) { g.nodes[1].clear(); }, "is empty"));
  EXPECT_TRUE(broken([](Tpg& g) { g.nodes[0][1] = {1, 2}; }, "2 values"));
  EXPECT_TRUE(broken([](Tpg& g) { g.nodes[0][1] = {NAN}; }, "not finite"));
  EXPECT_TRUE(broken([](Tpg& g) { g.edges.push_back({0, 5, 1, 1}); },
                     "does not exist"));
  EXPECT_TRUE(broken([](Tpg& g) { g.edges.push_back({0, 1, 0, 2}); }, "itself"));
  EXPECT_TRUE(broken([](Tpg& g) { g.edges.push_back({0, 1, 1, 0}); },
                     "start node"));
  EXPECT_TRUE(broken(
      [](Tpg& g) {
        g.edges.push_back({0, 1, 1, 1});
        g.edges.push_back({1, 1, 0, 1});
      },
      "cycle"));
  Tpg g = chains({3, 3});
  EXPECT_TRUE(armada_test::throws_error_mentioning([&] { validate_tpg(g, {1}, "f"); },
                                                   {"2 robots"}));
  EXPECT_NO_THROW(validate_tpg(g, {1, 1}, "f"));
}

}  // namespace
}  // namespace armada
