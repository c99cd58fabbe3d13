// armada bench shortcut: DTS on the same initial trajectories with each backend; the makespan
// improvement over time, and how much sooner ours reaches a given improvement than FCL.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>

#include "armada/common/error.hpp"
#include "armada/scene/scene_loader.hpp"
#include "armada/shortcut/shortcutter.hpp"
#include "backends.hpp"
#include "cli.hpp"
#include "paper_instances.hpp"
#include "run_groups.hpp"

namespace {

const char* kUsage =
    "usage: armada bench shortcut [--env A,B,..] [--planner rrt,cbs] [--limit K] [--time S]\n"
    "                             [--fcl-time S] [--plan-time S] [--method M] [--csv FILE]\n"
    "                             [--quick] [--mode certified,discrete] [--sweep-step M]\n"
    "                             [--resolution R] [--padding M]\n"
    "  Initial trajectories: each planner (on our checker) on the paper's instances of each\n"
    "  scene (default panda_two_rod, panda_four, panda_four_bins); each is shortcut with our\n"
    "  checker for --time (default 1 s) and with FCL for --fcl-time (default 60 s), same seed.\n"
    "  --limit K: the first K instances per scene. --quick: 2 instances, rrt, 0.2 s / 2 s.\n"
    "  --mode: motion checks, one pass per mode (default certified; --discrete = --mode\n"
    "  discrete): each mode plans its own initial trajectories; discrete rows are rrt/d, cbs/d.\n"
    "  Prints the time each backend needs to reach 50/90/100% of the improvement ours reaches\n"
    "  in --time, averaged over instances; --csv writes the curves.\n";

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// One shortcutting run: the makespan after each change.
struct Run {
  std::string scene, planner, backend, instance;
  std::string mode = "certified";
  double initial = 0;
  std::vector<std::pair<double, double>> curve;  // (seconds, makespan)

  double makespan_at(double t) const {
    double m = initial;
    for (const auto& [time, makespan] : curve) {
      if (time > t) break;
      m = makespan;
    }
    return m;
  }
};

double fraction_removed(const Run& r, double makespan) {
  return r.initial > 0 ? (r.initial - makespan) / r.initial : 0;
}

double mean_improvement_at(const std::vector<const Run*>& runs, double t) {
  double sum = 0;
  for (const Run* r : runs) sum += fraction_removed(*r, r->makespan_at(t));
  return runs.empty() ? 0 : sum / runs.size();
}

// Earliest time at which the improvement averaged over `runs` reaches `level`.
double time_to_reach(const std::vector<const Run*>& runs, double level) {
  struct Event {
    double time;
    std::size_t run;
    double fraction;
  };
  std::vector<Event> events;
  for (std::size_t i = 0; i < runs.size(); ++i)
    for (const auto& [time, makespan] : runs[i]->curve)
      events.push_back({time, i, fraction_removed(*runs[i], makespan)});
  std::stable_sort(events.begin(), events.end(),
                   [](const Event& a, const Event& b) { return a.time < b.time; });
  std::vector<double> current(runs.size(), 0.0);
  double sum = 0;
  const double target = level * runs.size() - 1e-12;
  if (sum >= target) return 0;
  for (const Event& e : events) {
    sum += e.fraction - current[e.run];
    current[e.run] = e.fraction;
    if (sum >= target) return e.time;
  }
  return kInfinity;
}

// 1 ms to `end`, ten points a decade, and `end` itself.
std::vector<double> log_times(double end) {
  std::vector<double> t;
  for (int i = 0;; ++i) {
    const double v = 1e-3 * std::pow(10.0, i / 10.0);
    if (v >= end * (1 - 1e-9)) break;
    t.push_back(v);
  }
  t.push_back(end);
  return t;
}

std::string seconds_text(double s) {
  if (!std::isfinite(s)) return "not reached";
  std::ostringstream o;
  o << std::fixed << std::setprecision(s < 0.01 ? 5 : 3) << s;
  return o.str();
}

}  // namespace

