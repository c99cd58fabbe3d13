// armada bench execution: TPG execution against the naive clock replay, on the same plans,
// delay models and seeds, in simulated time with the full collision check on every tick.
#include <algorithm>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "armada/common/error.hpp"
#include "armada/execution/simulation.hpp"
#include "armada/scene/scene_loader.hpp"
#include "armada/tpg/build.hpp"
#include "backends.hpp"
#include "paper_instances.hpp"

namespace {

const char* kUsage =
    "usage: armada bench execution [--env A,B,..] [--planner rrt,cbs] [--limit K] [--seeds N]\n"
    "                              [--delays mild,heavy] [--csv FILE]\n"
    "  Plans (each planner, our checker, 30 s budget) K of the paper's instances per scene\n"
    "  (default 2; scenes default to every shipped one with more than one arm), DTS-shortcuts\n"
    "  them 1 s and builds their TPGs (transit). Each graph then runs N times (default 100\n"
    "  seeds) under each delay model (default mild,heavy; see armada execute --help), once by\n"
    "  the executor and once as the naive clock replay, with the same seed. Prints, per scene,\n"
    "  planner and delays: runs with any contact, contact ticks, deadlocks and time-outs,\n"
    "  executed / planned makespan, waits, and the executor's and monitor's time per tick.\n";

struct Run {
  std::string scene, planner, instance, delays, mode;
  std::uint64_t seed = 0;
  std::string status;
  std::size_t ticks = 0, contact_ticks = 0;
  double planned = 0, executed = 0, wait = 0, per_tick_us = 0;
};

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / v.size();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace armada;
  cli::Args args(argc, argv, "bench execution",
                 {"--env", "--planner", "--limit", "--seeds", "--delays", "--csv"}, {});
  if (args.help()) {
    std::cout << kUsage;
    return 0;
  }
  const long limit = args.integer("--limit", 2);
  const long seeds = args.integer("--seeds", 100);
  if (seeds > 100000) args.fail("--seeds must be at most 100000");
  const auto planners = cli::split(args.get("--planner", "rrt,cbs"), ',');
  for (const auto& p : planners) cli::make_planner(args, p);
  std::vector<std::pair<std::string, DelayModel>> delay_models;
  std::vector<Run> runs;
  try {
    for (const auto& d : cli::split(args.get("--delays", "mild,heavy"), ','))
      delay_models.push_back({d, parse_delay_model(d)});
    for (const auto& env :
         cli::split(args.get("--env", "panda_two,panda_two_rod,panda_four,panda_four_bins"), ',')) {
      const Scene scene = load_scene(env);
      SimdChecker simd(scene);
      const auto all = cli::paper_instances(scene, simd);
      const std::vector<cli::Problem> problems = cli::spread_instances(all, limit);
      for (const auto& planner_name : planners) {
        const auto planner = cli::make_planner(args, planner_name);
        for (std::size_t i = 0; i < problems.size(); ++i) {
          Trajectory t;
          if (!cli::plan_and_shortcut(*planner, simd, problems[i], i + 1,
                                      "bench execution: " + env + " " + planner_name, t))
            continue;
          const TpgBuildOutcome b = build_tpg({&simd}, t, TpgBuildOptions{});
          if (b.status != TpgBuildStatus::kSuccess) {
            std::cerr << "bench execution: " << env << " " << planner_name << " "
                      << problems[i].name << ": no TPG (" << b.message << ")\n";
            continue;
          }
          std::cerr << "bench execution: " << env << " " << planner_name << " "
                    << problems[i].name << " (" << b.graph.total_nodes() << " nodes, "
                    << b.graph.edges.size() << " edges)\n";
          for (const auto& [delay_name, delays] : delay_models)
            for (long s = 1; s <= seeds; ++s)
              for (const bool naive : {false, true}) {
                SimulationOptions o;
                o.log = false;
                const ExecutionResult e =
                    naive ? simulate_naive_execution(simd, b.graph, delays, s, o)
                          : simulate_tpg_execution(simd, b.graph, delays, s, o);
                Run r;
                r.scene = env;
                r.planner = planner_name;
                r.instance = problems[i].name;
                r.delays = delay_name;
                r.mode = naive ? "naive" : "tpg";
                r.seed = s;
                r.status = execution_status_name(e.status);
                r.ticks = e.ticks;
                r.contact_ticks = e.contact_ticks;
                r.planned = e.planned_makespan;
                r.executed = e.executed_makespan;
                r.wait = mean(e.wait_time);
                r.per_tick_us = 1e6 * e.compute_seconds / std::max<std::size_t>(1, e.ticks);
                runs.push_back(r);
              }
        }
      }
    }
  } catch (const Error& e) {
    args.fail(e.what());
  }

