#pragma once
// The collision-checking interface every planner layer talks to. Two implementations: the SIMD
// checker (armada/collision/simd_checker.hpp) and the FCL baseline (armada/baseline/), so the same
// planner code runs on either and benchmarks compare like with like.
//
// Configurations are flat arrays of doubles: a composite configuration holds every robot's
// joints in scene order (robot r at scene.robots()[r].offset); a robot configuration holds one
// robot's joints. Batches are row-major arrays of `count` such configurations.
//
// Scene changes go through scene(): the checker sees the version counters move and refreshes
// only the caches that depend on what changed.
#include <cstddef>
#include <string>
#include <vector>

#include "armada/collision/sweep.hpp"
#include "armada/scene/scene.hpp"

namespace armada {

enum class ContactKind { kSelf, kEnvironment, kRobot };
const char* contact_kind_name(ContactKind k);  // "self", "env", "robot"

// One colliding pair. Parts are named "robot/link", "attachment:NAME" or the obstacle's name.
struct Contact {
  ContactKind kind;
  std::string first, second;
};

struct RobotPair {
  int a = 0, b = 0;
};

class CollisionChecker {
 public:
  explicit CollisionChecker(Scene scene) : scene_(std::move(scene)) {}
  virtual ~CollisionChecker() = default;
  CollisionChecker(const CollisionChecker&) = delete;
  CollisionChecker& operator=(const CollisionChecker&) = delete;

  // Which implementation this is ("simd", "fcl", ...): for messages and cache file names.
  virtual const char* backend_name() const = 0;

  Scene& scene() { return scene_; }
  const Scene& scene() const { return scene_; }

  // Motion checks come in two modes.
  // Certified (the default): a motion is valid only when every state on the straight line
  // between its ends is collision-free. The line is cut into parts in which no point of any body
  // travels further than sweep_step() (collision/sweep.hpp bounds the travel); each part's middle
  // state is checked with every body inflated by half its travel over the part, which covers
  // the part. A part that fails so is checked at its middle without inflation (a collision
  // there ends the check) and else split in two, down to a margin of kFinestMargin: a motion
  // that comes closer than that to contact is refused.
  // Discrete (the paper's setting): only interpolated states no more than resolution() apart
  // (L1 per robot) are checked; the motion between them is not.
  bool discrete() const { return discrete_; }
  void set_discrete(bool d) { discrete_ = d; }
  static constexpr double kMaxSweepStep = 0.1;
  static constexpr double kFinestMargin = 1e-5;
  double sweep_step() const { return sweep_step_; }
  void set_sweep_step(double s);  // metres, in (0, kMaxSweepStep]; throws Error otherwise
  // Discrete mode: the largest L1 joint distance per robot between consecutive checked states
  // of an edge.
  double resolution() const { return resolution_; }
  void set_resolution(double r) { resolution_ = r; }

  // Batch queries are true only when every configuration is; they stop at the first failure.
  // Filters: a disabled robot-obstacle pair also exempts that robot's attachments; attachments on
  // one robot are always checked against each other.
  // (a) Full check (self, environment, robot-robot, attachments) of composite configurations.
  virtual bool valid(const double* q) = 0;
  virtual bool valid_batch(const double* qs, std::size_t count) = 0;
  // The straight motion a -> b. Certified: all of it, a and b included. Discrete: every
  // interpolated state from a (exclusive; assumed already valid) to b (inclusive).
  bool motion_valid(const double* a, const double* b);

  // (b) One robot alone against itself and the environment (roadmap construction).
  virtual bool robot_valid(int robot, const double* q) = 0;
  virtual bool robot_valid_batch(int robot, const double* qs, std::size_t count) = 0;
  bool robot_motion_valid(int robot, const double* a, const double* b);

  // (c) Robot-robot only, for chosen pairs: result[c * pairs.size() + p] is 1 when pair p
  // collides in composite configuration c.
  virtual std::vector<char> colliding_pairs(const double* qs, std::size_t count,
                                            const std::vector<RobotPair>& pairs) = 0;
  // The same along the straight motion a -> b (composite configurations): result[p] is 1 when
  // pair p may collide anywhere on it (certified), or at one of its interpolated states from a
  // (exclusive) to b (discrete).
  std::vector<char> colliding_pairs_along(const double* a, const double* b,
                                          const std::vector<RobotPair>& pairs);

  // (d) One robot's configurations against the other robots frozen at `others` (a composite
  // configuration; the moving robot's entries in it are ignored). Robot-robot only unless
  // `with_self_and_env`.
  virtual bool robot_valid_against(int robot, const double* qs, std::size_t count,
                                   const double* others, bool with_self_and_env) = 0;

