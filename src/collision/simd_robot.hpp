#pragma once
// Internal: one scene robot compiled for the SIMD kernels, and the per-robot working buffers.
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "armada/collision/primitives.hpp"
#include "armada/scene/scene.hpp"

namespace armada::collision {

// frame[s+1] = frame[parent] * m * Rz(v) (or Tz(v)); m is row-major 3x4. v is q[joint], or
// for a mimic joint multiplier * q[joint] + offset (RobotModel's FkStep).
struct FkStepF {
  int parent = 0;
  int joint = 0;
  bool prismatic = false;
  bool mimic = false;
  float multiplier = 1, offset = 0;
  float m[12];
  Vf lanes[12];  // m broadcast, ready to use as operands
  Vf multiplier_lanes, offset_lanes;
};

// A rigid collision body: a model link with spheres, or an attached object (its exact shape,
// with its sphere cover for the bound).
struct Part {
  std::string name;  // "robot/link" or "attachment:NAME"
  int frame = 0;
  int first = 0, count = 0;  // its spheres
  float bound[4];            // enclosing sphere in the frame: x, y, z, r
  int link = -1;             // model link index, or -1 for an attachment
  int attachment = -1;       // scene attachment index, or -1
  int exact = -1;            // attachments: index of its exact shape
};

// An attached object's exact shape, posed in its part's FK frame. Robot spheres are tested
// against it exactly, obstacles and other attachments shape to shape (convex_overlap).
struct ExactShape {
  ShapeType type = ShapeType::kSphere;
  float m[12];    // shape frame in the FK frame, row-major 3x4
  float half[3];  // box half extents; cylinder/capsule half length in half[2]
  float r = 0;
};

// The shape grown by m on every side. Grown boxes and cylinders contain the shape's
// m-neighbourhood (corners and rims square rather than rounded), as FCL's twin grows them.
inline ExactShape grown(ExactShape e, float m) {
  switch (e.type) {
    case ShapeType::kBox:
      for (float& h : e.half) h += m;
      break;
    case ShapeType::kCylinder:
      e.half[2] += m;
      e.r += m;
      break;
    case ShapeType::kSphere:
    case ShapeType::kCapsule:
      e.r += m;
      break;
  }
  return e;
}

// The per-lane pose of an exact shape: centre and its three axes.
struct ShapePose {
  Vf c[3];
  Vf axes[3][3];
};

// Obstacles of the environment in this robot's base frame, grouped by kind so that each loop
// runs one test without a switch.
struct Aabb {
  float lo[3], hi[3];
};

struct BoxAxes {
  float axes[3][3];  // axes[i] = local axis i in the base frame
};
struct AlignedBox {
  float c[3];  // centre along its orientation's axes
  float half[3];
};

enum class ObstacleKind { kBox, kSphere, kCylinder, kCapsule };

// A (part, obstacle) pair that sampled configurations often find in contact.
struct LikelyHit {
  int part;
  ObstacleKind kind;
  int index;  // in the cache's list of that kind
};

struct ObstacleCache {
  std::vector<SphereObstacle> spheres;
  std::vector<BoxObstacle> boxes;
  std::vector<AxisObstacle> cylinders, capsules;
  // Scene obstacle index of each entry, for contact reports.
  std::vector<int> sphere_ids, box_ids, cylinder_ids, capsule_ids;
  // Each entry's bounding box in the base frame: an obstacle no lane's arm box reaches is
  // skipped whole.
  std::vector<Aabb> sphere_aabbs, box_aabbs, cylinder_aabbs, capsule_aabbs;
  // Parts fixed to the base never move, so their contacts with obstacles are decided once
  // here, (part, scene obstacle) pairs in contact; the kernels then skip those parts.
  std::vector<std::pair<int, int>> static_hits;
  // The pairs a batch most likely collides in, most likely first (see obstacle_order.hpp).
  // The kernels test them before the rest, computing FK only as far as each pair's part, so
  // that a batch colliding there exits before the rest of the arm is placed.
  std::vector<LikelyHit> likely_hits;
  // The distinct orientations of the boxes (a cell's tables and bins mostly share the
  // world's), each as its three axes, and per box its orientation and its centre along those
  // axes. The kernels turn the part bounds into an orientation once per batch and then test
  // them against its boxes as axis-aligned ones, with no rotation per test.
  std::vector<BoxAxes> box_orientations;
  std::vector<int> box_orientation;
  std::vector<AlignedBox> aligned_boxes;
};

struct CompiledRobot {
  int dof = 0;
  int offset = 0;  // in the composite configuration
  std::vector<FkStepF> steps;
  std::vector<float> sx, sy, sz, sr;  // sphere centres in their part's frame, radii
  std::vector<Part> parts;
  // Attachments' shapes; the kernels read `exact`, grown by the scene's padding (as are
  // sphere_r and bound_r; sr and the parts' bounds are the model's own).
  std::vector<ExactShape> exact, exact_unpadded;
  float padding = 0;
  std::vector<std::pair<int, int>> self_pairs;  // part indices
  std::vector<int> moving_parts;                // parts not fixed to the base (frame > 0)
  std::vector<Vf> bound_r;   // part bound radii, broadcast: the kernels' most frequent test
  std::vector<Vf> sphere_r;  // sr (plus padding) broadcast
  float reach = 0;           // bound on |sphere point| in the base frame
  float base[12];            // base pose, row-major 3x4
  ObstacleCache obstacles;
};

// The part pairs checked between robots a < b, as one bit row per part of a over the parts of
// b (`words` 64-bit words a row), so that a loop visits only the pairs both of whose parts
// are near the other robot.
struct PartnerBits {
  int words = 0;
  std::vector<std::uint64_t> bits;
  const std::uint64_t* row(int i) const { return bits.data() + static_cast<size_t>(i) * words; }
};

// Per lane, an axis-aligned box (over a robot's part bounds).
struct LaneBox {
  Vf lo[3], hi[3];
};

// Sphere centres of one robot for one batch, in SoA: spheres first, then part bounds.
// Bounds and shapes are filled for every batch; a part's spheres only once a test needs them
// (`ready` per part), since most part pairs are settled by their bounds.
struct SphereBuffer {
  std::vector<Vf> x, y, z;
  std::vector<ShapePose> shapes;  // one per exact shape
  std::vector<char> ready;        // per part: spheres filled for the current batch
  LaneBox box;                    // world buffers: the box over all part bounds
  void resize(size_t n, size_t exact, size_t parts) {
    x.resize(n);
    y.resize(n);
    z.resize(n);
    shapes.resize(exact);
    ready.assign(parts, 0);
  }
  void forget_spheres() { std::fill(ready.begin(), ready.end(), 0); }
};

}  // namespace armada::collision
