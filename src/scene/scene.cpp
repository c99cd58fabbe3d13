#include "armada/scene/scene.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>

#include "armada/common/error.hpp"

namespace armada {
namespace {
const std::string kSource = "scene";

std::atomic<std::uint64_t> g_sequence{0};

// Moves a counter forward to a value no other scene's change has used.
void bump(std::uint64_t& counter) {
  counter = std::max(counter + 1, ++g_sequence);
}
}  // namespace

const char* shape_name(ShapeType t) {
  switch (t) {
    case ShapeType::kSphere:
      return "sphere";
    case ShapeType::kBox:
      return "box";
    case ShapeType::kCylinder:
      return "cylinder";
    case ShapeType::kCapsule:
      return "capsule";
  }
  return "?";
}

Scene::Scene(std::string name, std::vector<SceneRobot> robots, std::vector<Obstacle> obstacles,
             std::vector<Attachment> attachments)
    : name_(std::move(name)), robots_(std::move(robots)) {
  if (robots_.empty()) throw Error(kSource, "robots", "a scene needs at least one robot");
  for (size_t i = 0; i < robots_.size(); ++i) {
    auto& r = robots_[i];
    if (!r.model) throw Error(kSource, "robots[" + std::to_string(i) + "].model", "missing");
    validate_pose(r.base, "robots[" + std::to_string(i) + "].base");
    for (size_t k = 0; k < i; ++k)
      if (robots_[k].name == r.name)
        throw Error(kSource, "robots[" + std::to_string(i) + "].name",
                    "duplicate robot name '" + r.name + "'");
    r.offset = dof_;
    dof_ += r.model->dof();
  }
  robot_pair_disabled_.assign(robots_.size() * robots_.size(), 0);
  versions_.lineage = ++g_sequence;
  versions_.bases.assign(robots_.size(), 0);
  for (const auto& o : obstacles) add_obstacle(o);
  for (const auto& a : attachments) attach(a);
  // A new construction starts its counters afresh; `lineage` tells it apart.
  versions_.obstacles = obstacles_.size();
  versions_.attachments = attachments_.size();
}

int Scene::robot_index(const std::string& name) const {
  for (size_t i = 0; i < robots_.size(); ++i)
    if (robots_[i].name == name) return static_cast<int>(i);
  return -1;
}
int Scene::obstacle_index(const std::string& name) const {
  for (size_t i = 0; i < obstacles_.size(); ++i)
    if (obstacles_[i].name == name) return static_cast<int>(i);
  return -1;
}
int Scene::attachment_index(const std::string& name) const {
  for (size_t i = 0; i < attachments_.size(); ++i)
    if (attachments_[i].name == name) return static_cast<int>(i);
  return -1;
}

void Scene::validate_pose(const Pose& p, const std::string& field) const {
  if (!p.matrix().allFinite()) throw Error(kSource, field, "not finite");
  if (!(p.translation().cwiseAbs().maxCoeff() <= kWorkspaceBound))
    throw Error(kSource, field, "position beyond the workspace bound of 1e4 m");
}

void Scene::validate_name(const std::string& name, const char* what) const {
  const std::string field = std::string(what) + ".name";
  if (name.empty()) throw Error(kSource, field, "must not be empty");
  if (name.size() > kMaxNameLength)
    throw Error(kSource, field, "longer than 256 characters");
  if (name.find('/') != std::string::npos)
    throw Error(kSource, field, "'" + name + "' contains '/' (reserved for robot/link)");
  if (name.rfind("attachment:", 0) == 0)
    throw Error(kSource, field, "'" + name + "' starts with 'attachment:' (reserved)");
  if (robot_index(name) >= 0)
    throw Error(kSource, field, "'" + name + "' is a robot's name");
}

void Scene::validate_shape(const Shape& s, const std::string& field) const {
  auto positive = [](double v) { return std::isfinite(v) && v > 0 && v <= kWorkspaceBound; };
  switch (s.type) {
    case ShapeType::kBox:
      if (!positive(s.size.x()) || !positive(s.size.y()) || !positive(s.size.z()))
        throw Error(kSource, field + ".size", "box extents must be positive, at most 1e4 m");
      break;
    case ShapeType::kSphere:
      if (!positive(s.radius))
        throw Error(kSource, field + ".radius", "must be positive, at most 1e4 m");
      break;
    case ShapeType::kCylinder:
    case ShapeType::kCapsule:
      if (!positive(s.radius))
        throw Error(kSource, field + ".radius", "must be positive, at most 1e4 m");
      if (!positive(s.length))
        throw Error(kSource, field + ".length", "must be positive, at most 1e4 m");
      break;
  }
}

int Scene::require_link(int robot, const std::string& link, const std::string& field) const {
  if (robot < 0 || robot >= robot_count())
    throw Error(kSource, field, "robot index " + std::to_string(robot) + " out of range");
  const int l = robots_[robot].model->link_index(link);
  if (l < 0)
    throw Error(kSource, field, "robot '" + robots_[robot].name + "' has no link '" + link + "'");
  return l;
}

void Scene::set_base(int robot, const Pose& base) {
  if (robot < 0 || robot >= robot_count())
    throw Error(kSource, "robot", "index " + std::to_string(robot) + " out of range");
  validate_pose(base, "base");
  robots_[robot].base = base;
  bump(versions_.bases[robot]);
}

void Scene::add_obstacle(const Obstacle& o) {
  validate_name(o.name, "obstacle");
  const std::string field = "obstacle '" + o.name + "'";
  if (obstacle_index(o.name) >= 0) throw Error(kSource, field, "an obstacle of that name exists");
  validate_shape(o.shape, field);
  validate_pose(o.pose, field + ".pose");
  obstacles_.push_back(o);
  bump(versions_.obstacles);
}

void Scene::move_obstacle(const std::string& name, const Pose& pose) {
  const int i = obstacle_index(name);
  if (i < 0) throw Error(kSource, "obstacle", "unknown obstacle '" + name + "'");
  validate_pose(pose, "obstacle '" + name + "'.pose");
  obstacles_[i].pose = pose;
  bump(versions_.obstacles);
}

void Scene::remove_obstacle(const std::string& name) {
  const int i = obstacle_index(name);
  if (i < 0) throw Error(kSource, "obstacle", "unknown obstacle '" + name + "'");
  const std::string removed = obstacles_[i].name;  // `name` may alias the erased entry
  obstacles_.erase(obstacles_.begin() + i);
  // A later obstacle of the same name starts with every robot checked against it.
  const auto filtered =
      std::remove_if(robot_obstacle_disabled_.begin(), robot_obstacle_disabled_.end(),
                     [&](const auto& e) { return e.second == removed; });
  if (filtered != robot_obstacle_disabled_.end()) {
    robot_obstacle_disabled_.erase(filtered, robot_obstacle_disabled_.end());
    bump(versions_.filters);
  }
  bump(versions_.obstacles);
}

void Scene::validate_attachment(const Attachment& a) const {
  validate_name(a.name, "attachment");
  const std::string field = "attachment '" + a.name + "'";
  if (attachment_index(a.name) >= 0)
    throw Error(kSource, field, "an attachment of that name exists");
  require_link(a.robot, a.link, field + ".link");
  validate_shape(a.shape, field);
  validate_pose(a.pose, field + ".pose");
  for (const auto& l : a.allowed_contacts) require_link(a.robot, l, field + ".allowed_contacts");
}

void Scene::attach(const Attachment& a) {
  validate_attachment(a);
  attachments_.push_back(a);
  bump(versions_.attachments);
}

void Scene::detach(const std::string& name) {
  const int i = attachment_index(name);
  if (i < 0) throw Error(kSource, "attachment", "unknown attachment '" + name + "'");
  attachments_.erase(attachments_.begin() + i);
  bump(versions_.attachments);
}

void Scene::set_allowed_contact(const std::string& attachment, const std::string& link,
                                bool allowed) {
  const int i = attachment_index(attachment);
  if (i < 0) throw Error(kSource, "attachment", "unknown attachment '" + attachment + "'");
  auto& a = attachments_[i];
  const std::string field = "attachment '" + attachment + "'.allowed_contacts";
  require_link(a.robot, link, field);
  // Contact with the link the object hangs on is always allowed (the object touches its
  // holder by construction); a request to disallow it would silently do nothing.
  if (link == a.link && !allowed)
    throw Error(kSource, field,
                "'" + link + "' holds the object: its contact is always allowed (detach the "
                "object to have it checked)");
  auto it = std::find(a.allowed_contacts.begin(), a.allowed_contacts.end(), link);
  if (allowed && it == a.allowed_contacts.end()) a.allowed_contacts.push_back(link);
  if (!allowed && it != a.allowed_contacts.end()) a.allowed_contacts.erase(it);
  bump(versions_.attachments);
}

Scene::LinkPair Scene::normalized(int ra, int la, int rb, int lb) {
  if (ra > rb || (ra == rb && la > lb)) return {rb, lb, ra, la};
  return {ra, la, rb, lb};
}

void Scene::set_link_pair_enabled(int robot_a, const std::string& link_a, int robot_b,
                                  const std::string& link_b, bool enabled) {
  const int la = require_link(robot_a, link_a, "link_a");
  const int lb = require_link(robot_b, link_b, "link_b");
  if (robot_a == robot_b && la == lb)
    throw Error(kSource, "link pair",
                "'" + robots_[robot_a].name + "/" + link_a + "' cannot pair with itself");
  if (link_pair_enabled(robot_a, la, robot_b, lb) == enabled) return;
  const LinkPair p = normalized(robot_a, la, robot_b, lb);
  auto it = std::find(link_pair_overrides_.begin(), link_pair_overrides_.end(), p);
  if (it != link_pair_overrides_.end())
    link_pair_overrides_.erase(it);
  else
    link_pair_overrides_.push_back(p);
  bump(versions_.filters);
}

void Scene::set_robot_pair_enabled(int a, int b, bool enabled) {
  if (a < 0 || a >= robot_count() || b < 0 || b >= robot_count())
    throw Error(kSource, "robot pair",
                "robot index " + std::to_string(a < 0 || a >= robot_count() ? a : b) +
                    " out of range (" + std::to_string(robot_count()) + " robots)");
  if (a == b)
    throw Error(kSource, "robot pair", "'" + robots_[a].name + "' cannot pair with itself");
  robot_pair_disabled_[a * robot_count() + b] = robot_pair_disabled_[b * robot_count() + a] =
      enabled ? 0 : 1;
  bump(versions_.filters);
}

void Scene::set_robot_obstacle_enabled(int robot, const std::string& obstacle, bool enabled) {
  if (robot < 0 || robot >= robot_count())
    throw Error(kSource, "robot", "index " + std::to_string(robot) + " out of range");
  if (obstacle_index(obstacle) < 0)
    throw Error(kSource, "obstacle", "unknown obstacle '" + obstacle + "'");
  const std::pair<int, std::string> key{robot, obstacle};
  auto it = std::find(robot_obstacle_disabled_.begin(), robot_obstacle_disabled_.end(), key);
  if (!enabled && it == robot_obstacle_disabled_.end()) robot_obstacle_disabled_.push_back(key);
  if (enabled && it != robot_obstacle_disabled_.end()) robot_obstacle_disabled_.erase(it);
  bump(versions_.filters);
}

void Scene::set_padding(double metres) {
  if (!std::isfinite(metres) || metres < 0 || metres > kMaxPadding) {
    char text[96];
    std::snprintf(text, sizeof text, "needs metres in [0, %g], got %g", kMaxPadding, metres);
    throw Error(kSource, "padding", text);
  }
  if (metres == padding_) return;
  padding_ = metres;
  bump(versions_.filters);  // every checker recompiles its robot geometry
}

bool Scene::robot_pair_enabled(int a, int b) const {
  return a != b && !robot_pair_disabled_[a * robot_count() + b];
}

bool Scene::link_pair_enabled(int ra, int la, int rb, int lb) const {
  bool default_on = true;
  if (ra == rb) {
    const auto& pairs = robots_[ra].model->self_pairs;
    const int lo = std::min(la, lb), hi = std::max(la, lb);
    default_on = std::find(pairs.begin(), pairs.end(), std::make_pair(lo, hi)) != pairs.end();
  }
  const bool flipped = std::find(link_pair_overrides_.begin(), link_pair_overrides_.end(),
                                 normalized(ra, la, rb, lb)) != link_pair_overrides_.end();
  return default_on != flipped;
}

bool Scene::robot_obstacle_enabled(int robot, int obstacle) const {
  const std::pair<int, std::string> key{robot, obstacles_[obstacle].name};
  return std::find(robot_obstacle_disabled_.begin(), robot_obstacle_disabled_.end(), key) ==
         robot_obstacle_disabled_.end();
}

std::vector<FilterOverride> Scene::filter_overrides() const {
  std::vector<FilterOverride> out;
  for (int a = 0; a < robot_count(); ++a)
    for (int b = a + 1; b < robot_count(); ++b)
      if (!robot_pair_enabled(a, b)) out.push_back({robots_[a].name, robots_[b].name, false});
  auto link_name = [&](int r, int l) {
    return robots_[r].name + "/" + robots_[r].model->links[l].name;
  };
  for (const LinkPair& p : link_pair_overrides_)
    out.push_back({link_name(p.ra, p.la), link_name(p.rb, p.lb),
                   link_pair_enabled(p.ra, p.la, p.rb, p.lb)});
  for (const auto& [robot, obstacle] : robot_obstacle_disabled_)
    out.push_back({robots_[robot].name, obstacle, false});
  return out;
}

bool Scene::attachment_may_touch(int attachment, int link) const {
  const auto& a = attachments_[attachment];
  const auto& model = *robots_[a.robot].model;
  const std::string& name = model.links[link].name;
  return name == a.link || std::find(a.allowed_contacts.begin(), a.allowed_contacts.end(), name) !=
                               a.allowed_contacts.end();
}

void Scene::check_config(const double* q, int size, const std::string& source) const {
  if (size != dof_)
    throw Error(source, "configuration",
                "expected " + std::to_string(dof_) + " joint values, got " + std::to_string(size));
  for (const auto& r : robots_)
    for (int j = 0; j < r.model->dof(); ++j) {
      const double v = q[r.offset + j];
      const auto& info = r.model->joints[j];
      const std::string field = r.name + "/" + info.name;
      if (!std::isfinite(v)) throw Error(source, field, "not a finite number");
      // A continuous joint takes any value (a trajectory that turns it past +-pi goes on past
      // it), within a bound that refuses nonsense cheaply.
      if (info.continuous) {
        if (std::abs(v) > kMaxContinuousTurn) {
          char text[128];
          std::snprintf(text, sizeof text, "%g beyond +-%g rad (a continuous joint)", v,
                        kMaxContinuousTurn);
          throw Error(source, field, text);
        }
        continue;
      }
      if (v < info.lower - 1e-9 || v > info.upper + 1e-9) {
        char text[128];  // %g: 1e308 stays short
        std::snprintf(text, sizeof text, "%g outside limits [%g, %g]", v, info.lower, info.upper);
        throw Error(source, field, text);
      }
    }
}

}  // namespace armada
