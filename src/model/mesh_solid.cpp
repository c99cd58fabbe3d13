// Distances to triangle meshes, and the solid one encloses.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "armada/model/solid.hpp"

namespace armada {
namespace {

using Eigen::Vector3d;

// Ericson, Real-Time Collision Detection, 5.1.5.
Vector3d nearest_on_triangle(const Vector3d& p, const Vector3d& a, const Vector3d& b,
                             const Vector3d& c) {
  const Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double box_distance2(const Eigen::AlignedBox3d& box, const Vector3d& p) {
  return (box.min() - p).cwiseMax(p - box.max()).cwiseMax(0.0).squaredNorm();
}

// Signed distance to the solid a triangle mesh encloses. Robot meshes exported from CAD are
// often thin covers around hollow insides, several shells, not closed, so the solid is taken
// as everything the outside cannot reach: a voxel grid flood-filled from its border through
// voxels no triangle touches. Cavities, and pockets whose openings are narrower than a voxel,
// count as solid, as they do for collision.
//
// The value returned is an upper bound on the true signed distance, exact outside: there the
// nearest triangle is on the outer boundary. Inside, the depth is the distance to the nearest
// triangle that touches the outside, which the true boundary cannot be nearer than. Within a
// voxel of the outer boundary, where the grid cannot tell inside from outside, the distance is
// taken as positive. Spheres sized by it stick out less than the tolerance, never more, and a
// measured protrusion is never smaller than the true one.

// Nearest-triangle queries through a bounding-box tree: median splits, leaves of at most 4.
class TriangleTree {
 public:
  TriangleTree(const TriangleMesh& mesh, std::vector<int> triangles)
      : mesh_(mesh), order_(std::move(triangles)) {
    if (!order_.empty()) build(0, static_cast<int>(order_.size()));
  }

  double distance(const Vector3d& p) const {
    double best = std::numeric_limits<double>::infinity();
    if (nodes_.empty()) return best;
    int stack[128];  // the tree's depth stays below 64 for any mesh we accept
    int top = 0;
    stack[top++] = 0;
    while (top) {
      const Node& node = nodes_[stack[--top]];
      if (box_distance2(node.box, p) >= best) continue;
      if (node.count) {
        for (int i = node.first; i < node.first + node.count; ++i) {
          const int t = order_[i];
          best = std::min(
              best,
              (p - nearest_on_triangle(p, corner(t, 0), corner(t, 1), corner(t, 2))).squaredNorm());
        }
        continue;
      }
      // Nearer child last, so it is searched first.
      const bool left_first =
          box_distance2(nodes_[node.left].box, p) < box_distance2(nodes_[node.right].box, p);
      stack[top++] = left_first ? node.right : node.left;
      stack[top++] = left_first ? node.left : node.right;
    }
    return std::sqrt(best);
  }

 private:
  struct Node {
    Eigen::AlignedBox3d box;
    int left = 0, right = 0;   // children, when count == 0
    int first = 0, count = 0;  // leaf: order_[first, first + count)
  };
  const Vector3d& corner(int t, int k) const { return mesh_.vertices[mesh_.triangles[t][k]]; }
  Vector3d centroid(int t) const { return (corner(t, 0) + corner(t, 1) + corner(t, 2)) / 3; }

  int build(int first, int count) {
    const int id = static_cast<int>(nodes_.size());
    nodes_.emplace_back();
    Eigen::AlignedBox3d box, centres;
    for (int i = first; i < first + count; ++i) {
      for (int k = 0; k < 3; ++k) box.extend(corner(order_[i], k));
      centres.extend(centroid(order_[i]));
    }
    nodes_[id].box = box;
    if (count <= 4) {
      nodes_[id].first = first;
      nodes_[id].count = count;
      return id;
    }
    int axis = 0;
    centres.sizes().maxCoeff(&axis);
    const int mid = first + count / 2;
    std::nth_element(order_.begin() + first, order_.begin() + mid, order_.begin() + first + count,
                     [&](int a, int b) { return centroid(a)[axis] < centroid(b)[axis]; });
    const int left = build(first, mid - first);
    const int right = build(mid, first + count - mid);
    nodes_[id].left = left;
    nodes_[id].right = right;
    return id;
  }

  const TriangleMesh& mesh_;
  std::vector<int> order_;
  std::vector<Node> nodes_;
};

class MeshSolid final : public Solid {
 public:
  explicit MeshSolid(TriangleMesh mesh) : mesh_(std::move(mesh)) {
    for (const auto& v : mesh_.vertices) bounds_.extend(v);
    for (size_t t = 0; t < mesh_.triangles.size(); ++t) {
      const Vector3d n = (corner(t, 1) - corner(t, 0)).cross(corner(t, 2) - corner(t, 0));
      area_ += 0.5 * n.norm();
      face_normals_.push_back(n.normalized());
    }
    std::vector<int> all(mesh_.triangles.size());
    std::iota(all.begin(), all.end(), 0);
    all_ = std::make_unique<TriangleTree>(mesh_, all);
    classify_voxels();
  }

  double signed_distance(const Vector3d& p) const override {
    const int v = voxel_of(p);
    if (v < 0 || cls_[v] != kInside) return all_->distance(p);
    return -outer_->distance(p);
  }

  std::vector<SurfacePoint> surface_grid(double gap) const override {
    // Each triangle split into n^2 similar ones with edges at most gap * sqrt(3): every point of
    // a triangle lies within (longest edge) / sqrt(3) of a corner.
    const double edge = gap * std::sqrt(3.0);
    std::vector<SurfacePoint> out;
    for (size_t t = 0; t < mesh_.triangles.size(); ++t) {
      const Vector3d a = corner(t, 0), b = corner(t, 1), c = corner(t, 2);
      const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
      const int n = std::max(1, static_cast<int>(std::ceil(longest / edge)));
      for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n - i; ++j)
          out.push_back(
              {a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n), face_normals_[t]});
    }
    return out;
  }

