#pragma once
// RViz markers of an execution: each arm's collision spheres at its measured state, coloured by
// its status, and, faintly, at the node it is heading to.
#include <visualization_msgs/MarkerArray.h>

#include <vector>

#include "armada/scene/scene.hpp"

namespace armada_ros {

enum class ArmStatus { kMoving, kWaiting, kDone };

// Namespaces "execution_arms" (green moving, orange waiting, blue done) and "execution_targets"
// (each arm's colour, translucent); the first marker deletes the previous frame's.
visualization_msgs::MarkerArray execution_markers(const armada::Scene& scene,
                                                  const std::vector<double>& measured,
                                                  const std::vector<double>& targets,
                                                  const std::vector<ArmStatus>& status);

}  // namespace armada_ros
