#pragma once
// RViz markers of an execution: each arm's collision spheres at its measured state, coloured by
// its status, and, faintly, at the node it is heading to.
#include <visualization_msgs/MarkerArray.h>

#include <vector>

#include "armada/execution/modal_scene.hpp"
#include "armada/scene/scene.hpp"

namespace armada_ros {

enum class ArmStatus { kMoving, kWaiting, kDone };

// Namespaces "execution_arms" (green moving, orange waiting, blue done) and "execution_targets"
// (each arm's colour, translucent); the first marker deletes the previous frame's.
visualization_msgs::MarkerArray execution_markers(const armada::Scene& scene,
                                                  const std::vector<double>& measured,
                                                  const std::vector<double>& targets,
                                                  const std::vector<ArmStatus>& status);

// The parts of a multi-modal execution (namespace "execution_parts"): sand at their sources,
// green while carried (at the gripper of the measured state), blue where they were released.
void append_part_markers(visualization_msgs::MarkerArray& out, const armada::Scene& scene,
                         const armada::ModalTpg& tpg, const armada::ModalSceneTracker& parts,
                         const std::vector<double>& measured);

// Where part `object` is at the measured composite state: standing, or in its carrier's gripper.
armada::Pose part_pose(const armada::Scene& scene, const armada::ModalTpg& tpg,
                       const armada::ModalSceneTracker& parts, int object,
                       const std::vector<double>& measured);

}  // namespace armada_ros
