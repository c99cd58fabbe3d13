#pragma once
// Checkers and planners by the names the command line uses.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <set>
#include <string>

#include <fcl/config.h>

#include "armada/baseline/fcl_checker.hpp"
#include "armada/collision/simd_checker.hpp"
#include "armada/planning/cbs.hpp"
#include "armada/planning/rrt_connect.hpp"
#include "cli.hpp"

namespace armada::cli {

// "simd" or "fcl"; anything else fails the command with the list of names.
inline std::unique_ptr<CollisionChecker> make_checker(const Args& args, const std::string& name,
                                                      Scene scene) {
  if (name == "simd") return std::make_unique<SimdChecker>(std::move(scene));
  if (name == "fcl") return std::make_unique<FclChecker>(std::move(scene));
  args.fail("unknown backend '" + name + "' (simd, fcl)");
}

// "rrt" or "cbs"; "rrt:before" for RRT-Connect's earlier settings, "rrt[:before]:KEY=VALUE
// [:KEY=VALUE...]" to set its options (RrtConnect::Options::set), "cbs:suboptimality=W" for
// CBS-MP's focal search.
inline std::unique_ptr<Planner> make_planner(const Args& args, const std::string& name) {
  if (name.size() > 256) args.fail("planner: a name of at most 256 characters");
  if (name == "cbs") return std::make_unique<Cbs>();
  if (name.rfind("cbs:suboptimality=", 0) == 0) {
    const std::string text = name.substr(18);
    char* end = nullptr;
    const double w = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !(w >= 1 && w <= 100))
      args.fail("planner '" + name + "': suboptimality needs a number in [1, 100]");
    Cbs::Options options;
    options.suboptimality = w;
    return std::make_unique<Cbs>(options);
  }
  if (name == "rrt" || name.rfind("rrt:", 0) == 0) {
    RrtConnect::Options options;
    const auto parts = split(name, ':');
    for (std::size_t i = 1; i < parts.size(); ++i) {
      if (i == 1 && parts[i] == "before") {
        options = RrtConnect::Options::before();
        continue;
      }
      const std::size_t eq = parts[i].find('=');
      std::string error;
      if (eq == std::string::npos)
        args.fail("planner '" + name + "': expected KEY=VALUE after ':', got '" + parts[i] + "'");
      if (!options.set(parts[i].substr(0, eq), parts[i].substr(eq + 1), error))
        args.fail("planner '" + name + "': " + error);
    }
    return std::make_unique<RrtConnect>(options);
  }
  args.fail("unknown planner '" + name.substr(0, 64) +
            "' (available: rrt, rrt:before, rrt:KEY=VALUE, cbs, cbs:suboptimality=W)");
}

// The motion-check options every tool that checks motions takes (and the scene's padding).
inline const std::set<std::string> kMotionOptions = {"--resolution", "--sweep-step", "--padding"};
inline const std::set<std::string> kMotionFlags = {"--discrete"};
inline std::set<std::string> with_motion_options(std::set<std::string> s) {
  s.insert(kMotionOptions.begin(), kMotionOptions.end());
  return s;
}
inline std::set<std::string> with_motion_flags(std::set<std::string> s) {
  s.insert(kMotionFlags.begin(), kMotionFlags.end());
  return s;
}

// The value of a number option in (lo, hi]; anything else fails the command.
inline double number_in(const Args& args, const std::string& key, double lo, double hi) {
  const std::string text = args.get(key);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v) || !(v > lo) || v > hi)
    args.fail(key + " needs a number in (" + std::to_string(lo) + ", " + std::to_string(hi) +
              "], got '" + text + "'");
  return v;
}
inline constexpr double kMaxResolution = 10;  // rad

// --padding M: the scene's padding (Scene::padding), in [0, Scene::kMaxPadding] metres; without
// it, what the scene file says.
inline void configure_padding(const Args& args, Scene& scene) {
  if (!args.has("--padding")) return;
  const std::string text = args.get("--padding");
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v) || v < 0 || v > Scene::kMaxPadding) {
    char range[64];
    std::snprintf(range, sizeof range, "[0, %g]", Scene::kMaxPadding);
    args.fail("--padding needs metres in " + std::string(range) + ", got '" + text + "'");
  }
  scene.set_padding(v);
}

// --discrete [--resolution R] (the paper's states R rad apart) or certified [--sweep-step M];
// and --padding.
inline void configure_motion(const Args& args, CollisionChecker& checker) {
  configure_padding(args, checker.scene());
  checker.set_discrete(args.has("--discrete"));
  if (args.has("--resolution")) {
    if (!args.has("--discrete")) args.fail("--resolution applies to --discrete motion checks");
    checker.set_resolution(number_in(args, "--resolution", 0, kMaxResolution));
  }
  if (args.has("--sweep-step")) {
    if (args.has("--discrete")) args.fail("--sweep-step applies to certified motion checks");
    checker.set_sweep_step(number_in(args, "--sweep-step", 0, CollisionChecker::kMaxSweepStep));
  }
}

// --sweep-step and --resolution alone, for the benchmarks that run both modes in one run.
inline void configure_steps(const Args& args, CollisionChecker& checker) {
  if (args.has("--sweep-step"))
    checker.set_sweep_step(number_in(args, "--sweep-step", 0, CollisionChecker::kMaxSweepStep));
  if (args.has("--resolution"))
    checker.set_resolution(number_in(args, "--resolution", 0, kMaxResolution));
}

// "certified (sweep step 0.04 m)" or "discrete (resolution 0.1 rad)": for benchmark headers.
inline std::string motion_mode(const CollisionChecker& checker) {
  char text[96];
  if (checker.discrete())
    std::snprintf(text, sizeof text, "discrete (states %g rad apart, L1 per robot)",
                  checker.resolution());
  else
    std::snprintf(text, sizeof text, "certified (sweep step %g m)", checker.sweep_step());
  std::string out = text;
  if (checker.scene().padding() > 0) {
    std::snprintf(text, sizeof text, ", padding %g m", checker.scene().padding());
    out += text;
  }
  return out;
}

// How both sides were built, for benchmark headers: ours from this build's flags (CMake), FCL
// as Debian builds it (its library holds no AVX instructions: objdump finds no ymm register),
// with our calls into it built with our flags.
inline std::string build_flags() {
#ifndef ARMADA_BUILD_FLAGS
#define ARMADA_BUILD_FLAGS "unknown"
#define ARMADA_AVX512_BUILD_FLAGS "unknown"
#endif
  return std::string("Build: ours g++ ") + __VERSION__ + " " + ARMADA_BUILD_FLAGS +
         " (AVX-512 kernels also " + ARMADA_AVX512_BUILD_FLAGS + "); FCL " + FCL_VERSION +
         " as Debian's libfcl package builds it (no AVX instructions), our calls into it with "
         "our flags";
}

// A number of seconds > 0 (>= 0 when zero_ok).
inline double seconds(const Args& args, const std::string& key, const std::string& fallback,
                      bool zero_ok = false) {
  const std::string text = args.get(key, fallback);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v) || v < 0 || (v == 0 && !zero_ok))
    args.fail(key + " needs a positive number of seconds, got '" + text + "'");
  return v;
}

}  // namespace armada::cli
