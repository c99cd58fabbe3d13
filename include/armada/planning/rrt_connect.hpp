#pragma once
// Composite RRT-Connect: all robots' joints as one configuration space, distance = the largest
// per-robot distance (L1 or L2), edges validated by the checker's motion validation.
#include <string>

#include "armada/planning/planner.hpp"

namespace armada {

class RrtConnect final : public Planner {
 public:
  // How the trees grow. The defaults are the settings chosen by the single-arm and multi-arm
  // benchmarks (README, "Planning"); `before()` gives the earlier ones for comparison.
  struct Options {
    enum class Metric { kL1, kL2 };  // per robot; the composite distance is the largest
    enum class Sampler { kUniform, kHalton };
    double step = 2.0;        // distance per extension ("range")
    double goal_bias = 0.05;  // chance of extending toward the other tree's root
    Metric metric = Metric::kL1;
    // kHalton: a Halton sequence (prime bases per coordinate), rotated by a per-seed random
    // offset (Cranley-Patterson) so that a seed still fixes the result and seeds differ.
    Sampler sampler = Sampler::kUniform;
    bool check_samples = false;  // true: draw until a sample is collision-free
    // Dynamic domain (Yershova et al. 2005): a node whose extension failed accepts only samples
    // within its radius, first `domain_radius`, shrunk by (1 - domain_alpha) on each further
    // failure down to `domain_min` and grown by (1 + domain_alpha) on success.
    bool dynamic_domain = false;
    double domain_radius = 4.0, domain_alpha = 1e-4, domain_min = 1.0;
    // Balance: the trees take turns, except that the one that just grew grows again while the
    // other is over (1 + tree_ratio) times its size.
    bool balance = true;
    double tree_ratio = 1.0;

    static Options before();  // the settings before the single-arm benchmark existed
    // Sets one option from text ("step", "goal_bias", "metric" l1|l2, "sampler" uniform|halton,
    // "check_samples" 0|1, "dynamic_domain" 0|1, "domain_radius", "domain_alpha",
    // "domain_min", "balance" 0|1, "tree_ratio"); false with `error` set on a bad key or value.
    bool set(const std::string& key, const std::string& value, std::string& error);
  };
  RrtConnect() = default;
  explicit RrtConnect(Options options) : options_(options) {}
  const char* name() const override { return "rrt"; }
  const Options& options() const { return options_; }
  PlanOutcome plan(CollisionChecker& checker, const PlanRequest& request,
                   const std::atomic<bool>* stop = nullptr) override;

 private:
  Options options_;
};

}  // namespace armada
