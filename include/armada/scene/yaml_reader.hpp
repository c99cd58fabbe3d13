#pragma once
// Reading armada's YAML config files (scenes, poses, tasks): every failure names the file and
// the YAML path of the field (armada::Error).
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "armada/common/error.hpp"
#include "armada/scene/scene.hpp"

namespace armada {

// Field readers for one file: each failure is an Error naming the file and the field.
class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}
  [[noreturn]] void fail(const std::string& field, const std::string& msg) const {
    throw Error(file_, field, msg);
  }
  YAML::Node child(const YAML::Node& n, const std::string& key, const std::string& field) const {
    if (!n.IsMap()) fail(field, "expected a mapping");
    YAML::Node c = n[key];
    if (!c) fail(field + "." + key, "missing");
    return c;
  }
  std::string text(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar()) fail(field, "expected a string");
    return n.as<std::string>();
  }
  double number(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar()) fail(field, "expected a number");
    double v = 0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(field, "'" + n.as<std::string>() + "' is not a number");
    }
    if (!std::isfinite(v)) fail(field, "not a finite number");
    return v;
  }
  std::vector<double> vector(const YAML::Node& n, const std::string& field, size_t len) const {
    if (!n.IsSequence()) fail(field, "expected a list of " + std::to_string(len) + " numbers");
    if (len != 0 && n.size() != len)
      fail(field, "expected " + std::to_string(len) + " numbers, got " + std::to_string(n.size()));
    std::vector<double> out;
    for (size_t i = 0; i < n.size(); ++i)
      out.push_back(number(n[i], field + "[" + std::to_string(i) + "]"));
    return out;
  }
  Pose pose(const YAML::Node& n, const std::string& field) const {
    if (!n.IsMap()) fail(field, "expected {xyz: [x, y, z], rpy: [r, p, y]}");
    const auto xyz = n["xyz"] ? vector(n["xyz"], field + ".xyz", 3) : std::vector<double>(3, 0.0);
    const auto rpy = n["rpy"] ? vector(n["rpy"], field + ".rpy", 3) : std::vector<double>(3, 0.0);
    return pose_from_xyz_rpy({xyz[0], xyz[1], xyz[2]}, {rpy[0], rpy[1], rpy[2]});
  }
  Shape shape(const YAML::Node& n, const std::string& field) const {
    Shape s;
    const std::string type = text(child(n, "shape", field), field + ".shape");
    if (type == "box") {
      s.type = ShapeType::kBox;
      const auto v = vector(child(n, "size", field), field + ".size", 3);
      s.size = {v[0], v[1], v[2]};
    } else if (type == "sphere") {
      s.type = ShapeType::kSphere;
      s.radius = number(child(n, "radius", field), field + ".radius");
    } else if (type == "cylinder" || type == "capsule") {
      s.type = type == "cylinder" ? ShapeType::kCylinder : ShapeType::kCapsule;
      s.radius = number(child(n, "radius", field), field + ".radius");
      s.length = number(child(n, "length", field), field + ".length");
    } else {
      fail(field + ".shape", "unknown shape '" + type + "' (box, sphere, cylinder, capsule)");
    }
    return s;
  }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

// The parsed file; a missing or malformed one is an Error naming it.
YAML::Node load_yaml(const std::string& path);

// A name (config/FOLDER/NAME.yaml) or a path (anything with '/', an existing file or a .yaml
// name). A bare name that is not shipped fails naming `what` and listing the shipped ones.
std::string resolve_config_file(const std::string& name_or_path, const std::string& folder,
                                const std::string& what);

}  // namespace armada
