#pragma once
// Simulated execution of a multi-modal TPG (tpg/modal_tpg.hpp): the executor runs the arms
// through their nodes as for any TPG, and the scene follows the parts: an arm takes hold of a
// part when it reaches the attach node, lets go of it where it actually is when it reaches the
// detach node (the arm comes to rest at both: ExecutorOptions::stops), and may touch a part in
// the phases the graph allows. The safety monitor checks
// every tick in that mode: arms, held parts, parts standing at their sources or where they were
// released.
#include <vector>

#include "armada/execution/simulation.hpp"
#include "armada/tpg/modal_tpg.hpp"

namespace armada {

struct ModalExecutionResult {
  ExecutionResult run;
  std::vector<Pose> final_poses;  // every part's pose at the end (world)
  int attaches = 0, detaches = 0;
};

// `checker` holds the task's scene without parts (they are added at their sources, and the
// scene is restored after).
ModalExecutionResult simulate_modal_execution(CollisionChecker& checker, const ModalTpg& tpg,
                                              const DelayModel& delays, std::uint64_t seed,
                                              const SimulationOptions& options = {});

}  // namespace armada
