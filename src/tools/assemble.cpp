// armada assemble: a task file planned end to end (assignment, then every step in its mode, one
// arm at a time), with the paper's Table III stages timed.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "armada/common/error.hpp"
#include "armada/execution/modal_execution.hpp"
#include "armada/scene/scene_loader.hpp"
#include "armada/task/assembly_plan.hpp"
#include "armada/tpg/modal_shortcut.hpp"
#include "armada/tpg/modal_tpg.hpp"
#include "armada/tpg/modal_tpg_file.hpp"
#include "backends.hpp"
#include "cli.hpp"
#include "tpg_common.hpp"

namespace {

const char* kUsage =
    "usage: armada assemble --task NAME|FILE [--backend simd|fcl] [--seed N] [--motion-time S]\n"
    "                       [--shortcut S] [--tpg-shortcut S] [--threads N] [--out DIR]\n"
    "                       [--execute [--delays M] [--exec-seed N]]\n"
    "  Assigns every step of the task to an arm (config/tasks/NAME.yaml), then plans each step\n"
    "  in dependency order with that arm alone (the others at home), in its mode: pick (attach),\n"
    "  carry, place (detach). Prints per step the arm and its duration, then the stage times\n"
    "  (task assignment, motion planning, multi-modal TPG construction, TPG shortcutting) and\n"
    "  the makespans: one arm at a time, the TPG's, and after shortcutting.\n"
    "  --motion-time: RRT-Connect seconds per free motion (default 5); --shortcut: DTS seconds\n"
    "  per free motion (default 0.1); --tpg-shortcut: seconds of TPG shortcutting (default 1,\n"
    "  0: none; seed --seed); --threads: TPG construction threads (default 1 for simd, all\n"
    "  cores for fcl). --out DIR writes tpg.json (the multi-modal TPG: armada-tpg-1 with\n"
    "  its modes, for armada execute), synchronous.csv (the one-arm-at-a-time trajectory) and\n"
    "  steps.csv (step, part, robot, activity, first and last row in that trajectory).\n"
    "  --execute: then runs the multi-modal TPG on simulated controllers under --delays\n"
    "  (none, mild, heavy or a spec as for armada execute; default mild), seed --exec-seed,\n"
    "  the safety monitor checking every tick with the parts where they are; prints the\n"
    "  executed makespan, contacts and how far each part ended from its target; exit 1 on a\n"
    "  contact or a part more than 2 mm off.\n";

}  // namespace

