#pragma once
// A link's collision geometry as a solid the sphere generator can query: signed distance (to
// place and size spheres, and to measure how far they stick out) and surface points (to check
// that the spheres cover it). Meshes come through Assimp; URDF boxes, cylinders and spheres are
// exact.
#include <Eigen/Geometry>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "armada/common/pose.hpp"

namespace armada {

struct SurfacePoint {
  Eigen::Vector3d position;
  Eigen::Vector3d normal;  // outward, unit
};

class Solid {
 public:
  virtual ~Solid() = default;
  // Distance to the surface, negative inside.
  virtual double signed_distance(const Eigen::Vector3d& p) const = 0;
  // Points on the surface such that every surface point lies within `gap` of one of them.
  virtual std::vector<SurfacePoint> surface_grid(double gap) const = 0;
  // Points drawn uniformly by area (for checks independent of surface_grid).
  virtual std::vector<Eigen::Vector3d> random_surface_points(size_t count,
                                                             std::mt19937_64& rng) const = 0;
  virtual Eigen::AlignedBox3d bounds() const = 0;
  virtual double area() const = 0;
};

// A closed triangle surface. Vertices are welded (equal within 1 nm) and degenerate triangles
// dropped, so edges can be matched for the sign of the distance.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  // Edges not shared by exactly two triangles: 0 for a closed, manifold surface. The sign of the
  // distance (inside or outside) is only meaningful when it is 0.
  size_t open_edges = 0;
};

// Reads STL, OBJ, DAE (anything Assimp reads), scaled per axis then moved by `pose`. Throws
// armada::Error naming the file on a missing, unreadable, empty or oversized mesh.
TriangleMesh read_mesh_file(const std::string& path, const Eigen::Vector3d& scale,
                            const Pose& pose);
// A URDF's mesh file name as a path: relative to the URDF, absolute, file://, or
// package://PKG/rest found in the nearest folder above the URDF that holds rest (the core has
// no ROS package lookup; a catkin package's root is such a folder). Throws armada::Error
// naming `field` when it names no file.
std::string resolve_mesh_path(const std::string& urdf_path, const std::string& filename,
                              const std::string& field);
// Welds, drops degenerate triangles and counts open edges.
TriangleMesh clean_mesh(std::vector<Eigen::Vector3d> vertices,
                        const std::vector<std::array<int, 3>>& triangles);

// Meshes larger than this are refused before any work: no robot link needs more.
constexpr size_t kMaxMeshTriangles = 2'000'000;

std::unique_ptr<Solid> make_mesh_solid(TriangleMesh mesh);
std::unique_ptr<Solid> make_box_solid(const Eigen::Vector3d& size, const Pose& pose);
// Axis along local z, centred at the pose.
std::unique_ptr<Solid> make_cylinder_solid(double radius, double length, const Pose& pose);
std::unique_ptr<Solid> make_sphere_solid(double radius, const Eigen::Vector3d& centre);
// Several collision elements of one link. Inside, the depth is the deepest part's, which
// underestimates the union's: spheres sized by it stick out less, never more.
std::unique_ptr<Solid> make_union_solid(std::vector<std::unique_ptr<Solid>> parts);

}  // namespace armada
