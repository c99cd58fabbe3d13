#pragma once
// Building the temporal plan graph (graph.hpp) of a synchronized trajectory.
//
// Every pair of phases of different robots whose segments may collide (the checker's
// stretches_collide, certified unless the checker is discrete) is ordered by an edge. Two ways
// to find those pairs:
// - pointwise (APEX-MR): one check per pair of phases;
// - transit (the paper): k consecutive phases of a robot form a transit node, and one grouped
//   check per pair of transit nodes of different robots says whether any state of one may touch
//   any state of the other. A colliding pair of transit nodes with at least one transit node
//   between them in time is ordered whole, from the earlier to the later (the plan's timing
//   satisfies that order with k steps to spare). Transit nodes at the same or adjacent times (or
//   where the earlier one holds its robot's last phase, which never ends) are refined to their
//   phases: ordering them whole would make one arm wait out the other's k steps, orders of
//   adjacent pairs in both directions would close cycles, and skipping them (as the reference
//   does for pairs at the same time) would break the invariant. Where the whole orders leave no
//   order that fits (below), those pairs are refined to their phases too.
// Orders are read off one reference execution in which no two colliding phases overlap (a
// prioritized coordination of the arms, tpg_internal.hpp), so they cannot close a cycle. Ordering
// pair by pair by the plan's timing does not work: where two arms pass one region at about the
// same steps, the plan's own synchronous timing overlaps colliding phases, and orders taken from
// it close cycles.
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "armada/collision/checker.hpp"
#include "armada/planning/trajectory.hpp"
#include "armada/tpg/graph.hpp"

namespace armada {

enum class TpgMethod { kTransit, kPointwise };
const char* tpg_method_name(TpgMethod m);  // "transit", "pointwise"
bool parse_tpg_method(const std::string& name, TpgMethod& out);

struct TpgBuildOptions {
  TpgMethod method = TpgMethod::kTransit;
  int group = 8;  // phases per transit node (the tools default to the SIMD lane count)
};

struct TpgBuildStats {
  std::vector<int> nodes;  // per robot
  std::size_t edges_before = 0, edges_after = 0;  // type-2, before and after the reduction
  std::uint64_t checks = 0;        // stretches_collide queries
  std::uint64_t colliding = 0;     // of them, how many collided
  std::uint64_t refined = 0;       // transit node pairs refined to phases
  std::uint64_t flipped = 0;       // pairs ordered against the plan's timing
  double build_seconds = 0;        // wall time of the whole build
  double trajectory_makespan = 0;  // seconds
  double makespan = 0;             // the graph's earliest schedule
  int threads = 1;
  int subdivisions = 0;  // the grid was halved this many times (see build_tpg)
};

enum class TpgBuildStatus { kSuccess, kInvalidTrajectory, kCollision, kTargetConflict,
                            kStartConflict, kUnorderable, kCancelled };
const char* tpg_build_status_name(TpgBuildStatus s);

struct TpgBuildOutcome {
  TpgBuildStatus status = TpgBuildStatus::kInvalidTrajectory;
  std::string message;
  Tpg graph;
  TpgBuildStats stats;
};

// Builds the graph of `trajectory` (composite samples on its dt grid; every checker holds the
// same scene, one thread per checker). The trajectory is refused, with a message naming the
// cause, when a sample has the wrong size, it collides (samples or motions between them), or two
// arms end in collision with each other's final poses (no order of execution is safe).
// Where no order keeps every colliding pair of phases apart on the trajectory's grid (two arms
// pass one region so closely that whole steps of theirs cannot be kept apart), the same motion
// (the straight lines between samples) is tried on grids up to kMaxSubdivisions times halved:
// the graph's dt then says which, and stats.subdivisions how often.
inline constexpr int kMaxSubdivisions = 2;
// Longer trajectories are refused (the pairs to check grow with the square of the length);
// grids are subdivided only while they stay within twice this.
inline constexpr std::size_t kMaxTpgSamples = 4096;
// `stop` set: the build ends soon after with kCancelled.
TpgBuildOutcome build_tpg(const std::vector<CollisionChecker*>& checkers,
                          const Trajectory& trajectory, const TpgBuildOptions& options,
                          const std::atomic<bool>* stop = nullptr);

// The same motion (straight lines between samples) on a grid twice as fine: the midpoints
// inserted, dt halved.
Trajectory subdivided_trajectory(const Trajectory& trajectory);

// The nodes of each robot: its samples up to its last moving one.
std::vector<std::vector<std::vector<double>>> tpg_nodes(const Scene& scene,
                                                        const Trajectory& trajectory);

}  // namespace armada
