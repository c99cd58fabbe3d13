// Greedy set cover of a surface grid by candidate spheres. A sphere centred at c with radius
// tolerance - sd(c) never reaches farther than the tolerance outside the solid: any point of it
// is within that radius of c, and c is within sd(c) of the solid. Candidates are the grid points
// themselves (so every grid point can be covered) and points inward along the normals up to the
// medial axis, where spheres are largest for the protrusion they cost.
#include <algorithm>
#include <cmath>
#include <queue>
#include <unordered_set>

#include "armada/common/error.hpp"
#include "armada/model/spherize.hpp"
#include "lattice_cell.hpp"

namespace armada {
namespace {

using Eigen::Vector3d;

// Grid points bucketed in a dense lattice of cells, for ball queries.
class PointGrid {
 public:
  PointGrid(const std::vector<Vector3d>& points, const Eigen::AlignedBox3d& box, double cell)
      : points_(points), origin_(box.min()), cell_(cell) {
    for (int k = 0; k < 3; ++k)
      dims_[k] = std::max(1, static_cast<int>(std::ceil(box.sizes()[k] / cell)) + 1);
    start_.assign(static_cast<size_t>(dims_[0]) * dims_[1] * dims_[2] + 1, 0);
    std::vector<size_t> cell_of(points.size());
    for (size_t i = 0; i < points.size(); ++i) ++start_[(cell_of[i] = index(points[i])) + 1];
    for (size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    members_.resize(points.size());
    std::vector<size_t> fill(start_.begin(), start_.end() - 1);
    for (size_t i = 0; i < points.size(); ++i) members_[fill[cell_of[i]]++] = static_cast<int>(i);
  }

  // Calls f(i) for every point within `radius` of `centre`.
  template <typename F>
  void within(const Vector3d& centre, double radius, F&& f) const {
    if (radius < 0) return;
    int lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::max(0, static_cast<int>(std::floor((centre[k] - radius - origin_[k]) / cell_)));
      hi[k] = std::min(dims_[k] - 1,
                       static_cast<int>(std::floor((centre[k] + radius - origin_[k]) / cell_)));
    }
    const double r2 = radius * radius;
    for (int x = lo[0]; x <= hi[0]; ++x)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int z = lo[2]; z <= hi[2]; ++z) {
          const size_t c = (static_cast<size_t>(x) * dims_[1] + y) * dims_[2] + z;
          for (size_t m = start_[c]; m < start_[c + 1]; ++m)
            if ((points_[members_[m]] - centre).squaredNorm() <= r2) f(members_[m]);
        }
  }