int main(int argc, char** argv) {
  armada::cli::Args args(argc, argv, "assemble",
                         {"--task", "--backend", "--seed", "--motion-time", "--shortcut",
                          "--tpg-shortcut", "--threads", "--out", "--delays", "--exec-seed"},
                         {"--execute"});
  if (args.help()) {
    std::cout << kUsage;
    return 0;
  }
  try {
    const std::string task_arg = args.require("--task");
    armada::Scene scene = armada::load_scene(armada::task_scene(task_arg));
    const armada::Task task = armada::load_task(task_arg, scene);
    armada::AssemblyOptions options;
    options.seed = static_cast<std::uint64_t>(args.integer("--seed", 1));
    options.motion_time = armada::cli::seconds(args, "--motion-time", "5");
    if (args.has("--shortcut"))
      options.shortcut_time = armada::cli::seconds(args, "--shortcut", "");
    const double tpg_shortcut_time = armada::cli::seconds(args, "--tpg-shortcut", "1", true);
    const std::string out_dir = args.get("--out", "");
    if (!out_dir.empty() && !std::filesystem::is_directory(out_dir))
      args.fail("--out: '" + out_dir + "' is not a directory");
    const std::string backend = args.get("--backend", "simd");
    const int threads = armada::cli::tpg_threads(args, backend);
    // One checker per TPG construction thread; the first does everything else.
    const auto checkers = armada::cli::make_checkers(args, backend, scene, threads);
    armada::CollisionChecker* checker = checkers.front().get();

    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<int> assignment = armada::assign_steps(*checker, task);
    const double assignment_time =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const armada::AssemblyPlan plan = armada::plan_assembly(*checker, task, assignment, options);
    armada::ModalBuildStats tpg_stats;
    std::vector<armada::CollisionChecker*> builders;
    for (const auto& c : checkers) builders.push_back(c.get());
    armada::ModalTpg tpg = armada::build_modal_tpg(builders, task, plan, &tpg_stats);
    armada::TpgShortcutOptions shortcut_options;
    shortcut_options.time_budget = tpg_shortcut_time;
    shortcut_options.seed = options.seed;
    shortcut_options.max_velocity = plan.max_velocity;
    armada::TpgShortcutStats shortcut;
    shortcut.makespan_before = shortcut.makespan_after = tpg_stats.makespan;
    if (tpg_shortcut_time > 0)
      shortcut = armada::shortcut_modal_tpg(*checker, tpg, shortcut_options);
    const armada::Scene& s = checker->scene();

    std::cout << "task: " << task.name << " (" << task.parts.size() << " parts, "
              << task.steps.size() << " steps, scene " << s.name() << ", "
              << checker->backend_name() << ")\n";
    std::cout << std::fixed << std::setprecision(2);
    for (const auto& sp : plan.steps)
      std::cout << "step " << sp.step << ": " << task.parts[sp.part].name << " by "
                << s.robots()[sp.robot].name << ", " << sp.duration << " s\n";
    std::cout << std::setprecision(3) << "task_assignment_s: " << assignment_time << "\n"
              << "motion_planning_s: " << plan.planning_time << "\n"
              << "single_arm_shortcut_s: " << plan.shortcut_time << " (of motion planning)\n"
              << "tpg_construction_s: " << tpg_stats.build_seconds << " (" << threads
              << (threads == 1 ? " thread" : " threads") << ")\n"
              << "total_s: " << assignment_time + plan.planning_time + tpg_stats.build_seconds
              << "\n"
              << "tpg_shortcut_s: " << shortcut.seconds << " (" << shortcut.accepted << " of "
              << shortcut.attempts << " attempts accepted)\n"
              << "end_to_end_s: "
              << assignment_time + plan.planning_time + tpg_stats.build_seconds + shortcut.seconds
              << "\n"
              << "tpg_checks: " << tpg_stats.checks << " (" << tpg_stats.colliding
              << " colliding)\n"
              << "tpg_edges: " << tpg_stats.edges_after << " (robot " << tpg_stats.robot_edges
              << ", task " << tpg_stats.task_edges << " before reduction)\n"
              << std::setprecision(2) << "synchronous_makespan_s: " << plan.synchronous.makespan()
              << "\n"
              << "tpg_makespan_s: " << tpg_stats.makespan << "\n"
              << "final_makespan_s: " << shortcut.makespan_after << " (" << std::setprecision(1)
              << 100.0 * (1.0 - shortcut.makespan_after / plan.synchronous.makespan())
              << "% below one arm at a time)\n";
    if (!out_dir.empty()) {
      const std::string& dir = out_dir;
      std::ofstream graph(dir + "/tpg.json");
      if (!graph) args.fail(dir + "/tpg.json: cannot write");
      graph << armada::modal_tpg_json(s, s.name(), tpg,
                                      {{"assignment_s", assignment_time},
                                       {"planning_s", plan.planning_time},
                                       {"tpg_build_s", tpg_stats.build_seconds},
                                       {"tpg_shortcut_s", shortcut.seconds},
                                       {"synchronous_makespan_s", plan.synchronous.makespan()},
                                       {"tpg_makespan_s", tpg_stats.makespan}});
      std::ofstream traj(dir + "/synchronous.csv");
      if (!traj) args.fail(dir + "/synchronous.csv: cannot write");
      traj << armada::trajectory_csv(s, plan.synchronous);
      std::ofstream steps(dir + "/steps.csv");
      if (!steps) args.fail(dir + "/steps.csv: cannot write");
      steps << "step,part,robot,activity,first_row,last_row\n";
      std::size_t row = 0;  // the synchronous trajectory's rows, walked as plan_assembly laid them
      for (const auto& sp : plan.steps)
        for (const auto& a : sp.activities) {
          const std::size_t last = a.path.empty() ? row : row + a.path.size() - 1;
          steps << sp.step << "," << task.parts[sp.part].name << "," << s.robots()[sp.robot].name
                << "," << armada::activity_name(a.kind) << "," << row << "," << last << "\n";
          row = last;
        }
    }
    if (args.has("--execute")) {
      const armada::DelayModel delays = armada::parse_delay_model(args.get("--delays", "mild"));
      armada::SimulationOptions sim;
      sim.log = false;
      sim.stop_on_contact = true;
      const auto seed = static_cast<std::uint64_t>(args.integer("--exec-seed", 1));
      const armada::ModalExecutionResult r =
          armada::simulate_modal_execution(*checker, tpg, delays, seed, sim);
      std::vector<int> last(task.parts.size(), -1);
      for (std::size_t k = 0; k < task.steps.size(); ++k)
        last[task.steps[k].part] = static_cast<int>(k);
      double worst = 0;
      for (std::size_t p = 0; p < task.parts.size(); ++p)
        worst = std::max(
            worst,
            (r.final_poses[p].translation() - task.steps[last[p]].target.translation()).norm());
      std::cout << "execution: "
                << (r.run.status == armada::ExecutionStatus::kSucceeded ? "done" : r.run.message)
                << "\n"
                << std::setprecision(2) << "executed_makespan_s: " << r.run.executed_makespan
                << "\n"
                << "contact_ticks: " << r.run.contact_ticks << "\n"
                << std::setprecision(2) << "parts_off_target_max_mm: " << worst * 1e3 << "\n";
      if (r.run.status != armada::ExecutionStatus::kSucceeded || r.run.contact_ticks > 0 ||
          worst > 2e-3)
        return 1;
    }
  } catch (const armada::Error& e) {
    args.fail(e.what());
  }
  return 0;
}
