// URDF's boxes, cylinders and spheres as exact solids, and unions of a link's elements.
#include <algorithm>
#include <cmath>

#include "armada/model/solid.hpp"

namespace armada {
namespace {

using Eigen::Vector3d;

// Steps of at most `step` splitting [0, length]: n + 1 values.
std::vector<double> steps(double length, double step) {
  const int n = std::max(1, static_cast<int>(std::ceil(length / step)));
  std::vector<double> out(n + 1);
  for (int i = 0; i <= n; ++i) out[i] = length * i / n;
  return out;
}

class BoxSolid final : public Solid {
 public:
  BoxSolid(const Vector3d& size, const Pose& pose) : half_(size / 2), pose_(pose) {}
  double signed_distance(const Vector3d& p) const override {
    const Vector3d q = (pose_.inverse() * p).cwiseAbs() - half_;
    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
  }
  std::vector<SurfacePoint> surface_grid(double gap) const override {
    // A rectangle's grid with cells of side gap * sqrt(2) leaves no point farther than gap.
    std::vector<SurfacePoint> out;
    for (int axis = 0; axis < 3; ++axis)
      for (int side : {-1, 1}) {
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        for (double a : steps(2 * half_[u], gap * std::sqrt(2.0)))
          for (double b : steps(2 * half_[v], gap * std::sqrt(2.0))) {
            Vector3d local;
            local[axis] = side * half_[axis];
            local[u] = a - half_[u];
            local[v] = b - half_[v];
            out.push_back({pose_ * local, pose_.linear() * (side * Vector3d::Unit(axis))});
          }
      }
    return out;
  }
  std::vector<Vector3d> random_surface_points(size_t count, std::mt19937_64& rng) const override {
    const Vector3d s = 2 * half_;
    const double faces[3] = {s.y() * s.z(), s.z() * s.x(), s.x() * s.y()};
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Vector3d> out;
    for (size_t i = 0; i < count; ++i) {
      const double pick = u(rng) * (faces[0] + faces[1] + faces[2]);
      const int axis = pick < faces[0] ? 0 : pick < faces[0] + faces[1] ? 1 : 2;
      Vector3d local(s.x() * (u(rng) - 0.5), s.y() * (u(rng) - 0.5), s.z() * (u(rng) - 0.5));
      local[axis] = u(rng) < 0.5 ? -half_[axis] : half_[axis];
      out.push_back(pose_ * local);
    }
    return out;
  }
  Eigen::AlignedBox3d bounds() const override {
    Eigen::AlignedBox3d box;
    for (int c = 0; c < 8; ++c)
      box.extend(pose_ * Vector3d(c & 1 ? half_.x() : -half_.x(), c & 2 ? half_.y() : -half_.y(),
                                  c & 4 ? half_.z() : -half_.z()));
    return box;
  }
  double area() const override {
    return 8 * (half_.x() * half_.y() + half_.y() * half_.z() + half_.z() * half_.x());
  }

 private:
  Vector3d half_;
  Pose pose_;
};

class CylinderSolid final : public Solid {
 public:
  CylinderSolid(double radius, double length, const Pose& pose)
      : radius_(radius), half_(length / 2), pose_(pose) {}
  double signed_distance(const Vector3d& p) const override {
    const Vector3d q = pose_.inverse() * p;
    const Eigen::Vector2d d(std::hypot(q.x(), q.y()) - radius_, std::abs(q.z()) - half_);
    return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
  }
  std::vector<SurfacePoint> surface_grid(double gap) const override {
    // Side and caps in (angle, height) and (ring, angle) cells whose sides are at most
    // gap * sqrt(2) long along the surface.
    const double step = gap * std::sqrt(2.0);
    std::vector<SurfacePoint> out;
    const auto ring = [&](double rho, double z, const Vector3d* cap_normal) {
      const int n = std::max(1, static_cast<int>(std::ceil(2 * M_PI * rho / step)));
      for (int k = 0; k < n; ++k) {
        const double a = 2 * M_PI * k / n;
        const Vector3d local(rho * std::cos(a), rho * std::sin(a), z);
        const Vector3d normal = cap_normal ? *cap_normal : Vector3d(std::cos(a), std::sin(a), 0);
        out.push_back({pose_ * local, pose_.linear() * normal});
      }
    };
    for (double z : steps(2 * half_, step)) ring(radius_, z - half_, nullptr);
    for (int side : {-1, 1}) {
      const Vector3d normal(0, 0, side);
      for (double rho : steps(radius_, step)) ring(rho, side * half_, &normal);
    }
    return out;
  }
  std::vector<Vector3d> random_surface_points(size_t count, std::mt19937_64& rng) const override {
    std::uniform_real_distribution<double> u(0, 1);
    const double side = 2 * M_PI * radius_ * 2 * half_, caps = 2 * M_PI * radius_ * radius_;
    std::vector<Vector3d> out;
    for (size_t i = 0; i < count; ++i) {
      const double a = 2 * M_PI * u(rng);
      Vector3d local;
      if (u(rng) * (side + caps) < side) {
        local = Vector3d(radius_ * std::cos(a), radius_ * std::sin(a), half_ * (2 * u(rng) - 1));
      } else {
        const double rho = radius_ * std::sqrt(u(rng));
        local = Vector3d(rho * std::cos(a), rho * std::sin(a), u(rng) < 0.5 ? -half_ : half_);
      }
      out.push_back(pose_ * local);
    }
    return out;
  }
  Eigen::AlignedBox3d bounds() const override {
    Eigen::AlignedBox3d box;
    for (int c = 0; c < 8; ++c)
      box.extend(pose_ * Vector3d(c & 1 ? radius_ : -radius_, c & 2 ? radius_ : -radius_,
                                  c & 4 ? half_ : -half_));
    return box;
  }
  double area() const override { return 2 * M_PI * radius_ * (radius_ + 2 * half_); }