 private:
  size_t index(const Vector3d& p) const {
    size_t c[3];
    for (int k = 0; k < 3; ++k)
      c[k] = static_cast<size_t>(
          std::clamp(static_cast<int>(std::floor((p[k] - origin_[k]) / cell_)), 0, dims_[k] - 1));
    return (c[0] * dims_[1] + c[1]) * dims_[2] + c[2];
  }
  const std::vector<Vector3d>& points_;
  Vector3d origin_;
  double cell_;
  int dims_[3];
  std::vector<size_t> start_;
  std::vector<int> members_;
};

// Grid points that coincide to within `lattice` (shared triangle corners and edges) kept once.
std::vector<SurfacePoint> deduplicated(const std::vector<SurfacePoint>& points, double lattice) {
  std::unordered_set<LatticeCell, LatticeCellHash> seen;
  std::vector<SurfacePoint> out;
  for (const auto& p : points)
    if (seen.insert({std::llround(p.position.x() / lattice), std::llround(p.position.y() / lattice),
                     std::llround(p.position.z() / lattice)})
            .second)
      out.push_back(p);
  return out;
}

struct Candidate {
  Vector3d centre;
  double radius;
};

// Spheres that may be picked: on the surface (sd = 0, radius = tolerance) and along rays into
// the solid from `seeds`, at depths tol/2, tol, 2 tol, ... while the depth still grows with the
// step (past the medial axis it falls behind); both ways, as CAD exports do not always orient
// their faces outward.
void add_ray_candidates(const Solid& solid, const SurfacePoint& seed, double tolerance,
                        std::vector<Candidate>& out) {
  out.push_back({seed.position, tolerance});
  for (double side : {-1.0, 1.0})
    for (double t = tolerance / 2;; t *= 2) {
      const Vector3d c = seed.position + side * t * seed.normal;
      const double sd = solid.signed_distance(c);
      if (sd < tolerance) out.push_back({c, tolerance - sd});
      if (!(-sd >= 0.75 * t)) break;  // also stops on NaN
    }
}

std::vector<Candidate> candidates(const Solid& solid, const std::vector<SurfacePoint>& grid,
                                  double tolerance) {
  std::vector<Candidate> out;
  constexpr size_t kMaxSeeds = 1500;
  const size_t stride = std::max<size_t>(1, grid.size() / kMaxSeeds);
  for (size_t i = 0; i < grid.size(); i += stride)
    add_ray_candidates(solid, grid[i], tolerance, out);
  // And a lattice through the inside, for bulky parts whose medial points the rays miss.
  const Eigen::AlignedBox3d box = solid.bounds();
  const double step = box.sizes().maxCoeff() / 16;
  if (step > 0)
    for (double x = box.min().x() + step / 2; x < box.max().x(); x += step)
      for (double y = box.min().y() + step / 2; y < box.max().y(); y += step)
        for (double z = box.min().z() + step / 2; z < box.max().z(); z += step) {
          const double sd = solid.signed_distance({x, y, z});
          if (sd < 0) out.push_back({{x, y, z}, tolerance - sd});
        }
  return out;
}

// Greedy set cover at one tolerance. Lazy: a candidate's count only falls as points get
// covered, so a popped count that is still current is the best. Points the candidates leave
// uncovered get their own rays and the greedy goes on, so every grid point ends covered.
// Each grid point is covered with `gap` to spare.
std::vector<Sphere> greedy_cover(const Solid& solid, const std::vector<SurfacePoint>& grid_points,
                                 const std::vector<Vector3d>& points, const PointGrid& grid,
                                 std::vector<Candidate> cands, double tolerance, double gap) {
  std::vector<int> owner(points.size(), -1);
  auto uncovered = [&](const Candidate& c) {
    size_t n = 0;
    grid.within(c.centre, c.radius - gap, [&](int i) { n += owner[i] < 0; });
    return n;
  };
  std::vector<int> picked;
  size_t left = points.size();
  std::priority_queue<std::pair<size_t, int>> queue;
  size_t queued = 0;
  while (left) {
    for (; queued < cands.size(); ++queued)
      queue.push({uncovered(cands[queued]), static_cast<int>(queued)});
    while (left && !queue.empty()) {
      auto [count, c] = queue.top();
      queue.pop();
      if (count == 0) {
        queue = {};
        break;
      }
      const size_t now = uncovered(cands[c]);
      if (now < count) {
        queue.push({now, c});
        continue;
      }
      const int id = static_cast<int>(picked.size());
      picked.push_back(c);
      grid.within(cands[c].centre, cands[c].radius - gap, [&](int i) {
        if (owner[i] < 0) owner[i] = id, --left;
      });
    }
    const size_t before = cands.size();
    for (size_t i = 0; i < points.size() && left; ++i)
      if (owner[i] < 0) add_ray_candidates(solid, grid_points[i], tolerance, cands);
    if (cands.size() == before) break;  // nothing left to add: every point is covered
  }
  // Tighten: each point goes to the picked sphere it lies deepest in, then each sphere shrinks
  // to the points it holds. Points stay covered; spheres stick out less.
  std::vector<double> radius(picked.size());
  for (size_t k = 0; k < picked.size(); ++k) radius[k] = cands[picked[k]].radius;
  for (int round = 0; round < 2; ++round) {
    std::vector<double> slack(points.size(), -1);
    for (size_t k = 0; k < picked.size(); ++k)
      grid.within(cands[picked[k]].centre, radius[k] - gap, [&](int i) {
        const double s = radius[k] - gap - (points[i] - cands[picked[k]].centre).norm();
        if (s > slack[i]) slack[i] = s, owner[i] = static_cast<int>(k);
      });
    std::vector<double> reach(picked.size(), -1);
    for (size_t i = 0; i < points.size(); ++i)
      if (owner[i] >= 0)
        reach[owner[i]] =
            std::max(reach[owner[i]], (points[i] - cands[picked[owner[i]]].centre).norm());
    for (size_t k = 0; k < picked.size(); ++k) radius[k] = reach[k] < 0 ? 0 : reach[k] + gap;
  }
  std::vector<Sphere> out;
  for (size_t k = 0; k < picked.size(); ++k)
    if (radius[k] > 0) out.push_back({cands[picked[k]].centre, radius[k]});
  return out;
}

}  // namespace

