// armada bench planning: each planner on each backend over the paper's instances (or a user's
// problem file), same instances and seeds for both backends; prints a summary, writes CSV.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>

#include "armada/common/error.hpp"
#include "armada/scene/scene_loader.hpp"
#include "backends.hpp"
#include "cli.hpp"
#include "configuration_args.hpp"
#include "paper_instances.hpp"
#include "run_groups.hpp"

namespace {

const char* kUsage =
    "usage: armada bench planning [--env A,B,..] [--planner rrt,cbs] [--backend simd,fcl]\n"
    "                             [--time S] [--limit K] [--problems FILE] [--csv FILE] [--quick]\n"
    "  Default instances: all ordered pairs of the first 12 collision-free named poses of each\n"
    "  scene (11 for panda_two_rod); default scenes panda_two_rod, panda_four, panda_four_bins;\n"
    "  by default each planner (rrt, cbs) runs on each backend (simd, fcl) with a budget of\n"
    "  60 s. --limit K: the first K instances of each scene. --problems FILE: a YAML list\n"
    "  of {name, env, start, goal[, group]} (pose names or one joint list per robot; group:\n"
    "  the plot's panel, default the folder of env's file or the scene). --quick: 3\n"
    "  instances per scene with a 5 s budget. --mode certified,discrete: motion checks along\n"
    "  the whole line (certified, default; --sweep-step M) and/or the paper's discrete states\n"
    "  (--resolution R), in one run; discrete rows are labelled planner/d.\n"
    "  --fcl-roadmaps ours|own: CBS on FCL searches the roadmaps our checker built (default:\n"
    "  the same graphs; ours run first, or are cached) or builds its own (minutes per arm).\n"
    "  --fcl-recheck: every trajectory our checker plans is validated again by FCL (densely,\n"
    "  in its mode; not timed); the summary says how many pass.\n";

using armada::cli::paper_instances;
using armada::cli::Problem;

struct SceneProblems {
  std::string env;
  std::vector<Problem> problems;
  std::vector<std::string> groups;  // per problem: the panel of the plot (empty: the scene's)
};

struct Run {
  std::string scene, planner, backend, instance, status;
  std::string group;  // the plot's panel
  std::string mode;   // "certified" or "discrete"
  double time = 0, makespan = 0;
  long ct_expansions = -1;  // cbs only
  armada::PlanTimes parts;
  int fcl_free = -1;  // --fcl-recheck, our solved runs: 1 when FCL passes the trajectory too
};

std::vector<double> problem_configuration(const YAML::Node& node, const armada::Scene& scene,
                                          const std::string& field) {
  if (node.IsScalar())
    return armada::cli::resolve_configuration(node.as<std::string>(), scene, scene.name(), field);
  if (!node.IsSequence() || static_cast<int>(node.size()) != scene.robot_count())
    throw armada::Error(field, "", "expected a pose name or one joint list per robot");
  std::string text;
  for (size_t r = 0; r < node.size(); ++r) {
    if (!node[r].IsSequence()) throw armada::Error(field, "", "expected a list of joint values");
    for (size_t j = 0; j < node[r].size(); ++j)
      text += (j ? "," : "") + node[r][j].as<std::string>();
    if (r + 1 < node.size()) text += ";";
  }
  return armada::cli::parse_values(text, scene, field);
}

std::vector<SceneProblems> problems_from_file(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw armada::Error(path, "YAML", e.what());
  }
  if (!root.IsSequence())
    throw armada::Error(path, "", "expected a list of {name, env, start, goal}");
  std::vector<SceneProblems> out;
  for (size_t i = 0; i < root.size(); ++i) {
    const std::string field = path + ": [" + std::to_string(i) + "]";
    for (const char* key : {"name", "env", "start", "goal"})
      if (!root[i][key]) throw armada::Error(field, key, "missing");
    const std::string env = root[i]["env"].as<std::string>();
    const armada::Scene scene = armada::load_scene(env);
    Problem p{root[i]["name"].as<std::string>(),
              problem_configuration(root[i]["start"], scene, field + ".start"),
              problem_configuration(root[i]["goal"], scene, field + ".goal")};
    // A list of many one-problem scenes plots by folder (shelves/, cages/, ...), not by scene.
    std::string group = root[i]["group"] ? root[i]["group"].as<std::string>() : std::string();
    const std::size_t slash = env.find_last_of('/');
    if (group.empty() && slash != std::string::npos && slash > 0) {
      const std::size_t before = env.find_last_of('/', slash - 1);
      group = env.substr(before == std::string::npos ? 0 : before + 1,
                         slash - (before == std::string::npos ? 0 : before + 1));
    }
    if (group.size() > 64 || group.find(',') != std::string::npos)
      throw armada::Error(field, "group", "at most 64 characters, no comma");
    auto it =
        std::find_if(out.begin(), out.end(), [&](const SceneProblems& s) { return s.env == env; });
    if (it == out.end()) it = out.insert(out.end(), SceneProblems{env, {}, {}});
    it->problems.push_back(std::move(p));
    it->groups.push_back(group);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  armada::cli::Args args(argc, argv, "bench planning",
                         {"--env", "--planner", "--backend", "--time", "--limit", "--problems",
                          "--csv", "--mode", "--sweep-step", "--resolution", "--fcl-roadmaps"},
                         {"--quick", "--fcl-recheck"});
  if (args.help()) {
    std::cout << kUsage;
    return 0;
  }
  const bool quick = args.has("--quick");
  const bool fcl_recheck = args.has("--fcl-recheck");
  const double budget = armada::cli::seconds(args, "--time", quick ? "5" : "60");
  const long limit = args.integer("--limit", quick ? 3 : 1000000);
  const auto planners = armada::cli::split(args.get("--planner", "rrt,cbs"), ',');
  for (const auto& p : planners) armada::cli::make_planner(args, p);  // fails on unknown names
  const std::string fcl_roadmaps = args.get("--fcl-roadmaps", "ours");
  if (fcl_roadmaps != "ours" && fcl_roadmaps != "own")
    args.fail("--fcl-roadmaps: ours or own, got '" + fcl_roadmaps + "'");
  const auto modes = armada::cli::split(args.get("--mode", "certified"), ',');
  for (const auto& m : modes)
    if (m != "certified" && m != "discrete")
      args.fail("unknown mode '" + m + "' (certified, discrete)");
  const auto backends = armada::cli::split(args.get("--backend", "simd,fcl"), ',');
  for (const auto& b : backends)
    if (b != "simd" && b != "fcl") args.fail("unknown backend '" + b + "' (simd, fcl)");

  std::vector<Run> runs;
  std::string sweep_mode, discrete_mode;
  try {
    std::vector<SceneProblems> sets;
    if (args.has("--problems")) {
      sets = problems_from_file(args.get("--problems"));
    } else {
      for (const auto& env :
           armada::cli::split(args.get("--env", "panda_two_rod,panda_four,panda_four_bins"), ','))
        sets.push_back({env, {}, {}});
    }
    for (auto& set : sets) {
      const armada::Scene scene = armada::load_scene(set.env);
      armada::SimdChecker simd(scene);
      armada::FclChecker fcl(scene);
      fcl.set_rake_lanes(simd.lanes());  // both visit an edge's states in the same order
      armada::cli::configure_steps(args, simd);
      armada::cli::configure_steps(args, fcl);
      sweep_mode = armada::cli::motion_mode(simd);
      simd.set_discrete(true);
      discrete_mode = armada::cli::motion_mode(simd);
      simd.set_discrete(false);
      if (set.problems.empty()) set.problems = paper_instances(scene, simd);
      if (static_cast<long>(set.problems.size()) > limit) set.problems.resize(limit);
      set.groups.resize(set.problems.size());
      for (auto& g : set.groups)
        if (g.empty()) g = scene.name();
      std::cerr << "bench planning: " << scene.name() << ", " << set.problems.size()
                << " instances\n";
      for (const auto& mode : modes)
        for (const auto& planner_name : planners)
          for (const auto& backend : backends) {
            armada::CollisionChecker& checker =
                backend == "simd" ? static_cast<armada::CollisionChecker&>(simd) : fcl;
            checker.set_discrete(mode == "discrete");
            auto planner = armada::cli::make_planner(args, planner_name);
            const bool is_cbs = planner_name.rfind("cbs", 0) == 0;
            if (is_cbs && backend == "fcl" && fcl_roadmaps == "ours") {
              armada::Cbs::Options borrowed = static_cast<armada::Cbs&>(*planner).options();
              borrowed.roadmap.builder = simd.backend_name();
              planner = std::make_unique<armada::Cbs>(borrowed);
            }
            for (size_t i = 0; i < set.problems.size(); ++i) {
              const Problem& p = set.problems[i];
              armada::PlanRequest request;
              request.start = p.start;
              request.goal = p.goal;
              request.time_budget = budget;
              request.seed = i + 1;  // the same seed for both backends
              const armada::PlanOutcome r = planner->plan(checker, request);
              runs.push_back(
                  {scene.name(), planner_name, backend, p.name, armada::plan_status_name(r.status),
                   set.groups[i], mode, r.planning_time, r.trajectory.makespan(),
                   is_cbs ? static_cast<long>(r.stats.ct_expansions) : -1, r.stats.times});
              // Our trajectory through the other backend, in the same mode, after the timing.
              if (fcl_recheck && backend == "simd" && r.status == armada::PlanStatus::kSuccess) {
                fcl.set_discrete(mode == "discrete");
                runs.back().fcl_free = armada::trajectory_valid(fcl, r.trajectory) ? 1 : 0;
              }
            }
          }
    }
  } catch (const armada::Error& e) {
    args.fail(e.what());
  }

  // Summary per scene and planner: each backend, then the ratio of median times.
  int pw = 8;  // the planner column fits the longest label (rrt:KEY=VALUE..., planner/d)
  for (const auto& r : runs) pw = std::max<int>(pw, static_cast<int>(r.planner.size()) + 4);
  int sw = 18;  // and the scene column the longest scene name
  for (const auto& r : runs) sw = std::max<int>(sw, static_cast<int>(r.scene.size()) + 2);
  std::cout << "\nPlanning, budget " << budget << " s (same instances and seeds per backend)\n"
            << "motion checks: " << sweep_mode << "; planner/d: " << discrete_mode << "\n"
            << "CBS roadmaps on FCL: "
            << (fcl_roadmaps == "ours" ? "the ones our checker built (the same graphs)"
                                       : "built by FCL")
            << "; roadmap loads and builds are not planning time\n"
            << armada::cli::build_flags() << "\n"
            << std::left << std::setw(sw) << "scene" << std::setw(pw) << "planner" << std::setw(8)
            << "backend" << std::right << std::setw(10) << "solved" << std::setw(14) << "median_s"
            << std::setw(14) << "mean_s" << std::setw(12) << "fcl/ours"
            << "\n";
  auto groups = armada::cli::group_runs(runs);
  auto& by = groups.by;
  const auto& order = groups.order;
  for (const auto& key : order) {
    std::map<std::string, double> medians;
    for (const auto& backend : backends) {
      const auto& list = by[key][backend];
      if (list.empty()) continue;
      std::vector<double> times;
      int solved = 0;
      double sum = 0;
      for (const Run* r : list) {
        times.push_back(r->time);
        sum += r->time;
        solved += r->status == "success";
      }
      medians[backend] = armada::cli::median(times);
      std::cout << std::left << std::setw(sw) << key.first << std::setw(pw) << key.second
                << std::setw(8) << backend << std::right << std::setw(5) << solved << "/"
                << std::setw(4) << list.size() << std::fixed << std::setprecision(6)
                << std::setw(14) << medians[backend] << std::setw(14) << sum / list.size();
      if (backend == "fcl" && medians.count("simd") && medians["simd"] > 0)
        std::cout << std::setprecision(1) << std::setw(11) << medians["fcl"] / medians["simd"]
                  << "x";
      std::cout << "\n";
      for (const Run* r : list)
        if (r->status != "success")
          std::cout << "  unsolved: " << r->instance << " (" << r->status << ")\n";
      if (fcl_recheck && backend == "simd") {
        int passed = 0, rechecked = 0;
        for (const Run* r : list)
          if (r->fcl_free >= 0) ++rechecked, passed += r->fcl_free;
        std::cout << "  FCL re-check of these trajectories: " << passed << "/" << rechecked
                  << " free\n";
        for (const Run* r : list)
          if (r->fcl_free == 0) std::cout << "  FCL refuses: " << r->instance << "\n";
      }
    }
  }
  // Where the time goes, for the solved runs: the search alone compares with planners that
  // return only a path.
  std::cout << "\nParts of the planning time, mean over solved runs, ms\n"
            << std::left << std::setw(sw) << "scene" << std::setw(pw) << "planner" << std::setw(8)
            << "backend" << std::right << std::setw(12) << "validation" << std::setw(13)
            << "preparation" << std::setw(12) << "search" << std::setw(12) << "param"
            << std::setw(12) << "recheck" << std::setw(12) << "total"
            << "\n";
  for (const auto& key : order)
    for (const auto& backend : backends) {
      armada::PlanTimes sum;
      double total = 0;
      int solved = 0;
      for (const Run* r : by[key][backend]) {
        if (r->status != "success") continue;
        ++solved;
        sum.validation += r->parts.validation;
        sum.preparation += r->parts.preparation;
        sum.search += r->parts.search;
        sum.parametrization += r->parts.parametrization;
        sum.recheck += r->parts.recheck;
        total += r->time;
      }
      if (solved == 0) continue;
      const double k = 1e3 / solved;
      std::cout << std::left << std::setw(sw) << key.first << std::setw(pw) << key.second
                << std::setw(8) << backend << std::right << std::fixed << std::setprecision(3)
                << std::setw(12) << k * sum.validation << std::setw(13) << k * sum.preparation
                << std::setw(12) << k * sum.search << std::setw(12) << k * sum.parametrization
                << std::setw(12) << k * sum.recheck << std::setw(12) << k * total << "\n";
    }
  if (args.has("--csv")) {
    std::ofstream csv(args.get("--csv"));
    if (!csv) args.fail(args.get("--csv") + ": cannot write");
    csv << "scene,planner,backend,instance,status,planning_time_s,makespan_s,ct_expansions,mode,"
           "group,validation_s,preparation_s,search_s,parametrization_s,recheck_s\n";
    for (const auto& r : runs)
      csv << r.scene << "," << r.planner << "," << r.backend << "," << r.instance << "," << r.status
          << "," << r.time << "," << r.makespan << ","
          << (r.ct_expansions >= 0 ? std::to_string(r.ct_expansions) : std::string()) << ","
          << r.mode << "," << r.group << "," << r.parts.validation << "," << r.parts.preparation
          << "," << r.parts.search << "," << r.parts.parametrization << "," << r.parts.recheck
          << "\n";
  }
  return 0;
}
