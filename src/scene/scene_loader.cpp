// YAML scene and named-pose files -> Scene / NamedPose. Every failure names the file and the
// YAML path of the offending field.
#include "armada/scene/scene_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "armada/common/error.hpp"

namespace armada {
namespace fs = std::filesystem;
namespace {

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}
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

YAML::Node load_yaml(const std::string& path) {
  if (!fs::is_regular_file(path)) throw Error(path, "", "no such file");
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw Error(path, "YAML",
                "malformed at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

// A bare name that is not shipped fails here, listing the names that are.
std::string resolve(const std::string& name_or_path, const std::string& folder) {
  if (name_or_path.find('/') != std::string::npos || fs::exists(name_or_path) ||
      (name_or_path.size() > 5 && name_or_path.substr(name_or_path.size() - 5) == ".yaml"))
    return name_or_path;
  const fs::path dir = fs::path(config_dir()) / folder;
  const fs::path path = dir / (name_or_path + ".yaml");
  if (fs::is_regular_file(path)) return path.string();
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw Error(name_or_path, folder == "envs" ? "scene" : "poses",
              "unknown name: no file config/" + folder + "/" + name_or_path +
                  ".yaml (shipped: " + known + ")");
}

}  // namespace

std::string config_dir() {
  if (const char* env = std::getenv("ARMADA_CONFIG_DIR"); env && *env) return env;
  return ARMADA_CONFIG_DIR;
}

std::string resolve_scene_path(const std::string& name_or_path) {
  return resolve(name_or_path, "envs");
}

Scene load_scene(const std::string& name_or_path) {
  const std::string path = resolve_scene_path(name_or_path);
  const YAML::Node root = load_yaml(path);
  const Reader rd(path);
  if (!root.IsMap()) rd.fail("", "expected a mapping with name, robots, obstacles");
  const std::string name =
      root["name"] ? rd.text(root["name"], "name") : fs::path(path).stem().string();

  // Models are looked up beside the scene first (../robots/MODEL/), then in the shipped config.
  std::map<std::string, std::shared_ptr<const RobotModel>> models;
  auto model_for = [&](const std::string& model, const std::string& field) {
    if (auto it = models.find(model); it != models.end()) return it->second;
    for (const fs::path& dir : {fs::path(path).parent_path() / ".." / "robots" / model,
                                fs::path(config_dir()) / "robots" / model}) {
      const fs::path urdf = dir / (model + ".urdf");
      if (fs::is_regular_file(urdf))
        return models[model] = load_robot_model(urdf.string(), (dir / (model + ".srdf")).string());
    }
    rd.fail(field,
            "unknown robot model '" + model + "' (no robots/" + model + "/" + model + ".urdf)");
  };

  std::vector<SceneRobot> robots;
  const YAML::Node rs = rd.child(root, "robots", "");
  if (!rs.IsSequence() || rs.size() == 0) rd.fail("robots", "expected a non-empty list");
  for (size_t i = 0; i < rs.size(); ++i) {
    const std::string f = "robots[" + std::to_string(i) + "]";
    SceneRobot r;
    r.name = rd.text(rd.child(rs[i], "name", f), f + ".name");
    r.model = model_for(rd.text(rd.child(rs[i], "model", f), f + ".model"), f + ".model");
    if (rs[i]["base"]) r.base = rd.pose(rs[i]["base"], f + ".base");
    robots.push_back(std::move(r));
  }

  std::vector<Obstacle> obstacles;
  if (const YAML::Node os = root["obstacles"]; os && !os.IsNull()) {
    if (!os.IsSequence()) rd.fail("obstacles", "expected a list");
    for (size_t i = 0; i < os.size(); ++i) {
      const std::string f = "obstacles[" + std::to_string(i) + "]";
      Obstacle o;
      o.name = rd.text(rd.child(os[i], "name", f), f + ".name");
      o.shape = rd.shape(os[i], f);
      if (os[i]["pose"]) o.pose = rd.pose(os[i]["pose"], f + ".pose");
      obstacles.push_back(std::move(o));
    }
  }

  std::vector<Attachment> attachments;
  if (const YAML::Node as = root["attachments"]; as && !as.IsNull()) {
    if (!as.IsSequence()) rd.fail("attachments", "expected a list");
    for (size_t i = 0; i < as.size(); ++i) {
      const std::string f = "attachments[" + std::to_string(i) + "]";
      Attachment a;
      a.name = rd.text(rd.child(as[i], "name", f), f + ".name");
      const std::string robot = rd.text(rd.child(as[i], "robot", f), f + ".robot");
      auto it = std::find_if(robots.begin(), robots.end(),
                             [&](const SceneRobot& r) { return r.name == robot; });
      if (it == robots.end()) rd.fail(f + ".robot", "unknown robot '" + robot + "'");
      a.robot = static_cast<int>(it - robots.begin());
      a.link = rd.text(rd.child(as[i], "link", f), f + ".link");
      if (it->model->link_index(a.link) < 0)
        rd.fail(f + ".link", "robot '" + robot + "' has no link '" + a.link + "'");
      a.shape = rd.shape(as[i], f);
      if (as[i]["pose"]) a.pose = rd.pose(as[i]["pose"], f + ".pose");
      if (const YAML::Node ac = as[i]["allowed_contacts"]; ac) {
        if (!ac.IsSequence()) rd.fail(f + ".allowed_contacts", "expected a list of link names");
        for (size_t k = 0; k < ac.size(); ++k) {
          const std::string fk = f + ".allowed_contacts[" + std::to_string(k) + "]";
          const std::string link = rd.text(ac[k], fk);
          if (it->model->link_index(link) < 0)
            rd.fail(fk, "robot '" + robot + "' has no link '" + link + "'");
          a.allowed_contacts.push_back(link);
        }
      }
      attachments.push_back(std::move(a));
    }
  }
  try {
    return Scene(name, std::move(robots), std::move(obstacles), std::move(attachments));
  } catch (const Error& e) {
    throw Error(path, e.field(), e.detail());
  }
}

std::vector<NamedPose> load_poses(const std::string& name_or_path, const Scene& scene) {
  const std::string path = resolve(name_or_path, "poses");
  const YAML::Node root = load_yaml(path);
  const Reader rd(path);
  if (!root.IsMap()) rd.fail("", "expected a mapping with robot_order and poses");
  // robot_order maps the file's per-robot vectors onto the scene's robots.
  std::vector<int> order;
  if (const YAML::Node ro = root["robot_order"]) {
    if (!ro.IsSequence() || static_cast<int>(ro.size()) != scene.robot_count())
      rd.fail("robot_order", "expected " + std::to_string(scene.robot_count()) + " robot names");
    for (size_t i = 0; i < ro.size(); ++i) {
      const std::string n = rd.text(ro[i], "robot_order[" + std::to_string(i) + "]");
      const int idx = scene.robot_index(n);
      if (idx < 0) rd.fail("robot_order[" + std::to_string(i) + "]", "unknown robot '" + n + "'");
      if (std::find(order.begin(), order.end(), idx) != order.end())
        rd.fail("robot_order[" + std::to_string(i) + "]", "robot '" + n + "' named twice");
      order.push_back(idx);
    }
  } else {
    for (int i = 0; i < scene.robot_count(); ++i) order.push_back(i);
  }
  const YAML::Node ps = rd.child(root, "poses", "");
  if (!ps.IsMap()) rd.fail("poses", "expected a mapping of name -> list of joint vectors");
  std::vector<NamedPose> out;
  for (const auto& kv : ps) {
    NamedPose p;
    p.name = rd.text(kv.first, "poses");
    const std::string f = "poses." + p.name;
    if (!kv.second.IsSequence() || static_cast<int>(kv.second.size()) != scene.robot_count())
      rd.fail(f,
              "expected one joint vector per robot (" + std::to_string(scene.robot_count()) + ")");
    p.config.assign(scene.dof(), 0.0);
    for (size_t i = 0; i < order.size(); ++i) {
      const auto& robot = scene.robots()[order[i]];
      const auto v = rd.vector(kv.second[i], f + "[" + std::to_string(i) + "]", robot.model->dof());
      std::copy(v.begin(), v.end(), p.config.begin() + robot.offset);
    }
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace armada
