#pragma once
// Anytime shortcutting of a synchronized composite trajectory (Dynamic Thompson Shortcutting and
// its single strategies). The checker is a parameter, so the same code runs on the SIMD checker
// or on the FCL baseline. The makespan never increases, start and goal never change (but for
// whole turns of continuous joints: the same pose, when a shortcut takes the short way round
// where the input wound the long way), and every
// accepted change is collision-checked: new states against the scene and the other robots at the
// same times, and the motions between consecutive states.
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "armada/collision/checker.hpp"
#include "armada/planning/trajectory.hpp"

namespace armada {

// The three ways to shorten a trajectory (see shortcut_strategies.hpp).
enum class ShortcutStrategy { kComposite = 0, kPrioritized = 1, kPath = 2 };
constexpr int kShortcutStrategies = 3;
const char* shortcut_strategy_name(ShortcutStrategy s);  // "composite", "prioritized", "path"

// How the next strategy is chosen: Thompson sampling (DTS), one strategy only, or round-robin.
enum class ShortcutMethod { kDts, kComposite, kPrioritized, kPath, kRoundRobin };
const char* shortcut_method_name(ShortcutMethod m);  // "dts", "composite", ..., "rr"
// False when `name` is none of the names above.
bool parse_shortcut_method(const std::string& name, ShortcutMethod& method);

struct ShortcutOptions {
  ShortcutMethod method = ShortcutMethod::kDts;
  double time_budget = 1.0;  // seconds
  std::uint64_t seed = 1;
  double max_velocity = 1.0;       // rad/s, every joint; with the trajectory's dt, the step limit
  double feedback_interval = 0.1;  // seconds between progress callbacks
  // 0: no limit. Otherwise the loop ends after this many iterations (random draws of a strategy
  // and two samples), whatever the time: a fixed amount of work, so that two backends given the
  // same trajectory, seed and iterations make the same attempts (benchmarks, "work-equal").
  std::uint64_t max_iterations = 0;
};

// One point of the progress log.
struct ShortcutProgress {
  double time = 0;         // seconds since the start of shortcutting
  double makespan = 0;     // seconds
  double path_length = 0;  // sum over robots of the L1 joint distance travelled
  std::array<std::uint64_t, kShortcutStrategies> tried{}, accepted{};
};

enum class ShortcutStatus { kSuccess, kPreempted, kInvalidInput };
const char* shortcut_status_name(ShortcutStatus s);  // "success", "preempted", "invalid_input"

struct ShortcutOutcome {
  ShortcutStatus status = ShortcutStatus::kInvalidInput;
  std::string message;
  Trajectory trajectory;  // the input when it was rejected; otherwise the best found
  // A point at the start, one after every accepted change and one at the end.
  std::vector<ShortcutProgress> log;
  std::uint64_t iterations = 0;  // of the loop (see ShortcutOptions::max_iterations)
};

using ShortcutCallback = std::function<void(const ShortcutProgress&)>;

// Shortcuts `input` (samples at input.dt, no robot moving more than max_velocity * dt per step,
// collision-free) for the time budget, or until `stop` is set (status kPreempted, with the best
// trajectory so far), or until the makespan reaches its lower bound (the slowest robot's straight
// line from start to goal). Input that breaks these rules is answered with kInvalidInput and a
// message naming what is wrong.
ShortcutOutcome shortcut_trajectory(CollisionChecker& checker, const Trajectory& input,
                                   const ShortcutOptions& options,
                                   const std::atomic<bool>* stop = nullptr,
                                   const ShortcutCallback& progress = nullptr);

// Sum over robots of the L1 joint distance along the samples.
double path_length(const Trajectory& trajectory);

}  // namespace armada
