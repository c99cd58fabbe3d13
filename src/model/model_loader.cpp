// URDF + SRDF -> RobotModel. Fixed joints are folded into constant transforms and every joint
// axis is rotated onto z, so the FK kernel needs only two kinds of step (see robot_model.hpp).
#include <tinyxml2.h>
#include <yaml-cpp/yaml.h>

#include <urdf_parser/urdf_parser.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "armada/common/error.hpp"
#include "armada/model/robot_model.hpp"
#include "urdf_collisions.hpp"

namespace armada {
namespace {

std::string read_file(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw Error(path, what, "cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Pose to_pose(const urdf::Pose& p) {
  Pose out = Pose::Identity();
  out.linear() =
      Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  out.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return out;
}

bool finite_pose(const Pose& p) {
  return p.matrix().allFinite();
}

struct Walker {
  const std::string& path;
  RobotModel& model;

  void add_link(const urdf::Link& link, int frame, const Pose& frame_to_link) {
    LinkInfo info;
    info.name = link.name;
    info.frame = frame;
    info.frame_to_link = frame_to_link;
    for (const auto& c : link.collision_array) {
      if (!c || !c->geometry) continue;
      if (c->geometry->type != urdf::Geometry::SPHERE)
        throw Error(path, "link '" + link.name + "' <collision>",
                    "only sphere collision geometry is supported (armada spherize makes spheres "
                    "from meshes and shapes)");
      const double r = static_cast<const urdf::Sphere&>(*c->geometry).radius;
      const Eigen::Vector3d centre = frame_to_link * to_pose(c->origin).translation();
      if (!std::isfinite(r) || r <= 0 || !centre.allFinite())
        throw Error(path, "link '" + link.name + "' <collision>",
                    "sphere radius must be positive and finite");
      info.spheres.push_back({centre, r});
    }
    if (link.visual && link.visual->geometry &&
        link.visual->geometry->type == urdf::Geometry::MESH) {
      const auto& mesh = static_cast<const urdf::Mesh&>(*link.visual->geometry);
      info.mesh = mesh.filename;
      info.mesh_origin = to_pose(link.visual->origin);
      info.mesh_scale = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
    }
    model.links.push_back(std::move(info));

    for (const auto& joint : link.child_joints) {
      const auto child =
          std::find_if(link.child_links.begin(), link.child_links.end(),
                       [&](const auto& l) { return l->name == joint->child_link_name; });
      if (child == link.child_links.end()) continue;
      const Pose origin = to_pose(joint->parent_to_joint_origin_transform);
      if (!finite_pose(origin))
        throw Error(path, "joint '" + joint->name + "' <origin>", "not finite");
      const Pose parent_to_joint = frame_to_link * origin;
      if (joint->type == urdf::Joint::FIXED) {
        add_link(**child, frame, parent_to_joint);
        continue;
      }
      JointInfo j;
      j.name = joint->name;
      if (joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::CONTINUOUS)
        j.type = JointType::kRevolute;
      else if (joint->type == urdf::Joint::PRISMATIC)
        j.type = JointType::kPrismatic;
      else
        throw Error(path, "joint '" + joint->name + "' type",
                    "only revolute, continuous, prismatic and fixed joints are supported");
      if (joint->mimic) {
        // Its limits are its master's, mapped: a mimic joint is not a degree of freedom.
        add_mimic_step(*joint, j.type, frame, parent_to_joint, **child);
        continue;
      }
      if (joint->type == urdf::Joint::CONTINUOUS) {
        j.lower = -M_PI;
        j.upper = M_PI;
        j.continuous = true;
      } else {
        if (!joint->limits) throw Error(path, "joint '" + joint->name + "' <limit>", "missing");
        j.lower = joint->limits->lower;
        j.upper = joint->limits->upper;
      }
      if (joint->limits) j.max_velocity = joint->limits->velocity;
      if (!std::isfinite(j.lower) || !std::isfinite(j.upper) || j.lower > j.upper)
        throw Error(path, "joint '" + joint->name + "' <limit>",
                    "lower and upper must be finite with lower <= upper");
      FkStep step;
      step.type = j.type;
      step.joint = static_cast<int>(model.joints.size());
      model.joints.push_back(j);
      add_step(*joint, step, frame, parent_to_joint, **child);
    }
  }

  // Rotates the joint's axis onto z (R_axis(v) = A Rz(v) A^T, A folded into the neighbours),
  // appends the step and walks on into the child link.
  void add_step(const urdf::Joint& joint, FkStep step, int frame, const Pose& parent_to_joint,
                const urdf::Link& child) {
    Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
    if (!axis.allFinite() || axis.norm() < 1e-9)
      throw Error(path, "joint '" + joint.name + "' <axis>", "must be a finite non-zero vector");
    const Eigen::Matrix3d a =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis.normalized())
            .toRotationMatrix();
    Pose to_z = Pose::Identity();
    to_z.linear() = a;
    step.parent_frame = frame;
    step.fixed = parent_to_joint * to_z;
    step.name = joint.name;
    model.steps.push_back(step);
    const int new_frame = static_cast<int>(model.steps.size());
    add_link(child, new_frame, to_z.inverse());
  }

  // A mimic joint's step, its driving joint resolved once the whole tree is read (the master
  // may come later in the walk): see resolve_mimic_joints.
  void add_mimic_step(const urdf::Joint& joint, JointType type, int frame,
                      const Pose& parent_to_joint, const urdf::Link& child) {
    const std::string field = "joint '" + joint.name + "' <mimic>";
    if (!std::isfinite(joint.mimic->multiplier) || !std::isfinite(joint.mimic->offset) ||
        std::abs(joint.mimic->multiplier) > 1e3 || std::abs(joint.mimic->offset) > 1e3)
      throw Error(path, field, "multiplier and offset must be finite and at most 1e3");
    FkStep step;
    step.type = type;
    step.joint = -1;
    step.mimic = true;
    step.multiplier = joint.mimic->multiplier;
    step.offset = joint.mimic->offset;
    mimics.push_back({model.steps.size(), joint.name, joint.mimic->joint_name,
                      step.multiplier, step.offset});
    add_step(joint, step, frame, parent_to_joint, child);
  }

  // Each mimic step driven by its master's joint; a master that mimics a third joint is
  // followed through (v = m1 (m2 q + o2) + o1).
  void resolve_mimic_joints() {
    for (const PendingMimic& pending : mimics) {
      FkStep& step = model.steps[pending.step];
      const std::string field = "joint '" + pending.joint + "' <mimic>";
      const PendingMimic* at = &pending;
      for (size_t hops = 0;; ++hops) {
        if (hops > mimics.size())
          throw Error(path, field, "mimic joints follow each other in a cycle");
        const std::string& name = at->master;
        const auto own = std::find_if(model.joints.begin(), model.joints.end(),
                                      [&](const JointInfo& j) { return j.name == name; });
        if (own != model.joints.end()) {
          if (own->continuous)
            throw Error(path, field,
                        "follows continuous joint '" + name +
                            "': not supported (its turns by 2 pi would not be the same pose)");
          step.joint = static_cast<int>(own - model.joints.begin());
          break;
        }
        const auto next = std::find_if(mimics.begin(), mimics.end(),
                                       [&](const PendingMimic& m) { return m.joint == name; });
        if (next == mimics.end())
          throw Error(path, field,
                      "follows '" + name + "', which is not a revolute or prismatic joint");
        step.offset += step.multiplier * next->offset;
        step.multiplier *= next->multiplier;
        at = &*next;
      }
      if (std::abs(step.multiplier) > 1e3 || std::abs(step.offset) > 1e3)
        throw Error(path, field, "multiplier and offset through its chain must be at most 1e3");
    }
  }

  struct PendingMimic {
    size_t step;
    std::string joint, master;
    double multiplier, offset;  // the URDF's own, before following a chain
  };
  std::vector<PendingMimic> mimics;
};

void apply_srdf(const std::string& path, RobotModel& model) {
  const std::string text = path.empty() ? "<robot/>" : read_file(path, "SRDF");
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
    throw Error(path, "XML", std::string("malformed: ") + doc.ErrorStr());
  const auto* robot = doc.FirstChildElement("robot");
  if (!robot) throw Error(path, "<robot>", "missing root element");
  const size_t n = model.links.size();
  std::vector<char> disabled(n * n, 0);
  for (const auto* e = robot->FirstChildElement("disable_collisions"); e;
       e = e->NextSiblingElement("disable_collisions")) {
    const char* l1 = e->Attribute("link1");
    const char* l2 = e->Attribute("link2");
    if (!l1 || !l2) throw Error(path, "<disable_collisions>", "needs link1 and link2 attributes");
    const int a = model.link_index(l1), b = model.link_index(l2);
    if (a < 0)
      throw Error(path, "<disable_collisions> link1", std::string("unknown link '") + l1 + "'");
    if (b < 0)
      throw Error(path, "<disable_collisions> link2", std::string("unknown link '") + l2 + "'");
    disabled[a * n + b] = disabled[b * n + a] = 1;
  }
  model.self_pairs.clear();
  for (size_t a = 0; a < n; ++a)
    for (size_t b = a + 1; b < n; ++b)
      if (!model.links[a].spheres.empty() && !model.links[b].spheres.empty() &&
          !disabled[a * n + b])
        model.self_pairs.emplace_back(static_cast<int>(a), static_cast<int>(b));
}

// joint_limits.yaml (MoveIt's schema): per joint has_acceleration_limits / max_acceleration and
// has_velocity_limits / max_velocity. A velocity may only lower the URDF's: the URDF is the
// drive's rating, the file a deployment's choice.
void apply_joint_limits(const std::string& path, RobotModel& model) {
  constexpr double kLargest = 1e4;  // rad/s, rad/s^2: beyond any arm; refuses typos cheaply
  for (JointInfo& j : model.joints) j.max_acceleration = kDefaultMaxAcceleration;
  if (!std::filesystem::is_regular_file(path)) return;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw Error(path, "YAML", e.what());
  }
  const YAML::Node limits = root["joint_limits"];
  if (!limits) return;
  if (!limits.IsMap()) throw Error(path, "joint_limits", "expected a mapping of joint names");
  auto number = [&](const YAML::Node& n, const std::string& field) {
    double v = 0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      throw Error(path, field, "expected a number");
    }
    if (!std::isfinite(v) || v <= 0 || v > kLargest)
      throw Error(path, field, "must be positive and at most 1e4");
    return v;
  };
  auto flag = [&](const YAML::Node& n, const std::string& field) {
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      throw Error(path, field, "expected true or false");
    }
  };
  for (const auto& entry : limits) {
    std::string name;
    try {
      name = entry.first.as<std::string>();
    } catch (const YAML::Exception&) {
      throw Error(path, "joint_limits", "expected joint names as keys");
    }
    const auto joint = std::find_if(model.joints.begin(), model.joints.end(),
                                    [&](const JointInfo& j) { return j.name == name; });
    if (joint == model.joints.end())
      throw Error(path, "joint_limits." + name, "no such movable joint in the URDF");
    const YAML::Node& e = entry.second;
    const std::string field = "joint_limits." + name;
    if (!e.IsMap()) throw Error(path, field, "expected a mapping");
    const bool acceleration = !e["has_acceleration_limits"] ||
                              flag(e["has_acceleration_limits"], field + ".has_acceleration_limits");
    if (acceleration && e["max_acceleration"])
      joint->max_acceleration = number(e["max_acceleration"], field + ".max_acceleration");
    const bool velocity = !e["has_velocity_limits"] || flag(e["has_velocity_limits"], field + ".has_velocity_limits");
    if (velocity && e["max_velocity"]) {
      const double v = number(e["max_velocity"], field + ".max_velocity");
      if (joint->max_velocity <= 0 || v < joint->max_velocity) joint->max_velocity = v;
    }
  }
}

}  // namespace

