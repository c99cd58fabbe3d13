// Simulated executions: the tick loop shared by the TPG executor and the naive replay.
#include "armada/execution/simulation.hpp"

#include <chrono>
#include <iomanip>
#include <memory>
#include <sstream>

#include "armada/common/error.hpp"

namespace armada {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Team {
  std::vector<std::unique_ptr<SimulatedController>> controllers;
  std::vector<ArmController*> arms;

  Team(const Tpg& graph, const DelayModel& delays, std::uint64_t seed, double tick) {
    for (int r = 0; r < graph.robot_count(); ++r) {
      controllers.push_back(
          std::make_unique<SimulatedController>(graph.nodes[r][0], delays, seed, r, tick));
      arms.push_back(controllers.back().get());
    }
  }
  void tick() {
    for (auto& c : controllers) c->tick();
  }
  void composite(const Scene& scene, std::vector<double>& q) const {
    q.resize(scene.dof());
    for (int r = 0; r < scene.robot_count(); ++r) {
      const std::vector<double> m = controllers[r]->measured();
      std::copy(m.begin(), m.end(), q.begin() + scene.robots()[r].offset);
    }
  }
};

void check_inputs(const CollisionChecker& checker, const Tpg& graph,
                  const SimulationOptions& options) {
  const Scene& scene = checker.scene();
  std::vector<int> dofs;
  for (const SceneRobot& r : scene.robots()) dofs.push_back(r.model->dof());
  if (graph.robot_count() != scene.robot_count())
    throw Error("execute", "graph",
                "has " + std::to_string(graph.robot_count()) + " robots, scene " + scene.name() +
                    " " + std::to_string(scene.robot_count()));
  validate_tpg(graph, dofs, "execute");
  if (!(options.tick >= 1e-4) || !(options.tick <= 1))
    throw Error("execute", "tick", "must lie in [1e-4, 1] s");
  if (!(options.time_limit >= 0) || !(options.time_limit <= 1e6))
    throw Error("execute", "time_limit", "must lie in [0, 1e6] s");
}

double time_limit(const SimulationOptions& options, double planned) {
  return options.time_limit > 0 ? options.time_limit : 30 + 10 * planned;
}

std::string describe(const Contact& c) {
  return std::string(contact_kind_name(c.kind)) + " contact " + c.first + " - " + c.second;
}

// One tick's monitoring and logging, shared by both loops; false when the run must stop.
struct Recorder {
  const Scene& scene;
  SafetyMonitor monitor;
  const SimulationOptions& options;
  ExecutionResult& result;
  std::vector<double> q;

  bool record(double t, const Team& team, std::string& contact) {
    team.composite(scene, q);
    if (options.log) {
      result.log_times.push_back(t);
      result.log_states.insert(result.log_states.end(), q.begin(), q.end());
    }
    const auto t0 = Clock::now();
    const bool free = monitor.check(t, q.data());
    result.compute_seconds += seconds_since(t0);
    if (!free && options.stop_on_contact) {
      std::ostringstream m;
      m << describe(monitor.contacts().back().contact) << " at t = " << std::fixed
        << std::setprecision(2) << t << " s";
      contact = m.str();
      return false;
    }
    return true;
  }
  void finish() {
    result.contacts = monitor.contacts();
    result.ticks = monitor.ticks();
    result.contact_ticks = monitor.contact_ticks();
  }
};

}  // namespace

ExecutionResult simulate_tpg_execution(CollisionChecker& checker, const Tpg& graph,
                                       const DelayModel& delays, std::uint64_t seed,
                                       const SimulationOptions& options) {
  return simulate_tpg_execution(checker, graph, delays, seed, options, TickHook());
}

