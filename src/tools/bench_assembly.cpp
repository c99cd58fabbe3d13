// armada bench assembly: the paper's Table III on our shipped tasks, our checker against the
// FCL baseline in one run: task assignment, motion planning, TPG construction, total, and the
// makespans (one arm at a time, and the multi-modal TPG's).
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
    "usage: armada bench assembly [--task A,B,..] [--seed N] [--csv FILE]\n"
    "  For each task (default cliff, fish, vessel, chair: config/tasks/), the whole pipeline\n"
    "  with our checker and with FCL, the same algorithm and seeds on both, certified motion\n"
    "  checks: task assignment, motion planning (every step in its mode, RRT-Connect 5 s and DTS\n"
    "  0.1 s per free motion), multi-modal TPG construction (one thread); both checkers warmed up\n"
    "  on the scene first. Prints seconds per\n"
    "  stage for both and FCL / ours, and the makespans; --csv writes one row per task and\n"
    "  backend.\n";

struct Row {
  std::string task, backend;
  std::size_t parts = 0, steps = 0;
  double assignment = 0, planning = 0, tpg = 0, total = 0;
  double synchronous = 0, makespan = 0;
  int motions = 0;
  std::uint64_t checks = 0;
  std::size_t edges = 0;
};

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

Row run(const armada::cli::Args& args, const std::string& task_name, const std::string& backend,
        std::uint64_t seed) {
  armada::Scene scene = armada::load_scene(armada::task_scene(task_name));
  const armada::Task task = armada::load_task(task_name, scene);
  auto checker = armada::cli::make_checker(args, backend, std::move(scene));
  // Both checkers warmed up on the scene before the clock starts (ours builds its caches on
  // first use, FCL's at construction).
  checker->valid(task.home.data());
  Row row;
  row.task = task.name;
  row.backend = backend;
  row.parts = task.parts.size();
  row.steps = task.steps.size();
  auto t = std::chrono::steady_clock::now();
  const auto assignment = armada::assign_steps(*checker, task);
  row.assignment = seconds_since(t);
  armada::AssemblyOptions options;
  options.seed = seed;
  t = std::chrono::steady_clock::now();
  const armada::AssemblyPlan plan = armada::plan_assembly(*checker, task, assignment, options);
  row.planning = seconds_since(t);
  armada::ModalBuildStats stats;
  t = std::chrono::steady_clock::now();
  armada::build_modal_tpg(*checker, task, plan, &stats);
  row.tpg = seconds_since(t);
  row.total = row.assignment + row.planning + row.tpg;
  row.synchronous = plan.synchronous.makespan();
  row.makespan = stats.makespan;
  row.motions = plan.motions;
  row.checks = stats.checks;
  row.edges = stats.edges_after;
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  armada::cli::Args args(argc, argv, "bench assembly", {"--task", "--seed", "--csv"}, {});
  if (args.help()) {
    std::cout << kUsage;
    return 0;
  }
  std::vector<Row> rows;
  try {
    const auto tasks = armada::cli::split(args.get("--task", "cliff,fish,vessel,chair"), ',');
    const auto seed = static_cast<std::uint64_t>(args.integer("--seed", 1));
    std::cout << "armada bench assembly: ours (SIMD) and FCL, the same algorithm and seeds; "
                 "certified motion checks; one thread\n";
    std::cout << std::left << std::setw(8) << "task" << std::right << std::setw(6) << "parts"
              << std::setw(18) << "stage" << std::setw(11) << "ours s" << std::setw(11) << "FCL s"
              << std::setw(10) << "FCL/ours"
              << "\n";
    for (const auto& name : tasks) {
      const Row ours = run(args, name, "simd", seed);
      const Row fcl = run(args, name, "fcl", seed);
      rows.push_back(ours);
      rows.push_back(fcl);
      const std::pair<const char*, double Row::*> stages[] = {{"task assignment", &Row::assignment},
                                                              {"motion planning", &Row::planning},
                                                              {"TPG construction", &Row::tpg},
                                                              {"total", &Row::total}};
      for (const auto& [label, field] : stages)
        std::cout << std::left << std::setw(8) << ours.task << std::right << std::setw(6)
                  << ours.parts << std::setw(18) << label << std::fixed << std::setprecision(3)
                  << std::setw(11) << ours.*field << std::setw(11) << fcl.*field
                  << std::setprecision(1) << std::setw(9) << fcl.*field / ours.*field << "x\n";
      std::cout << std::left << std::setw(8) << ours.task << std::right << std::setw(6)
                << ours.parts << std::setw(18) << "makespan" << std::fixed << std::setprecision(1)
                << "   one arm at a time " << ours.synchronous << " s, TPG " << ours.makespan
                << " s (" << 100.0 * (1.0 - ours.makespan / ours.synchronous)
                << "% less); FCL's plan " << fcl.synchronous << " s, TPG " << fcl.makespan
                << " s\n";
    }
  } catch (const armada::Error& e) {
    args.fail(e.what());
  }
  if (args.has("--csv")) {
    std::ofstream out(args.get("--csv"));
    if (!out) args.fail(args.get("--csv") + ": cannot write");
    out << "task,parts,steps,backend,assignment_s,planning_s,tpg_s,total_s,"
           "synchronous_makespan_s,tpg_makespan_s,motions,tpg_checks,tpg_edges\n";
    for (const auto& r : rows)
      out << r.task << "," << r.parts << "," << r.steps << "," << r.backend << "," << r.assignment
          << "," << r.planning << "," << r.tpg << "," << r.total << "," << r.synchronous << ","
          << r.makespan << "," << r.motions << "," << r.checks << "," << r.edges << "\n";
  }
  return 0;
}