std::shared_ptr<const RobotModel> load_robot_model(const std::string& urdf_path,
                                                   const std::string& srdf_path) {
  const std::string xml = read_file(urdf_path, "URDF");
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw Error(urdf_path, "XML", std::string("malformed: ") + doc.ErrorStr());
  // urdfdom rejects geometry it cannot parse with a console message only; check first so the
  // user learns which link is wrong.
  const auto* robot = doc.FirstChildElement("robot");
  if (!robot) throw Error(urdf_path, "<robot>", "missing root element");
  auto name_of = [](const tinyxml2::XMLElement* e) {
    const char* n = e->Attribute("name");
    return std::string(n ? n : "(unnamed)");
  };
  if (const auto other = model_internal::first_non_sphere_collision(*robot); other.link)
    throw Error(urdf_path, "link '" + name_of(other.link) + "' <collision>",
                "only sphere collision geometry is supported (armada spherize makes spheres "
                "from meshes and shapes)");
  for (const auto* joint = robot->FirstChildElement("joint"); joint;
       joint = joint->NextSiblingElement("joint")) {
    const char* type = joint->Attribute("type");
    const std::string t = type ? type : "";
    if ((t == "revolute" || t == "prismatic") && !joint->FirstChildElement("limit"))
      throw Error(urdf_path, "joint '" + name_of(joint) + "' <limit>",
                  "missing (required for " + t + " joints)");
  }
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(xml);
  if (!urdf || !urdf->getRoot())
    throw Error(urdf_path, "URDF", "not a valid URDF model (urdfdom rejected it)");

  auto model = std::make_shared<RobotModel>();
  model->name = urdf->getName();
  model->source = urdf_path;
  model->mesh_source = urdf_path;
  Walker walker{urdf_path, *model, {}};
  walker.add_link(*urdf->getRoot(), 0, Pose::Identity());
  walker.resolve_mimic_joints();
  if (model->joints.empty()) throw Error(urdf_path, "joints", "the robot has no movable joint");
  if (model->sphere_count() == 0) throw Error(urdf_path, "<collision>", "the robot has no spheres");
  apply_srdf(srdf_path, *model);
  apply_joint_limits(
      (std::filesystem::path(urdf_path).parent_path() / "joint_limits.yaml").string(), *model);
  return model;
}

}  // namespace armada
