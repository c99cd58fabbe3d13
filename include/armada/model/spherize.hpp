#pragma once
// Collision spheres for a solid: a set whose union contains the solid's surface, none sticking
// out of the solid by more than a tolerance, as few as a greedy cover finds.
#include <cstdint>
#include <vector>

#include "armada/model/robot_model.hpp"
#include "armada/model/solid.hpp"

namespace armada {

struct SpherizeOptions {
  double tolerance = 0.01;  // m: no sphere reaches farther than this outside the solid
  // 0: no limit. Otherwise the tolerance grows (x1.25 each time) until the cover fits.
  int max_spheres = 0;
  // Spacing bound of the surface grid the cover is built on; 0: tolerance / 8.
  // Each grid point is covered with this much to spare, so points between them are covered too.
  double gap = 0;
};

struct SphereCover {
  std::vector<Sphere> spheres;
  double tolerance = 0;  // the one used: the requested one unless max_spheres raised it
  size_t grid_points = 0;
  size_t candidates = 0;
};

// Throws armada::Error when the options are out of range (tolerance in [0.1 mm, 1 m],
// max_spheres in [0, 10000]).
SphereCover cover_with_spheres(const Solid& solid, const SpherizeOptions& options);

struct CoverQuality {
  size_t checked_points = 0;     // random surface points, independent of the cover's grid
  size_t uncovered_points = 0;   // of them, outside every sphere
  double max_protrusion = 0;     // m: farthest any sphere reaches outside the solid
  double median_protrusion = 0;  // m: median over spheres of each one's farthest reach
};

// Checks a cover: `surface_points` random surface points (seeded) against the spheres, and
// 256 points on each sphere against the solid's signed distance.
CoverQuality measure_cover(const Solid& solid, const std::vector<Sphere>& spheres,
                           size_t surface_points, uint64_t seed);

}  // namespace armada
