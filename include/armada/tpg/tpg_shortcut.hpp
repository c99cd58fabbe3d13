#pragma once
// TPG shortcutting (APEX-MR): anytime, within a budget, seeded. An attempt samples a robot and
// two of its nodes and replaces the stretch between them by a straight line at the velocity
// limit when that takes fewer steps. It is accepted only when
// - the line is collision-free against the scene and the robot itself (a certified motion
//   check unless the checker is discrete), and against every phase of the other robots that
//   the graph does not order before the stretch's start or after its end (stretches_collide);
// - the graph stays acyclic and its makespan does not grow.
// Edges into the stretch's inner nodes move to its end (weaker for the robot, covered by the
// check above), edges out of them move to its end too (stronger); every path between other
// nodes survives, so the invariant (graph.hpp) holds after every accepted shortcut.
#include <atomic>
#include <cstdint>
#include <functional>

#include "armada/collision/checker.hpp"
#include "armada/tpg/graph.hpp"

namespace armada {

struct TpgShortcutOptions {
  double time_budget = 1.0;        // seconds
  std::uint64_t max_attempts = 0;  // 0: no limit (tests use attempts, not time)
  std::uint64_t seed = 1;
  double max_velocity = 1.0;  // rad/s: a robot moves at most this L1 joint distance per second
};

struct TpgShortcutStats {
  std::uint64_t attempts = 0, accepted = 0, checks = 0;
  double makespan_before = 0, makespan_after = 0;
  double seconds = 0;
};

// Shortcuts `graph` in place (it must be valid for the checker's scene: validate_tpg, and
// satisfy the invariant) until the budget or the attempts run out or `stop` is set.
TpgShortcutStats shortcut_tpg(CollisionChecker& checker, Tpg& graph,
                              const TpgShortcutOptions& options,
                              const std::atomic<bool>* stop = nullptr);

}  // namespace armada
