#pragma once
// Internal: the order in which a robot's cached obstacles are tested.
#include "armada/model/robot_model.hpp"
#include "simd_robot.hpp"

namespace armada::collision {

// Early exit pays only when the obstacles most likely hit come first. Reorders each kind of
// the robot's obstacle cache greedily over a fixed set of sampled configurations (within the
// joint limits): next comes the obstacle hit by the most samples that no earlier one hits.
// Obstacles no sample tells apart keep their order. Deterministic, so reports are too.
// The same samples choose the cache's likely hits: the few (link part, obstacle) pairs that
// cover the most samples, greedily, each adding at least 1/16 of them.
void order_obstacles_by_hits(const RobotModel& model, CompiledRobot& cr);

}  // namespace armada::collision
