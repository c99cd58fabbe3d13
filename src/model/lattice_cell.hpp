#pragma once
// A point's cell on a cubic lattice, as a hash key: mesh welding and grid deduplication both
// keep one point per cell. Callers round the coordinates themselves (their scale differs).
#include <cstddef>
#include <functional>

namespace armada {

struct LatticeCell {
  long long x, y, z;
  bool operator==(const LatticeCell& o) const { return x == o.x && y == o.y && z == o.z; }
};

struct LatticeCellHash {
  std::size_t operator()(const LatticeCell& c) const {
    return std::hash<long long>()(c.x * 73856093LL ^ c.y * 19349663LL ^ c.z * 83492791LL);
  }
};

}  // namespace armada
