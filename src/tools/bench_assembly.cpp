// armada bench assembly: the paper's Table III on our shipped tasks, our checker against the
// FCL baseline in one run: task assignment, motion planning, TPG construction, total, and the
// makespans (one arm at a time, the multi-modal TPG's, and after TPG shortcutting).
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "armada/common/error.hpp"
#include "armada/scene/scene_loader.hpp"
#include "armada/task/assembly_plan.hpp"
#include "armada/tpg/modal_shortcut.hpp"
#include "armada/tpg/modal_tpg.hpp"
#include "backends.hpp"
#include "cli.hpp"
#include "tpg_common.hpp"

namespace {

const char* kUsage =
    "usage: armada bench assembly [--task A,B,..] [--seed N] [--tpg-shortcut S] [--threads N]\n"
    "                             [--work-equal] [--csv FILE]\n"
    "  For each task (default cliff, fish, vessel, chair: config/tasks/), the whole pipeline\n"
    "  with our checker and with FCL, the same algorithm and seeds on both, certified motion\n"
    "  checks: task assignment, motion planning (every step in its mode, RRT-Connect 5 s and DTS\n"
    "  0.1 s per free motion; printed also without the DTS, whose budget is the same on both\n"
    "  sides, and the DTS alone), multi-modal TPG construction (--threads per side, default all\n"
    "  cores for both), TPG shortcutting\n"
    "  (--tpg-shortcut seconds, default 1, the same on both); both checkers warmed up on the\n"
    "  scene first. Prints seconds per stage for both and FCL / ours (total: up to the TPG;\n"
    "  end to end: with the shortcutting), and the makespans; --csv writes one row per task\n"
    "  and backend.\n"
    "  --work-equal: FCL does our amount of shortcutting instead of the same seconds: each\n"
    "  motion's DTS the iterations ours made in its 0.1 s, the TPG shortcutting our attempts\n"
    "  (the same seeds, so the same draws), however long that takes FCL.\n";

struct Row {
  std::string task, backend;
  std::size_t parts = 0, steps = 0;
  double assignment = 0, planning = 0, tpg = 0, total = 0, shortcut = 0, end_to_end = 0;
  // Of planning: single-arm shortcutting (a time budget a motion) and the rest (RRT-Connect,
  // the straight lines and their IK: the same work on both sides).
  double arm_shortcut = 0, planning_work = 0;
  double synchronous = 0, makespan = 0, final_makespan = 0;
  int motions = 0;
  std::uint64_t checks = 0, shortcut_attempts = 0, shortcut_accepted = 0;
  std::vector<std::uint64_t> dts_iterations;  // per shortcut motion
  std::uint64_t dts_iterations_total = 0;
  std::size_t edges = 0;
};

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

Row run(const armada::cli::Args& args, const std::string& task_name, const std::string& backend,
        std::uint64_t seed, double shortcut_budget, int threads, const Row* same_work) {
  armada::Scene scene = armada::load_scene(armada::task_scene(task_name));
  const armada::Task task = armada::load_task(task_name, scene);
  const auto checkers = armada::cli::make_checkers(args, backend, scene, threads);
  armada::CollisionChecker* checker = checkers.front().get();
  std::vector<armada::CollisionChecker*> builders;
  for (const auto& c : checkers) builders.push_back(c.get());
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
  if (same_work) options.shortcut_iterations = same_work->dts_iterations;
  t = std::chrono::steady_clock::now();
  const armada::AssemblyPlan plan = armada::plan_assembly(*checker, task, assignment, options);
  row.planning = seconds_since(t);
  row.arm_shortcut = plan.shortcut_time;
  row.planning_work = row.planning - row.arm_shortcut;
  row.dts_iterations = plan.shortcut_iterations;
  for (const auto n : plan.shortcut_iterations) row.dts_iterations_total += n;
  armada::ModalBuildStats stats;
  t = std::chrono::steady_clock::now();
  armada::ModalTpg tpg = armada::build_modal_tpg(builders, task, plan, &stats);
  row.tpg = seconds_since(t);
  row.total = row.assignment + row.planning + row.tpg;
  row.synchronous = plan.synchronous.makespan();
  row.makespan = row.final_makespan = stats.makespan;
  if (shortcut_budget > 0) {
    armada::TpgShortcutOptions o;
    o.time_budget = shortcut_budget;
    o.seed = seed;
    o.max_velocity = plan.max_velocity;
    if (same_work) {  // our attempts, however long they take
      o.max_attempts = same_work->shortcut_attempts;
      o.time_budget = 1e6;
    }
    const armada::TpgShortcutStats s = armada::shortcut_modal_tpg(*checker, tpg, o);
    row.shortcut = s.seconds;
    row.final_makespan = s.makespan_after;
    row.shortcut_attempts = s.attempts;
    row.shortcut_accepted = s.accepted;
  }
  row.end_to_end = row.total + row.shortcut;
  row.motions = plan.motions;
  row.checks = stats.checks;
  row.edges = stats.edges_after;
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  armada::cli::Args args(argc, argv, "bench assembly",
                         {"--task", "--seed", "--tpg-shortcut", "--threads", "--csv"},
                         {"--work-equal"});
  if (args.help()) {
    std::cout << kUsage;
    return 0;
  }
  std::vector<Row> rows;
  try {
    const auto tasks = armada::cli::split(args.get("--task", "cliff,fish,vessel,chair"), ',');
    const auto seed = static_cast<std::uint64_t>(args.integer("--seed", 1));
    const double shortcut_budget = armada::cli::seconds(args, "--tpg-shortcut", "1", true);
    const long threads = args.integer("--threads", armada::cli::all_cores());
    if (threads > 256) args.fail("--threads must be at most 256");
    const bool work_equal = args.has("--work-equal");
    std::cout << "armada bench assembly: ours (SIMD) and FCL, the same algorithm and seeds; "
                 "certified motion checks; TPG construction on "
              << threads << (threads == 1 ? " thread" : " threads")
              << " each, everything else on one\n"
              << armada::cli::build_flags() << "\n";
    std::cout << std::left << std::setw(8) << "task" << std::right << std::setw(6) << "parts"
              << std::setw(18) << "stage" << std::setw(11) << "ours s" << std::setw(11) << "FCL s"
              << std::setw(10) << "FCL/ours"
              << "\n";
    for (const auto& name : tasks) {
      const Row ours =
          run(args, name, "simd", seed, shortcut_budget, static_cast<int>(threads), nullptr);
      const Row fcl = run(args, name, "fcl", seed, shortcut_budget, static_cast<int>(threads),
                          work_equal ? &ours : nullptr);
      rows.push_back(ours);
      rows.push_back(fcl);
      const std::pair<const char*, double Row::*> stages[] = {
          {"task assignment", &Row::assignment},  {"motion planning", &Row::planning},
          {"  without DTS", &Row::planning_work},
          {work_equal ? "  DTS (same work)" : "  DTS (budget)", &Row::arm_shortcut},
          {"TPG construction", &Row::tpg},        {"total", &Row::total},
          {"end to end", &Row::end_to_end}};
      for (const auto& [label, field] : stages)
        std::cout << std::left << std::setw(8) << ours.task << std::right << std::setw(6)
                  << ours.parts << std::setw(18) << label << std::fixed << std::setprecision(3)
                  << std::setw(11) << ours.*field << std::setw(11) << fcl.*field
                  << std::setprecision(1) << std::setw(9) << fcl.*field / ours.*field << "x\n";
      std::cout << std::left << std::setw(8) << ours.task << std::right << std::setw(6)
                << ours.parts << std::setw(18) << "makespan" << std::fixed << std::setprecision(1)
                << "   one arm at a time " << ours.synchronous << " s, TPG " << ours.makespan
                << " s, shortcut " << ours.final_makespan << " s ("
                << 100.0 * (1.0 - ours.final_makespan / ours.synchronous) << "% less); FCL's plan "
                << fcl.synchronous << " s, TPG " << fcl.makespan << " s, shortcut "
                << fcl.final_makespan << " s\n";
      std::cout << std::left << std::setw(8) << ours.task << std::right << std::setw(6)
                << ours.parts << std::setw(18) << "shortcutting"
                << "   accepted " << ours.shortcut_accepted << " of " << ours.shortcut_attempts
                << " attempts; FCL " << fcl.shortcut_accepted << " of " << fcl.shortcut_attempts
                << "\n";
      std::cout << std::left << std::setw(8) << ours.task << std::right << std::setw(6)
                << ours.parts << std::setw(18) << "DTS iterations"
                << "   ours " << ours.dts_iterations_total << " over "
                << ours.dts_iterations.size() << " motions; FCL " << fcl.dts_iterations_total
                << " over " << fcl.dts_iterations.size()
                << (work_equal ? " (given ours)" : " (in the same budget)") << "\n";
    }
  } catch (const armada::Error& e) {
    args.fail(e.what());
  }
  if (args.has("--csv")) {
    std::ofstream out(args.get("--csv"));
    if (!out) args.fail(args.get("--csv") + ": cannot write");
    out << "task,parts,steps,backend,assignment_s,planning_s,tpg_s,total_s,"
           "synchronous_makespan_s,tpg_makespan_s,motions,tpg_checks,tpg_edges,tpg_shortcut_s,"
           "shortcut_attempts,shortcut_accepted,final_makespan_s,end_to_end_s,"
           "planning_without_dts_s,planning_dts_s,dts_iterations,work_equal\n";
    for (const auto& r : rows)
      out << r.task << "," << r.parts << "," << r.steps << "," << r.backend << "," << r.assignment
          << "," << r.planning << "," << r.tpg << "," << r.total << "," << r.synchronous << ","
          << r.makespan << "," << r.motions << "," << r.checks << "," << r.edges << ","
          << r.shortcut << "," << r.shortcut_attempts << "," << r.shortcut_accepted << ","
          << r.final_makespan << "," << r.end_to_end << "," << r.planning_work << ","
          << r.arm_shortcut << "," << r.dts_iterations_total << ","
          << (args.has("--work-equal") ? 1 : 0) << "\n";
  }
  return 0;
}
