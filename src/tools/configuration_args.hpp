#pragma once
// Composite configurations on the command line: a named pose, or joint values with ',' between
// joints and ';' between robots, in scene order.
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "armada/common/error.hpp"
#include "armada/scene/scene_loader.hpp"
#include "cli.hpp"

namespace armada::cli {

inline std::vector<double> parse_values(const std::string& text, const Scene& scene,
                                        const std::string& field) {
  const auto robots = split(text, ';');
  if (static_cast<int>(robots.size()) != scene.robot_count())
    throw Error(field, "",
                "expected " + std::to_string(scene.robot_count()) +
                    " robots separated by ';', got " + std::to_string(robots.size()));
  std::vector<double> q;
  for (size_t r = 0; r < robots.size(); ++r) {
    const auto values = split(robots[r], ',');
    const int dof = scene.robots()[r].model->dof();
    if (static_cast<int>(values.size()) != dof)
      throw Error(field, scene.robots()[r].name,
                  "expected " + std::to_string(dof) + " joint values, got " +
                      std::to_string(values.size()));
    for (const auto& v : values) {
      char* end = nullptr;
      const double x = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !std::isfinite(x))
        throw Error(field, scene.robots()[r].name, "'" + v + "' is not a number");
      q.push_back(x);
    }
  }
  return q;
}

// `poses` names the pose file (a name under config/poses or a path).
inline std::vector<double> resolve_configuration(const std::string& text, const Scene& scene,
                                                 const std::string& poses,
                                                 const std::string& field) {
  if (text.find_first_of(",;") != std::string::npos) return parse_values(text, scene, field);
  for (const auto& p : load_poses(poses, scene))
    if (p.name == text) return p.config;
  throw Error(field, "", "no pose named '" + text + "' in " + poses);
}

}  // namespace armada::cli
