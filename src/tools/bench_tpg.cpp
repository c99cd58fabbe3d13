// armada bench tpg: temporal plan graph construction on the paper's instances, ours (transit
// and pointwise) against FCL (pointwise, one thread and all cores), in one run; then how build
// time grows with the trajectory's length.
#include <algorithm>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>

#include "armada/common/error.hpp"
#include "armada/scene/scene_loader.hpp"
#include "armada/shortcut/shortcutter.hpp"
#include "cli.hpp"
#include "paper_instances.hpp"
#include "tpg_common.hpp"

namespace {

const char* kUsage =
    "usage: armada bench tpg [--env A,B,..] [--planner rrt,cbs] [--limit K] [--threads N]\n"
    "                        [--shortcut S] [--csv FILE] [--no-scaling]\n"
    "  Trajectories: each planner (our checker) on the paper's instances of each scene (default\n"
    "  panda_two_rod, panda_four, panda_four_bins), DTS-shortcut 1 s, the same seeds for all.\n"
    "  Each is turned into a TPG by ours (transit, K = SIMD lanes; pointwise; one thread) and\n"
    "  by FCL (pointwise; one thread and --threads, default all cores), certified checks; every\n"
    "  graph is TPG-shortcut for --shortcut seconds (default 1) on its own backend.\n"
    "  --limit K: K instances per scene, evenly spread over the paper's list (default 3). Then\n"
    "  the first instance at dt 0.1, 0.05 and 0.025 (the same motion, 2x and 4x the nodes)\n"
    "  unless --no-scaling.\n"
    "  Prints build times, the ratios, nodes, edges and makespans; --csv writes every run.\n";

struct Run {
  std::string scene, planner, instance, method, backend;
  int threads = 1;
  double dt = 0.1;
  std::string status;
  double build_s = 0;
  std::size_t nodes = 0, edges = 0;
  double trajectory_makespan = 0, makespan = 0, shortcut_makespan = 0;
};

struct Variant {
  const char* method;
  const char* backend;
  bool all_threads;
};
const Variant kVariants[] = {{"transit", "simd", false},
                             {"pointwise", "simd", false},
                             {"pointwise", "fcl", false},
                             {"pointwise", "fcl", true}};

Run build_one(const armada::cli::Args& args, const armada::Scene& scene,
              const armada::Trajectory& t, const Variant& v, int threads, int group,
              double shortcut) {
  using namespace armada;
  Run run;
  run.method = v.method;
  run.backend = v.backend;
  run.threads = v.all_threads ? threads : 1;
  run.dt = t.dt;
  const auto checkers = cli::make_checkers(args, v.backend, scene, run.threads);
  TpgBuildOptions o;
  parse_tpg_method(v.method, o.method);
  o.group = group;
  const TpgBuildOutcome b = build_tpg(cli::raw(checkers), t, o);
  run.status = tpg_build_status_name(b.status);
  run.trajectory_makespan = t.makespan();
  if (b.status != TpgBuildStatus::kSuccess) {
    std::cerr << "  " << v.method << "/" << v.backend << ": " << b.message << "\n";
    return run;
  }
  run.build_s = b.stats.build_seconds;
  run.nodes = b.graph.total_nodes();
  run.edges = b.graph.edges.size();
  run.makespan = b.stats.makespan;
  run.dt = b.graph.dt;
  Tpg g = b.graph;
  TpgShortcutOptions so;
  so.time_budget = shortcut;
  run.shortcut_makespan = shortcut > 0 ? shortcut_tpg(*checkers[0], g, so).makespan_after
                                       : run.makespan;
  return run;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / v.size();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace armada;
  cli::Args args(argc, argv, "bench tpg",
                 {"--env", "--planner", "--limit", "--threads", "--shortcut", "--csv"},
                 {"--no-scaling"});
  if (args.help()) {
    std::cout << kUsage;
    return 0;
  }
  const long limit = args.integer("--limit", 3);
  const int threads = cli::tpg_threads(args, "fcl");
  const double shortcut = cli::seconds(args, "--shortcut", "1", true);
  const auto planners = cli::split(args.get("--planner", "rrt,cbs"), ',');
  for (const auto& p : planners) cli::make_planner(args, p);
  std::vector<Run> runs;
  int group = 0;
  try {
    bool scaled = args.has("--no-scaling");
    for (const auto& env :
         cli::split(args.get("--env", "panda_two_rod,panda_four,panda_four_bins"), ',')) {
      const Scene scene = load_scene(env);
      SimdChecker simd(scene);
      group = simd.lanes();
      const auto all = cli::paper_instances(scene, simd);
      const std::vector<cli::Problem> problems = cli::spread_instances(all, limit);
      for (const auto& planner_name : planners) {
        const auto planner = cli::make_planner(args, planner_name);
        for (std::size_t i = 0; i < problems.size(); ++i) {
          Trajectory t;
          if (!cli::plan_and_shortcut(*planner, simd, problems[i], i + 1,
                                      "bench tpg: " + env + " " + planner_name, t))
            continue;
          std::cerr << "bench tpg: " << env << " " << planner_name << " " << problems[i].name
                    << " (" << t.points.size() << " samples)\n";
          std::vector<Trajectory> grids = {t};
          if (!scaled) {
            grids.push_back(subdivided_trajectory(grids.back()));
            grids.push_back(subdivided_trajectory(grids.back()));
            scaled = true;
          }
          for (std::size_t k = 0; k < grids.size(); ++k)
            for (const Variant& v : kVariants) {
              // 4x the nodes is 16x the pairs: FCL's single thread only on the paper's grid.
              if (k == 2 && std::string(v.backend) == "fcl" && !v.all_threads) continue;
              Run r = build_one(args, scene, grids[k], v, threads, group, k == 0 ? shortcut : 0);
              r.scene = env;
              r.planner = planner_name;
              r.instance = problems[i].name + (k ? "@dt" + std::to_string(grids[k].dt).substr(0, 5) : "");
              runs.push_back(r);
            }
        }
      }
    }
  } catch (const Error& e) {
    args.fail(e.what());
  }

  // Per scene and planner, on the trajectories' own grid: means over instances built by all.
  std::cout << "\nTPG construction (certified checks; transit K = " << group
            << "; FCL all cores = " << threads << " threads)\n"
            << cli::build_flags() << "\n"
            << std::left << std::setw(16) << "scene" << std::setw(6) << "plan" << std::setw(11)
            << "method" << std::setw(6) << "back" << std::right << std::setw(4) << "thr"
            << std::setw(5) << "ok" << std::setw(12) << "build_s" << std::setw(10) << "nodes"
            << std::setw(8) << "edges" << std::setw(11) << "traj_s" << std::setw(9) << "tpg_s"
            << std::setw(10) << "short_s" << std::setw(10) << "vs ours" << "\n";
  std::vector<std::pair<std::string, std::string>> keys;
  for (const Run& r : runs)
    if (r.instance.find('@') == std::string::npos &&
        std::find(keys.begin(), keys.end(), std::make_pair(r.scene, r.planner)) == keys.end())
      keys.push_back({r.scene, r.planner});
  for (const auto& key : keys) {
    double ours = 0;
    for (const Variant& v : kVariants) {
      std::vector<double> build, nodes, edges, traj, tpg, shortened;
      int ok = 0, all = 0;
      for (const Run& r : runs) {
        if (r.scene != key.first || r.planner != key.second || r.method != v.method ||
            r.backend != v.backend || (r.threads > 1) != v.all_threads ||
            r.instance.find('@') != std::string::npos)
          continue;
        ++all;
        if (r.status != "success") continue;
        ++ok;
        build.push_back(r.build_s);
        nodes.push_back(r.nodes);
        edges.push_back(r.edges);
        traj.push_back(r.trajectory_makespan);
        tpg.push_back(r.makespan);
        shortened.push_back(r.shortcut_makespan);
      }
      if (all == 0) continue;
      const double b = mean(build);
      if (&v == &kVariants[0]) ours = b;
      std::cout << std::left << std::setw(16) << key.first << std::setw(6) << key.second
                << std::setw(11) << v.method << std::setw(6) << v.backend << std::right
                << std::setw(4) << (v.all_threads ? threads : 1) << std::setw(3) << ok << "/"
                << all << std::fixed << std::setprecision(4) << std::setw(11) << b
                << std::setprecision(0) << std::setw(10) << mean(nodes) << std::setw(8)
                << mean(edges) << std::setprecision(2) << std::setw(11) << mean(traj)
                << std::setw(9) << mean(tpg) << std::setw(10) << mean(shortened);
      if (&v != &kVariants[0] && ours > 0) std::cout << std::setprecision(1) << std::setw(9) << b / ours << "x";
      std::cout << "\n";
    }
  }
  std::cout << "\nBuild time against trajectory length (the same motion on finer grids)\n";
  for (const Run& r : runs) {
    const bool first_of_scaling =
        r.instance.find('@') != std::string::npos ||
        std::any_of(runs.begin(), runs.end(), [&](const Run& o) {
          return o.instance.rfind(r.instance + "@", 0) == 0 && o.scene == r.scene &&
                 o.planner == r.planner;
        });
    if (!first_of_scaling) continue;
    std::cout << std::left << std::setw(16) << r.scene << std::setw(6) << r.planner
              << std::setw(11) << r.method << std::setw(6) << r.backend << std::right
              << std::setw(4) << r.threads << std::fixed << std::setprecision(3) << "  dt "
              << r.dt << std::setw(8) << r.nodes << " nodes" << std::setprecision(4)
              << std::setw(11) << r.build_s << " s  " << r.status << "\n";
  }
  if (args.has("--csv")) {
    std::ofstream csv(args.get("--csv"));
    if (!csv) args.fail(args.get("--csv") + ": cannot write");
    csv << "scene,planner,instance,method,backend,threads,build_s,nodes,edges,makespan_s,"
           "tpg_shortcut_makespan_s,dt,status,trajectory_makespan_s\n";
    for (const Run& r : runs)
      csv << r.scene << "," << r.planner << "," << r.instance << "," << r.method << ","
          << r.backend << "," << r.threads << "," << r.build_s << "," << r.nodes << ","
          << r.edges << "," << r.makespan << "," << r.shortcut_makespan << "," << r.dt << ","
          << r.status << "," << r.trajectory_makespan << "\n";
  }
  return 0;
}
