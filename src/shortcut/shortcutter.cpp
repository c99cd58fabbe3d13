#include "armada/shortcut/shortcutter.hpp"

#include <chrono>
#include <cmath>
#include <random>
#include <sstream>

#include "armada/shortcut/shortcut_strategies.hpp"
#include "armada/shortcut/strategy_selector.hpp"

namespace armada {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Empty when the input is something we can shortcut; otherwise what is wrong with it.
std::string input_problem(CollisionChecker& checker, const Trajectory& t,
                          const ShortcutOptions& o) {
  std::ostringstream why;
  const Scene& scene = checker.scene();
  if (!(o.time_budget >= 0) || !std::isfinite(o.time_budget))
    return "time_budget: must be a finite number of seconds >= 0";
  if (!(o.max_velocity > 0) || !std::isfinite(o.max_velocity))
    return "max_velocity: must be positive and finite";
  if (!(t.dt > 0) || !std::isfinite(t.dt)) return "trajectory.dt: must be positive and finite";
  if (t.points.empty()) return "trajectory: has no samples";
  const double limit = o.max_velocity * t.dt * (1 + 1e-6) + 1e-9;
  for (std::size_t k = 0; k < t.points.size(); ++k) {
    const auto& q = t.points[k];
    if (static_cast<int>(q.size()) != scene.dof()) {
      why << "trajectory: sample " << k << " has " << q.size() << " values, the scene has "
          << scene.dof() << " joints";
      return why.str();
    }
    for (double v : q)
      if (!std::isfinite(v)) {
        why << "trajectory: sample " << k << " has a non-finite value";
        return why.str();
      }
    if (k == 0) continue;
    for (const auto& r : scene.robots()) {
      double d = 0;
      for (int j = 0; j < r.model->dof(); ++j)
        d += std::abs(q[r.offset + j] - t.points[k - 1][r.offset + j]);
      if (d > limit) {
        why << "trajectory: robot " << r.name << " moves " << d << " from sample " << k - 1
            << " to " << k << ", more than max_velocity * dt = " << o.max_velocity * t.dt;
        return why.str();
      }
    }
  }
  if (trajectory_valid(checker, t)) return "";
  for (std::size_t k = 0; k < t.points.size(); ++k) {
    const auto contacts = checker.contacts(t.points[k].data(), false);
    if (!contacts.empty()) {
      why << "trajectory: sample " << k << " (t = " << k * t.dt
          << " s) is in collision: " << contact_kind_name(contacts.front().kind) << " "
          << contacts.front().first << " - " << contacts.front().second;
      return why.str();
    }
  }
  return "trajectory: a motion between consecutive samples collides";
}

}  // namespace

const char* shortcut_strategy_name(ShortcutStrategy s) {
  switch (s) {
    case ShortcutStrategy::kComposite:
      return "composite";
    case ShortcutStrategy::kPrioritized:
      return "prioritized";
    case ShortcutStrategy::kPath:
      return "path";
  }
  return "?";
}

const char* shortcut_method_name(ShortcutMethod m) {
  switch (m) {
    case ShortcutMethod::kDts:
      return "dts";
    case ShortcutMethod::kComposite:
      return "composite";
    case ShortcutMethod::kPrioritized:
      return "prioritized";
    case ShortcutMethod::kPath:
      return "path";
    case ShortcutMethod::kRoundRobin:
      return "rr";
  }
  return "?";
}

bool parse_shortcut_method(const std::string& name, ShortcutMethod& method) {
  for (auto m : {ShortcutMethod::kDts, ShortcutMethod::kComposite, ShortcutMethod::kPrioritized,
                 ShortcutMethod::kPath, ShortcutMethod::kRoundRobin})
    if (name == shortcut_method_name(m)) {
      method = m;
      return true;
    }
  return false;
}

const char* shortcut_status_name(ShortcutStatus s) {
  switch (s) {
    case ShortcutStatus::kSuccess:
      return "success";
    case ShortcutStatus::kPreempted:
      return "preempted";
    case ShortcutStatus::kInvalidInput:
      return "invalid_input";
  }
  return "?";
}

double path_length(const Trajectory& trajectory) {
  double d = 0;
  for (std::size_t k = 1; k < trajectory.points.size(); ++k)
    for (std::size_t j = 0; j < trajectory.points[k].size(); ++j)
      d += std::abs(trajectory.points[k][j] - trajectory.points[k - 1][j]);
  return d;
}

ShortcutOutcome shortcut_trajectory(CollisionChecker& checker, const Trajectory& input,
                                    const ShortcutOptions& options, const std::atomic<bool>* stop,
                                    const ShortcutCallback& progress) {
  ShortcutOutcome result;
  result.trajectory = input;
  result.message = input_problem(checker, input, options);
  if (!result.message.empty()) return result;
  // The budget and the log count shortcutting only, not checking the input once.
  const auto t0 = Clock::now();

  const Scene& scene = checker.scene();
  WorkingTrajectory w(scene, input, options.max_velocity);
  const int lower_bound = makespan_lower_bound(scene, w);
  std::mt19937_64 rng(options.seed);
  StrategySelector selector(options.method);
  ShortcutProgress now;
  auto record = [&] {
    now.time = seconds_since(t0);
    now.makespan = w.makespan();
    now.path_length = w.path_length();
    result.log.push_back(now);
  };
  record();
  double next_feedback = options.feedback_interval;

  result.status = ShortcutStatus::kSuccess;
  while (w.steps() > lower_bound && w.steps() >= 2) {
    if (stop && stop->load(std::memory_order_relaxed)) {
      result.status = ShortcutStatus::kPreempted;
      break;
    }
    const double elapsed = seconds_since(t0);
    if (options.max_iterations > 0 ? result.iterations >= options.max_iterations
                                   : elapsed >= options.time_budget)
      break;
    ++result.iterations;
    if (progress && elapsed >= next_feedback) {
      now.time = elapsed;
      progress(now);
      next_feedback = elapsed + options.feedback_interval;
    }
    const ShortcutStrategy s = selector.next(rng);
    // Two distinct samples far enough apart for a shortcut to save a step.
    std::uniform_int_distribution<int> pick(0, w.steps());
    int a = pick(rng), b = pick(rng);
    if (a > b) std::swap(a, b);
    const int robot = std::uniform_int_distribution<int>(0, scene.robot_count() - 1)(rng);
    if (b - a < 2) continue;

    const int before = w.steps();
    const std::uint64_t checked_before = w.checked_states();
    bool accepted = false;
    switch (s) {
      case ShortcutStrategy::kComposite:
        accepted = try_composite(checker, w, a, b);
        break;
      case ShortcutStrategy::kPrioritized:
        accepted = try_prioritized(checker, w, robot, a, b);
        break;
      case ShortcutStrategy::kPath:
        accepted = try_path(checker, w, robot, a, b);
        break;
    }
    const double cost = static_cast<double>(w.checked_states() - checked_before);
    const int i = static_cast<int>(s);
    ++now.tried[i];
    if (accepted) ++now.accepted[i];
    selector.report(s, static_cast<double>(before - w.steps()) / before, cost);
    if (accepted) record();
  }
  result.trajectory = w.to_trajectory();
  record();
  if (progress) progress(now);
  result.message = result.status == ShortcutStatus::kPreempted ? "stopped on request" : "";
  return result;
}

}  // namespace armada
