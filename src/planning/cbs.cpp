// CBS-MP's high level: roadmaps per request, start and goal on them, then best-first search of
// the constraint tree (best-first, or focal within a bound on makespan). The parts are declared
// in cbs_internal.hpp.
#include "armada/planning/cbs.hpp"

#include <algorithm>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "cbs_internal.hpp"
#include "cbs_roadmap_ends.hpp"
#include "stage_timer.hpp"

namespace armada {
namespace {

using cbs::Clock;

// Where a trajectory fails: the first invalid sample and its contact, for the error message.
std::string describe_failure(CollisionChecker& checker, const Trajectory& trajectory) {
  for (std::size_t k = 0; k < trajectory.points.size(); ++k) {
    const bool bad =
        !checker.valid(trajectory.points[k]) ||
        (k > 0 && !checker.motion_valid(trajectory.points[k - 1], trajectory.points[k]));
    if (!bad) continue;
    std::string out =
        " (at sample " + std::to_string(k) + " of " + std::to_string(trajectory.points.size());
    for (const auto& c : checker.contacts(trajectory.points[k].data(), false))
      out += std::string(": ") + contact_kind_name(c.kind) + " " + c.first + " / " + c.second;
    return out + ")";
  }
  return "";
}

// Makes `work` equal to `base` again after a request added to it: requests only append vertices
// and add edges, so restoring the lists whose length changed suffices, without the allocation per
// vertex a fresh copy costs on every request. Anything else (another roadmap, a held robot's
// one-vertex map, a copy moved away) is replaced by a copy.
void reset_to(Roadmap& work, const Roadmap& base) {
  if (work.key != base.key || work.robot != base.robot || work.dof != base.dof ||
      work.size() < base.size() || work.adjacency.size() != work.vertices.size() / base.dof) {
    work = base;
    return;
  }
  work.vertices.resize(base.vertices.size());
  work.adjacency.resize(base.adjacency.size());
  for (std::size_t v = 0; v < base.adjacency.size(); ++v)
    if (work.adjacency[v].size() != base.adjacency[v].size()) work.adjacency[v] = base.adjacency[v];
}

}  // namespace

PlanOutcome Cbs::plan(CollisionChecker& checker, const PlanRequest& request,
                      const std::atomic<bool>* stop) {
  const auto started = Clock::now();
  PlanOutcome result;
  auto seconds = [](Clock::duration d) { return std::chrono::duration<double>(d).count(); };
  // Roadmap loads and builds are taken out of the stages, as out of planning time.
  PlanTimes& times = result.stats.times;
  StageTimer stages(started, &times.validation, &result.stats.roadmap_time);
  // Each moving robot's roadmap for this request: the planner's working copy, moved in and
  // moved back when the request ends (reset_to restores it at the next request).
  std::vector<Roadmap> maps;
  std::vector<std::string> keys, borrowed;  // borrowed[r]: the working copy's key, or empty
  auto finish = [&](PlanStatus status, std::string message) {
    for (std::size_t r = 0; r < borrowed.size(); ++r)
      if (!borrowed[r].empty()) working_[borrowed[r]] = std::move(maps[r]);
    stages.enter(nullptr);
    result.status = status;
    result.message = std::move(message);
    result.planning_time = seconds(Clock::now() - started) - result.stats.roadmap_time;
    return result;
  };
  result.status = validate_request(checker, request, result.message);
  if (result.status != PlanStatus::kSuccess) return finish(result.status, result.message);
  stages.enter(&times.preparation);

  const Scene& scene = checker.scene();
  const int robots = scene.robot_count();
  const std::vector<char> moving = moving_robots(request, robots);
  // Roadmaps: the in-memory one, else the disk cache, else a build. Only loads and builds go to
  // roadmap_time (once per scene); the working copy's reset and the key are planning time, since
  // a user waits for them on every request.
  try {
    for (int r = 0; r < robots; ++r) {
      keys.push_back(roadmap_cache_key(checker, r, options_.roadmap));
      if (!moving[r]) {  // held at its start: its roadmap is that one vertex (below)
        maps.emplace_back();
        continue;
      }
      auto it = roadmaps_.find(keys.back());
      if (it == roadmaps_.end()) {
        const auto load_started = Clock::now();
        try {
          it = roadmaps_
                   .emplace(keys.back(), load_or_build(checker, r, options_.roadmap,
                                                       options_.cache_dir, nullptr, stop))
                   .first;
        } catch (const RoadmapInterrupted&) {
          result.stats.roadmap_time += seconds(Clock::now() - load_started);
          throw;
        }
        result.stats.roadmap_time += seconds(Clock::now() - load_started);
      }
      // Start and goal must not pollute the cached roadmap: they go into the working copy.
      Roadmap& work = working_[keys.back()];
      reset_to(work, it->second);
      maps.push_back(std::move(work));
    }
  } catch (const RoadmapInterrupted&) {
    return finish(PlanStatus::kTimedOut, "stopped while building roadmaps");
  }
  // Only the current scene's roadmaps stay in memory: a long-running node that sees many scene
  // changes would otherwise keep one set per change (older ones reload from disk if needed).
  for (auto* kept : {&roadmaps_, &working_})
    for (auto it = kept->begin(); it != kept->end();)
      it = std::find(keys.begin(), keys.end(), it->first) == keys.end() ? kept->erase(it)
                                                                        : std::next(it);
  borrowed.assign(keys.size(), "");
  for (int r = 0; r < robots; ++r)
    if (moving[r]) borrowed[r] = keys[r];
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(request.time_budget));

