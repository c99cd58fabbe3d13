// YAML scene and named-pose files -> Scene / NamedPose. Every failure names the file and the
// YAML path of the offending field.
#include "armada/scene/scene_loader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "armada/common/error.hpp"
#include "armada/model/model_cache.hpp"
#include "armada/scene/yaml_reader.hpp"

namespace armada {
namespace fs = std::filesystem;
std::string config_dir() {
  if (const char* env = std::getenv("ARMADA_CONFIG_DIR"); env && *env) return env;
  return ARMADA_CONFIG_DIR;
}

std::string resolve_scene_path(const std::string& name_or_path) {
  return resolve_config_file(name_or_path, "envs", "scene");
}

Scene load_scene(const std::string& name_or_path) {
  const std::string path = resolve_scene_path(name_or_path);
  const YAML::Node root = load_yaml(path);
  const YamlReader rd(path);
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
        return models[model] =
                   load_robot_model_spherizing(urdf.string(), (dir / (model + ".srdf")).string())
                       .model;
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
  const double padding = root["padding"] ? rd.number(root["padding"], "padding") : 0.0;
  try {
    Scene scene(name, std::move(robots), std::move(obstacles), std::move(attachments));
    scene.set_padding(padding);
    return scene;
  } catch (const Error& e) {
    throw Error(path, e.field(), e.detail());
  }
}

std::vector<NamedPose> load_poses(const std::string& name_or_path, const Scene& scene) {
  const std::string path = resolve_config_file(name_or_path, "poses", "poses");
  const YAML::Node root = load_yaml(path);
  const YamlReader rd(path);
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