  std::vector<Vector3d> random_surface_points(size_t count, std::mt19937_64& rng) const override {
    std::vector<double> cumulative(mesh_.triangles.size());
    double sum = 0;
    for (size_t t = 0; t < cumulative.size(); ++t)
      cumulative[t] = sum +=
          (corner(t, 1) - corner(t, 0)).cross(corner(t, 2) - corner(t, 0)).norm();
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Vector3d> out;
    if (cumulative.empty()) return out;
    out.reserve(count);
    for (size_t i = 0; i < count; ++i) {
      const size_t t =
          std::min<size_t>(cumulative.size() - 1,
                           std::lower_bound(cumulative.begin(), cumulative.end(), u(rng) * sum) -
                               cumulative.begin());
      double s = u(rng), r = u(rng);
      if (s + r > 1) s = 1 - s, r = 1 - r;
      out.push_back(corner(t, 0) + s * (corner(t, 1) - corner(t, 0)) +
                    r * (corner(t, 2) - corner(t, 0)));
    }
    return out;
  }

  Eigen::AlignedBox3d bounds() const override { return bounds_; }
  double area() const override { return area_; }

 private:
  enum : unsigned char { kOutside = 0, kSurface = 1, kInside = 2 };

  const Vector3d& corner(size_t t, int k) const { return mesh_.vertices[mesh_.triangles[t][k]]; }

  int voxel_of(const Vector3d& p) const {
    const Vector3d c = (p - origin_) / cell_;
    int idx[3];
    for (int k = 0; k < 3; ++k) {
      if (!(c[k] >= 0 && c[k] < dims_[k])) return -1;
      idx[k] = static_cast<int>(c[k]);
    }
    return (idx[0] * dims_[1] + idx[1]) * dims_[2] + idx[2];
  }

