#pragma once
// The paper's benchmark instances: all ordered pairs of the first 12 collision-free named poses
// of a scene (11 for panda_two_rod), as in its Sec. IV-A.
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "armada/collision/checker.hpp"
#include "armada/planning/planner.hpp"
#include "armada/scene/scene_loader.hpp"
#include "armada/shortcut/shortcutter.hpp"

namespace armada::cli {

struct Problem {
  std::string name;
  std::vector<double> start, goal;
};

inline std::vector<Problem> paper_instances(const Scene& scene, CollisionChecker& check) {
  const std::size_t count = scene.name() == "panda_two_rod" ? 11 : 12;
  std::vector<NamedPose> poses;
  for (const auto& p : load_poses(scene.name(), scene))
    if (poses.size() < count && check.valid(p.config)) poses.push_back(p);
  std::vector<Problem> out;
  for (const auto& s : poses)
    for (const auto& g : poses)
      if (s.name != g.name) out.push_back({s.name + "->" + g.name, s.config, g.config});
  return out;
}

// K of them spread evenly over the list (its first ones share a start pose).
inline std::vector<Problem> spread_instances(const std::vector<Problem>& all, long k) {
  std::vector<Problem> out;
  for (long i = 0; i < k && i < static_cast<long>(all.size()); ++i)
    out.push_back(all[i * all.size() / std::min<long>(k, all.size())]);
  return out;
}

// The benchmarks' trajectories: `problem` planned with a 30 s budget and DTS-shortcut 1 s,
// both with `seed`. False, with a line on stderr naming `label` (tool, scene, planner), when
// it did not plan.
inline bool plan_and_shortcut(Planner& planner, CollisionChecker& checker, const Problem& problem,
                              std::uint64_t seed, const std::string& label, Trajectory& out) {
  PlanRequest request;
  request.start = problem.start;
  request.goal = problem.goal;
  request.time_budget = 30;
  request.seed = seed;
  const PlanOutcome plan = planner.plan(checker, request);
  if (plan.status != PlanStatus::kSuccess) {
    std::cerr << label << " " << problem.name << ": not planned (" << plan.message << ")\n";
    return false;
  }
  ShortcutOptions shortcut;
  shortcut.seed = seed;
  out = shortcut_trajectory(checker, plan.trajectory, shortcut).trajectory;
  return true;
}

}  // namespace armada::cli
