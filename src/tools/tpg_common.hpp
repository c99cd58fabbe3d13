#pragma once
// Shared by armada tpg, armada plan --tpg and armada bench tpg: checkers for the builder's
// threads, the default transit group size, and the build's report lines.
#include <iomanip>
#include <iostream>
#include <memory>
#include <thread>
#include <vector>

#include "armada/tpg/build.hpp"
#include "armada/tpg/tpg_shortcut.hpp"
#include "backends.hpp"

namespace armada::cli {

inline const std::set<std::string> kTpgOptions = {"--method", "--group", "--threads"};

inline int all_cores() { return std::max(1u, std::thread::hardware_concurrency()); }

// One checker per thread, each configured as `args` says (motion options).
inline std::vector<std::unique_ptr<CollisionChecker>> make_checkers(const Args& args,
                                                                    const std::string& backend,
                                                                    const Scene& scene,
                                                                    int threads) {
  std::vector<std::unique_ptr<CollisionChecker>> out;
  for (int t = 0; t < threads; ++t) {
    out.push_back(make_checker(args, backend, scene));
    configure_motion(args, *out.back());
  }
  return out;
}

inline std::vector<CollisionChecker*> raw(const std::vector<std::unique_ptr<CollisionChecker>>& v) {
  std::vector<CollisionChecker*> out;
  for (const auto& c : v) out.push_back(c.get());
  return out;
}

// The SIMD lane count of this machine: transit nodes of one batch.
inline int simd_lanes(const Scene& scene) { return SimdChecker(scene).lanes(); }

// The method (option `method_option`, default transit) and --group (default: the lane count),
// from `args`.
inline TpgBuildOptions tpg_options(const Args& args, const Scene& scene,
                                   const std::string& method_option = "--method") {
  TpgBuildOptions o;
  const std::string method = args.get(method_option, "transit");
  if (!parse_tpg_method(method, o.method))
    args.fail("unknown " + method_option + " '" + method + "' (transit, pointwise)");
  o.group = static_cast<int>(args.integer("--group", simd_lanes(scene)));
  if (o.group > 4096) args.fail("--group must be at most 4096");
  return o;
}

// --threads (default: 1 for simd, all cores for fcl, whose builder the paper ran on 16).
inline int tpg_threads(const Args& args, const std::string& backend) {
  const long t = args.integer("--threads", backend == "fcl" ? all_cores() : 1);
  if (t > 256) args.fail("--threads must be at most 256");
  return static_cast<int>(t);
}

inline void print_tpg_build(const Scene& scene, const TpgBuildOutcome& b) {
  std::cout << "nodes:";
  for (int r = 0; r < scene.robot_count(); ++r)
    std::cout << (r ? ", " : " ") << scene.robots()[r].name << " " << b.stats.nodes[r];
  std::cout << "\n"
            << "edges_before_reduction: " << b.stats.edges_before << "\n"
            << "edges: " << b.stats.edges_after << "\n"
            << "checks: " << b.stats.checks << " (" << b.stats.colliding << " colliding, "
            << b.stats.refined << " transit pairs refined, " << b.stats.flipped
            << " ordered against plan time)\n"
            << std::fixed << std::setprecision(6) << "build_time_s: " << b.stats.build_seconds
            << " (" << b.stats.threads << " thread" << (b.stats.threads > 1 ? "s" : "") << ")\n"
            << std::setprecision(4) << "dt_s: " << b.graph.dt
            << (b.stats.subdivisions ? " (no safe order on the trajectory's grid; halved " +
                                           std::to_string(b.stats.subdivisions) + "x)"
                                     : std::string())
            << "\n"
            << std::setprecision(2) << "trajectory_makespan_s: " << b.stats.trajectory_makespan
            << "\n"
            << "tpg_makespan_s: " << b.stats.makespan << "\n";
}

inline void print_tpg_shortcut(const TpgShortcutStats& s) {
  std::cout << std::fixed << std::setprecision(2)
            << "shortcut_makespan_s: " << s.makespan_after << "\n"
            << "shortcut: " << s.accepted << " of " << s.attempts << " attempts accepted in "
            << std::setprecision(3) << s.seconds << " s\n";
}

inline std::vector<std::pair<std::string, double>> tpg_file_stats(const TpgBuildStats& b) {
  return {{"build_s", b.build_seconds},
          {"threads", static_cast<double>(b.threads)},
          {"checks", static_cast<double>(b.checks)},
          {"edges_before_reduction", static_cast<double>(b.edges_before)},
          {"trajectory_makespan_s", b.trajectory_makespan},
          {"tpg_makespan_s", b.makespan}};
}

}  // namespace armada::cli
