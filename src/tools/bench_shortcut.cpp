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
    "  Prints, per instance, the time each backend needs to reach FCL's improvement at 1 s and\n"
    "  50% and 90% of it (exact times of the accepted changes), FCL's time / ours, and the\n"
    "  medians; --csv FILE writes the curves (10 us to the budget) and FILE_instances.csv the\n"
    "  per-instance times.\n";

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

// Earliest time at which `run` has removed `level` of its initial makespan: the time of an
// accepted change, exact rather than read off a sampled curve.
double time_to_reach(const Run& run, double level) {
  if (level <= 1e-12) return 0;
  for (const auto& [time, makespan] : run.curve)
    if (fraction_removed(run, makespan) >= level - 1e-12) return time;
  return kInfinity;
}

constexpr double kShares[] = {0.5, 0.9, 1.0};
constexpr int kShareCount = 3;

// One instance: FCL's improvement at the mark, and for each share of it the time each backend
// first reaches it (infinite: not within its budget).
struct InstanceRatios {
  std::string scene, planner, instance;
  double fcl_gain = 0;
  double fcl_time[kShareCount] = {}, ours_time[kShareCount] = {};
  // FCL's time / ours; when ours never got there, FCL's time / our budget, an upper bound.
  double ratio(int k, double ours_budget) const {
    return fcl_time[k] / (std::isfinite(ours_time[k]) ? ours_time[k] : ours_budget);
  }
};

std::vector<InstanceRatios> instance_ratios(armada::cli::RunGroups<Run>& groups, double fcl_mark,
                                            double ours_budget) {
  std::vector<InstanceRatios> out;
  for (const auto& key : groups.order) {
    const auto& ours = groups.by[key]["simd"];
    const auto& fcl = groups.by[key]["fcl"];
    for (std::size_t i = 0; i < ours.size() && i < fcl.size(); ++i) {
      InstanceRatios r;
      r.scene = key.first;
      r.planner = key.second;
      r.instance = ours[i]->instance;
      r.fcl_gain = fraction_removed(*fcl[i], fcl[i]->makespan_at(fcl_mark));
      for (int k = 0; k < kShareCount; ++k) {
        r.fcl_time[k] = r.fcl_gain > 0 ? time_to_reach(*fcl[i], kShares[k] * r.fcl_gain) : 0;
        r.ours_time[k] = r.fcl_gain > 0 ? time_to_reach(*ours[i], kShares[k] * r.fcl_gain) : 0;
        if (r.ours_time[k] > ours_budget) r.ours_time[k] = kInfinity;
      }
      out.push_back(r);
    }
  }
  return out;
}

std::string ms_text(double s) {
  if (!std::isfinite(s)) return "-";
  std::ostringstream o;
  const double ms = 1e3 * s;
  o << std::fixed << std::setprecision(ms < 0.1 ? 4 : ms < 10 ? 3 : 1) << ms;
  return o.str();
}

std::string ratio_text(const InstanceRatios& r, int k, double ours_budget) {
  std::ostringstream o;
  const double x = r.ratio(k, ours_budget);
  o << (std::isfinite(r.ours_time[k]) ? "" : "<") << std::fixed << std::setprecision(x < 10 ? 2 : 0)
    << x << "x";
  return o.str();
}