  // Calls f(voxel) for each voxel a triangle touches: those whose centre lies within the
  // voxel's half-diagonal of it (every voxel the triangle passes through, and a few more).
  template <typename F>
  void for_voxels_of(size_t t, F&& f) const {
    const double reach = cell_ * std::sqrt(3.0) / 2;
    Eigen::AlignedBox3d box;
    for (int k = 0; k < 3; ++k) box.extend(corner(t, k));
    int lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      lo[k] =
          std::max(0, static_cast<int>(std::floor((box.min()[k] - reach - origin_[k]) / cell_)));
      hi[k] = std::min(dims_[k] - 1,
                       static_cast<int>(std::floor((box.max()[k] + reach - origin_[k]) / cell_)));
    }
    for (int x = lo[0]; x <= hi[0]; ++x)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int z = lo[2]; z <= hi[2]; ++z) {
          const Vector3d centre = origin_ + cell_ * Vector3d(x + 0.5, y + 0.5, z + 0.5);
          const Vector3d n = nearest_on_triangle(centre, corner(t, 0), corner(t, 1), corner(t, 2));
          if ((centre - n).squaredNorm() <= reach * reach) f((x * dims_[1] + y) * dims_[2] + z);
        }
  }

  void classify_voxels() {
    // About 128 voxels along the longest side, none finer than 0.5 mm, and two of margin so
    // the border is outside.
    cell_ = std::max(bounds_.sizes().maxCoeff() / 128, 5e-4);
    origin_ = bounds_.min() - Vector3d::Constant(2 * cell_);
    for (int k = 0; k < 3; ++k)
      dims_[k] = static_cast<int>(std::ceil(bounds_.sizes()[k] / cell_)) + 4;
    cls_.assign(static_cast<size_t>(dims_[0]) * dims_[1] * dims_[2], kInside);
    for (size_t t = 0; t < mesh_.triangles.size(); ++t)
      for_voxels_of(t, [&](int v) { cls_[v] = kSurface; });
    // Flood the outside from a border voxel through voxels no triangle touches.
    std::vector<int> queue{0};
    cls_[0] = kOutside;
    const int strides[3] = {dims_[1] * dims_[2], dims_[2], 1};
    while (!queue.empty()) {
      const int v = queue.back();
      queue.pop_back();
      const int idx[3] = {v / strides[0], (v / strides[1]) % dims_[1], v % dims_[2]};
      for (int k = 0; k < 3; ++k)
        for (int step : {-1, 1}) {
          if (idx[k] + step < 0 || idx[k] + step >= dims_[k]) continue;
          const int w = v + step * strides[k];
          if (cls_[w] == kInside) cls_[w] = kOutside, queue.push_back(w);
        }
    }
    // Surface voxels next to the outside stay ambiguous; the rest of the surface is inside.
    auto touches_outside = [&](int v) {
      const int idx[3] = {v / strides[0], (v / strides[1]) % dims_[1], v % dims_[2]};
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            const int x = idx[0] + dx, y = idx[1] + dy, z = idx[2] + dz;
            if (x < 0 || y < 0 || z < 0 || x >= dims_[0] || y >= dims_[1] || z >= dims_[2])
              return true;
            if (cls_[(x * dims_[1] + y) * dims_[2] + z] == kOutside) return true;
          }
      return false;
    };
    std::vector<int> outer;
    std::vector<int> surface;
    for (size_t v = 0; v < cls_.size(); ++v)
      if (cls_[v] == kSurface) surface.push_back(static_cast<int>(v));
    std::vector<char> near_outside(cls_.size(), 0);
    for (int v : surface) near_outside[v] = touches_outside(v);
    for (int v : surface)
      if (!near_outside[v]) cls_[v] = kInside;
    // The triangles that bound the outside: the inside's depth is measured to them.
    for (size_t t = 0; t < mesh_.triangles.size(); ++t) {
      bool is_outer = false;
      for_voxels_of(t, [&](int v) { is_outer = is_outer || near_outside[v]; });
      if (is_outer) outer.push_back(static_cast<int>(t));
    }
    outer_ = std::make_unique<TriangleTree>(mesh_, outer);
  }

  TriangleMesh mesh_;
  std::vector<Vector3d> face_normals_;
  std::unique_ptr<TriangleTree> all_, outer_;
  Eigen::AlignedBox3d bounds_;
  double area_ = 0;
  Vector3d origin_ = Vector3d::Zero();
  double cell_ = 1;
  int dims_[3] = {1, 1, 1};
  std::vector<unsigned char> cls_;
};

}  // namespace

std::unique_ptr<Solid> make_mesh_solid(TriangleMesh mesh) {
  return std::make_unique<MeshSolid>(std::move(mesh));
}

}  // namespace armada
