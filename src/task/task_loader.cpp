// config/tasks/NAME.yaml -> Task, every failure naming the file, the step and the field.
#include <algorithm>
#include <cmath>
#include <set>

#include "armada/scene/scene_loader.hpp"
#include "armada/scene/yaml_reader.hpp"
#include "armada/task/task.hpp"

namespace armada {
namespace {

// Separating-axis test of two boxes (full extents `size`), each grown by `margin` on every side.
bool boxes_overlap(const Shape& a, const Pose& pa, const Shape& b, const Pose& pb, double margin) {
  const Eigen::Vector3d ha = 0.5 * a.size + Eigen::Vector3d::Constant(margin);
  const Eigen::Vector3d hb = 0.5 * b.size + Eigen::Vector3d::Constant(margin);
  const Eigen::Matrix3d ra = pa.linear(), rb = pb.linear();
  const Eigen::Vector3d d = pb.translation() - pa.translation();
  std::vector<Eigen::Vector3d> axes;
  for (int i = 0; i < 3; ++i) axes.push_back(ra.col(i)), axes.push_back(rb.col(i));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d c = ra.col(i).cross(rb.col(j));
      if (c.norm() > 1e-9) axes.push_back(c.normalized());
    }
  for (const auto& axis : axes) {
    double reach = 0;
    for (int i = 0; i < 3; ++i)
      reach += ha[i] * std::abs(ra.col(i).dot(axis)) + hb[i] * std::abs(rb.col(i).dot(axis));
    if (std::abs(d.dot(axis)) > reach) return false;
  }
  return true;
}

// World-aligned bounds of a box.
void bounds(const Shape& s, const Pose& p, Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
  const Eigen::Vector3d half = p.linear().cwiseAbs() * (0.5 * s.size);
  lo = p.translation() - half;
  hi = p.translation() + half;
}

// Does the box at `upper` rest on the one at `lower` (its bottom within 2 cm above the other's
// top, their footprints overlapping)?
bool rests_on(const Shape& upper_shape, const Pose& upper, const Shape& lower_shape,
              const Pose& lower) {
  Eigen::Vector3d ulo, uhi, llo, lhi;
  bounds(upper_shape, upper, ulo, uhi);
  bounds(lower_shape, lower, llo, lhi);
  const double gap = ulo.z() - lhi.z();
  return gap > -1e-6 && gap < 0.02 && ulo.x() < lhi.x() && llo.x() < uhi.x() && ulo.y() < lhi.y() &&
         llo.y() < uhi.y();
}

}  // namespace

std::string task_scene(const std::string& name_or_path) {
  const std::string path = resolve_config_file(name_or_path, "tasks", "task");
  const YAML::Node root = load_yaml(path);
  const YamlReader rd(path);
  return rd.text(rd.child(root, "scene", ""), "scene");
}