SphereCover cover_with_spheres(const Solid& solid, const SpherizeOptions& options) {
  if (!(options.tolerance >= 1e-4 && options.tolerance <= 1))
    throw Error("spherize", "tolerance", "must be between 0.1 mm and 1 m");
  if (options.max_spheres < 0 || options.max_spheres > 10000)
    throw Error("spherize", "max_spheres", "must be between 0 (no limit) and 10000");
  if (options.gap < 0 || options.gap > options.tolerance / 2 || !std::isfinite(options.gap))
    throw Error("spherize", "gap", "must be between 0 and half the tolerance");
  const Eigen::AlignedBox3d box = solid.bounds();
  if (box.isEmpty() || !box.sizes().allFinite() || box.sizes().maxCoeff() > 100)
    throw Error("spherize", "geometry", "empty, not finite, or larger than 100 m");
  SphereCover cover;
  double tolerance = options.tolerance;
  for (int attempt = 0; attempt < 40; ++attempt, tolerance *= 1.25) {
    const double gap = options.gap > 0 ? options.gap : tolerance / 16;
    const double area_cells = solid.area() / (gap * gap);
    if (!(area_cells <= 5e7))
      throw Error("spherize", "geometry",
                  "too large a surface for this tolerance (raise --tolerance)");
    // A dropped duplicate lies within lattice * sqrt(3) of the point kept for it: covering the
    // kept points with that much more to spare still covers every surface point.
    const double lattice = gap / 64;
    const std::vector<SurfacePoint> grid = deduplicated(solid.surface_grid(gap), lattice);
    const double spare = gap + lattice * std::sqrt(3.0);
    std::vector<Vector3d> points(grid.size());
    for (size_t i = 0; i < grid.size(); ++i) points[i] = grid[i].position;
    Eigen::AlignedBox3d extent = box;
    extent.extend(box.min() - Vector3d::Constant(gap)).extend(box.max() + Vector3d::Constant(gap));
    const PointGrid index(points, extent, std::max(extent.sizes().maxCoeff() / 48, 4 * gap));
    const std::vector<Candidate> cands = candidates(solid, grid, tolerance);
    cover.spheres = greedy_cover(solid, grid, points, index, cands, tolerance, spare);
    cover.tolerance = tolerance;
    cover.grid_points = points.size();
    cover.candidates = cands.size();
    if (options.max_spheres == 0 || static_cast<int>(cover.spheres.size()) <= options.max_spheres)
      return cover;
  }
  throw Error("spherize", "max_spheres",
              "no cover within " + std::to_string(options.max_spheres) + " spheres");
}

CoverQuality measure_cover(const Solid& solid, const std::vector<Sphere>& spheres,
                           size_t surface_points, uint64_t seed) {
  CoverQuality q;
  std::mt19937_64 rng(seed);
  for (const Vector3d& p : solid.random_surface_points(surface_points, rng)) {
    ++q.checked_points;
    const bool inside = std::any_of(spheres.begin(), spheres.end(), [&](const Sphere& s) {
      return (p - s.center).squaredNorm() <= s.radius * s.radius * (1 + 1e-12);
    });
    q.uncovered_points += !inside;
  }
  // A Fibonacci lattice on each sphere: near-uniform directions.
  constexpr int kPerSphere = 256;
  std::vector<double> reach;
  for (const Sphere& s : spheres) {
    double worst = 0;
    for (int k = 0; k < kPerSphere; ++k) {
      const double z = 1 - (2 * k + 1.0) / kPerSphere;
      const double a = k * M_PI * (3 - std::sqrt(5.0));
      const double rho = std::sqrt(1 - z * z);
      worst = std::max(
          worst, solid.signed_distance(
                     s.center + s.radius * Vector3d(rho * std::cos(a), rho * std::sin(a), z)));
    }
    reach.push_back(worst);
  }
  if (!reach.empty()) {
    q.max_protrusion = *std::max_element(reach.begin(), reach.end());
    std::nth_element(reach.begin(), reach.begin() + reach.size() / 2, reach.end());
    q.median_protrusion = reach[reach.size() / 2];
  }
  return q;
}

}  // namespace armada
