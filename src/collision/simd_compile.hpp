#pragma once
// Internal: Scene -> the float data the SIMD kernels read.
#include "armada/scene/scene.hpp"
#include "simd_robot.hpp"

namespace armada::collision {

// Kinematics, link and attachment spheres, self pairs and base pose of robot r.
CompiledRobot compile_robot(const Scene& scene, int r);
// (Re)build robot r's obstacle cache: enabled obstacles within reach, in its base frame.
void cache_obstacles(const Scene& scene, int r, CompiledRobot& robot);
// For robots a < b: which part pairs are checked, row-major [part of a][part of b].
std::vector<char> part_pair_table(const Scene& scene, int a, const CompiledRobot& ra, int b,
                                  const CompiledRobot& rb);

}  // namespace armada::collision
