#pragma once
// The robots' own meshes as the last word on a trajectory: every link that has a mesh (its URDF
// visual, which for the shipped models is its collision mesh) checked with FCL against the
// scene's obstacles, the other robots' link meshes and its own robot's (the SRDF's pairs), at
// every sample and between samples at a joint resolution. Sphere models are an approximation
// (VAMP's Panda leaves up to 4 cm of its links out); this says what the arm itself clears.
// Links fixed to a robot's base are not checked against obstacles (what the arm stands on
// touches its base's mesh; no motion changes that), only against other robots. Held objects
// are not part of it: both checkers test their exact shapes already.
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "armada/collision/checker.hpp"
#include "armada/scene/scene.hpp"

namespace armada {

struct MeshCheckResult {
  bool collision_free = true;
  // Smallest distance between a link mesh and anything it is checked against, over every
  // checked state (m; 0 when something touches, +infinity when nothing is checked).
  double min_clearance = std::numeric_limits<double>::infinity();
  Contact nearest;       // the pair at min_clearance (the first contact, when one)
  double contact_time = 0;  // s along the trajectory of that contact
  size_t states = 0;        // composite states checked
  size_t links_without_mesh = 0;  // sphere-carrying links with no mesh (not checked here)
};

class MeshChecker {
 public:
  // Loads every link's mesh once. Throws armada::Error naming the model and link when a mesh
  // cannot be read. Keeps a reference to `scene`, which must outlive it.
  explicit MeshChecker(const Scene& scene);
  ~MeshChecker();
  MeshChecker(const MeshChecker&) = delete;
  MeshChecker& operator=(const MeshChecker&) = delete;

  // One composite state: the smallest clearance and its pair (0 and the pair on contact).
  double clearance(const double* q, Contact* nearest);
  // States at t = k dt (a sampled trajectory), and between consecutive ones so that no robot
  // moves more than `resolution` (rad, L1) from one checked state to the next. Stops at the
  // first contact.
  MeshCheckResult check(const std::vector<std::vector<double>>& states, double dt,
                        double resolution);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace armada
