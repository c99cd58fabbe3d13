#pragma once
// Internal: Scene -> the float data the SIMD kernels read.
#include "armada/scene/scene.hpp"
#include "simd_robot.hpp"

namespace armada::collision {

// A pose as the kernels store it: row-major 3x4 floats.
void to_rows(const Pose& p, float* m);

// Kinematics, link and attachment spheres, self pairs and base pose of robot r.
CompiledRobot compile_robot(const Scene& scene, int r);
// (Re)build robot r's obstacle cache: enabled obstacles within reach, in its base frame.
void cache_obstacles(const Scene& scene, int r, CompiledRobot& robot);
// For robots a < b: the part pairs (part of a, part of b) that are checked.
PartnerBits checked_part_pairs(const Scene& scene, int a, const CompiledRobot& ra, int b,
                               const CompiledRobot& rb);

}  // namespace armada::collision
