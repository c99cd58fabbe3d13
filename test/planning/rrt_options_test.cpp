// RRT-Connect's options: parsing from text, the Halton sequence, and every option changing the
// search (the same seed, another result) while a seed still fixes it.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "armada/collision/simd_checker.hpp"
#include "armada/planning/rrt_connect.hpp"
#include "armada/scene/scene_loader.hpp"
#include "planning/halton_sequence.hpp"
#include "support/scene_helpers.hpp"

namespace armada {
namespace {

using Options = RrtConnect::Options;

TEST(RrtConnectOptions, SetParsesEveryKey) {
  Options o;
  std::string error;
  EXPECT_TRUE(o.set("step", "1.5", error) && o.step == 1.5) << error;
  EXPECT_TRUE(o.set("goal_bias", "0", error) && o.goal_bias == 0) << error;
  EXPECT_TRUE(o.set("metric", "l2", error) && o.metric == Options::Metric::kL2) << error;
  EXPECT_TRUE(o.set("sampler", "halton", error) && o.sampler == Options::Sampler::kHalton);
  EXPECT_TRUE(o.set("check_samples", "0", error) && !o.check_samples) << error;
  EXPECT_TRUE(o.set("dynamic_domain", "1", error) && o.dynamic_domain) << error;
  EXPECT_TRUE(o.set("domain_radius", "6", error) && o.domain_radius == 6) << error;
  EXPECT_TRUE(o.set("domain_alpha", "0.01", error) && o.domain_alpha == 0.01) << error;
  EXPECT_TRUE(o.set("domain_min", "0.5", error) && o.domain_min == 0.5) << error;
  EXPECT_TRUE(o.set("balance", "0", error) && !o.balance) << error;
  EXPECT_TRUE(o.set("tree_ratio", "2", error) && o.tree_ratio == 2) << error;
}

TEST(RrtConnectOptions, BadKeysAndValuesAreRefusedByName) {
  Options o;
  const Options before = o;
  std::string error;
  EXPECT_FALSE(o.set("range", "1", error));
  EXPECT_NE(error.find("unknown RRT-Connect option 'range'"), std::string::npos) << error;
  for (const auto& [key, value] :
       std::vector<std::pair<std::string, std::string>>{{"step", "0"},
                                                        {"step", "nan"},
                                                        {"step", "1e300"},
                                                        {"step", "2x"},
                                                        {"goal_bias", "1.5"},
                                                        {"metric", "l3"},
                                                        {"sampler", "sobol"},
                                                        {"balance", "yes"},
                                                        {"domain_alpha", "-1"},
                                                        {"tree_ratio", std::string(100, '9')}}) {
    error.clear();
    EXPECT_FALSE(o.set(key, value, error)) << key << "=" << value;
    EXPECT_NE(error.find("RRT-Connect option " + key), std::string::npos) << error;
  }
  EXPECT_EQ(o.step, before.step);
  EXPECT_EQ(o.goal_bias, before.goal_bias);
  EXPECT_EQ(o.tree_ratio, before.tree_ratio);
}

// Undo the per-seed rotation of coordinate k, recovered from the first point (index 1 is 1/2,
// 1/3, 1/5, ... before rotation).
TEST(HaltonSequence, EachCoordinateStratifiesInItsBase) {
  const int dims = 3;
  const unsigned bases[dims] = {2, 3, 5};
  rrt::HaltonSequence h(dims, 7);
  const int n = 2 * 3 * 5 * 25;  // 750 points: a multiple of each base squared
  std::vector<std::vector<double>> points(n, std::vector<double>(dims));
  for (auto& p : points) h.next(p.data());
  for (int k = 0; k < dims; ++k) {
    const double offset = std::fmod(points[0][k] - 1.0 / bases[k] + 1.0, 1.0);
    // The first b^2 points of base b fall one into each cell of width 1/b^2.
    const int cells = static_cast<int>(bases[k] * bases[k]);
    std::set<int> seen;
    for (int i = 0; i < cells; ++i) {
      const double u = std::fmod(points[i][k] - offset + 1.0, 1.0);
      seen.insert(static_cast<int>(std::floor(u * cells + 1e-9)) % cells);
    }
    EXPECT_EQ(static_cast<int>(seen.size()), cells) << "base " << bases[k];
  }
  rrt::HaltonSequence same(dims, 7), other(dims, 8);
  std::vector<double> a(dims), b(dims);
  same.next(a.data());
  other.next(b.data());
  EXPECT_EQ(a, points[0]);
  EXPECT_NE(a, b);
}

struct SearchRun {
  PlanStatus status;
  std::vector<std::vector<double>> path;
  std::uint64_t iterations, state_checks;
};

SearchRun run(const Options& o, CollisionChecker& checker, const std::vector<double>& start,
              const std::vector<double>& goal) {
  PlanRequest req;
  req.start = start;
  req.goal = goal;
  req.seed = 5;
  const PlanOutcome r = RrtConnect(o).plan(checker, req);
  return {r.status, r.path, r.stats.iterations, r.stats.state_checks};
}

// Into the cage from outside: a search of hundreds of iterations, where each option changes
// which configurations the trees reach.
TEST(RrtConnectOptions, EachOptionChangesTheSearchAndASeedFixesIt) {
  const Scene scene = load_scene("panda_cage");
  SimdChecker simd(scene);
  const auto start = named_pose(scene, "panda_cage", "behind");
  const auto goal = named_pose(scene, "panda_cage", "inside_low_right");
  const Options base = Options::before();
  const SearchRun reference = run(base, simd, start, goal);
  ASSERT_EQ(reference.status, PlanStatus::kSuccess);
  ASSERT_GT(reference.iterations, 20u);
  EXPECT_GT(reference.state_checks, 0u);
  for (const auto& [key, value] :
       std::vector<std::pair<std::string, std::string>>{{"step", "1.5"},
                                                        {"goal_bias", "0"},
                                                        {"metric", "l2"},
                                                        {"sampler", "halton"},
                                                        {"check_samples", "0"},
                                                        {"dynamic_domain", "1"},
                                                        {"balance", "1"}}) {
    SCOPED_TRACE(key + "=" + value);
    Options o = base;
    std::string error;
    ASSERT_TRUE(o.set(key, value, error)) << error;
    const SearchRun a = run(o, simd, start, goal), b = run(o, simd, start, goal);
    ASSERT_EQ(a.status, PlanStatus::kSuccess);
    EXPECT_EQ(a.path, b.path);
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_TRUE(a.path != reference.path || a.iterations != reference.iterations);
    if (key == "check_samples") {
      EXPECT_EQ(a.state_checks, 0u);
    }
  }
}

}  // namespace
}  // namespace armada
