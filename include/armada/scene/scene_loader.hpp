#pragma once
#include <string>
#include <utility>
#include <vector>

#include "armada/scene/scene.hpp"

namespace armada {

// The shipped config/ folder (robots/, envs/, poses/). ARMADA_CONFIG_DIR overrides it at run time.
std::string config_dir();

// A scene argument is a name (config/envs/NAME.yaml) or a path to a file in that schema.
std::string resolve_scene_path(const std::string& name_or_path);
Scene load_scene(const std::string& name_or_path);

struct NamedPose {
  std::string name;
  std::vector<double> config;  // composite, scene order
};
// Poses for a scene: a name (config/poses/NAME.yaml) or a path. Robots are matched by
// robot_order; every pose must hold one vector per robot of the right length.
std::vector<NamedPose> load_poses(const std::string& name_or_path, const Scene& scene);

}  // namespace armada