int main(int argc, char** argv) {
  armada::cli::Args args(
      argc, argv, "bench shortcut",
      armada::cli::with_motion_options({"--env", "--planner", "--limit", "--time", "--fcl-time",
                                        "--plan-time", "--method", "--csv", "--mode"}),
      armada::cli::with_motion_flags({"--quick"}));
  if (args.help()) {
    std::cout << kUsage;
    return 0;
  }
  const bool quick = args.has("--quick");
  const double ours_budget = armada::cli::seconds(args, "--time", quick ? "0.2" : "1");
  const double fcl_budget = armada::cli::seconds(args, "--fcl-time", quick ? "2" : "60");
  const double plan_budget = armada::cli::seconds(args, "--plan-time", "10");
  const long limit = args.integer("--limit", quick ? 2 : 1000000);
  const auto planners = armada::cli::split(args.get("--planner", quick ? "rrt" : "rrt,cbs"), ',');
  for (const auto& p : planners) armada::cli::make_planner(args, p);
  armada::ShortcutMethod method = armada::ShortcutMethod::kDts;
  if (!armada::parse_shortcut_method(args.get("--method", "dts"), method))
    args.fail("unknown method '" + args.get("--method") +
              "' (dts, composite, prioritized, path, rr)");

  if (args.has("--mode") && args.has("--discrete")) args.fail("--discrete is --mode discrete");
  const std::string default_mode = args.has("--discrete") ? "discrete" : "certified";
  const auto modes = armada::cli::split(args.get("--mode", default_mode), ',');
  for (const auto& m : modes)
    if (m != "certified" && m != "discrete")
      args.fail("unknown mode '" + m + "' (certified, discrete)");
  if (args.has("--resolution") && std::find(modes.begin(), modes.end(), "discrete") == modes.end())
    args.fail("--resolution applies to discrete motion checks");
  if (args.has("--sweep-step") && std::find(modes.begin(), modes.end(), "certified") == modes.end())
    args.fail("--sweep-step applies to certified motion checks");

  std::vector<Run> runs;
  std::vector<std::string> unplanned;
  std::vector<std::string> motion_modes;
  try {
    for (const auto& env :
         armada::cli::split(args.get("--env", "panda_two_rod,panda_four,panda_four_bins"), ',')) {
      armada::Scene scene = armada::load_scene(env);
      armada::cli::configure_padding(args, scene);
      armada::SimdChecker simd(scene);
      armada::FclChecker fcl(scene);
      fcl.set_rake_lanes(simd.lanes());  // both visit an edge's states in the same order
      armada::cli::configure_steps(args, simd);
      armada::cli::configure_steps(args, fcl);
      auto problems = armada::cli::paper_instances(scene, simd);
      if (static_cast<long>(problems.size()) > limit) problems.resize(limit);
      for (const auto& mode : modes)
      for (const auto& planner_name : planners) {
        simd.set_discrete(mode == "discrete");
        fcl.set_discrete(mode == "discrete");
        const std::string described = armada::cli::motion_mode(simd);
        if (std::find(motion_modes.begin(), motion_modes.end(), described) == motion_modes.end())
          motion_modes.push_back(described);
        auto planner = armada::cli::make_planner(args, planner_name);
        std::cerr << "bench shortcut: " << scene.name() << ", " << planner_name << ", " << mode
                  << ", " << problems.size() << " instances\n";
        for (std::size_t i = 0; i < problems.size(); ++i) {
          armada::PlanRequest request;
          request.start = problems[i].start;
          request.goal = problems[i].goal;
          request.time_budget = plan_budget;
          request.seed = i + 1;
          const armada::PlanOutcome plan = planner->plan(simd, request);
          if (plan.status != armada::PlanStatus::kSuccess) {
            unplanned.push_back(scene.name() + " " + planner_name + " " + mode + " " +
                                problems[i].name + " (" + armada::plan_status_name(plan.status) +
                                ")");
            continue;
          }
          for (const char* backend : {"simd", "fcl"}) {
            const bool ours = backend == std::string("simd");
            armada::ShortcutOptions options;
            options.method = method;
            options.seed = i + 1;  // the same seed for both backends
            options.time_budget = ours ? ours_budget : fcl_budget;
            armada::CollisionChecker& checker =
                ours ? static_cast<armada::CollisionChecker&>(simd) : fcl;
            const auto result = armada::shortcut_trajectory(checker, plan.trajectory, options);
            if (result.status != armada::ShortcutStatus::kSuccess)
              throw armada::Error(scene.name() + " " + problems[i].name, backend, result.message);
            Run run{scene.name(),
                    planner_name,
                    backend,
                    problems[i].name,
                    mode,
                    plan.trajectory.makespan(),
                    {}};
            for (const auto& p : result.log) run.curve.emplace_back(p.time, p.makespan);
            runs.push_back(std::move(run));
          }
        }
      }
    }
  } catch (const armada::Error& e) {
    args.fail(e.what());
  }

  auto groups = armada::cli::group_runs(runs);
  auto& by = groups.by;
  const auto& order = groups.order;
  std::cout << "\nShortcutting (method " << armada::shortcut_method_name(method) << "), ours "
            << ours_budget << " s, FCL " << fcl_budget
            << " s, same initial trajectories and seeds; motion checks: ";
  for (std::size_t m = 0; m < motion_modes.size(); ++m)
    std::cout << (m ? "; " : "") << motion_modes[m];
  std::cout << (modes.size() > 1 ? " (rows /d)" : "") << "\n"
            << armada::cli::build_flags() << "\n"
            << "Improvement = fraction of the initial makespan removed, averaged over instances.\n"
            << std::left << std::setw(17) << "scene" << std::setw(8) << "planner" << std::right
            << std::setw(4) << "n" << std::setw(12) << "ours@0.1s" << std::setw(12) << "ours@end"
            << std::setw(12) << "fcl@end" << std::setw(10) << "0.1s/end"
            << "\n";
  for (const auto& key : order) {
    const auto& ours = by[key]["simd"];
    const auto& fcl = by[key]["fcl"];
    const double ours_end = mean_improvement_at(ours, ours_budget);
    const double ours_early = mean_improvement_at(ours, 0.1);
    std::cout << std::left << std::setw(17) << key.first << std::setw(8) << key.second << std::right
              << std::setw(4) << ours.size() << std::fixed << std::setprecision(1) << std::setw(11)
              << 100 * ours_early << "%" << std::setw(11) << 100 * ours_end << "%" << std::setw(11)
              << 100 * mean_improvement_at(fcl, fcl_budget) << "%" << std::setw(9)
              << (ours_end > 0 ? 100 * ours_early / ours_end : 0) << "%\n";
  }
  std::cout << "\nTime to reach a share of the improvement ours reaches in " << ours_budget
            << " s\n"
            << std::left << std::setw(17) << "scene" << std::setw(8) << "planner" << std::right
            << std::setw(7) << "share" << std::setw(13) << "ours_s" << std::setw(13) << "fcl_s"
            << std::setw(11) << "fcl/ours"
            << "\n";
  for (const auto& key : order) {
    const auto& ours = by[key]["simd"];
    const auto& fcl = by[key]["fcl"];
    const double goal = mean_improvement_at(ours, ours_budget);
    for (double share : {0.5, 0.9, 1.0}) {
      std::cout << std::left << std::setw(17) << key.first << std::setw(8) << key.second
                << std::right << std::setw(6) << static_cast<int>(share * 100) << "%";
      if (!(goal > 0)) {
        std::cout << std::setw(13) << "no gain"
                  << "\n";
        continue;
      }
      const double t_ours = time_to_reach(ours, share * goal);
      const double t_fcl = time_to_reach(fcl, share * goal);
      std::cout << std::setw(13) << seconds_text(t_ours) << std::setw(13) << seconds_text(t_fcl);
      if (std::isfinite(t_fcl) && t_ours > 0)
        std::cout << std::setw(10) << std::fixed << std::setprecision(1) << t_fcl / t_ours << "x";
      else if (!std::isfinite(t_fcl))
        std::cout << std::setw(11)
                  << ">" + std::to_string(static_cast<int>(fcl_budget / t_ours)) + "x";
      std::cout << "\n";
    }
  }
  // The target's form: how much sooner ours reaches what FCL reaches in one second.
  const double fcl_mark = std::min(1.0, fcl_budget);
  std::cout << "\nTime ours needs to reach FCL's improvement at " << fcl_mark << " s\n"
            << std::left << std::setw(17) << "scene" << std::setw(8) << "planner" << std::right
            << std::setw(12) << "fcl_gain" << std::setw(13) << "ours_s" << std::setw(11) << "sooner"
            << "\n";
  for (const auto& key : order) {
    const double gain = mean_improvement_at(by[key]["fcl"], fcl_mark);
    std::cout << std::left << std::setw(17) << key.first << std::setw(8) << key.second << std::right
              << std::fixed << std::setprecision(1) << std::setw(11) << 100 * gain << "%";
    const double t = time_to_reach(by[key]["simd"], gain);
    if (!(gain > 0))
      std::cout << std::setw(13) << "no gain";
    else if (!std::isfinite(t))
      std::cout << std::setw(13) << "not reached";
    else
      std::cout << std::setw(13) << seconds_text(t) << std::setw(10) << std::setprecision(1)
                << (t > 0 ? fcl_mark / t : kInfinity) << "x";
    std::cout << "\n";
  }
  for (const auto& u : unplanned) std::cout << "  not planned: " << u << "\n";

  if (args.has("--csv")) {
    std::ofstream csv(args.get("--csv"));
    if (!csv) args.fail(args.get("--csv") + ": cannot write");
    csv << "scene,planner,backend,mode,instance,time_s,makespan_s,initial_makespan_s\n";
    for (const auto& r : runs)
      for (double t : log_times(r.backend == "simd" ? ours_budget : fcl_budget))
        csv << r.scene << "," << r.planner << "," << r.backend << "," << r.mode << "," << r.instance
            << "," << t << "," << r.makespan_at(t) << "," << r.initial << "\n";
  }
  return 0;
}
