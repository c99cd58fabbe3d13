#pragma once
// Robot models from any URDF: one whose collision geometry is all spheres loads as it is; one
// with meshes, boxes or cylinders (a vendor's URDF) is spherized on load, as `armada spherize
// --tolerance 20` would, and the result cached, so that a scene's `model: NAME` works with only
// the vendor's robots/NAME/NAME.urdf (and its meshes).
//
// The cache: sphere_cache_dir()/KEY/ holding robot.urdf, robot.srdf and a copy of the URDF's
// joint_limits.yaml when it has one. KEY hashes everything the result depends on: the URDF text,
// the bytes of every collision mesh it names, the SRDF given (if any), joint_limits.yaml, the
// tolerance and the sample count. A changed mesh therefore makes a new entry; old entries are
// never read again and may be deleted at will. Entries are written to a temporary folder and
// renamed into place, so a reader never sees half of one.
#include <memory>
#include <string>

#include "armada/model/robot_model.hpp"

namespace armada {

struct SpherizeOnLoad {
  double tolerance = 0.02;  // m, as the shipped models were made
  int srdf_samples = 10000;  // configurations sampled for the SRDF's never / always pairs
  std::string cache_dir;     // empty: sphere_cache_dir()
};

struct LoadedModel {
  std::shared_ptr<const RobotModel> model;
  bool spherized = false;  // the URDF had other collision geometry than spheres
  bool from_cache = false;  // ... and its spheres came from the cache
  std::string cache_entry;  // the entry's folder, when spherized
};

// $ARMADA_SPHERE_CACHE_DIR, else $HOME/.cache/armada/spheres; empty when neither is set.
std::string sphere_cache_dir();

// True when every <collision> of the URDF is a sphere (load_robot_model reads it as it is).
bool urdf_has_only_spheres(const std::string& urdf_path);

// As load_robot_model, spherizing first when the URDF needs it. A missing srdf_path file (or an
// empty path) means: generate the self-collision pairs, as `armada spherize --srdf` does. With no
// cache folder at all, the spheres are made and used without being kept. Throws armada::Error
// naming the file and element on bad input, as the spherize tool reports it.
LoadedModel load_robot_model_spherizing(const std::string& urdf_path, const std::string& srdf_path,
                                        const SpherizeOnLoad& options = {});

}  // namespace armada
