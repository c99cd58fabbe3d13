#pragma once
// What `armada shortcut` and `armada plan --shortcut` print about a shortcutting run.
#include <iomanip>
#include <iostream>

#include "armada/shortcut/shortcutter.hpp"

namespace armada::cli {

inline void print_shortcut_report(const Trajectory& before, const ShortcutOutcome& r) {
  const ShortcutProgress& last = r.log.back();
  std::cout << "shortcut_status: " << shortcut_status_name(r.status) << "\n"
            << std::fixed << std::setprecision(2) << "makespan_before_s: " << before.makespan()
            << "\n"
            << "makespan_after_s: " << r.trajectory.makespan() << "\n"
            << std::setprecision(3) << "path_length_before: " << path_length(before) << "\n"
            << "path_length_after: " << path_length(r.trajectory) << "\n"
            << "shortcut_time_s: " << last.time << "\n";
  for (int s = 0; s < kShortcutStrategies; ++s)
    std::cout << "accepted_" << shortcut_strategy_name(static_cast<ShortcutStrategy>(s)) << ": "
              << last.accepted[s] << "/" << last.tried[s] << "\n";
}

}  // namespace armada::cli
