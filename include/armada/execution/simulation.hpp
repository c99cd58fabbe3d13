#pragma once
// Simulated execution in the core: simulated controllers, the executor (or the naive clock
// replay) and the safety monitor on one fixed tick, in simulated time that runs as fast as it
// computes. Same graph, delays and seed: the same run, tick for tick.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "armada/execution/executor.hpp"
#include "armada/execution/safety_monitor.hpp"
#include "armada/execution/sim_controller.hpp"

namespace armada {

struct SimulationOptions {
  double tick = 0.01;  // s: controllers, executor and monitor all run at this rate
  // Simulated seconds before a run counts as timed out (0: 30 s plus 10 times the planned
  // makespan).
  double time_limit = 0;
  bool stop_on_contact = false;  // as the nodes do; off in benchmarks, to count contact ticks
  bool log = true;               // keep every tick's composite state
  ExecutorOptions executor;
};

struct ExecutionResult {
  ExecutionStatus status = ExecutionStatus::kRunning;
  std::string message;
  double planned_makespan = 0;    // TPG: its earliest schedule; naive: the trajectory's
  double executed_makespan = 0;   // until every arm stood at its goal (when it succeeded)
  std::vector<double> wait_time;  // per robot (TPG execution)
  std::vector<std::vector<double>> reached_at;  // TPG execution: per robot and node (s)
  std::vector<ContactEvent> contacts;
  std::size_t ticks = 0, contact_ticks = 0;
  double compute_seconds = 0;      // wall time in the executor and the monitor, all ticks
  std::vector<double> log_times;   // every tick (with log)
  std::vector<double> log_states;  // composite state per tick, row-major
};

// The graph's nodes run by the executor on one simulated controller per robot.
ExecutionResult simulate_tpg_execution(CollisionChecker& checker, const Tpg& graph,
                                       const DelayModel& delays, std::uint64_t seed,
                                       const SimulationOptions& options = {});

// The same, with `on_tick` called every tick after the controllers moved and before the
// monitor checks the arms' state (which may change the checker's scene: modal execution).
using TickHook = std::function<void(double t, const TpgExecutor& executor,
                                    const std::vector<ArmController*>& arms)>;
ExecutionResult simulate_tpg_execution(CollisionChecker& checker, const Tpg& graph,
                                       const DelayModel& delays, std::uint64_t seed,
                                       const SimulationOptions& options, const TickHook& on_tick);

// The naive baseline: the same motion played by the clock, as one composite trajectory timed
// over every arm's joints together (what a user gets without a TPG). Each arm receives its
// share at t = 0 and nothing waits for anything. Under no delays it is collision-free; under
// delays the arms drift apart in time.
ExecutionResult simulate_naive_execution(CollisionChecker& checker, const Tpg& graph,
                                         const DelayModel& delays, std::uint64_t seed,
                                         const SimulationOptions& options = {});

// The log as CSV (t, then one column per joint named robot_joint), as plan --out writes
// trajectories.
std::string execution_log_csv(const Scene& scene, const ExecutionResult& result);

}  // namespace armada
