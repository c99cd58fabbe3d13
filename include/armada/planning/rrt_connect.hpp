#pragma once
// Composite RRT-Connect: all robots' joints as one configuration space, distance = the largest
// per-robot L1 distance, edges validated by the checker's motion validation.
#include "armada/planning/planner.hpp"

namespace armada {

class RrtConnect final : public Planner {
 public:
  struct Options {
    double step = 2.0;        // composite distance per extension
    double goal_bias = 0.05;  // chance of extending toward the other tree's root
  };
  RrtConnect() = default;
  explicit RrtConnect(Options options) : options_(options) {}
  const char* name() const override { return "rrt"; }
  PlanOutcome plan(CollisionChecker& checker, const PlanRequest& request,
                   const std::atomic<bool>* stop = nullptr) override;

 private:
  Options options_;
};

}  // namespace armada
