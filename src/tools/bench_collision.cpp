// armada bench collision: our Table I. The same random samples are checked by the FCL baseline
// and by the SIMD checker in one run; prints microseconds per check and the speedup.
#include <algorithm>
#include <chrono>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <random>
#include <sstream>

#include "armada/baseline/fcl_checker.hpp"
#include "armada/collision/simd_checker.hpp"
#include "armada/common/error.hpp"
#include "armada/scene/scene_loader.hpp"
#include "backends.hpp"
#include "cli.hpp"

namespace {

const char* kUsage =
    "usage: armada bench collision [--samples N] [--motions M] [--env A,B,..] [--csv FILE]\n"
    "  Checks N random composite configurations (default 10000) and N random motions with the\n"
    "  FCL baseline and with armada's SIMD checker; motions both certified (motion: the whole\n"
    "  line, sweep step 0.04 m) and discrete (motion_d: states 0.1 rad apart, the paper's).\n"
    "  Split rows: single_valid / single_coll time N valid and N colliding configurations\n"
    "  (drawn until both are full); vv, vv_d: M motions (default 500) between two valid\n"
    "  configurations, what a planner mostly asks, timed apart as _free and _coll (the vv row\n"
    "  is their mix, weighted by their counts).\n"
    "  Default scenes: panda_two_rod, panda_four, panda_four_bins, panda_single.\n"
    "  Our kernels: AVX-512 where the CPU runs it, else AVX2; ARMADA_SIMD=avx2|avx512 forces "
    "one.\n";

using Clock = std::chrono::steady_clock;

std::vector<double> random_configs(const armada::Scene& scene, int count, std::mt19937_64& rng) {
  std::vector<double> out;
  out.reserve(static_cast<size_t>(count) * scene.dof());
  for (int i = 0; i < count; ++i)
    for (const auto& r : scene.robots())
      for (const auto& j : r.model->joints)
        out.push_back(std::uniform_real_distribution<double>(j.lower, j.upper)(rng));
  return out;
}

struct Timing {
  double us = 0;
  int valid = 0;
};

struct Timings {
  Timing fcl, ours;
};

// Both checkers over every sample, after a short warm-up: the samples in blocks, each block
// timed with one checker and then the other (which goes first alternates), so that a shared
// machine slowing down or speeding up mid-run weighs on both alike. Microseconds per call.
template <class FclCheck, class OursCheck>
Timings time_both(int count, FclCheck fcl, OursCheck ours) {
  constexpr int kBlock = 1000;
  Timings t;
  if (count <= 0) return t;
  for (int i = 0; i < std::min(count, 100); ++i) fcl(i), ours(i);
  double fcl_us = 0, ours_us = 0;
  auto run = [&](auto check, int from, int to, Timing& timing, double& us) {
    const auto start = Clock::now();
    for (int i = from; i < to; ++i) timing.valid += check(i) ? 1 : 0;
    us += std::chrono::duration<double, std::micro>(Clock::now() - start).count();
  };
  for (int from = 0, block = 0; from < count; from += kBlock, ++block) {
    const int to = std::min(count, from + kBlock);
    if (block % 2 == 0) {
      run(fcl, from, to, t.fcl, fcl_us);
      run(ours, from, to, t.ours, ours_us);
    } else {
      run(ours, from, to, t.ours, ours_us);
      run(fcl, from, to, t.fcl, fcl_us);
    }
  }
  t.fcl.us = fcl_us / count;
  t.ours.us = ours_us / count;
  return t;
}

struct Row {
  std::string scene, check;
  Timing fcl, ours;
  int samples = 0;
};

// Uniform configurations split by our checker's verdict: `count` valid and `count` colliding
// ones (fewer when a scene is so crowded that `count` * 1000 draws do not find them). Another
// generator than the one that orders the obstacles, so that the ordering was not tuned on them.
struct Pools {
  std::vector<double> valid, colliding;
  long draws = 0;
};

Pools split_by_validity(const armada::Scene& scene, armada::CollisionChecker& checker, int count,
                        std::mt19937_64& rng) {
  Pools p;
  const int dof = scene.dof();
  const long max_draws = 1000L * count;
  while (p.draws < max_draws && (static_cast<int>(p.valid.size()) < count * dof ||
                                 static_cast<int>(p.colliding.size()) < count * dof)) {
    const auto q = random_configs(scene, 1, rng);
    ++p.draws;
    auto& pool = checker.valid(q.data()) ? p.valid : p.colliding;
    if (static_cast<int>(pool.size()) < count * dof) pool.insert(pool.end(), q.begin(), q.end());
  }
  return p;
}

std::string speedup_text(const Row& r) {
  if (r.samples == 0) return "-";
  std::ostringstream o;
  o << std::fixed << std::setprecision(1) << r.fcl.us / r.ours.us << "x";
  return o.str();
}

// Two timed sets as one row: the per-call mean weighted by the sets' sizes.
Timing mix(const Timing& a, int na, const Timing& b, int nb) {
  Timing t;
  t.us = na + nb > 0 ? (a.us * na + b.us * nb) / (na + nb) : 0;
  t.valid = a.valid + b.valid;
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  armada::cli::Args args(argc, argv, "bench collision",
                         {"--samples", "--motions", "--env", "--csv"}, {});
  if (args.help()) {
    std::cout << kUsage;
    return 0;
  }
  const int samples = static_cast<int>(args.integer("--samples", 10000));
  const int motions = static_cast<int>(args.integer("--motions", 500));
  if (samples < 8 || samples > 10000000) args.fail("--samples: from 8 to 10000000");
  if (motions < 1 || motions > 1000000) args.fail("--motions: from 1 to 1000000");
  const auto scenes = armada::cli::split(
      args.get("--env", "panda_two_rod,panda_four,panda_four_bins,panda_single"), ',');
  std::vector<Row> rows;
  std::string isa;                // our kernels' instruction set, for the table and the CSV
  std::string sweep, resolution;  // the two motion modes
  try {
    for (const auto& name : scenes) {
      const armada::Scene scene = armada::load_scene(name);
      armada::SimdChecker ours(scene);
      armada::FclChecker fcl(scene);
      fcl.set_rake_lanes(ours.lanes());
      isa = ours.isa();
      std::mt19937_64 rng(7);
      const int dof = scene.dof();
      const auto configs = random_configs(scene, samples, rng);
      const auto ends = random_configs(scene, samples, rng);
      const double* q = configs.data();
      const double* e = ends.data();
      std::cerr << "bench collision: " << scene.name() << " (" << samples << " samples)...\n";

      const Timings single = time_both(
          samples, [&](int i) { return fcl.valid(q + i * dof); },
          [&](int i) { return ours.valid(q + i * dof); });
      rows.push_back({scene.name(), "single", single.fcl, single.ours, samples});

      std::mt19937_64 pool_rng(11);
      const Pools pools = split_by_validity(scene, ours, std::max(samples, 2 * motions), pool_rng);
      const int n_valid = static_cast<int>(pools.valid.size()) / dof;
      const int n_colliding = static_cast<int>(pools.colliding.size()) / dof;
      std::cerr << "  " << n_valid << " valid and " << n_colliding << " colliding of "
                << pools.draws << " draws\n";
      const double* qv = pools.valid.data();
      const double* qc = pools.colliding.data();
      const int single_valid = std::min(samples, n_valid);
      const int single_colliding = std::min(samples, n_colliding);
      const Timings sv = time_both(
          single_valid, [&](int i) { return fcl.valid(qv + i * dof); },
          [&](int i) { return ours.valid(qv + i * dof); });
      rows.push_back({scene.name(), "single_valid", sv.fcl, sv.ours, single_valid});
      const Timings sc = time_both(
          single_colliding, [&](int i) { return fcl.valid(qc + i * dof); },
          [&](int i) { return ours.valid(qc + i * dof); });
      rows.push_back({scene.name(), "single_coll", sc.fcl, sc.ours, single_colliding});

      // Eight different configurations per call (one SIMD batch for us).
      const Timings batch = time_both(
          samples / 8, [&](int i) { return fcl.valid_batch(q + 8 * i * dof, 8); },
          [&](int i) { return ours.valid_batch(q + 8 * i * dof, 8); });
      rows.push_back({scene.name(), "batch8", batch.fcl, batch.ours, samples / 8});

      // Both motion modes in one run: certified (the default) and the paper's discrete states.
      sweep = armada::cli::motion_mode(ours);
      for (const bool discrete : {false, true}) {
        ours.set_discrete(discrete);
        fcl.set_discrete(discrete);
        const Timings motion = time_both(
            samples, [&](int i) { return fcl.motion_valid(q + i * dof, e + i * dof); },
            [&](int i) { return ours.motion_valid(q + i * dof, e + i * dof); });
        rows.push_back(
            {scene.name(), discrete ? "motion_d" : "motion", motion.fcl, motion.ours, samples});

        // Valid to valid: start i, end i + half of the pool, split by our verdict.
        const int vv = std::min(motions, n_valid / 2);
        const double* ev = qv + static_cast<std::size_t>(n_valid / 2) * dof;
        std::vector<int> free, colliding;
        for (int i = 0; i < vv; ++i)
          (ours.motion_valid(qv + i * dof, ev + i * dof) ? free : colliding).push_back(i);
        auto time_set = [&](const std::vector<int>& set) {
          return time_both(
              static_cast<int>(set.size()),
              [&](int k) { return fcl.motion_valid(qv + set[k] * dof, ev + set[k] * dof); },
              [&](int k) { return ours.motion_valid(qv + set[k] * dof, ev + set[k] * dof); });
        };
        const Timings tf = time_set(free), tc = time_set(colliding);
        const int nf = static_cast<int>(free.size()), nc = static_cast<int>(colliding.size());
        const std::string vv_name = discrete ? "vv_d" : "vv";
        rows.push_back({scene.name(), vv_name, mix(tf.fcl, nf, tc.fcl, nc),
                        mix(tf.ours, nf, tc.ours, nc), vv});
        rows.push_back({scene.name(), vv_name + "_free", tf.fcl, tf.ours, nf});
        rows.push_back({scene.name(), vv_name + "_coll", tc.fcl, tc.ours, nc});
      }
      resolution = armada::cli::motion_mode(ours);
    }
  } catch (const armada::Error& err) {
    args.fail(err.what());
  }

  std::cout << "\nCollision checking, microseconds per call (" << samples
            << " random samples, the same for both, timed in alternating blocks; our kernels: "
            << isa << ")\nmotion: " << sweep << "; motion_d: " << resolution << "\n"
            << armada::cli::build_flags() << "\n";
  int sw = 18;  // the scene column fits the longest name
  for (const auto& r : rows) sw = std::max<int>(sw, static_cast<int>(r.scene.size()) + 2);
  std::cout << std::left << std::setw(sw) << "scene" << std::setw(13) << "check" << std::right
            << std::setw(12) << "fcl_us" << std::setw(12) << "ours_us" << std::setw(10) << "speedup"
            << std::setw(11) << "valid_fcl" << std::setw(12) << "valid_ours" << std::setw(9)
            << "count"
            << "\n";
  for (const auto& r : rows)
    std::cout << std::left << std::setw(sw) << r.scene << std::setw(13) << r.check << std::right
              << std::fixed << std::setprecision(3) << std::setw(12) << r.fcl.us << std::setw(12)
              << r.ours.us << std::setprecision(1) << std::setw(10) << speedup_text(r)
              << std::setw(11) << r.fcl.valid << std::setw(12) << r.ours.valid << std::setw(9)
              << r.samples << "\n";
  if (args.has("--csv")) {
    std::ofstream csv(args.get("--csv"));
    if (!csv) args.fail(args.get("--csv") + ": cannot write");
    csv << "scene,check,fcl_us,ours_us,speedup,valid_fcl,valid_ours,samples,isa\n";
    for (const auto& r : rows)
      csv << r.scene << "," << r.check << "," << r.fcl.us << "," << r.ours.us << ","
          << (r.samples > 0 ? std::to_string(r.fcl.us / r.ours.us) : "") << "," << r.fcl.valid
          << "," << r.ours.valid << "," << r.samples << "," << isa << "\n";
  }
  return 0;
}
