// The SIMD checker against the independent double-precision reference and the FCL baseline, on
// every shipped scene (100,000 configurations each, all also run through FCL) and on two of them
// edited to hold every obstacle and attachment shape and every kind of filter. A disagreement
// is allowed only within tolerance of contact:
//   SIMD vs reference: |reference signed clearance| <= kTol.
//   SIMD free, FCL colliding: reference signed clearance >= -kTol.
//   SIMD colliding, FCL free: FCL clearance <= convex slack + kTol (attachments meet obstacles
//     and each other through SimdChecker's separating-axis test, which may call contact up to
//     SimdChecker::kConvexSlack early).
// Motions: a disagreement needs a state of the edge within tolerance of contact.
// Configurations mix uniform samples, named poses perturbed by noise of several sizes, and
// points bisected onto the SIMD checker's own contact boundary, so that many are close to
// contact and a good share are collision-free.
// ARMADA_CROSS_CONFIGS, _FCL_CONFIGS, _MOTIONS, _FCL_MOTIONS and _QUERIES override the sizes.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "armada/baseline/fcl_checker.hpp"
#include "armada/collision/motion.hpp"
#include "armada/collision/simd_checker.hpp"
#include "armada/scene/scene_loader.hpp"
#include "armada/simd/vector.hpp"
#include "support/moving_fingers.hpp"
#include "support/reference_checker.hpp"
#include "support/scene_helpers.hpp"
#include "support/toy_robot.hpp"

