#pragma once
// A URDF's collision geometry (meshes, boxes, cylinders, spheres) replaced by sphere covers, in
// the form load_robot_model reads; and the SRDF of self-collision pairs to skip.
#include <string>
#include <utility>
#include <vector>

#include "armada/model/robot_model.hpp"
#include "armada/model/spherize.hpp"

namespace armada {

struct LinkSphereReport {
  std::string link;
  std::string geometry;  // what the link's collision was: "mesh", "box", ... or "spheres" (kept)
  std::vector<Sphere> spheres;  // in the link's frame
  double tolerance = 0;         // used
  CoverQuality quality;
  size_t open_edges = 0;  // of its meshes: 0 when closed (the distance's sign is exact)
  // The collision geometry itself as triangles in the link's frame (primitives tessellated,
  // round ones circumscribed), for the SRDF's contact sampling.
  TriangleMesh surface;
};

struct SpherizedUrdf {
  std::string xml;  // the rewritten URDF
  std::vector<LinkSphereReport> links;
  // Links joined by a joint, links without collision geometry skipped (MoveIt's "Adjacent").
  std::vector<std::pair<std::string, std::string>> adjacent;
};

// `out_path` only rebases relative mesh file names of visuals, so they still resolve from the
// written file. Mesh collision file names: relative to the URDF, absolute, file://, or
// package://PKG/... (looked up in a folder PKG above the URDF, then beside it). Throws
// armada::Error naming the link and element on bad input. With `existing`, its spheres are
// checked against the URDF's geometry instead of new ones made (links matched by name).
SpherizedUrdf spherize_urdf(const std::string& urdf_path, const std::string& out_path,
                            const SpherizeOptions& options, size_t check_points,
                            const RobotModel* existing = nullptr);

struct DisabledPair {
  std::string link1, link2;
  std::string reason;  // "Adjacent", "Never" (no contact in any sample) or "Always"
};

// The self-collision pairs a checker may skip: adjacent links, and link pairs whose collision
// geometry (the links' `surface`, as MoveIt's setup assistant uses the meshes, not the spheres)
// is never (or always) in contact over `samples` uniform configurations within the joint limits.
// A cover's spheres overlap where the links they contain never meet; judged on the spheres,
// those pairs would stay checked and refuse states the robot can take.
std::vector<DisabledPair> disabled_collision_pairs(
    const RobotModel& model, const std::vector<LinkSphereReport>& links,
    const std::vector<std::pair<std::string, std::string>>& adjacent, int samples,
    uint64_t seed);
std::string srdf_text(const std::string& robot, const std::vector<DisabledPair>& pairs,
                      int samples);

}  // namespace armada