ExecutionResult simulate_tpg_execution(CollisionChecker& checker, const Tpg& graph,
                                       const DelayModel& delays, std::uint64_t seed,
                                       const SimulationOptions& options, const TickHook& on_tick) {
  check_inputs(checker, graph, options);
  const Scene& scene = checker.scene();
  std::vector<JointLimits> limits;
  ExecutorOptions eo = options.executor;
  eo.robot_names.clear();
  for (const SceneRobot& r : scene.robots()) {
    limits.push_back(robot_joint_limits(*r.model));
    eo.robot_names.push_back(r.name);
  }
  TpgExecutor executor(graph, limits, eo);
  Team team(graph, delays, seed, options.tick);
  ExecutionResult result;
  result.planned_makespan = executor.planned_makespan();
  Recorder recorder{scene, SafetyMonitor(checker), options, result, {}};
  const double limit = time_limit(options, result.planned_makespan);
  std::string contact;
  recorder.record(0, team, contact);
  double t = 0;
  for (std::size_t k = 0;; ++k) {
    const auto t0 = Clock::now();
    const ExecutionStatus s = executor.step(t, k ? options.tick : 0, team.arms);
    result.compute_seconds += seconds_since(t0);
    if (s != ExecutionStatus::kRunning) break;
    team.tick();
    t = (k + 1) * options.tick;
    if (on_tick) on_tick(t, executor, team.arms);
    if (!recorder.record(t, team, contact)) {
      executor.abort(team.arms, ExecutionStatus::kCollision, contact);
      break;
    }
    if (t > limit) {
      executor.abort(team.arms, ExecutionStatus::kTimedOut,
                     "not done after " + std::to_string(limit) + " s of simulated time");
      break;
    }
  }
  recorder.finish();
  result.status = executor.status();
  result.message = executor.message();
  result.executed_makespan = executor.finish_time();
  for (const RobotProgress& p : executor.progress()) {
    result.wait_time.push_back(p.wait_time);
    result.reached_at.push_back(p.reached_at);
  }
  return result;
}

ExecutionResult simulate_naive_execution(CollisionChecker& checker, const Tpg& graph,
                                         const DelayModel& delays, std::uint64_t seed,
                                         const SimulationOptions& options) {
  check_inputs(checker, graph, options);
  const Scene& scene = checker.scene();
  // The composite trajectory the graph came from: robots that finished early stay put.
  int samples = 0;
  for (int r = 0; r < graph.robot_count(); ++r) samples = std::max(samples, graph.node_count(r));
  std::vector<double> points;
  for (int k = 0; k < samples; ++k)
    for (int r = 0; r < graph.robot_count(); ++r) {
      const auto& node = graph.nodes[r][std::min(k, graph.node_count(r) - 1)];
      points.insert(points.end(), node.begin(), node.end());
    }
  const TimedSegment composite =
      time_polyline(points.data(), samples, composite_joint_limits(scene), graph.dt,
                    options.executor.sample_period);
  Team team(graph, delays, seed, options.tick);
  ExecutionResult result;
  result.planned_makespan = (samples - 1) * graph.dt;
  result.wait_time.assign(graph.robot_count(), 0.0);
  Recorder recorder{scene, SafetyMonitor(checker), options, result, {}};
  std::string contact;
  recorder.record(0, team, contact);
  for (int r = 0; r < graph.robot_count(); ++r) {
    std::string error;
    if (!team.arms[r]->send(
            composite.joints(scene.robots()[r].offset, scene.robots()[r].model->dof()), error))
      throw Error("execute", scene.robots()[r].name, error);
  }
  const double limit = time_limit(options, result.planned_makespan);
  const double thr2 = options.executor.reach_threshold * options.executor.reach_threshold;
  result.status = ExecutionStatus::kRunning;
  for (std::size_t k = 0;; ++k) {
    const double t = k * options.tick;
    bool done = true;
    for (int r = 0; r < graph.robot_count(); ++r) {
      const std::vector<double> q = team.arms[r]->measured();
      const auto& goal = graph.nodes[r].back();
      double d = 0;
      for (std::size_t j = 0; j < q.size(); ++j) d += (q[j] - goal[j]) * (q[j] - goal[j]);
      done = done && team.arms[r]->state() == ControllerState::kIdle && d <= thr2;
    }
    if (done) {
      result.status = ExecutionStatus::kSucceeded;
      result.executed_makespan = t;
      break;
    }
    team.tick();
    if (!recorder.record((k + 1) * options.tick, team, contact)) {
      for (ArmController* a : team.arms) a->stop();
      result.status = ExecutionStatus::kCollision;
      result.message = contact;
      break;
    }
    if (t > limit) {
      result.status = ExecutionStatus::kTimedOut;
      result.message = "not done after " + std::to_string(limit) + " s of simulated time";
      break;
    }
  }
  recorder.finish();
  return result;
}

std::string execution_log_csv(const Scene& scene, const ExecutionResult& result) {
  std::ostringstream out;
  out << "t";
  for (const SceneRobot& r : scene.robots())
    for (const JointInfo& j : r.model->joints) out << "," << r.name << "_" << j.name;
  out << "\n" << std::setprecision(10);
  const std::size_t dof = scene.dof();
  for (std::size_t k = 0; k < result.log_times.size(); ++k) {
    out << result.log_times[k];
    for (std::size_t j = 0; j < dof; ++j) out << "," << result.log_states[k * dof + j];
    out << "\n";
  }
  return out.str();
}

}  // namespace armada
