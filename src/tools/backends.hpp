#pragma once
// Checkers and planners by the names the command line uses.
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>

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

// "rrt" or "cbs".
inline std::unique_ptr<Planner> make_planner(const Args& args, const std::string& name) {
  if (name == "rrt") return std::make_unique<RrtConnect>();
  if (name == "cbs") return std::make_unique<Cbs>();
  args.fail("unknown planner '" + name + "' (available: rrt, cbs)");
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