  ProgressTicker ticker(request);
  auto out_of_time = [&] {
    const auto now = Clock::now();
    ticker.poll(seconds(now - started) - result.stats.roadmap_time, result.stats);
    return now > deadline || (stop && stop->load());
  };

  std::vector<int> starts(robots), goals(robots);
  std::string joined_by_rrt;
  for (int r = 0; r < robots; ++r) {
    const int off = scene.robots()[r].offset;
    // A stream per arm, fixed by the request seed.
    const std::uint64_t seed =
        request.seed + 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(r + 1);
    cbs::RoadmapEnds ends;
    if (!moving[r]) {
      maps[r] =
          cbs::held_roadmap(r, scene.robots()[r].model->dof(), request.start.data() + off, ends);
    } else if (!cbs::join_roadmap_ends(maps[r], checker, request.start.data() + off,
                                       request.goal.data() + off, options_.fallback, seed,
                                       out_of_time, result.stats, ends))
      return finish(PlanStatus::kTimedOut,
                    "robot " + scene.robots()[r].name +
                        ": start and goal are not joined on its roadmap, and single-arm "
                        "RRT-Connect found no path between them within the budget");
    starts[r] = ends.start;
    goals[r] = ends.goal;
    if (ends.by_rrt) joined_by_rrt += (joined_by_rrt.empty() ? "" : ", ") + scene.robots()[r].name;
  }
  const cbs::Timeline timeline(scene, request, maps);
  cbs::LowLevel low_level(checker, timeline, starts, goals, result.stats, deadline,
                          options_.low_level_time, stop, moving);
  cbs::ConflictDetector conflicts(checker, timeline, result.stats);

  // The constraint tree.
  stages.enter(&times.search);
  std::vector<std::unique_ptr<cbs::CtNode>> nodes;
  cbs::FocalQueue open(options_.suboptimality);
  auto timed_out = [&] {
    return finish(PlanStatus::kTimedOut,
                  "no conflict-free plan within " + std::to_string(request.time_budget) +
                      " s after " + std::to_string(result.stats.ct_expansions) + " CT expansions");
  };
  {
    auto root = std::make_unique<cbs::CtNode>();
    root->paths.resize(robots);
    root->constraints.resize(robots);
    for (int r = 0; r < robots; ++r) {
      auto low = low_level.search(r, {}, root->paths[r]);
      if (low == cbs::LowLevelStatus::kNoPath && moving[r] &&
          std::count(moving.begin(), moving.end(), 0) > 0) {
        // The arms that hold their start may wall this one's roadmap off from its goal.
        const std::uint64_t seed = request.seed + 0x5851F42D4C957F2DULL * (r + 1);
        if (!cbs::join_around_held(maps[r], checker, request, r, {starts[r], goals[r], false},
                                   options_.fallback, seed, out_of_time, result.stats))
          return timed_out();
        low_level.roadmap_changed(r);
        low = low_level.search(r, {}, root->paths[r]);
      }
      if (low == cbs::LowLevelStatus::kTimedOut) return timed_out();
      if (low == cbs::LowLevelStatus::kNoPath)
        return finish(PlanStatus::kFailed, "robot " + scene.robots()[r].name + ": no roadmap path");
    }
    conflicts.evaluate(*root);
    open.push(root->makespan, root->conflicts, 0);
    nodes.push_back(std::move(root));
  }
  while (!open.empty()) {
    if (out_of_time()) return timed_out();
    const std::size_t id = open.pop();
    ++result.stats.ct_expansions;
    const cbs::CtNode& node = *nodes[id];
    if (node.conflicts == 0) {
      result.path = timeline.waypoints(node.paths);
      stages.enter(&times.parametrization);
      result.trajectory = time_parametrize(result.path, request.dt, request.max_velocity, scene);
      stages.enter(&times.recheck);
      if (!trajectory_valid(checker, result.trajectory))
        return finish(PlanStatus::kFailed,
                      "internal error: the trajectory failed dense re-validation" +
                          describe_failure(checker, result.trajectory));
      result.stats.tree_nodes = nodes.size();
      return finish(PlanStatus::kSuccess,
                    "path of " + std::to_string(result.path.size()) + " timesteps after " +
                        std::to_string(result.stats.ct_expansions) + " CT expansions" +
                        (joined_by_rrt.empty()
                             ? ""
                             : " (RRT-Connect joined start and goal of " + joined_by_rrt + ")"));
    }
    const auto children = cbs::split(node, moving);
    for (const auto& [robot, constraint] : children) {
      auto child = std::make_unique<cbs::CtNode>();
      child->paths = node.paths;
      child->constraints = node.constraints;
      child->constraints[robot].push_back(constraint);
      const auto low = low_level.search(robot, child->constraints[robot], child->paths[robot]);
      if (low == cbs::LowLevelStatus::kTimedOut) return timed_out();
      if (low == cbs::LowLevelStatus::kNoPath) continue;
      conflicts.evaluate(*child);
      open.push(child->makespan, child->conflicts, nodes.size());
      nodes.push_back(std::move(child));
    }
    ++result.stats.iterations;
  }
  return finish(PlanStatus::kFailed,
                "the constraint tree ran out of nodes (no plan on these roadmaps)");
}

}  // namespace armada