  std::cout << "\nExecution in simulated time (tick 0.01 s, full check every tick), " << seeds
            << " seeds per graph\n"
            << cli::build_flags() << "\n"
            << std::left << std::setw(16) << "scene" << std::setw(5) << "plan" << std::setw(7)
            << "delays" << std::setw(6) << "mode" << std::right << std::setw(6) << "runs"
            << std::setw(9) << "contact" << std::setw(10) << "c_ticks" << std::setw(7) << "dead"
            << std::setw(11) << "planned_s" << std::setw(11) << "executed_s" << std::setw(8)
            << "ratio" << std::setw(8) << "wait_s" << std::setw(9) << "us/tick" << "\n";
  std::vector<std::tuple<std::string, std::string, std::string, std::string>> keys;
  for (const Run& r : runs) {
    const auto k = std::make_tuple(r.scene, r.planner, r.delays, r.mode);
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  }
  std::size_t tpg_contacts = 0, tpg_dead = 0;
  for (const auto& k : keys) {
    int n = 0, contact = 0, dead = 0;
    std::size_t cticks = 0;
    std::vector<double> planned, executed, ratio, wait, us;
    for (const Run& r : runs) {
      if (std::make_tuple(r.scene, r.planner, r.delays, r.mode) != k) continue;
      ++n;
      contact += r.contact_ticks > 0;
      cticks += r.contact_ticks;
      dead += r.status == "deadlocked" || r.status == "timed_out";
      planned.push_back(r.planned);
      if (r.status == "success") {
        executed.push_back(r.executed);
        ratio.push_back(r.executed / r.planned);
      }
      wait.push_back(r.wait);
      us.push_back(r.per_tick_us);
    }
    if (std::get<3>(k) == "tpg") tpg_contacts += contact, tpg_dead += dead;
    std::cout << std::left << std::setw(16) << std::get<0>(k) << std::setw(5) << std::get<1>(k)
              << std::setw(7) << std::get<2>(k) << std::setw(6) << std::get<3>(k) << std::right
              << std::setw(6) << n << std::setw(9) << contact << std::setw(10) << cticks
              << std::setw(7) << dead << std::fixed << std::setprecision(2) << std::setw(11)
              << mean(planned) << std::setw(11) << mean(executed) << std::setw(8) << mean(ratio)
              << std::setw(8) << mean(wait) << std::setprecision(1) << std::setw(9) << mean(us)
              << "\n";
  }
  std::cout << "\nTPG runs with a contact: " << tpg_contacts << ", deadlocked or timed out: "
            << tpg_dead << "\n";
  if (args.has("--csv")) {
    std::ofstream csv(args.get("--csv"));
    if (!csv) args.fail(args.get("--csv") + ": cannot write");
    csv << "scene,planner,instance,delays,mode,seed,status,ticks,contact_ticks,planned_s,"
           "executed_s,mean_wait_s,us_per_tick\n";
    for (const Run& r : runs)
      csv << r.scene << "," << r.planner << "," << r.instance << "," << r.delays << ","
          << r.mode << "," << r.seed << "," << r.status << "," << r.ticks << ","
          << r.contact_ticks << "," << r.planned << "," << r.executed << "," << r.wait << ","
          << r.per_tick_us << "\n";
  }
  return tpg_contacts == 0 && tpg_dead == 0 ? 0 : 1;
}
