#include "support/trajectory_checks.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "armada/planning/cbs.hpp"
#include "armada/planning/rrt_connect.hpp"
#include "armada/shortcut/shortcutter.hpp"
#include "support/scene_helpers.hpp"

namespace armada {

double largest_step(const Scene& scene, const Trajectory& t) {
  double worst = 0;
  for (std::size_t k = 0; k + 1 < t.points.size(); ++k)
    for (const auto& r : scene.robots()) {
      double l1 = 0;
      for (int j = r.offset; j < r.offset + r.model->dof(); ++j)
        l1 += std::abs(t.points[k + 1][j] - t.points[k][j]);
      worst = std::max(worst, l1);
    }
  return worst;
}

Trajectory planned_trajectory(CollisionChecker& checker, const std::string& start_pose,
                              const std::string& goal_pose, std::uint64_t seed) {
  const Scene& scene = checker.scene();
  PlanRequest request;
  request.start = named_pose(scene, scene.name(), start_pose);
  request.goal = named_pose(scene, scene.name(), goal_pose);
  request.time_budget = 10;
  request.seed = seed;
  const PlanOutcome r = RrtConnect().plan(checker, request);
  EXPECT_EQ(r.status, PlanStatus::kSuccess)
      << start_pose << " -> " << goal_pose << ": " << r.message;
  return r.trajectory;
}

Trajectory planned_and_shortcut(CollisionChecker& checker, const ShippedRequest& r, bool cbs,
                                const std::string& cache_dir) {
  PlanRequest req;
  req.start = named_pose(checker.scene(), r.scene, r.start);
  req.goal = named_pose(checker.scene(), r.scene, r.goal);
  req.time_budget = 20;
  req.seed = 3;
  Cbs::Options options;
  options.roadmap.samples = 600;
  options.cache_dir = cache_dir;
  const PlanOutcome plan = cbs ? Cbs(options).plan(checker, req) : RrtConnect().plan(checker, req);
  EXPECT_EQ(plan.status, PlanStatus::kSuccess) << plan.message;
  ShortcutOptions s;
  s.time_budget = 0.2;
  const ShortcutOutcome out = shortcut_trajectory(checker, plan.trajectory, s);
  EXPECT_EQ(out.status, ShortcutStatus::kSuccess) << out.message;
  return out.trajectory;
}

void expect_valid_shortcut(const Trajectory& before, const Trajectory& after,
                           CollisionChecker& used, CollisionChecker& other) {
  ASSERT_FALSE(after.points.empty());
  EXPECT_EQ(after.points.front(), before.points.front());
  EXPECT_EQ(after.points.back(), before.points.back());
  EXPECT_LE(after.makespan(), before.makespan() + 1e-9);
  EXPECT_LE(largest_step(used.scene(), after), after.dt * 1.0 + 1e-9);
  EXPECT_TRUE(trajectory_valid(used, after));
  if (trajectory_valid(other, after)) return;
  // The SIMD checker may reject what an exact backend accepts only where it stands in an
  // attachment's conservative sphere cover: attachment against obstacle or attachment.
  ASSERT_STREQ(other.backend_name(), "simd")
      << "the other backend rejects the shortcut trajectory (near-contact disagreement?)";
  for (std::size_t k = 0; k < after.points.size(); ++k)
    for (const Contact& c : other.contacts(after.points[k].data(), true)) {
      const bool first_covered = c.first.rfind("attachment:", 0) == 0;
      const bool second_covered =
          c.kind == ContactKind::kEnvironment || c.second.rfind("attachment:", 0) == 0;
      EXPECT_TRUE(first_covered && second_covered)
          << "sample " << k << ": SIMD finds " << contact_kind_name(c.kind) << " " << c.first
          << " - " << c.second << " where " << used.backend_name() << " finds none";
    }
}

}  // namespace armada