namespace armada {
namespace {

constexpr double kTol = 1e-4;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kConfigs = 100000;  // per shipped scene

std::size_t env_count(const char* name, std::size_t fallback) {
  if (const char* v = std::getenv(name); v && *v) return static_cast<std::size_t>(std::atol(v));
  return fallback;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Poses for scenes made in a test rather than shipped (by scene name).
std::map<std::string, std::vector<NamedPose>>& test_scene_poses() {
  static std::map<std::string, std::vector<NamedPose>> poses;
  return poses;
}

std::vector<NamedPose> poses_for(const Scene& scene) {
  const auto it = test_scene_poses().find(scene.name());
  return it != test_scene_poses().end() ? it->second : load_poses(scene.name(), scene);
}

class Sampler {
 public:
  Sampler(const Scene& scene, std::uint64_t seed)
      : scene_(scene), poses_(poses_for(scene)), rng_(seed) {}

  const std::vector<NamedPose>& poses() const { return poses_; }

  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  int index(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

  void clamp(std::vector<double>& q) const {
    for (const auto& r : scene_.robots())
      for (int j = 0; j < r.model->dof(); ++j) {
        const auto& info = r.model->joints[j];
        q[r.offset + j] = std::clamp(q[r.offset + j], info.lower, info.upper);
      }
  }

  std::vector<double> uniform_config() {
    std::vector<double> q(scene_.dof());
    for (const auto& r : scene_.robots())
      for (int j = 0; j < r.model->dof(); ++j)
        q[r.offset + j] = uniform(r.model->joints[j].lower, r.model->joints[j].upper);
    return q;
  }

  // A named pose (each robot, now and then, from another pose), plus Gaussian noise of a size
  // drawn per configuration.
  std::vector<double> near_pose() {
    static constexpr double kSigmas[] = {0.005, 0.02, 0.05, 0.1, 0.2, 0.4};
    const double sigma = kSigmas[index(6)];
    const int main_pose = index(static_cast<int>(poses_.size()));
    std::vector<double> q(scene_.dof());
    std::normal_distribution<double> noise(0.0, sigma);
    for (const auto& r : scene_.robots()) {
      const int p = uniform(0, 1) < 0.7 ? main_pose : index(static_cast<int>(poses_.size()));
      for (int j = 0; j < r.model->dof(); ++j)
        q[r.offset + j] = poses_[p].config[r.offset + j] + noise(rng_);
    }
    clamp(q);
    return q;
  }

  // Close to the boundary of `valid`: bisects the segment between a free and a colliding
  // configuration for a random number of steps and takes either end, so the distance to
  // contact spreads over several orders of magnitude down to ~1e-9 m. Bisecting on the
  // checker under test puts the samples on its boundary, where any offset of its answers
  // shows as the reference's clearance there.
  std::vector<double> boundary(const std::function<bool(const double*)>& valid) {
    for (int attempt = 0; attempt < 10; ++attempt) {
      auto a = near_pose();
      auto b = nearby(a);
      const bool va = valid(a.data());
      if (va == valid(b.data())) continue;
      if (!va) std::swap(a, b);
      std::vector<double> q(a.size());
      auto lerp = [&](double t) {
        for (std::size_t j = 0; j < q.size(); ++j) q[j] = a[j] + (b[j] - a[j]) * t;
      };
      double lo = 0, hi = 1;
      const int steps = 4 + index(27);
      for (int k = 0; k < steps; ++k) {
        const double mid = 0.5 * (lo + hi);
        lerp(mid);
        (valid(q.data()) ? lo : hi) = mid;
      }
      lerp(uniform(0, 1) < 0.5 ? lo : hi);
      return q;
    }
    return near_pose();
  }

  // 15 % uniform, 15 % near the contact boundary (when `valid` is given), the rest near poses.
  std::vector<double> mixed(const std::function<bool(const double*)>& valid = {}) {
    const double u = uniform(0, 1);
    if (u < 0.15) return uniform_config();
    if (valid && u < 0.3) return boundary(valid);
    return near_pose();
  }

  // An end state near `a`: every joint moved by up to +-d, d drawn per motion.
  std::vector<double> nearby(const std::vector<double>& a) {
    static constexpr double kSteps[] = {0.02, 0.1, 0.3, 0.6};
    const double d = kSteps[index(4)];
    std::vector<double> b = a;
    for (double& v : b) v += uniform(-d, d);
    clamp(b);
    return b;
  }

 private:
  const Scene& scene_;
  std::vector<NamedPose> poses_;
  std::mt19937_64 rng_;
};

struct Counts {
  std::size_t simd_free_ref_coll = 0, simd_coll_ref_free = 0, bad = 0;
  double worst = 0;  // largest |clearance| among the disagreements
  void add(bool simd_free, double clearance) {
    (simd_free ? simd_free_ref_coll : simd_coll_ref_free)++;
    worst = std::max(worst, std::abs(clearance));
    if (std::abs(clearance) > kTol) ++bad;
  }
  std::size_t total() const { return simd_free_ref_coll + simd_coll_ref_free; }
};

struct Budget {
  std::size_t configs = kConfigs;  // SIMD vs reference
  std::size_t fcl_configs = kConfigs;
  std::size_t motions = 3000;
  std::size_t fcl_motions = 500;
  std::size_t queries = 4000;  // each of (b), (c), (d); contacts()
};

Budget budget_from_env(Budget b) {
  b.configs = std::max<std::size_t>(1, env_count("ARMADA_CROSS_CONFIGS", b.configs));
  b.fcl_configs = std::min(b.configs, env_count("ARMADA_CROSS_FCL_CONFIGS", b.fcl_configs));
  b.motions = env_count("ARMADA_CROSS_MOTIONS", b.motions);
  b.fcl_motions = std::min(b.motions, env_count("ARMADA_CROSS_FCL_MOTIONS", b.fcl_motions));
  b.queries = std::max<std::size_t>(1, env_count("ARMADA_CROSS_QUERIES", b.queries));
  return b;
}

std::uint64_t seed_of(const std::string& label) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a: the same on every platform
  for (char c : label) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

// (a) single configurations, batches, and motions; SIMD vs reference vs FCL.
void check_full(const Scene& scene, const std::string& label, const Budget& budget) {
  const auto t_start = std::chrono::steady_clock::now();
  const std::size_t configs = budget.configs;
  const int dof = scene.dof();
  SimdChecker simd(scene);
  test::ReferenceChecker ref(scene);
  FclChecker fcl(scene);
  const double convex_slack = scene.attachments().empty() ? 0.0 : SimdChecker::kConvexSlack;
  const double fcl_slack = convex_slack + kTol;
  Sampler sampler(scene, seed_of(label));

  std::vector<double> qs(configs * dof);
  const auto simd_valid = [&](const double* q) { return simd.valid(q); };
  auto t0 = std::chrono::steady_clock::now();
  for (std::size_t c = 0; c < configs; ++c) {
    const auto q = sampler.mixed(simd_valid);
    std::copy(q.begin(), q.end(), qs.begin() + c * dof);
  }
  auto at = [&](std::size_t c) { return qs.data() + c * dof; };

  // Single configurations: SIMD valid() against the reference.
  const double t_sample = seconds_since(t0);
  std::vector<char> ref_ok(configs), simd_ok(configs);
  t0 = std::chrono::steady_clock::now();
  for (std::size_t c = 0; c < configs; ++c) ref_ok[c] = ref.valid(at(c));
  const double t_ref = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  for (std::size_t c = 0; c < configs; ++c) simd_ok[c] = simd.valid(at(c));
  const double t_simd = seconds_since(t0);
  // How close to contact the sample is, on its first 10,000 configurations.
  std::size_t within_mm = 0, within_tol = 0;
  const std::size_t probe = std::min<std::size_t>(configs, 10000);
  for (std::size_t c = 0; c < probe; ++c) {
    const double cl = std::abs(ref.signed_clearance(at(c)));
    within_mm += cl <= 1e-3;
    within_tol += cl <= kTol;
  }
  std::size_t valid_count = 0;
  Counts single;
  for (std::size_t c = 0; c < configs; ++c) {
    valid_count += ref_ok[c];
    if (simd_ok[c] != ref_ok[c]) {
      const double cl = ref.signed_clearance(at(c));
      single.add(simd_ok[c], cl);
      if (std::abs(cl) > kTol && single.bad <= 5)
        ADD_FAILURE() << label << " config " << c << ": simd " << int(simd_ok[c]) << " reference "
                      << int(ref_ok[c]) << " clearance " << cl;
    }
  }
  std::printf(
      "[cross] %s: %zu configs (sampled in %.1f s), valid fraction %.3f, within 1 mm of contact "
      "%.3f, within %.0e m %.4f (reference %.1f us/check, SIMD valid() %.2f us/check)\n",
      label.c_str(), configs, t_sample, double(valid_count) / configs, double(within_mm) / probe,
      kTol, double(within_tol) / probe, 1e6 * t_ref / configs, 1e6 * t_simd / configs);
  std::printf(
      "[cross] %s: SIMD vs reference: %zu disagreements (%zu SIMD-free/ref-colliding, %zu "
      "SIMD-colliding/ref-free), max |clearance| %.3g m, %zu beyond %.0e m\n",
      label.c_str(), single.total(), single.simd_free_ref_coll, single.simd_coll_ref_free,
      single.worst, single.bad, kTol);
  EXPECT_EQ(single.bad, 0u);

  // Batches of 1 .. 2 lanes + 3: valid_batch is the AND of its members.
  {
    std::size_t batches = 0, disagree = 0, bad = 0;
    for (std::size_t c = 0; c < configs;) {
      const std::size_t n =
          std::min<std::size_t>(1 + sampler.index(2 * simd.lanes() + 3), configs - c);
      const bool got = simd.valid_batch(at(c), n);
      bool want = true;
      for (std::size_t i = 0; i < n; ++i) want = want && ref_ok[c + i];
      ++batches;
      if (got != want) {
        ++disagree;
        // SIMD free: every reference collision in it is borderline; SIMD colliding: some
        // member is borderline.
        bool allowed = got;
        for (std::size_t i = 0; i < n; ++i) {
          const double cl = ref.signed_clearance(at(c + i));
          if (got && !ref_ok[c + i] && std::abs(cl) > kTol) allowed = false;
          if (!got && std::abs(cl) <= kTol) allowed = true;
        }
        if (!allowed) {
          ++bad;
          if (bad <= 5)
            ADD_FAILURE() << label << " batch at " << c << " of " << n << ": simd " << got
                          << " reference " << want;
        }
      }
      c += n;
    }
    std::printf(
        "[cross] %s: valid_batch (1..%d configs): %zu batches, %zu disagreements, %zu "
        "beyond tolerance\n",
        label.c_str(), 2 * simd.lanes() + 3, batches, disagree, bad);
    EXPECT_EQ(bad, 0u);
  }

  // FCL on the first fcl_count configurations.
  {
    const std::size_t fcl_count = budget.fcl_configs;
    std::size_t free_coll = 0, coll_free = 0, bad_free_coll = 0, bad_coll_free = 0;
    double worst_free_coll = 0, worst_coll_free = 0;
    t0 = std::chrono::steady_clock::now();
    for (std::size_t c = 0; c < fcl_count; ++c) {
      const bool f = fcl.valid(at(c));
      if (f == static_cast<bool>(simd_ok[c])) continue;
      if (simd_ok[c]) {  // SIMD free, FCL colliding
        ++free_coll;
        const double cl = ref.signed_clearance(at(c));
        worst_free_coll = std::min(worst_free_coll, cl);
        if (cl < -kTol && ++bad_free_coll <= 5)
          ADD_FAILURE() << label << " config " << c
                        << ": SIMD free, FCL colliding, reference clearance " << cl;
      } else {  // SIMD colliding, FCL free
        ++coll_free;
        const double cl = fcl.clearance(at(c));
        worst_coll_free = std::max(worst_coll_free, cl);
        if (cl > fcl_slack && ++bad_coll_free <= 5)
          ADD_FAILURE() << label << " config " << c << ": SIMD colliding, FCL free, FCL clearance "
                        << cl;
      }
    }
    const double t_fcl = seconds_since(t0);
    std::printf(
        "[cross] %s: SIMD vs FCL on %zu of %zu configs (%.0f us/FCL check): %zu SIMD-free/FCL-"
        "colliding (min reference clearance %.3g m, %zu beyond -%.0e), %zu SIMD-colliding/FCL-"
        "free (max FCL clearance %.3g m, %zu beyond %.3g = convex slack %.3g + %.0e)\n",
        label.c_str(), fcl_count, configs, 1e6 * t_fcl / std::max<std::size_t>(1, fcl_count),
        free_coll, worst_free_coll, bad_free_coll, kTol, coll_free, worst_coll_free, bad_coll_free,
        fcl_slack, convex_slack, kTol);
    EXPECT_EQ(bad_free_coll, 0u);
    EXPECT_EQ(bad_coll_free, 0u);
  }

  // Motions between nearby pairs.
  {
    const std::size_t motions = budget.motions;
    const std::size_t fcl_motions = budget.fcl_motions;
    std::size_t ref_valid = 0, disagree = 0, bad = 0, fcl_disagree = 0, fcl_bad = 0;
    std::size_t states_total = 0;
    for (std::size_t m = 0; m < motions; ++m) {
      // A third end right at contact (the last state of an edge is its end).
      std::vector<double> a, b;
      if (m % 3 == 0) {
        b = sampler.boundary(simd_valid);
        a = sampler.nearby(b);
      } else {
        a = sampler.near_pose();
        b = sampler.nearby(a);
      }
      const bool got = simd.motion_valid(a.data(), b.data());
      const bool want = ref.motion_valid(a, b);
      ref_valid += want;
      const auto states = ref.motion_states(a.data(), b.data());
      states_total += states.size();
      if (got != want) {
        ++disagree;
        bool allowed = got;
        for (const auto& s : states) {
          const double cl = ref.signed_clearance(s.data());
          if (got && cl <= 0 && std::abs(cl) > kTol) allowed = false;  // a missed collision
          if (!got && std::abs(cl) <= kTol) allowed = true;            // a borderline one
        }
        if (!allowed && ++bad <= 5)
          ADD_FAILURE() << label << " motion " << m << ": simd " << got << " reference " << want
                        << " (" << states.size() << " states)";
      }
      if (m >= fcl_motions) continue;
      const bool f = fcl.motion_valid(a, b);
      if (f == got) continue;
      ++fcl_disagree;
      // Judged by distances only: re-running a checker on the reference's interpolated states
      // is not enough, each backend rounds the interpolation its own way. SIMD free, FCL
      // colliding: the closest state is within kTol of contact. SIMD colliding, FCL free: some
      // state is within kTol of contact for the reference and within the slack for FCL.
      double min_ref = kInf, min_fcl = kInf;
      bool allowed = false;
      for (const auto& s : states) {
        const double cl = ref.signed_clearance(s.data());
        min_ref = std::min(min_ref, cl);
        if (!got && cl <= kTol) {
          const double fc = fcl.clearance(s);
          min_fcl = std::min(min_fcl, fc);
          if (fc <= fcl_slack) allowed = true;
        }
      }
      if (got) allowed = std::abs(min_ref) <= kTol;
      if (!allowed && ++fcl_bad <= 5)
        ADD_FAILURE() << label << " motion " << m << ": simd " << got << " FCL " << f
                      << ", smallest reference clearance on the edge " << min_ref
                      << ", smallest FCL clearance where the reference is within tolerance "
                      << min_fcl;
    }
    std::printf(
        "[cross] %s: motion_valid: %zu motions (%.1f states on average, valid fraction %.3f): %zu "
        "SIMD/reference disagreements (%zu beyond tolerance); FCL on the first %zu: %zu "
        "disagreements (%zu beyond tolerance)\n",
        label.c_str(), motions, double(states_total) / std::max<std::size_t>(1, motions),
        double(ref_valid) / std::max<std::size_t>(1, motions), disagree, bad, fcl_motions,
        fcl_disagree, fcl_bad);
    EXPECT_EQ(bad, 0u);
    EXPECT_EQ(fcl_bad, 0u);
  }
  std::printf("[cross] %s: %.1f s\n", label.c_str(), seconds_since(t_start));
}

// (b), (c), (d) against the reference.
void check_queries(const Scene& scene, const std::string& label, const Budget& budget) {
  const int dof = scene.dof();
  const int robots = scene.robot_count();
  SimdChecker simd(scene);
  test::ReferenceChecker ref(scene);
  Sampler sampler(scene, seed_of(label) + 1);
  const auto simd_valid = [&](const double* q) { return simd.valid(q); };
  const std::size_t count = budget.queries;

  // (b) robot_valid / robot_valid_batch / robot_motion_valid.
  {
    std::size_t checks = 0, valid = 0, bad = 0, disagree = 0, batch_bad = 0, motion_disagree = 0,
                motion_bad = 0;
    for (std::size_t i = 0; i < count; ++i) {
      const int r = sampler.index(robots);
      const auto& rb = scene.robots()[r];
      const int rdof = rb.model->dof();
      // A third of them near this robot's own contact boundary.
      const auto q = sampler.index(3) == 0 ? sampler.boundary([&](const double* c) {
        return simd.robot_valid(r, c + rb.offset);
      })
                                           : sampler.mixed();
      const double* qr = q.data() + rb.offset;
      const bool got = simd.robot_valid(r, qr), want = ref.robot_valid(r, qr);
      ++checks;
      valid += want;
      if (got != want) {
        ++disagree;
        const double cl = ref.robot_signed_clearance(r, qr);
        if (std::abs(cl) > kTol && ++bad <= 5)
          ADD_FAILURE() << label << " robot_valid(" << r << "): simd " << got << " reference "
                        << want << " clearance " << cl;
      }
      // A batch of this robot's configurations from several composite samples.
      const int n = 1 + sampler.index(2 * simd.lanes() + 3);
      std::vector<double> batch;
      bool batch_want = true, borderline = false;
      for (int k = 0; k < n; ++k) {
        const auto c = sampler.mixed();
        batch.insert(batch.end(), c.begin() + rb.offset, c.begin() + rb.offset + rdof);
        const double* p = batch.data() + k * rdof;
        batch_want = batch_want && ref.robot_valid(r, p);
        borderline = borderline || std::abs(ref.robot_signed_clearance(r, p)) <= kTol;
      }
      if (simd.robot_valid_batch(r, batch.data(), n) != batch_want && !borderline &&
          ++batch_bad <= 5)
        ADD_FAILURE() << label << " robot_valid_batch(" << r << ", " << n << ")";
      // A motion of this robot alone, ending at q (often right at contact).
      if (i % 4 == 0) {
        const auto start = sampler.nearby(q);
        const double* ar = start.data() + rb.offset;
        const bool mg = simd.robot_motion_valid(r, ar, qr), mw = ref.robot_motion_valid(r, ar, qr);
        if (mg != mw) {
          ++motion_disagree;
          const int ns = robot_motion_state_count(*rb.model, ar, qr, ref.resolution());
          bool allowed = false;
          std::vector<double> s(rdof);
          for (int k = 1; k <= ns; ++k) {
            for (int j = 0; j < rdof; ++j) s[j] = ar[j] + (qr[j] - ar[j]) * k / ns;
            if (std::abs(ref.robot_signed_clearance(r, s.data())) <= kTol) allowed = true;
          }
          if (!allowed && ++motion_bad <= 5)
            ADD_FAILURE() << label << " robot_motion_valid(" << r << "): simd " << mg
                          << " reference " << mw;
        }
      }
    }
    std::printf(
        "[cross] %s: robot_valid: %zu checks, valid fraction %.3f, %zu disagreements "
        "(%zu beyond tolerance); batches beyond tolerance %zu; robot motions %zu "
        "disagreements (%zu beyond tolerance)\n",
        label.c_str(), checks, double(valid) / checks, disagree, bad, batch_bad, motion_disagree,
        motion_bad);
    EXPECT_EQ(bad, 0u);
    EXPECT_EQ(batch_bad, 0u);
    EXPECT_EQ(motion_bad, 0u);
  }

  // (c) colliding_pairs: every pair, both orders, batches of 1 .. 2 lanes + 3.
  {
    std::vector<RobotPair> pairs;
    for (int a = 0; a < robots; ++a)
      for (int b = 0; b < robots; ++b)
        if (a != b) pairs.push_back({a, b});
    if (pairs.empty()) {
      std::printf("[cross] %s: colliding_pairs skipped (one robot)\n", label.c_str());
    } else {
      std::size_t entries = 0, hits = 0, disagree = 0, bad = 0;
      for (std::size_t done = 0; done < count;) {
        const std::size_t n = 1 + sampler.index(2 * simd.lanes() + 3);
        std::vector<double> qs;
        for (std::size_t k = 0; k < n; ++k) {
          // A third of them near the contact boundary of one robot pair.
          const RobotPair pair = pairs[sampler.index(static_cast<int>(pairs.size()))];
          const auto q = sampler.index(3) == 0 ? sampler.boundary([&](const double* c) {
            return !simd.colliding_pairs(c, 1, {pair})[0];
          })
                                               : sampler.mixed();
          qs.insert(qs.end(), q.begin(), q.end());
        }
        const auto got = simd.colliding_pairs(qs.data(), n, pairs);
        const auto want = ref.colliding_pairs(qs.data(), n, pairs);
        EXPECT_EQ(got.size(), n * pairs.size());
        for (std::size_t k = 0; k < n; ++k)
          for (std::size_t p = 0; p < pairs.size(); ++p) {
            const std::size_t e = k * pairs.size() + p;
            ++entries;
            hits += want[e];
            if (got[e] == want[e]) continue;
            ++disagree;
            const double cl = ref.query_clearance(qs.data() + k * dof, {}, {pairs[p]});
            if (std::abs(cl) > kTol && ++bad <= 5)
              ADD_FAILURE() << label << " colliding_pairs (" << pairs[p].a << ", " << pairs[p].b
                            << "): simd " << int(got[e]) << " reference " << int(want[e])
                            << " clearance " << cl;
          }
        done += n;
      }
      std::printf(
          "[cross] %s: colliding_pairs: %zu entries, colliding fraction %.3f, %zu "
          "disagreements (%zu beyond tolerance)\n",
          label.c_str(), entries, double(hits) / entries, disagree, bad);
      EXPECT_EQ(bad, 0u);
    }
  }

  // (d) robot_valid_against: frozen others reused for several calls (the SIMD checker caches
  // their spheres), and after base moves applied to both checkers.
  {
    std::size_t calls = 0, valid = 0, disagree = 0, bad = 0;
    auto run = [&](std::size_t n_calls) {
      std::vector<double> others = sampler.mixed(simd_valid);
      for (std::size_t i = 0; i < n_calls; ++i) {
        if (sampler.index(4) == 0) others = sampler.mixed(simd_valid);
        const int r = sampler.index(robots);
        const auto& rb = scene.robots()[r];
        const int rdof = rb.model->dof();
        const bool with = sampler.index(2) == 0;
        const int n = 1 + sampler.index(2 * simd.lanes() + 3);
        std::vector<double> qs;
        for (int k = 0; k < n; ++k) {
          // Near the frozen others, anywhere, or at the contact boundary of this very query.
          const double u = sampler.uniform(0, 1);
          const auto c = u < 0.4   ? sampler.nearby(others)
                         : u < 0.7 ? sampler.mixed()
                                   : sampler.boundary([&](const double* x) {
                                       return simd.robot_valid_against(r, x + rb.offset, 1,
                                                                       others.data(), with);
                                     });
          qs.insert(qs.end(), c.begin() + rb.offset, c.begin() + rb.offset + rdof);
        }
        const bool got = simd.robot_valid_against(r, qs.data(), n, others.data(), with);
        const bool want = ref.robot_valid_against(r, qs.data(), n, others.data(), with);
        ++calls;
        valid += want;
        if (got == want) continue;
        ++disagree;
        std::vector<RobotPair> pairs;
        for (int o = 0; o < robots; ++o)
          if (o != r) pairs.push_back({r, o});
        std::vector<int> self_env;
        if (with) self_env.push_back(r);
        bool allowed = false;
        std::vector<double> composite = others;
        for (int k = 0; k < n; ++k) {
          std::copy(qs.begin() + k * rdof, qs.begin() + (k + 1) * rdof,
                    composite.begin() + rb.offset);
          if (std::abs(ref.query_clearance(composite.data(), self_env, pairs)) <= kTol)
            allowed = true;
        }
        if (!allowed && ++bad <= 5)
          ADD_FAILURE() << label << " robot_valid_against(" << r << ", " << n
                        << ", with_self_and_env " << with << "): simd " << got << " reference "
                        << want;
      }
    };
    run(count);
    // Move every base a little, in both checkers, and check again (stale caches would show).
    for (int r = 0; r < robots; ++r) {
      Pose base = scene.robots()[r].base;
      base.translation() += Eigen::Vector3d(0.03 * (r + 1), -0.02, 0.01);
      simd.scene().set_base(r, base);
      ref.scene().set_base(r, base);
    }
    run(count / 2);
    std::printf(
        "[cross] %s: robot_valid_against: %zu calls (before and after base moves), valid "
        "fraction %.3f, %zu disagreements (%zu beyond tolerance)\n",
        label.c_str(), calls, double(valid) / calls, disagree, bad);
    EXPECT_EQ(bad, 0u);
  }
}

// Scene edits applied to both checkers, each followed by a round of comparisons: the SIMD
// checker refreshes its caches from the scene's version counters, so a stale cache shows as
// disagreements far from contact.
void check_edits(const Scene& scene, const std::string& label, const Budget& budget) {
  SimdChecker simd(scene);
  test::ReferenceChecker ref(scene);
  Sampler sampler(scene, seed_of(label) + 3);
  const auto simd_valid = [&](const double* q) { return simd.valid(q); };
  const std::size_t per_edit = std::max<std::size_t>(50, budget.queries / 8);
  std::size_t checks = 0, disagree = 0, bad = 0;
  auto compare = [&](const std::string& edit) {
    for (std::size_t i = 0; i < per_edit; ++i) {
      const auto q = sampler.mixed(simd_valid);
      ++checks;
      if (simd.valid(q.data()) != ref.valid(q.data())) {
        ++disagree;
        const double cl = ref.signed_clearance(q.data());
        if (std::abs(cl) > kTol && ++bad <= 5)
          ADD_FAILURE() << label << " after " << edit << ": valid() disagrees, clearance " << cl;
      }
      // The batch kernel and the single-robot path as well.
      std::vector<double> pair = q;
      const auto other = sampler.mixed();
      pair.insert(pair.end(), other.begin(), other.end());
      if (simd.valid_batch(pair.data(), 2) != ref.valid_batch(pair.data(), 2)) {
        ++disagree;
        if (std::abs(ref.signed_clearance(q.data())) > kTol &&
            std::abs(ref.signed_clearance(other.data())) > kTol && ++bad <= 5)
          ADD_FAILURE() << label << " after " << edit << ": valid_batch() disagrees";
      }
      const int r = sampler.index(scene.robot_count());
      const double* qr = q.data() + scene.robots()[r].offset;
      if (simd.robot_valid(r, qr) != ref.robot_valid(r, qr)) {
        ++disagree;
        const double cl = ref.robot_signed_clearance(r, qr);
        if (std::abs(cl) > kTol && ++bad <= 5)
          ADD_FAILURE() << label << " after " << edit << ": robot_valid(" << r
                        << ") disagrees, clearance " << cl;
      }
    }
  };
  auto both = [&](auto&& change) {
    change(simd.scene());
    change(ref.scene());
  };
  compare("nothing");
  both([](Scene& s) {
    s.set_base(0, s.robots()[0].base * pose_from_xyz_rpy({0.05, 0.02, 0}, {0, 0, 0.3}));
  });
  compare("set_base");
  const std::string first = scene.obstacles().front().name;
  both([&](Scene& s) {
    s.move_obstacle(first, pose_from_xyz_rpy({0, 0, 0.03}, {0, 0, 0}) * s.obstacles().front().pose);
  });
  compare("move_obstacle");
  both([](Scene& s) {
    Obstacle o;
    o.name = "extra_ball";
    o.shape.type = ShapeType::kSphere;
    o.shape.radius = 0.1;
    o.pose = pose_from_xyz_rpy({0.0, 0.1, 0.6}, {0, 0, 0});
    s.add_obstacle(o);
  });
  compare("add_obstacle");
  const std::string last = scene.obstacles().back().name;
  both([&](Scene& s) { s.remove_obstacle(last); });
  compare("remove_obstacle");
  both([](Scene& s) {
    Attachment a;
    a.name = "extra_box";
    a.robot = s.robot_count() - 1;
    a.link = "panda_hand";
    a.shape.type = ShapeType::kBox;
    a.shape.size = {0.04, 0.2, 0.04};
    a.pose = pose_from_xyz_rpy({0, 0, 0.11}, {0, 0, 0});
    a.allowed_contacts = {"panda_leftfinger", "panda_rightfinger"};
    s.attach(a);
  });
  compare("attach");
  both([](Scene& s) { s.set_allowed_contact("extra_box", "panda_leftfinger", false); });
  compare("set_allowed_contact");  // the box now always touches that finger
  both([](Scene& s) { s.set_allowed_contact("extra_box", "panda_leftfinger", true); });
  compare("set_allowed_contact back");
  if (!scene.attachments().empty()) {
    const std::string att = scene.attachments().front().name;
    both([&](Scene& s) { s.detach(att); });
    compare("detach");
  }
  both([&](Scene& s) {
    s.set_robot_obstacle_enabled(0, s.obstacles().front().name, false);
    s.set_link_pair_enabled(0, "panda_link5", 0, "panda_hand", false);
    if (s.robot_count() > 1) {
      s.set_robot_pair_enabled(0, 1, false);
      s.set_link_pair_enabled(s.robot_count() - 1, "panda_hand", 0, "panda_link7", false);
    }
  });
  compare("filters off");
  both([&](Scene& s) {
    s.set_robot_obstacle_enabled(0, s.obstacles().front().name, true);
    if (s.robot_count() > 1) s.set_robot_pair_enabled(0, 1, true);
  });
  compare("filters back on");
  std::printf(
      "[cross] %s: scene edits: %zu configurations after each of the edits, %zu disagreements (%zu "
      "beyond tolerance)\n",
      label.c_str(), checks, disagree, bad);
  EXPECT_EQ(bad, 0u);
}

// contacts(): every contact SIMD reports is a pair within kTol of contact in the reference,
// every pair the reference has deeper than kTol is reported, and the first-contact form
// reports exactly one contact when the configuration collides.
void check_contacts(const Scene& scene, const std::string& label, const Budget& budget) {
  SimdChecker simd(scene);
  test::ReferenceChecker ref(scene);
  Sampler sampler(scene, seed_of(label) + 2);
  const auto simd_valid = [&](const double* q) { return simd.valid(q); };
  auto same = [](const Contact& a, const Contact& b) {
    return a.kind == b.kind && ((a.first == b.first && a.second == b.second) ||
                                (a.first == b.second && a.second == b.first));
  };
  auto describe = [](const Contact& c) {
    return std::string(contact_kind_name(c.kind)) + " " + c.first + " / " + c.second;
  };
  std::size_t configs = 0, reported = 0, extra = 0, missing = 0, first_bad = 0, bad = 0;
  for (std::size_t i = 0; i < budget.queries; ++i) {
    const auto q = sampler.mixed(simd_valid);
    const auto got = simd.contacts(q.data(), true);
    const auto first = simd.contacts(q.data(), false);
    const auto near = ref.near_contacts(q.data(), kTol);
    ++configs;
    reported += got.size();
    for (const auto& c : got) {
      const bool known =
          std::any_of(near.begin(), near.end(), [&](const auto& n) { return same(n.contact, c); });
      if (known) continue;
      ++extra;
      if (++bad <= 5) ADD_FAILURE() << label << ": SIMD contact not in reference: " << describe(c);
    }
    for (const auto& n : near) {
      if (n.distance > -kTol) continue;
      if (std::any_of(got.begin(), got.end(), [&](const auto& c) { return same(n.contact, c); }))
        continue;
      ++missing;
      if (++bad <= 5)
        ADD_FAILURE() << label << ": reference contact " << describe(n.contact) << " at "
                      << n.distance << " m not reported by SIMD";
    }
    const bool collides = !simd.valid(q.data());
    const bool first_ok = first.size() == (collides ? 1u : 0u) && got.empty() == !collides &&
                          (first.empty() || std::any_of(got.begin(), got.end(), [&](const auto& c) {
                             return same(first[0], c);
                           }));
    // valid() runs the single-configuration kernel, contacts() the batch one: they may differ
    // right at contact.
    if (!first_ok && std::abs(ref.signed_clearance(q.data())) > kTol && ++first_bad <= 5)
      ADD_FAILURE() << label << ": contacts(q, false) gave " << first.size() << ", contacts(q, "
                    << "true) " << got.size() << ", valid() " << !collides;
  }
  std::printf(
      "[cross] %s: contacts: %zu configs, %zu contacts reported, %zu not in the "
      "reference, %zu reference contacts deeper than %.0e m missed, %zu first-contact "
      "mismatches\n",
      label.c_str(), configs, reported, extra, missing, kTol, first_bad);
  EXPECT_EQ(extra, 0u);
  EXPECT_EQ(missing, 0u);
  EXPECT_EQ(first_bad, 0u);
}

Shape make_shape(ShapeType type, Eigen::Vector3d size, double radius, double length) {
  Shape s;
  s.type = type;
  s.size = size;
  s.radius = radius;
  s.length = length;
  return s;
}

// A shipped scene with everything the shipped scenes lack: obstacles of every shape at oblique
// poses, attachments of every shape (two on one robot, allowed contacts beyond the link they
// hang on), link pairs and robot-obstacle pairs switched off and on, a tilted base and, with
// four robots, a robot pair switched off.
Scene edited_scene(const std::string& name) {
  Scene s = load_scene(name);
  const Eigen::Vector3d none = Eigen::Vector3d::Zero();
  s.add_obstacle({"ball", make_shape(ShapeType::kSphere, none, 0.07, 0),
                  pose_from_xyz_rpy({0.0, 0.5, 0.4}, {0, 0, 0})});
  s.add_obstacle({"pipe", make_shape(ShapeType::kCylinder, none, 0.04, 0.6),
                  pose_from_xyz_rpy({0.0, -0.5, 0.5}, {0.4, 1.2, 0.3})});
  s.add_obstacle({"pill", make_shape(ShapeType::kCapsule, none, 0.05, 0.3),
                  pose_from_xyz_rpy({0.05, 0.0, 1.05}, {1.0, 0.2, -0.5})});
  s.add_obstacle({"crate", make_shape(ShapeType::kBox, {0.2, 0.12, 0.16}, 0, 0),
                  pose_from_xyz_rpy({0.0, 0.05, 0.22}, {0.3, -0.2, 0.9})});
  for (const auto& a : std::vector<Attachment>(s.attachments())) s.detach(a.name);
  s.attach({"tray",
            0,
            "panda_hand",
            make_shape(ShapeType::kBox, {0.05, 0.18, 0.06}, 0, 0),
            pose_from_xyz_rpy({0, 0, 0.1}, {0, 0, 0.2}),
            {"panda_leftfinger", "panda_rightfinger"}});
  s.attach({"stick",
            0,
            "panda_link8",
            make_shape(ShapeType::kCapsule, none, 0.015, 0.3),
            pose_from_xyz_rpy({0, 0, 0.2}, {0, M_PI / 2, 0}),
            {}});
  s.attach({"bar",
            1,
            "panda_link8",
            make_shape(ShapeType::kCapsule, none, 0.02, 0.4),
            pose_from_xyz_rpy({0, 0, 0.12}, {M_PI / 2, 0, 0}),
            {}});
  s.attach({"can",
            1,
            "panda_link5",
            make_shape(ShapeType::kCylinder, none, 0.03, 0.12),
            pose_from_xyz_rpy({0, 0.1, -0.1}, {0, 0, 0}),
            {"panda_link4", "panda_link6"}});
  s.attach({"bead",
            1,
            "panda_hand",
            make_shape(ShapeType::kSphere, none, 0.025, 0),
            pose_from_xyz_rpy({0, 0, 0.2}, {0, 0, 0}),
            {}});
  s.set_link_pair_enabled(0, "panda_link0", 0, "panda_link4", true);
  s.set_link_pair_enabled(0, "panda_link5", 0, "panda_hand", false);
  s.set_link_pair_enabled(0, "panda_hand", 1, "panda_hand", false);
  s.set_robot_obstacle_enabled(1, "table_segment_0", false);
  Pose base = s.robots()[1].base;
  base.linear() = base.linear() * pose_from_xyz_rpy(none, {0.05, -0.04, 0.0}).linear();
  base.translation() += Eigen::Vector3d(0.02, -0.03, 0.0);
  s.set_base(1, base);
  if (s.robot_count() >= 4) s.set_robot_pair_enabled(0, 2, false);
  return s;
}

// Configurations and motions, robot queries and contacts, on one budget.
void check_all(const Scene& scene, const std::string& label, const Budget& b) {
  check_full(scene, label, b);
  check_queries(scene, label, b);
  check_contacts(scene, label, b);
}

class CrossCheck : public ::testing::TestWithParam<std::string> {};

TEST_P(CrossCheck, ValidAndMotionValid) {
  check_full(load_scene(GetParam()), GetParam(), budget_from_env(Budget{}));
}

TEST_P(CrossCheck, RobotQueries) {
  check_queries(load_scene(GetParam()), GetParam(), budget_from_env(Budget{}));
}

TEST_P(CrossCheck, Contacts) {
  Budget b;
  b.queries = 2000;
  check_contacts(load_scene(GetParam()), GetParam(), budget_from_env(b));
}

TEST_P(CrossCheck, SceneEdits) {
  check_edits(load_scene(GetParam()), GetParam(), budget_from_env(Budget{}));
}

INSTANTIATE_TEST_SUITE_P(ShippedScenes, CrossCheck,
                         ::testing::Values("panda_two", "panda_two_rod", "panda_four",
                                           "panda_four_bins"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

// The scenes of other sphere models and larger teams: Kinova Gen3s, a mixed team, eight arms and
// the containing Panda. Their robots carry up to 3.4x VAMP's Panda's spheres, so on a fifth of
// the budget.
class CrossCheckModels : public ::testing::TestWithParam<std::string> {};

TEST_P(CrossCheckModels, ValidMotionQueriesAndContacts) {
  check_all(load_scene(GetParam()), GetParam(), budget_from_env({20000, 5000, 600, 100, 1000}));
}

INSTANTIATE_TEST_SUITE_P(ShippedScenes, CrossCheckModels,
                         ::testing::Values("gen3_three", "mixed_four", "panda_eight",
                                           "panda_four_contained"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

// Robots with mimic joints, whose FK steps outnumber their degrees of freedom: two Pandas whose
// fingers move (the second through <mimic>) on panda_two's table, and two toy robots (a mimic
// finger on a slide, a mimic master later in the tree, a mimic of a mimic) among obstacles.
TEST(CrossCheckMimicJoints, PandasWithMovingFingers) {
  armada_test::TempDir dir;
  const Scene scene = armada_test::panda_two_with_moving_fingers(dir);
  const Scene two = load_scene("panda_two");
  // panda_two's poses with the fingers closed, half and fully open in turn.
  std::vector<NamedPose> poses;
  for (const NamedPose& p : load_poses("panda_two", two)) {
    NamedPose with_fingers{p.name, {}};
    for (int r = 0; r < 2; ++r) {
      with_fingers.config.insert(with_fingers.config.end(), p.config.begin() + 7 * r,
                                 p.config.begin() + 7 * (r + 1));
      with_fingers.config.push_back(0.02 * static_cast<double>((poses.size() + r) % 3));
    }
    poses.push_back(with_fingers);
  }
  test_scene_poses()["panda_two_fingers"] = poses;
  check_all(scene, "panda_two_fingers", budget_from_env({20000, 5000, 600, 100, 1000}));
}

TEST(CrossCheckMimicJoints, ToyRobots) {
  armada_test::TempDir dir;
  // Adjacent links overlap in the toy: their pairs are off, as an SRDF generator would leave them.
  std::string srdf = "<robot name=\"toy\">";
  for (const char* pair : {"base upper", "upper slider", "slider wrist", "wrist tip", "base side",
                           "base twin", "twin twin_tip", "slider finger"}) {
    const std::string p(pair);
    const size_t space = p.find(' ');
    srdf += "<disable_collisions link1=\"" + p.substr(0, space) + "\" link2=\"" +
            p.substr(space + 1) + "\" reason=\"Adjacent\"/>";
  }
  const auto model = load_robot_model(dir.write("toy.urdf", armada_test::kToyUrdf),
                                      dir.write("toy.srdf", srdf + "</robot>"));
  Pose second = Pose::Identity();
  second.translation() = Eigen::Vector3d(0.6, 0.05, 0);
  const std::vector<SceneRobot> robots = {{"toy0", model, Pose::Identity(), 0},
                                          {"toy1", model, second, model->dof()}};
  const std::vector<Obstacle> obstacles = {
      box_obstacle("box", {0.12, 0.1, 0.08}, {0.25, 0.0, 0.62}),
      sphere_obstacle("ball", {-0.05, 0.2, 0.55}, 0.08),
      sphere_obstacle("low", {-0.35, 0.25, 0.45}, 0.05)};
  const Scene scene("toy_two", robots, obstacles, {});
  std::mt19937_64 rng(5);
  std::vector<NamedPose> poses;
  for (int p = 0; p < 8; ++p) poses.push_back({"random_" + std::to_string(p), random_config(scene, rng)});
  test_scene_poses()["toy_two"] = poses;
  check_all(scene, "toy_two",
            budget_from_env({20000, 5000, 600, 100, 1000}));
}

class CrossCheckEdited : public ::testing::TestWithParam<std::string> {};

TEST_P(CrossCheckEdited, AllShapesAndFilters) {
  check_all(edited_scene(GetParam()), GetParam() + "+edits",
            budget_from_env({30000, 10000, 1000, 200, 2000}));
}

INSTANTIATE_TEST_SUITE_P(EditedScenes, CrossCheckEdited,
                         ::testing::Values("panda_two", "panda_four"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

}  // namespace
}  // namespace armada
