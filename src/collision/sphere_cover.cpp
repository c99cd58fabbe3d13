// Conservative sphere covers for attached objects: the union of the spheres contains the shape,
// so the kernel never reports "free" where the exact shape would touch something.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "armada/collision/simd_checker.hpp"
#include "armada/common/error.hpp"

namespace armada {

double SimdChecker::cover_size(const Shape& shape) {
  // The counts cover_shape's loops below produce, in doubles.
  auto at_least_one = [](double x) { return std::max(1.0, std::ceil(x - 1e-9)); };
  switch (shape.type) {
    case ShapeType::kSphere:
      return 1;
    case ShapeType::kCylinder:
      return at_least_one(shape.length / (2 * shape.radius));
    case ShapeType::kCapsule:
      return at_least_one(shape.length / shape.radius) + 1;
    case ShapeType::kBox: {
      const double cell = std::max(shape.size.minCoeff(), 0.01);
      double n = 1;
      for (int i = 0; i < 3; ++i) n *= at_least_one(shape.size[i] / cell);
      return n;
    }
  }
  return 1;
}

SimdChecker::Cover SimdChecker::cover_shape(const Shape& shape) {
  const double spheres = cover_size(shape);
  if (!(spheres <= static_cast<double>(kMaxCoverSpheres))) {
    char count[32];  // %g: a needle's 1e300 stays short
    std::snprintf(count, sizeof count, "%.3g", spheres);
    throw Error("attachment", "shape",
                std::string("too large for an attached object (its sphere cover would need ") +
                    count + " spheres, at most " + std::to_string(kMaxCoverSpheres) + ")");
  }
  Cover c;
  switch (shape.type) {
    case ShapeType::kSphere:
      c.spheres.emplace_back(0, 0, 0, shape.radius);
      break;
    case ShapeType::kCylinder: {
      // Slabs of thickness s <= 2r, one sphere through each slab's rim circles. The cover
      // sticks out most past the end faces, by rho - s/2; s = 2r balances that against the
      // radial excess rho - r, giving at most (sqrt(2) - 1) r.
      const double r = shape.radius, len = shape.length;
      const int n = std::max(1, static_cast<int>(std::ceil(len / (2 * r) - 1e-9)));
      const double s = len / n;
      const double rho = std::sqrt(r * r + 0.25 * s * s);
      for (int k = 0; k < n; ++k) c.spheres.emplace_back(0, 0, -0.5 * len + (k + 0.5) * s, rho);
      c.excess = std::max(rho - 0.5 * s, rho - r);
      break;
    }
    case ShapeType::kCapsule: {
      // Spheres on the segment no more than r apart: excess rho - r <= 0.118 r.
      const double r = shape.radius, len = shape.length;
      const int n = std::max(1, static_cast<int>(std::ceil(len / r - 1e-9)));
      const double s = len / n;
      const double rho = std::sqrt(r * r + 0.25 * s * s);
      for (int k = 0; k <= n; ++k) c.spheres.emplace_back(0, 0, -0.5 * len + k * s, rho);
      c.excess = rho - r;
      break;
    }
    case ShapeType::kBox: {
      // Cubic-ish cells no larger than the thinnest extent (at least 1 cm), one sphere around
      // each cell; a cover point is within a cell's half-diagonal of the box.
      const Eigen::Vector3d size = shape.size;
      const double cell = std::max(size.minCoeff(), 0.01);
      Eigen::Vector3i n;
      Eigen::Vector3d d;
      for (int i = 0; i < 3; ++i) {
        n[i] = std::max(1, static_cast<int>(std::ceil(size[i] / cell - 1e-9)));
        d[i] = size[i] / n[i];
      }
      const double rho = 0.5 * d.norm();
      for (int i = 0; i < n[0]; ++i)
        for (int j = 0; j < n[1]; ++j)
          for (int k = 0; k < n[2]; ++k)
            c.spheres.emplace_back(-0.5 * size[0] + (i + 0.5) * d[0],
                                   -0.5 * size[1] + (j + 0.5) * d[1],
                                   -0.5 * size[2] + (k + 0.5) * d[2], rho);
      c.excess = rho;
      break;
    }
  }
  return c;
}

}  // namespace armada