  // (e) Two robots' groups of configurations, every one of robot a's qa[0..na) against every
  // one of robot b's qb[0..nb) (each holds only its robot's joints): true when some pair
  // collides, robot-robot only (attachments included), stopping at the first. False for a
  // disabled pair or a == b. The temporal plan graph's grouped checks (tpg/) rest on it.
  virtual bool groups_collide(int a, const double* qa, std::size_t na, int b, const double* qb,
                              std::size_t nb) = 0;
  // Whether any state on robot a's stretch may collide with any state on robot b's stretch,
  // robot-robot only. A stretch is a polyline of its robot's configurations: the straight
  // lines between consecutive ones (a single configuration: that state).
  // Certified: every pair of states on the two polylines is covered (parts of both inflated by
  // half their travel, failing pairs of parts checked exactly and halved); a pair that comes
  // closer than kFinestMargin to contact counts as colliding, as does a search that would need
  // more than kMaxStretchPairs pairs of parts at once (or more than its first level's pairs).
  // Discrete: the configurations only.
  static constexpr std::size_t kMaxStretchPairs = 1024;
  bool stretches_collide(int a, const double* qa, std::size_t na, int b, const double* qb,
                         std::size_t nb);

  // What collides in one composite configuration: the first contact found, or all of them.
  virtual std::vector<Contact> contacts(const double* q, bool all) = 0;

  // Every straight motion between consecutive ones of `count` composite configurations, as
  // motion_valid would check them one by one (discrete: the first point too). Certified, their
  // parts share batches.
  bool path_valid(const double* points, std::size_t count);

  // Convenience overloads.
  bool valid(const std::vector<double>& q) { return valid(q.data()); }
  bool motion_valid(const std::vector<double>& a, const std::vector<double>& b) {
    return motion_valid(a.data(), b.data());
  }

 protected:
  // The backends' discrete motion checks (their own interpolation and rake).
  virtual bool discrete_motion_valid(const double* a, const double* b) = 0;
  virtual bool discrete_robot_motion_valid(int robot, const double* a, const double* b) = 0;
  // Every body inflated by its margin for the batch queries (valid_batch, robot_valid_batch,
  // colliding_pairs) that follow, until inflate(nullptr). Robot spheres grow by the margin,
  // attached shapes by at least it; obstacles do not change.
  virtual void inflate(const BodyMargins* margins) = 0;
  // Certified checks hand the backend sweep_batch() states at a time, and visit a motion's
  // parts in the rake order of sweep_rake_lanes() lanes (motion.hpp), so that every backend
  // meets them in the same order.
  virtual int sweep_batch() const = 0;
  virtual int sweep_rake_lanes() const = 0;

 public:
  // One part of a line to certify: line `line` (points line and line + 1), middle t, half
  // width h (parameters in [0, 1] along the line). Public for certified_motion.cpp's helpers.
  struct SweepPart {
    int line = 0;
    double t = 0, h = 0;
  };

 private:
  // The certified check of `lines` straight lines whose bodies travel sweep_.travel[l] along
  // line l: free(parts) runs the query on the parts' middle states (states_at) under the
  // margins inflate() has set. Defined (and only used) in certified_motion.cpp.
  template <class Free>
  bool certify(std::size_t lines, Free&& free);
  const SweepRates& rates();
  // The parts' middle states, points[line] + t (points[line + 1] - points[line]) of `dof`
  // joints each, in sweep_.states.
  const double* states_at(const double* points, int dof, const std::vector<SweepPart>& parts);
  void set_ends(const double* a, const double* b, int dof);  // sweep_.ends = {a, b}
  // stretches_collide's certified search (certified_stretches.cpp).
  bool certified_stretches_collide(int a, const double* qa, std::size_t na, int b,
                                   const double* qb, std::size_t nb);

  Scene scene_;
  double resolution_ = 0.1;
  double sweep_step_ = 0.04;
  bool discrete_ = false;
  SweepRates rates_;
  SceneVersions rates_seen_;
  bool rates_ready_ = false;
  // Buffers of the certified checks, kept between queries (no allocation per motion).
  struct SweepBuffers {
    std::vector<BodyMargins> travel;  // per line
    BodyMargins margins;
    std::vector<SweepPart> level, next, batch;
    std::vector<double> states, ends;
    std::vector<double> top;  // per line: the largest travel
    std::vector<int> parts;   // per line: level-0 parts (0: it does not move)
  } sweep_;
};

}  // namespace armada
