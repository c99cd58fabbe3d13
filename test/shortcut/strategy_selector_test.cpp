// Strategy choice: fixed methods, round-robin, and the Thompson-sampling posteriors of DTS.
#include "armada/shortcut/strategy_selector.hpp"

#include <gtest/gtest.h>

#include <array>

namespace armada {
namespace {

std::array<int, kShortcutStrategies> choices(StrategySelector& s, std::mt19937_64& rng, int n) {
  std::array<int, kShortcutStrategies> count{};
  for (int i = 0; i < n; ++i) ++count[static_cast<int>(s.next(rng))];
  return count;
}

TEST(StrategySelector, SingleMethodsAlwaysChooseTheirStrategy) {
  std::mt19937_64 rng(1);
  const std::pair<ShortcutMethod, ShortcutStrategy> fixed[] = {
      {ShortcutMethod::kComposite, ShortcutStrategy::kComposite},
      {ShortcutMethod::kPrioritized, ShortcutStrategy::kPrioritized},
      {ShortcutMethod::kPath, ShortcutStrategy::kPath}};
  for (const auto& [method, strategy] : fixed) {
    StrategySelector s(method);
    for (int i = 0; i < 20; ++i) {
      EXPECT_EQ(s.next(rng), strategy);
      s.report(strategy, i % 2 ? 0.1 : 0.0, 1e-5);
    }
  }
}

TEST(StrategySelector, RoundRobinCyclesThroughAllThree) {
  std::mt19937_64 rng(1);
  StrategySelector s(ShortcutMethod::kRoundRobin);
  for (int i = 0; i < 9; ++i) EXPECT_EQ(static_cast<int>(s.next(rng)), i % 3);
}

TEST(StrategySelector, ThompsonSamplingStartsWithCompositeAndFollowsTheRewards) {
  std::mt19937_64 rng(5);
  StrategySelector s(ShortcutMethod::kDts);
  // Priors favour composite.
  const auto early = choices(s, rng, 1000);
  EXPECT_GT(early[0], 800);
  // Composite keeps failing while path keeps removing makespan: path takes over.
  for (int i = 0; i < 400; ++i) {
    s.report(ShortcutStrategy::kComposite, 0.0, 1e-5);
    s.report(ShortcutStrategy::kPrioritized, 0.0, 1e-5);
    s.report(ShortcutStrategy::kPath, 0.02, 1e-5);
  }
  const auto late = choices(s, rng, 1000);
  EXPECT_GT(late[2], 900);
  EXPECT_LT(s.alpha()[0] / (s.alpha()[0] + s.beta()[0]), 0.5);
}

TEST(StrategySelector, RewardIsPerUnitOfCost) {
  // The same gain earns less alpha when it cost ten times the average attempt.
  StrategySelector cheap(ShortcutMethod::kDts), dear(ShortcutMethod::kDts);
  for (auto* s : {&cheap, &dear})
    for (int i = 0; i < 10; ++i) s->report(ShortcutStrategy::kPrioritized, 0.0, 10);
  cheap.report(ShortcutStrategy::kPath, 0.01, 10);
  dear.report(ShortcutStrategy::kPath, 0.01, 100);
  EXPECT_GT(cheap.alpha()[2] - 1, 5 * (dear.alpha()[2] - 1));
  EXPECT_GT(dear.alpha()[2], 1);
}

TEST(StrategySelector, PosteriorsAreRescaledSoTheyKeepAdapting) {
  StrategySelector s(ShortcutMethod::kDts);
  for (int i = 0; i < 5000; ++i) s.report(ShortcutStrategy::kComposite, 0.0, 1e-5);
  EXPECT_LE(s.alpha()[0] + s.beta()[0], 1000 + 1e-6);
  for (int i = 0; i < 500; ++i) s.report(ShortcutStrategy::kComposite, 0.5, 1e-5);
  EXPECT_LE(s.alpha()[0] + s.beta()[0], 1000 + 1e-6);
  EXPECT_GT(s.alpha()[0], s.beta()[0]) << "successes after a long failing run must still count";
}

}  // namespace
}  // namespace armada
