#include "scene_services.hpp"

#include <cstdio>

#include "armada/collision/simd_checker.hpp"
#include "request_error.hpp"
#include "scene_conversions.hpp"

namespace armada_ros {
namespace {

using Codes = armada::ErrorCodes;
constexpr std::size_t kMaxCoverSpheres = armada::SimdChecker::kMaxCoverSpheres;

int require_robot(const armada::Scene& s, const std::string& name, const std::string& field) {
  const int r = s.robot_index(name);
  if (r < 0)
    throw RequestError(Codes::INVALID_ROBOT_OR_JOINT, "", field, "unknown robot '" + name + "'");
  return r;
}

void require_obstacle(const armada::Scene& s, const std::string& name, const std::string& field) {
  if (s.attachment_index(name) >= 0)  // names are unique across obstacles and attachments
    throw RequestError(Codes::INVALID_ROBOT_OR_JOINT, "", field,
                       "'" + name +
                           "' is an attached object, not an obstacle (detach_object removes it; "
                           "allow_contacts sets what it may touch)");
  if (s.obstacle_index(name) < 0)
    throw RequestError(Codes::INVALID_ROBOT_OR_JOINT, "", field, "unknown obstacle '" + name + "'");
}

void require_attachment(const armada::Scene& s, const std::string& name, const std::string& field) {
  if (s.attachment_index(name) < 0)
    throw RequestError(Codes::INVALID_ROBOT_OR_JOINT, "", field,
                       "unknown attached object '" + name + "'");
}

void require_new_name(const armada::Scene& s, const std::string& name, const std::string& field) {
  if (s.obstacle_index(name) >= 0 || s.attachment_index(name) >= 0)
    throw RequestError(Codes::INVALID_REQUEST, "", field, "'" + name + "' already exists");
}

// "robot/link" -> (robot, link); a name without '/' -> (robot or -1, "").
std::pair<int, std::string> part(const armada::Scene& s, const std::string& name,
                                 const std::string& field) {
  const auto slash = name.find('/');
  if (slash == std::string::npos) return {s.robot_index(name), ""};
  const int r = require_robot(s, name.substr(0, slash), field);
  const std::string link = name.substr(slash + 1);
  if (s.robots()[r].model->link_index(link) < 0)
    throw RequestError(Codes::INVALID_ROBOT_OR_JOINT, "", field,
                       "robot '" + s.robots()[r].name + "' has no link '" + link + "'");
  return {r, link};
}

}  // namespace

SceneServices::SceneServices(ros::NodeHandle& nh, SharedScene& scene,
                             std::vector<std::string> pose_names, std::function<void()> changed)
    : scene_(scene), pose_names_(std::move(pose_names)), changed_(std::move(changed)) {
  servers_.push_back(nh.advertiseService("add_obstacle", &SceneServices::add_obstacle, this));
  servers_.push_back(nh.advertiseService("move_obstacle", &SceneServices::move_obstacle, this));
  servers_.push_back(nh.advertiseService("remove_obstacle", &SceneServices::remove_obstacle, this));
  servers_.push_back(nh.advertiseService("set_base", &SceneServices::set_base, this));
  servers_.push_back(nh.advertiseService("attach_object", &SceneServices::attach_object, this));
  servers_.push_back(nh.advertiseService("detach_object", &SceneServices::detach_object, this));
  servers_.push_back(nh.advertiseService("allow_contacts", &SceneServices::allow_contacts, this));
  servers_.push_back(
      nh.advertiseService("set_collision_pair", &SceneServices::set_collision_pair, this));
  servers_.push_back(nh.advertiseService("get_scene", &SceneServices::get_scene, this));
}

template <class Response>
bool SceneServices::apply(const char* service, Response& res,
                          const std::function<std::string(armada::Scene&)>& change) {
  try {
    std::string done;
    scene_.modify([&](armada::Scene& s) { done = change(s); });
    res.error_code.val = Codes::SUCCESS;
    res.message = done;
    changed_();
  } catch (...) {  // the scene's own validation is INVALID_REQUEST
    res.error_code.val = current_error(Codes::INVALID_REQUEST, res.message);
    res.message = std::string(service) + ": " + res.message;
    if (res.error_code.val == Codes::FAILURE) ROS_ERROR_STREAM("armada_planner: " << res.message);
  }
  return true;  // the outcome is in error_code; false would hide the message
}

bool SceneServices::add_obstacle(armada::AddObstacle::Request& req,
                                 armada::AddObstacle::Response& res) {
  return apply("add_obstacle", res, [&](armada::Scene& s) {
    const armada::Obstacle o = to_obstacle(req.obstacle, "");
    require_new_name(s, o.name, "obstacle.name");
    s.add_obstacle(o);
    poses_.remember("obstacle:" + o.name, as_applied(req.obstacle.pose), o.pose);
    return "added obstacle '" + o.name + "'";
  });
}

bool SceneServices::move_obstacle(armada::MoveObstacle::Request& req,
                                  armada::MoveObstacle::Response& res) {
  return apply("move_obstacle", res, [&](armada::Scene& s) {
    require_obstacle(s, req.name, "name");
    const std::string key = "obstacle:" + req.name;
    if (poses_.reports(key, s.obstacles()[s.obstacle_index(req.name)].pose, req.pose))
      return "obstacle '" + req.name + "' is already at that pose";
    const armada::Pose pose = to_pose(req.pose, "", "pose");
    s.move_obstacle(req.name, pose);
    poses_.remember(key, as_applied(req.pose), pose);
    return "moved obstacle '" + req.name + "'";
  });
}

bool SceneServices::remove_obstacle(armada::RemoveObstacle::Request& req,
                                    armada::RemoveObstacle::Response& res) {
  return apply("remove_obstacle", res, [&](armada::Scene& s) {
    require_obstacle(s, req.name, "name");
    s.remove_obstacle(req.name);
    poses_.forget("obstacle:" + req.name);
    return "removed obstacle '" + req.name + "'";
  });
}

bool SceneServices::set_base(armada::SetBase::Request& req, armada::SetBase::Response& res) {
  return apply("set_base", res, [&](armada::Scene& s) {
    const int r = require_robot(s, req.robot, "robot");
    const std::string key = "base:" + req.robot;
    if (poses_.reports(key, s.robots()[r].base, req.pose))
      return "the base of '" + req.robot + "' is already at that pose";
    const armada::Pose pose = to_pose(req.pose, "", "pose");
    s.set_base(r, pose);
    poses_.remember(key, as_applied(req.pose), pose);
    return "moved the base of '" + req.robot + "'";
  });
}

bool SceneServices::attach_object(armada::AttachObject::Request& req,
                                  armada::AttachObject::Response& res) {
  return apply("attach_object", res, [&](armada::Scene& s) {
    const armada::Attachment a = to_attachment(req.object, s, "");
    require_new_name(s, a.name, "object.name");
    // The checker builds a sphere cover for an attached object (its bound) and places it with
    // the arm; one of millions of spheres (a 10 m plate) would cost seconds and hundreds of MB.
    // Counted from the dimensions, before anything is built.
    const double spheres = armada::SimdChecker::cover_size(a.shape);
    if (!(spheres <= static_cast<double>(kMaxCoverSpheres))) {
      char count[32];
      std::snprintf(count, sizeof count, "%.3g", spheres);
      throw RequestError(Codes::INVALID_REQUEST, "", "object.shape",
                         std::string("too large for an attached object (its sphere cover would "
                                     "need ") + count + " spheres, at most " +
                             std::to_string(kMaxCoverSpheres) + ")");
    }
    s.attach(a);
    poses_.remember("attachment:" + a.name, as_applied(req.object.pose), a.pose);
    return "attached '" + a.name + "' to " + req.object.robot + "/" + a.link;
  });
}

bool SceneServices::detach_object(armada::DetachObject::Request& req,
                                  armada::DetachObject::Response& res) {
  return apply("detach_object", res, [&](armada::Scene& s) {
    require_attachment(s, req.name, "name");
    s.detach(req.name);
    poses_.forget("attachment:" + req.name);
    return "detached '" + req.name + "'";
  });
}

bool SceneServices::allow_contacts(armada::AllowContacts::Request& req,
                                   armada::AllowContacts::Response& res) {
  return apply("allow_contacts", res, [&](armada::Scene& s) {
    require_attachment(s, req.attachment, "attachment");
    const auto& a = s.attachments()[s.attachment_index(req.attachment)];
    const auto& model = *s.robots()[a.robot].model;
    for (std::size_t i = 0; i < req.links.size(); ++i) {
      const std::string field = "links[" + std::to_string(i) + "]";
      if (model.link_index(req.links[i]) < 0)
        throw RequestError(
            Codes::INVALID_ROBOT_OR_JOINT, "", field,
            "robot '" + s.robots()[a.robot].name + "' has no link '" + req.links[i] + "'");
      if (!req.allowed && req.links[i] == a.link)
        throw RequestError(Codes::INVALID_REQUEST, "", field,
                           "'" + a.link + "' holds '" + req.attachment +
                               "': that contact is always allowed (detach the object to have "
                               "it checked)");
    }
    for (const auto& link : req.links) s.set_allowed_contact(req.attachment, link, req.allowed);
    return std::string(req.allowed ? "allowed " : "disallowed ") +
           std::to_string(req.links.size()) + " contact(s) of '" + req.attachment + "'";
  });
}

bool SceneServices::set_collision_pair(armada::SetCollisionPair::Request& req,
                                       armada::SetCollisionPair::Response& res) {
  return apply("set_collision_pair", res, [&](armada::Scene& s) {
    const auto [ra, la] = part(s, req.first, "first");
    const auto [rb, lb] = part(s, req.second, "second");
    const std::string what =
        std::string(req.enabled ? "enabled " : "disabled ") + req.first + " - " + req.second;
    if (ra < 0)
      throw RequestError(Codes::INVALID_ROBOT_OR_JOINT, "", "first",
                         "'" + req.first + "' is neither a robot nor robot/link");
    if (ra == rb && la == lb)
      throw RequestError(Codes::INVALID_REQUEST, "", "second",
                         "'" + req.second + "' is the same as first: a pair needs two parts");
    if (!la.empty() || !lb.empty()) {
      if (la.empty() || lb.empty() || rb < 0)
        throw RequestError(Codes::INVALID_REQUEST, "", "second",
                           "a link pair needs robot/link on both sides");
      s.set_link_pair_enabled(ra, la, rb, lb, req.enabled);
    } else if (rb >= 0) {
      s.set_robot_pair_enabled(ra, rb, req.enabled);
    } else {
      require_obstacle(s, req.second, "second");
      s.set_robot_obstacle_enabled(ra, req.second, req.enabled);
    }
    return what;
  });
}

bool SceneServices::get_scene(armada::GetScene::Request&, armada::GetScene::Response& res) {
  const armada::Scene s = scene_.snapshot();
  res.name = s.name();
  for (const auto& r : s.robots()) {
    res.robots.push_back(to_msg(r));
    res.robots.back().base = poses_.report("base:" + r.name, r.base);
  }
  for (const auto& o : s.obstacles()) {
    res.obstacles.push_back(to_msg(o));
    res.obstacles.back().pose = poses_.report("obstacle:" + o.name, o.pose);
  }
  for (const auto& a : s.attachments()) {
    res.attachments.push_back(to_msg(a, s));
    res.attachments.back().pose = poses_.report("attachment:" + a.name, a.pose);
  }
  for (const auto& f : s.filter_overrides()) {
    armada::CollisionPair pair;
    pair.first = f.first;
    pair.second = f.second;
    pair.enabled = f.enabled;
    res.collision_pairs.push_back(pair);
  }
  res.pose_names = pose_names_;
  res.padding = s.padding();
  return true;
}

}  // namespace armada_ros