 private:
  double radius_, half_;
  Pose pose_;
};

class SphereSolid final : public Solid {
 public:
  SphereSolid(double radius, const Vector3d& centre) : radius_(radius), centre_(centre) {}
  double signed_distance(const Vector3d& p) const override {
    return (p - centre_).norm() - radius_;
  }
  std::vector<SurfacePoint> surface_grid(double gap) const override {
    // Latitude rings at most gap * sqrt(2) apart along the surface, points on them likewise.
    const double step = gap * std::sqrt(2.0);
    std::vector<SurfacePoint> out;
    for (double polar : steps(M_PI, step / radius_)) {
      const double rho = radius_ * std::sin(polar);
      const int n = std::max(1, static_cast<int>(std::ceil(2 * M_PI * rho / step)));
      for (int k = 0; k < n; ++k) {
        const double a = 2 * M_PI * k / n;
        const Vector3d normal(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a),
                              std::cos(polar));
        out.push_back({centre_ + radius_ * normal, normal});
      }
    }
    return out;
  }
  std::vector<Vector3d> random_surface_points(size_t count, std::mt19937_64& rng) const override {
    std::normal_distribution<double> g(0, 1);
    std::vector<Vector3d> out;
    for (size_t i = 0; i < count; ++i) {
      Vector3d d(g(rng), g(rng), g(rng));
      out.push_back(centre_ + radius_ * d.normalized());
    }
    return out;
  }
  Eigen::AlignedBox3d bounds() const override {
    return {centre_ - Vector3d::Constant(radius_), centre_ + Vector3d::Constant(radius_)};
  }
  double area() const override { return 4 * M_PI * radius_ * radius_; }

 private:
  double radius_;
  Vector3d centre_;
};

class UnionSolid final : public Solid {
 public:
  explicit UnionSolid(std::vector<std::unique_ptr<Solid>> parts) : parts_(std::move(parts)) {}
  double signed_distance(const Vector3d& p) const override {
    double d = std::numeric_limits<double>::infinity();
    for (const auto& s : parts_) d = std::min(d, s->signed_distance(p));
    return d;
  }
  std::vector<SurfacePoint> surface_grid(double gap) const override {
    std::vector<SurfacePoint> out;
    for (const auto& s : parts_) {
      auto part = s->surface_grid(gap);
      out.insert(out.end(), part.begin(), part.end());
    }
    return out;
  }
  std::vector<Vector3d> random_surface_points(size_t count, std::mt19937_64& rng) const override {
    // Split by area, so the union is sampled uniformly as one surface.
    const double total = area();
    std::vector<Vector3d> out;
    for (const auto& s : parts_) {
      auto part = s->random_surface_points(
          static_cast<size_t>(std::ceil(count * (total > 0 ? s->area() / total : 1.0))), rng);
      out.insert(out.end(), part.begin(), part.end());
    }
    return out;
  }
  Eigen::AlignedBox3d bounds() const override {
    Eigen::AlignedBox3d box;
    for (const auto& s : parts_) box.extend(s->bounds());
    return box;
  }
  double area() const override {
    double a = 0;
    for (const auto& s : parts_) a += s->area();
    return a;
  }

 private:
  std::vector<std::unique_ptr<Solid>> parts_;
};

}  // namespace

std::unique_ptr<Solid> make_box_solid(const Vector3d& size, const Pose& pose) {
  return std::make_unique<BoxSolid>(size, pose);
}
std::unique_ptr<Solid> make_cylinder_solid(double radius, double length, const Pose& pose) {
  return std::make_unique<CylinderSolid>(radius, length, pose);
}
std::unique_ptr<Solid> make_sphere_solid(double radius, const Vector3d& centre) {
  return std::make_unique<SphereSolid>(radius, centre);
}
std::unique_ptr<Solid> make_union_solid(std::vector<std::unique_ptr<Solid>> parts) {
  if (parts.size() == 1) return std::move(parts.front());
  return std::make_unique<UnionSolid>(std::move(parts));
}

}  // namespace armada
