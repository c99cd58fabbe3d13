#pragma once
// The baseline's exact FCL primitive for one of our shapes, also the yardstick the tests measure
// the SIMD shape-to-shape test against. Shape::length is FCL's lz for both axis shapes: a
// cylinder's full height, a capsule's segment between its cap centres.
#include <fcl/geometry/collision_geometry.h>

#include <memory>

#include "armada/scene/scene.hpp"

namespace armada {

std::shared_ptr<fcl::CollisionGeometryd> fcl_geometry(const Shape& shape);

}  // namespace armada
