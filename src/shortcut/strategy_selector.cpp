#include "armada/shortcut/strategy_selector.hpp"

#include <algorithm>

namespace armada {
namespace {

constexpr double kFailurePenalty = 0.1;
constexpr double kPosteriorCap = 1000;
// A success of average cost that removes 5% of the makespan adds 1 to alpha.
constexpr double kRewardPerGain = 20;
constexpr double kMaxReward = 10;

double beta_sample(double a, double b, std::mt19937_64& rng) {
  const double x = std::gamma_distribution<double>(a, 1.0)(rng);
  const double y = std::gamma_distribution<double>(b, 1.0)(rng);
  return x + y > 0 ? x / (x + y) : 0.5;
}

}  // namespace

StrategySelector::StrategySelector(ShortcutMethod method) : method_(method) {}

ShortcutStrategy StrategySelector::next(std::mt19937_64& rng) {
  switch (method_) {
    case ShortcutMethod::kComposite:
      return ShortcutStrategy::kComposite;
    case ShortcutMethod::kPrioritized:
      return ShortcutStrategy::kPrioritized;
    case ShortcutMethod::kPath:
      return ShortcutStrategy::kPath;
    case ShortcutMethod::kRoundRobin: {
      const int s = round_robin_;
      round_robin_ = (s + 1) % kShortcutStrategies;
      return static_cast<ShortcutStrategy>(s);
    }
    case ShortcutMethod::kDts:
      break;
  }
  int best = 0;
  double best_draw = -1;
  for (int s = 0; s < kShortcutStrategies; ++s) {
    const double draw = beta_sample(alpha_[s], beta_[s], rng);
    if (draw > best_draw) {
      best_draw = draw;
      best = s;
    }
  }
  return static_cast<ShortcutStrategy>(best);
}

void StrategySelector::report(ShortcutStrategy s, double gain, double cost) {
  ++attempts_;
  mean_cost_ += (cost - mean_cost_) / static_cast<double>(attempts_);
  const int i = static_cast<int>(s);
  if (gain > 0) {
    // Per unit of cost: an attempt twice as expensive as the average earns half the reward.
    const double relative = mean_cost_ > 0 && cost > 0 ? cost / mean_cost_ : 1.0;
    alpha_[i] += std::min(kMaxReward, kRewardPerGain * gain / relative);
  } else {
    beta_[i] += kFailurePenalty;
  }
  const double total = alpha_[i] + beta_[i];
  if (total > kPosteriorCap) {
    alpha_[i] *= kPosteriorCap / total;
    beta_[i] *= kPosteriorCap / total;
  }
}

}  // namespace armada
