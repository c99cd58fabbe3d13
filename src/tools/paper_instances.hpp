#pragma once
// The paper's benchmark instances: all ordered pairs of the first 12 collision-free named poses
// of a scene (11 for panda_two_rod), as in its Sec. IV-A.
#include <string>
#include <vector>

#include "armada/collision/checker.hpp"
#include "armada/scene/scene_loader.hpp"

namespace armada::cli {

struct Problem {
  std::string name;
  std::vector<double> start, goal;
};

inline std::vector<Problem> paper_instances(const Scene& scene, CollisionChecker& check) {
  const std::size_t count = scene.name() == "panda_two_rod" ? 11 : 12;
  std::vector<NamedPose> poses;
  for (const auto& p : load_poses(scene.name(), scene))
    if (poses.size() < count && check.valid(p.config)) poses.push_back(p);
  std::vector<Problem> out;
  for (const auto& s : poses)
    for (const auto& g : poses)
      if (s.name != g.name) out.push_back({s.name + "->" + g.name, s.config, g.config});
  return out;
}

}  // namespace armada::cli