Task load_task(const std::string& name_or_path, const Scene& scene) {
  const std::string path = resolve_config_file(name_or_path, "tasks", "task");
  const YAML::Node root = load_yaml(path);
  const YamlReader rd(path);
  if (!root.IsMap()) rd.fail("", "expected a mapping with scene, home, gripper, parts, steps");
  Task task;
  task.file = path;
  task.name = root["name"] ? rd.text(root["name"], "name") : name_or_path;
  task.scene = rd.text(rd.child(root, "scene", ""), "scene");

  // Home: a named pose of the scene's pose file, or one joint list per robot.
  const YAML::Node home = rd.child(root, "home", "");
  if (home.IsScalar()) {
    const std::string name = rd.text(home, "home");
    for (const auto& p : load_poses(scene.name(), scene))
      if (p.name == name) task.home = p.config;
    if (task.home.empty()) rd.fail("home", "no named pose '" + name + "' for " + scene.name());
  } else {
    if (!home.IsSequence() || static_cast<int>(home.size()) != scene.robot_count())
      rd.fail("home", "expected a pose name or one joint list per robot");
    for (int r = 0; r < scene.robot_count(); ++r) {
      const auto q = rd.vector(home[r], "home[" + std::to_string(r) + "]",
                               static_cast<size_t>(scene.robots()[r].model->dof()));
      task.home.insert(task.home.end(), q.begin(), q.end());
    }
  }
  try {
    scene.check_config(task.home.data(), static_cast<int>(task.home.size()), "home");
  } catch (const Error& e) {
    rd.fail("home", e.what());
  }

  const YAML::Node gripper = rd.child(root, "gripper", "");
  task.gripper_link = rd.text(rd.child(gripper, "link", "gripper"), "gripper.link");
  task.gripper_links = {task.gripper_link};
  if (const YAML::Node touch = gripper["touch"]; touch) {
    if (!touch.IsSequence()) rd.fail("gripper.touch", "expected a list of link names");
    for (size_t i = 0; i < touch.size(); ++i) {
      const std::string link = rd.text(touch[i], "gripper.touch[" + std::to_string(i) + "]");
      if (link != task.gripper_link) task.gripper_links.push_back(link);
    }
  }
  for (const auto& r : scene.robots())
    for (const auto& link : task.gripper_links)
      if (r.model->link_index(link) < 0)
        rd.fail("gripper", "robot '" + r.name + "' has no link '" + link + "'");

  TaskStep defaults;
  if (root["grasp"]) defaults.grasp = rd.pose(root["grasp"], "grasp");
  // At least a centimetre: the approach and the retreat are motions of their own (the
  // multi-modal TPG orders dependencies against their first nodes).
  auto distance = [&](const YAML::Node& n, const std::string& field) {
    const double v = rd.number(n, field);
    if (!(v >= 0.01) || v > 0.5) rd.fail(field, "must lie in [0.01, 0.5] m");
    return v;
  };
  if (root["approach"]) defaults.approach = distance(root["approach"], "approach");
  if (root["retreat"]) defaults.retreat = distance(root["retreat"], "retreat");

  auto within_workspace = [&](const Pose& p, const std::string& field) {
    if (p.translation().cwiseAbs().maxCoeff() > kWorkspaceBound)
      rd.fail(field, "beyond the 1e4 m workspace bound");
  };

  const YAML::Node parts = rd.child(root, "parts", "");
  if (!parts.IsSequence() || parts.size() == 0) rd.fail("parts", "expected a non-empty list");
  for (size_t i = 0; i < parts.size(); ++i) {
    const std::string f = "parts[" + std::to_string(i) + "]";
    TaskPart p;
    p.name = rd.text(rd.child(parts[i], "name", f), f + ".name");
    p.shape = rd.shape(parts[i], f);
    if (p.shape.type != ShapeType::kBox) rd.fail(f + ".shape", "parts are boxes");
    for (int k = 0; k < 3; ++k)
      if (!(p.shape.size[k] > 0) || p.shape.size[k] > 1)
        rd.fail(f + ".size", "each extent in (0, 1] m");
    p.source = rd.pose(rd.child(parts[i], "pose", f), f + ".pose");
    within_workspace(p.source, f + ".pose");
    for (const auto& q : task.parts)
      if (q.name == p.name) rd.fail(f + ".name", "a second part named '" + p.name + "'");
    if (scene.obstacle_index(p.name) >= 0 || scene.robot_index(p.name) >= 0 ||
        p.name.find('/') != std::string::npos)
      rd.fail(f + ".name", "'" + p.name + "' is a robot or obstacle name, or has a '/'");
    task.parts.push_back(p);
  }
  for (size_t i = 0; i < task.parts.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (boxes_overlap(task.parts[i].shape, task.parts[i].source, task.parts[j].shape,
                        task.parts[j].source, 0.5 * kPartGap))
        rd.fail("parts[" + std::to_string(i) + "].pose",
                "'" + task.parts[i].name + "' overlaps '" + task.parts[j].name +
                    "' at their sources (keep 4 mm apart)");

  const YAML::Node steps = rd.child(root, "steps", "");
  if (!steps.IsSequence() || steps.size() == 0) rd.fail("steps", "expected a non-empty list");
  std::vector<std::vector<int>> explicit_after(steps.size());
  for (size_t i = 0; i < steps.size(); ++i) {
    const std::string f = "steps[" + std::to_string(i) + "]";
    TaskStep s = defaults;
    const std::string part = rd.text(rd.child(steps[i], "part", f), f + ".part");
    s.part = -1;
    for (size_t k = 0; k < task.parts.size(); ++k)
      if (task.parts[k].name == part) s.part = static_cast<int>(k);
    if (s.part < 0) rd.fail(f + ".part", "unknown part '" + part + "'");
    s.target = rd.pose(rd.child(steps[i], "target", f), f + ".target");
    within_workspace(s.target, f + ".target");
    if (steps[i]["grasp"]) s.grasp = rd.pose(steps[i]["grasp"], f + ".grasp");
    if (steps[i]["approach"]) s.approach = distance(steps[i]["approach"], f + ".approach");
    if (steps[i]["retreat"]) s.retreat = distance(steps[i]["retreat"], f + ".retreat");
    const std::string robot =
        steps[i]["robot"] ? rd.text(steps[i]["robot"], f + ".robot") : std::string("any");
    if (robot != "any") {
      s.robot = scene.robot_index(robot);
      if (s.robot < 0) rd.fail(f + ".robot", "unknown robot '" + robot + "' (or any)");
    }
    if (steps[i]["skill"]) {
      s.skill = rd.text(steps[i]["skill"], f + ".skill");
      if (s.skill != "press" && s.skill != "insert")
        rd.fail(f + ".skill", "unknown skill '" + s.skill + "' (press, insert)");
    }
    if (const YAML::Node after = steps[i]["after"]; after) {
      if (!after.IsSequence()) rd.fail(f + ".after", "expected a list of step indices");
      for (size_t k = 0; k < after.size(); ++k) {
        const std::string fk = f + ".after[" + std::to_string(k) + "]";
        const double v = rd.number(after[k], fk);
        if (v != std::floor(v) || v < 0 || v >= static_cast<double>(steps.size()) ||
            v == static_cast<double>(i))
          rd.fail(fk, "must be the index of another step");
        explicit_after[i].push_back(static_cast<int>(v));
      }
    }
    task.steps.push_back(s);
  }

  // Dependencies: explicit; a part's steps in file order; resting on another step's target.
  std::set<std::pair<int, int>> deps;
  const int n = static_cast<int>(task.steps.size());
  for (int i = 0; i < n; ++i)
    for (int a : explicit_after[i]) deps.insert({a, i});
  std::vector<int> last_step(task.parts.size(), -1);
  for (int i = 0; i < n; ++i) {
    const int p = task.steps[i].part;
    if (last_step[p] >= 0) deps.insert({last_step[p], i});
    last_step[p] = i;
  }
  for (int b = 0; b < n; ++b)
    for (int a = 0; a < n; ++a) {
      if (a == b || task.steps[a].part == task.steps[b].part || last_step[task.steps[a].part] != a)
        continue;
      const Shape& sb = task.parts[task.steps[b].part].shape;
      const Shape& sa = task.parts[task.steps[a].part].shape;
      if (rests_on(sb, task.steps[b].target, sa, task.steps[a].target)) deps.insert({a, b});
    }
  // Supply stacks: a part lying on another at the sources is picked first.
  std::vector<int> first_step(task.parts.size(), -1);
  for (int i = n - 1; i >= 0; --i) first_step[task.steps[i].part] = i;
  for (std::size_t top = 0; top < task.parts.size(); ++top)
    for (std::size_t below = 0; below < task.parts.size(); ++below) {
      if (top == below || first_step[top] < 0 || first_step[below] < 0) continue;
      if (rests_on(task.parts[top].shape, task.parts[top].source, task.parts[below].shape,
                   task.parts[below].source))
        deps.insert({first_step[top], first_step[below]});
    }
  task.dependencies.assign(deps.begin(), deps.end());

  // Final placements must not overlap each other.
  for (size_t i = 0; i < task.parts.size(); ++i)
    for (size_t j = 0; j < i; ++j) {
      const int si = last_step[i], sj = last_step[j];
      if (si < 0 || sj < 0) continue;
      if (boxes_overlap(task.parts[i].shape, task.steps[si].target, task.parts[j].shape,
                        task.steps[sj].target, 0.5 * kPartGap))
        rd.fail("steps[" + std::to_string(std::max(si, sj)) + "].target",
                "'" + task.parts[i].name + "' and '" + task.parts[j].name +
                    "' overlap at their targets (keep 4 mm apart)");
    }
  // A spot where a step leaves a part on its way (a handover) is clear of every other part's
  // source and final place.
  for (int i = 0; i < n; ++i) {
    const int p = task.steps[i].part;
    if (last_step[p] == i) continue;
    for (std::size_t q = 0; q < task.parts.size(); ++q) {
      if (static_cast<int>(q) == p) continue;
      const bool at_source =
          boxes_overlap(task.parts[p].shape, task.steps[i].target, task.parts[q].shape,
                        task.parts[q].source, 0.5 * kPartGap);
      const bool at_place =
          last_step[q] >= 0 &&
          boxes_overlap(task.parts[p].shape, task.steps[i].target, task.parts[q].shape,
                        task.steps[last_step[q]].target, 0.5 * kPartGap);
      if (at_source || at_place)
        rd.fail("steps[" + std::to_string(i) + "].target",
                "'" + task.parts[p].name + "' overlaps '" + task.parts[q].name + "' at its " +
                    (at_source ? "source" : "target") + " (keep 4 mm apart)");
    }
  }
  try {
    step_order(task);
  } catch (const Error& e) {
    rd.fail(e.field(), e.detail());
  }
  return task;
}

std::vector<int> step_order(const Task& task) {
  const int n = static_cast<int>(task.steps.size());
  std::vector<int> waiting(n, 0);
  std::vector<std::vector<int>> next(n);
  for (const auto& [a, b] : task.dependencies) {
    ++waiting[b];
    next[a].push_back(b);
  }
  std::vector<int> order;
  std::vector<char> done(n, 0);
  while (static_cast<int>(order.size()) < n) {
    int pick = -1;
    for (int i = 0; i < n && pick < 0; ++i)
      if (!done[i] && waiting[i] == 0) pick = i;
    if (pick < 0) {
      std::string cycle;
      for (int i = 0; i < n; ++i)
        if (!done[i]) cycle += (cycle.empty() ? "" : ", ") + std::to_string(i);
      throw Error("task", "steps", "dependency cycle among steps " + cycle);
    }
    done[pick] = 1;
    order.push_back(pick);
    for (int b : next[pick]) --waiting[b];
  }
  return order;
}

}  // namespace armada
