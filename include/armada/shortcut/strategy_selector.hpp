#pragma once
// Which shortcut strategy to try next. DTS treats the choice as a multi-armed bandit: a Beta
// posterior per strategy of "this attempt removes makespan", sampled by Thompson sampling; a
// success adds to alpha in proportion to the makespan it removed per unit of cost (the states it
// had checked, which is what its time goes into), a failure adds 0.1 to beta, and a posterior
// whose alpha + beta exceeds 1000 is scaled back so that the bandit keeps adapting as the
// trajectory improves.
#include <array>
#include <random>

#include "armada/shortcut/shortcutter.hpp"

namespace armada {

class StrategySelector {
 public:
  explicit StrategySelector(ShortcutMethod method);

  ShortcutStrategy next(std::mt19937_64& rng);
  // The attempt of `s` cost `cost` (any unit proportional to time) and removed `gain` of the
  // makespan (a fraction, 0 when it was rejected or removed nothing).
  void report(ShortcutStrategy s, double gain, double cost);

  const std::array<double, kShortcutStrategies>& alpha() const { return alpha_; }
  const std::array<double, kShortcutStrategies>& beta() const { return beta_; }

 private:
  ShortcutMethod method_;
  int round_robin_ = 0;
  // Reference priors: composite, the strategy that helps most early on, starts favoured.
  std::array<double, kShortcutStrategies> alpha_{10, 1, 1}, beta_{1, 1, 1};
  double mean_cost_ = 0;
  std::uint64_t attempts_ = 0;
};

}  // namespace armada
