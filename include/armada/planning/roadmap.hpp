#pragma once
// A PRM roadmap for one robot alone (self + environment), the graph CBS-MP searches per arm.
//
// Construction: `samples` vertices drawn uniformly in the joint limits (seeded std::mt19937_64)
// and kept only when robot_valid passes (the reference skipped this check). Each vertex then
// chooses its candidate neighbours: the up to `max_neighbors` nearest other vertices within L1
// distance `radius` (ties broken by index). A candidate edge is kept when robot_motion_valid
// passes at the checker's resolution. Edges are undirected and stored once per endpoint, so the
// cap is on a vertex's own outgoing choice (as in the reference): a vertex chosen by many others
// can end up with a total degree above `max_neighbors`.
//
// Continuous joints: vertices hold values in [-pi, pi] (or as given), and an edge's motion
// takes the shortest way round: from v to unwrap_toward(v, w), w moved by whole turns to within
// half a turn of v. Distances are measured the same way, and CBS-MP unwraps its waypoints so
// that the trajectory runs on through +-pi as the checked motions did.
//
// Caching: load_or_build keys a roadmap on everything that changes it (the robot's compiled
// model, its base, the obstacles enabled for it, its attachments, its self-collision link-pair
// filters, the checker's type and resolution, the options) and stores it under one file per
// scene and robot; a file with another key, a bad checksum or a broken layout is ignored and
// rebuilt (and overwritten).
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <vector>

#include "armada/collision/checker.hpp"

namespace armada {

struct RoadmapOptions {
  int samples = 5000;      // valid vertices wanted
  double radius = 4.0;     // L1 neighbour radius (rad; m for prismatic joints)
  int max_neighbors = 25;  // candidate neighbours a vertex chooses itself
  std::uint64_t seed = 1;
  // The backend whose roadmap to use (its cache file and key); empty: the planning checker's.
  // A roadmap is built offline, once per scene: a benchmark hands the baseline the roadmap our
  // checker built, so that both search the same graph. Never built under another's name: when
  // that roadmap is not cached, load_or_build throws.
  std::string builder;
};

struct Roadmap {
  int robot = 0;
  int dof = 0;
  std::vector<double> vertices;             // flat, dof doubles a vertex
  std::vector<std::vector<int>> adjacency;  // neighbours of each vertex, ascending
  double build_time = 0;                    // seconds (of the original build when loaded)
  RoadmapOptions options;
  std::string key;            // cache key it was built with (binary); see roadmap_cache_key
  std::string cache_file;     // file it was loaded from or saved to; empty when nothing is cached
  std::string cache_message;  // why nothing was cached, or what was rebuilt and why

  int size() const { return static_cast<int>(adjacency.size()); }
  const double* vertex(int i) const { return vertices.data() + static_cast<std::size_t>(i) * dof; }
  std::size_t edge_count() const;  // undirected edges
};

// Thrown when a build is stopped through its stop flag; nothing is cached then.
struct RoadmapInterrupted : std::exception {
  const char* what() const noexcept override { return "roadmap build stopped"; }
};

// Builds a roadmap from scratch. Throws armada::Error (source "roadmap") on a bad robot index or
// options. If fewer than `samples` valid vertices turn up within 100 * samples draws, the roadmap
// is smaller. `stop`, when given, is polled between checks (RoadmapInterrupted).
Roadmap build_roadmap(CollisionChecker& checker, int robot, const RoadmapOptions& options,
                      const std::atomic<bool>* stop = nullptr);

// Adds q (a configuration of the roadmap's robot, e.g. a start or goal) as a vertex connected to
// its up to max_neighbors nearest vertices within the radius whose edge is motion-valid (nearest
// first, stopping at max_neighbors edges). Returns the new index, or -1 (roadmap unchanged) when
// q is invalid or no edge is valid.
int connect_vertex(Roadmap& roadmap, CollisionChecker& checker, const double* q);

// Whether vertices a and b lie in one connected component.
bool connected(const Roadmap& roadmap, int a, int b);

// The key load_or_build compares: a canonical byte string of everything that affects the roadmap.
std::string roadmap_cache_key(CollisionChecker& checker, int robot, const RoadmapOptions& options);
// 16 hex digits of a hash of a key, for messages.
std::string roadmap_key_digest(const std::string& key);

// $ARMADA_CACHE_DIR, else ~/.cache/armada/roadmaps; empty when neither can be determined.
std::string default_roadmap_cache_dir();
// The file load_or_build uses in `cache_dir` for this scene and robot (of the roadmap `builder`
// built; empty: the checker's backend, see RoadmapOptions::builder).
std::string roadmap_cache_path(const CollisionChecker& checker, int robot,
                               const std::string& cache_dir, const std::string& builder = "");

// File I/O. save writes atomically (temporary file + rename); false with `error` set on failure.
// load returns false with `error` set when the file is missing, malformed, fails its checksum or
// was built with another key; `out` is then untouched.
bool save_roadmap(const Roadmap& roadmap, const std::string& path, std::string& error);
bool load_roadmap(const std::string& path, const std::string& key, Roadmap& out,
                  std::string& error);

// The cached roadmap when its key matches, else a fresh build that is then saved (overwriting a
// stale file). `cache_dir` empty means default_roadmap_cache_dir(). If the directory cannot be
// created or written, the roadmap is built anyway and cache_message says nothing was cached.
Roadmap load_or_build(CollisionChecker& checker, int robot, const RoadmapOptions& options,
                      const std::string& cache_dir = "", bool* from_cache = nullptr,
                      const std::atomic<bool>* stop = nullptr);

}  // namespace armada
