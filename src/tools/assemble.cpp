// armada assemble: a task file planned end to end (assignment, then every step in its mode, one
// arm at a time), with the paper's Table III stages timed.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "armada/common/error.hpp"
#include "armada/scene/scene_loader.hpp"
#include "armada/task/assembly_plan.hpp"
#include "armada/tpg/modal_tpg.hpp"
#include "backends.hpp"
#include "cli.hpp"

namespace {

const char* kUsage =
    "usage: armada assemble --task NAME|FILE [--backend simd|fcl] [--seed N] [--motion-time S]\n"
    "                       [--shortcut S] [--out DIR]\n"
    "  Assigns every step of the task to an arm (config/tasks/NAME.yaml), then plans each step\n"
    "  in dependency order with that arm alone (the others at home), in its mode: pick (attach),\n"
    "  carry, place (detach). Prints per step the arm and its duration, then the stage times\n"
    "  (task assignment, motion planning, total) and the synchronous makespan.\n"
    "  --motion-time: RRT-Connect seconds per free motion (default 5); --shortcut: DTS seconds\n"
    "  per free motion (default 0.1). --out DIR writes synchronous.csv (the trajectory) and\n"
    "  steps.csv (step, part, robot, activity, first and last row in the trajectory).\n";

}  // namespace

int main(int argc, char** argv) {
  armada::cli::Args args(argc, argv, "assemble",
                         {"--task", "--backend", "--seed", "--motion-time", "--shortcut", "--out"},
                         {});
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
    auto checker = armada::cli::make_checker(args, args.get("--backend", "simd"), std::move(scene));

    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<int> assignment = armada::assign_steps(*checker, task);
    const double assignment_time =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const armada::AssemblyPlan plan = armada::plan_assembly(*checker, task, assignment, options);
    armada::ModalBuildStats tpg_stats;
    const armada::ModalTpg tpg = armada::build_modal_tpg(*checker, task, plan, &tpg_stats);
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
              << "tpg_construction_s: " << tpg_stats.build_seconds << "\n"
              << "total_s: " << assignment_time + plan.planning_time + tpg_stats.build_seconds
              << "\n"
              << "tpg_checks: " << tpg_stats.checks << " (" << tpg_stats.colliding
              << " colliding)\n"
              << "tpg_edges: " << tpg_stats.edges_after << " (robot " << tpg_stats.robot_edges
              << ", task " << tpg_stats.task_edges << " before reduction)\n"
              << std::setprecision(2) << "synchronous_makespan_s: "
              << plan.synchronous.makespan() << "\n"
              << "tpg_makespan_s: " << tpg_stats.makespan << "\n";
    if (args.has("--out")) {
      const std::string dir = args.get("--out");
      std::ofstream traj(dir + "/synchronous.csv");
      if (!traj) args.fail(dir + "/synchronous.csv: cannot write");
      traj << armada::trajectory_csv(s, plan.synchronous);
    }
  } catch (const armada::Error& e) {
    args.fail(e.what());
  }
  return 0;
}