void print_instance_ratios(std::ostream& out, const std::vector<InstanceRatios>& rows,
                           double fcl_mark, double ours_budget) {
  out << "\nPer instance: the time each backend first reaches FCL's improvement at " << fcl_mark
      << " s (100%) and 50% / 90% of it, in ms; ratio = FCL's time / ours\n"
      << "(\"<\": ours did not get there in its budget; the ratio uses the budget)\n"
      << std::left << std::setw(17) << "scene" << std::setw(8) << "planner" << std::setw(26)
      << "instance" << std::right << std::setw(8) << "gain";
  for (int k = 0; k < kShareCount; ++k) {
    const std::string pct = std::to_string(static_cast<int>(100 * kShares[k])) + "%";
    out << std::setw(11) << "fcl" + pct << std::setw(11) << "ours" + pct << std::setw(9) << "ratio";
  }
  out << "\n";
  std::size_t g = 0;
  while (g < rows.size()) {
    std::size_t end = g;
    std::vector<double> ratios[kShareCount];
    for (; end < rows.size() && rows[end].scene == rows[g].scene &&
           rows[end].planner == rows[g].planner;
         ++end) {
      const InstanceRatios& r = rows[end];
      out << std::left << std::setw(17) << r.scene << std::setw(8) << r.planner << std::setw(26)
          << r.instance << std::right << std::fixed << std::setprecision(1) << std::setw(7)
          << 100 * r.fcl_gain << "%";
      if (!(r.fcl_gain > 0)) {
        out << "  no gain\n";
        continue;
      }
      for (int k = 0; k < kShareCount; ++k) {
        out << std::setw(11) << ms_text(r.fcl_time[k]) << std::setw(11) << ms_text(r.ours_time[k])
            << std::setw(9) << ratio_text(r, k, ours_budget);
        ratios[k].push_back(r.ratio(k, ours_budget));
      }
      out << "\n";
    }
    out << std::left << std::setw(17) << rows[g].scene << std::setw(8) << rows[g].planner
        << std::setw(26) << "median (" + std::to_string(ratios[0].size()) + " with gain)"
        << std::right << std::setw(8) << "";
    for (int k = 0; k < kShareCount; ++k) {
      if (ratios[k].empty()) {
        out << std::setw(31) << "-";
        continue;
      }
      std::ostringstream x;
      const double m = armada::cli::median(ratios[k]);
      x << std::fixed << std::setprecision(m < 10 ? 2 : 0) << m << "x";
      out << std::setw(22) << "" << std::setw(9) << x.str();
    }
    out << "\n";
    g = end;
  }
}

void write_instance_ratios(std::ostream& csv, const std::vector<InstanceRatios>& rows) {
  csv << "scene,planner,instance,fcl_gain,share,fcl_time_s,ours_time_s\n" << std::setprecision(9);
  for (const auto& r : rows)
    for (int k = 0; k < kShareCount; ++k)
      csv << r.scene << "," << r.planner << "," << r.instance << "," << r.fcl_gain << ","
          << kShares[k] << "," << r.fcl_time[k] << "," << r.ours_time[k]
          << "\n";  // "inf": not reached
}

// 10 us to `end`, ten points a decade, and `end` itself: ours often reaches most of its gain
// within the first millisecond.
std::vector<double> log_times(double end) {
  std::vector<double> t;
  for (int i = 0;; ++i) {
    const double v = 1e-5 * std::pow(10.0, i / 10.0);
    if (v >= end * (1 - 1e-9)) break;
    t.push_back(v);
  }
  t.push_back(end);
  return t;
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
  // Per instance, the two times to reach the same improvement: FCL's at fcl_mark, and 50% and
  // 90% of it. Both come from the logs of accepted changes, so neither is rounded to a grid.
  const double fcl_mark = std::min(1.0, fcl_budget);
  const std::vector<InstanceRatios> per_instance = instance_ratios(groups, fcl_mark, ours_budget);
  print_instance_ratios(std::cout, per_instance, fcl_mark, ours_budget);
  for (const auto& u : unplanned) std::cout << "  not planned: " << u << "\n";

  if (args.has("--csv")) {
    std::ofstream csv(args.get("--csv"));
    if (!csv) args.fail(args.get("--csv") + ": cannot write");
    csv << "scene,planner,backend,mode,instance,time_s,makespan_s,initial_makespan_s\n";
    for (const auto& r : runs)
      for (double t : log_times(r.backend == "simd" ? ours_budget : fcl_budget))
        csv << r.scene << "," << r.planner << "," << r.backend << "," << r.mode << "," << r.instance
            << "," << t << "," << r.makespan_at(t) << "," << r.initial << "\n";
    std::string ratios_path = args.get("--csv");
    if (ratios_path.size() > 4 && ratios_path.compare(ratios_path.size() - 4, 4, ".csv") == 0)
      ratios_path.resize(ratios_path.size() - 4);
    ratios_path += "_instances.csv";
    std::ofstream ratios(ratios_path);
    if (!ratios) args.fail(ratios_path + ": cannot write");
    write_instance_ratios(ratios, per_instance);
  }
  return 0;
}
