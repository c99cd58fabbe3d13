#include "armada/execution/modal_execution.hpp"

#include "armada/execution/modal_scene.hpp"

namespace armada {

ModalExecutionResult simulate_modal_execution(CollisionChecker& checker, const ModalTpg& tpg,
                                              const DelayModel& delays, std::uint64_t seed,
                                              const SimulationOptions& options) {
  const Scene original = checker.scene();
  ModalExecutionResult out;
  try {
    ModalSceneTracker parts(checker.scene(), tpg);
    const auto on_tick = [&](double, const TpgExecutor& executor,
                             const std::vector<ArmController*>& arms) {
      parts.update(executor.progress(), arms);
    };
    SimulationOptions stopping = options;  // the arm rests where a gripper acts
    stopping.executor.stops = mode_change_stops(tpg);
    stopping.executor.skills = executor_skills(tpg);
    out.run = simulate_tpg_execution(checker, tpg.graph, delays, seed, stopping, on_tick);
    for (std::size_t o = 0; o < tpg.objects.size(); ++o)
      out.final_poses.push_back(parts.pose(static_cast<int>(o)));
    out.attaches = parts.attaches();
    out.detaches = parts.detaches();
  } catch (...) {
    checker.scene() = original;
    throw;
  }
  checker.scene() = original;
  return out;
}

}  // namespace armada
