// The multi-modal TPG file: armada-tpg-1 plus "modes" (modal_tpg_file.hpp).
#include "armada/tpg/modal_tpg_file.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "armada/common/error.hpp"
#include "armada/common/json.hpp"
#include "armada/tpg/tpg_file.hpp"

namespace armada {
namespace {

void write_pose(std::ostream& o, const Pose& p) {
  const Eigen::Quaterniond q(p.linear());
  const Eigen::Vector3d& t = p.translation();
  o << "[" << t.x() << ", " << t.y() << ", " << t.z() << ", " << q.x() << ", " << q.y() << ", "
    << q.z() << ", " << q.w() << "]";
}

void write_shape(std::ostream& o, const Shape& s) {
  o << "{\"type\": " << json_quote(shape_name(s.type));
  if (s.type == ShapeType::kBox)
    o << ", \"size\": [" << s.size.x() << ", " << s.size.y() << ", " << s.size.z() << "]";
  else
    o << ", \"radius\": " << s.radius;
  if (s.type == ShapeType::kCylinder || s.type == ShapeType::kCapsule)
    o << ", \"length\": " << s.length;
  o << "}";
}

// Reading: every field names itself in errors as modes.<path>.
class ModesReader {
 public:
  ModesReader(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw Error(source_, "modes." + field, what);
  }
  const Json& member(const Json& object, const std::string& key, Json::Type type,
                     const std::string& where) const {
    const std::string field = where.empty() ? key : where + "." + key;
    const Json* v = object.type == Json::Type::kObject ? object.find(key) : nullptr;
    if (!v) fail(field, "is missing");
    if (v->type != type) fail(field, "has the wrong type");
    return *v;
  }
  const Json& array(const Json& object, const std::string& key) const {
    return member(object, key, Json::Type::kArray, "");
  }
  int index(const Json& object, const std::string& key, const std::string& where, int lo,
            int hi) const {
    const Json& v = member(object, key, Json::Type::kNumber, where);
    if (!(v.number >= lo && v.number <= hi) || v.number != std::floor(v.number))
      fail(where + "." + key,
           "must be a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return static_cast<int>(v.number);
  }
  double number(const Json& v, const std::string& field) const {
    if (v.type != Json::Type::kNumber || !std::isfinite(v.number))
      fail(field, "must hold finite numbers");
    return v.number;
  }
  Pose pose(const Json& object, const std::string& key, const std::string& where) const {
    const Json& v = member(object, key, Json::Type::kArray, where);
    const std::string field = where + "." + key;
    if (v.array.size() != 7) fail(field, "must be [x, y, z, qx, qy, qz, qw]");
    double x[7];
    for (int k = 0; k < 7; ++k) x[k] = number(v.array[k], field);
    for (int k = 0; k < 3; ++k)
      if (std::abs(x[k]) > kWorkspaceBound) fail(field, "lies beyond the workspace bound (1e4 m)");
    const Eigen::Quaterniond q(x[6], x[3], x[4], x[5]);
    if (!(std::abs(q.norm() - 1) < 1e-6)) fail(field, "has a quaternion not of unit norm");
    Pose p = Pose::Identity();
    p.linear() = q.normalized().toRotationMatrix();
    p.translation() = Eigen::Vector3d(x[0], x[1], x[2]);
    return p;
  }
  Shape shape(const Json& object, const std::string& where) const {
    const Json& v = member(object, "shape", Json::Type::kObject, where);
    const std::string field = where + ".shape";
    const std::string& type = member(v, "type", Json::Type::kString, field).string;
    Shape s;
    bool known = false;
    for (ShapeType t :
         {ShapeType::kSphere, ShapeType::kBox, ShapeType::kCylinder, ShapeType::kCapsule})
      if (type == shape_name(t)) s.type = t, known = true;
    if (!known) fail(field + ".type", "is not box, sphere, cylinder or capsule");
    const auto extent = [&](const Json& e, const std::string& f) {
      const double d = number(e, f);
      if (!(d > 0 && d <= kWorkspaceBound)) fail(f, "must be positive, at most 1e4 m");
      return d;
    };
    if (s.type == ShapeType::kBox) {
      const Json& size = member(v, "size", Json::Type::kArray, field);
      if (size.array.size() != 3) fail(field + ".size", "must be [x, y, z]");
      for (int k = 0; k < 3; ++k) s.size[k] = extent(size.array[k], field + ".size");
    } else {
      s.radius = extent(member(v, "radius", Json::Type::kNumber, field), field + ".radius");
    }
    if (s.type == ShapeType::kCylinder || s.type == ShapeType::kCapsule)
      s.length = extent(member(v, "length", Json::Type::kNumber, field), field + ".length");
    return s;
  }

 private:
  const std::string& source_;
};

std::string at(const std::string& list, std::size_t k) {
  return list + "[" + std::to_string(k) + "]";
}

}  // namespace

std::string modal_tpg_json(const Scene& scene, const std::string& label, const ModalTpg& tpg,
                           const std::vector<std::pair<std::string, double>>& stats) {
  std::string base = tpg_json(scene, label, tpg.graph, stats);
  // The plain format ends with its object's closing brace: the modes go in before it.
  base.erase(base.find_last_of('}'));
  std::ostringstream o;
  o << std::setprecision(std::numeric_limits<double>::max_digits10);
  o << ",\n \"modes\": {\"gripper_link\": " << json_quote(tpg.gripper_link)
    << ", \"gripper_links\": [";
  for (std::size_t k = 0; k < tpg.gripper_links.size(); ++k)
    o << (k ? ", " : "") << json_quote(tpg.gripper_links[k]);
  o << "],\n  \"objects\": [";
  for (std::size_t k = 0; k < tpg.objects.size(); ++k) {
    const TpgObject& ob = tpg.objects[k];
    o << (k ? ",\n   " : "\n   ") << "{\"name\": " << json_quote(ob.name) << ", \"shape\": ";
    write_shape(o, ob.shape);
    o << ", \"source\": ";
    write_pose(o, ob.source);
    o << "}";
  }
  o << "],\n  \"changes\": [";
  for (std::size_t k = 0; k < tpg.changes.size(); ++k) {
    const TpgModeChange& c = tpg.changes[k];
    o << (k ? ",\n   " : "\n   ") << "{\"robot\": " << c.robot << ", \"node\": " << c.node
      << ", \"attach\": " << (c.attach ? "true" : "false") << ", \"object\": " << c.object
      << ", \"pose\": ";
    write_pose(o, c.pose);
    o << "}";
  }
  o << "],\n  \"skills\": [";
  for (std::size_t k = 0; k < tpg.skills.size(); ++k) {
    const TpgSkill& s = tpg.skills[k];
    o << (k ? ", " : "") << "{\"robot\": " << s.robot << ", \"first\": " << s.first
      << ", \"last\": " << s.last << ", \"name\": " << json_quote(s.name) << "}";
  }
  o << "],\n  \"touches\": [";
  for (std::size_t k = 0; k < tpg.touches.size(); ++k) {
    const TpgTouch& t = tpg.touches[k];
    o << (k ? ",\n   " : "\n   ") << "{\"robot\": " << t.robot << ", \"first\": " << t.first
      << ", \"last\": " << t.last << ", \"object\": " << t.object << "}";
  }
  o << "],\n  \"lines\": [";
  for (std::size_t k = 0; k < tpg.lines.size(); ++k) {
    const TpgLine& l = tpg.lines[k];
    o << (k ? ",\n   " : "\n   ") << "{\"robot\": " << l.robot << ", \"first\": " << l.first
      << ", \"last\": " << l.last << "}";
  }
  o << "],\n  \"steps\": [";
  for (std::size_t k = 0; k < tpg.steps.size(); ++k) {
    const TpgStepNodes& s = tpg.steps[k];
    o << (k ? ",\n   " : "\n   ") << "{\"step\": " << s.step << ", \"robot\": " << s.robot
      << ", \"gate\": " << s.gate << ", \"approach_first\": " << s.approach_first
      << ", \"attach\": " << s.attach << ", \"detach\": " << s.detach
      << ", \"descent_first\": " << s.descent_first << ", \"last\": " << s.last << "}";
  }
  o << "]}}\n";
  return base + o.str();
}

bool tpg_json_has_modes(const Json& doc) {
  return doc.type == Json::Type::kObject && doc.find("modes");
}

ModalTpg modal_tpg_from_json(const Scene& scene, const std::string& text,
                             const std::string& source) {
  return modal_tpg_from_json(scene, parse_json(text, source), source);
}

ModalTpg modal_tpg_from_json(const Scene& scene, const Json& doc, const std::string& source) {
  ModalTpg out;
  out.graph = tpg_from_json(scene, doc, source);
  const Json* found = doc.find("modes");
  if (!found) throw Error(source, "modes", "is missing (a TPG of one mode: use it as such)");
  if (found->type != Json::Type::kObject) throw Error(source, "modes", "has the wrong type");
  const Json& modes = *found;
  const ModesReader rd(source);
  // Types here; ranges and consistency in validate_modal_tpg.
  const auto whole = [&](const Json& v, const std::string& key, const std::string& where) {
    return rd.index(v, key, where, -1, 1 << 30);
  };
  out.gripper_link = rd.member(modes, "gripper_link", Json::Type::kString, "").string;
  const Json& links = rd.array(modes, "gripper_links");
  for (std::size_t k = 0; k < links.array.size(); ++k) {
    if (links.array[k].type != Json::Type::kString)
      rd.fail(at("gripper_links", k), "is not a string");
    out.gripper_links.push_back(links.array[k].string);
  }
  const Json& objects = rd.array(modes, "objects");
  for (std::size_t k = 0; k < objects.array.size(); ++k) {
    const std::string where = at("objects", k);
    TpgObject ob;
    ob.name = rd.member(objects.array[k], "name", Json::Type::kString, where).string;
    ob.shape = rd.shape(objects.array[k], where);
    ob.source = rd.pose(objects.array[k], "source", where);
    out.objects.push_back(ob);
  }
  const Json& changes = rd.array(modes, "changes");
  for (std::size_t k = 0; k < changes.array.size(); ++k) {
    const Json& v = changes.array[k];
    const std::string where = at("changes", k);
    TpgModeChange c;
    c.robot = whole(v, "robot", where);
    c.node = whole(v, "node", where);
    c.attach = rd.member(v, "attach", Json::Type::kBool, where).boolean;
    c.object = whole(v, "object", where);
    c.pose = rd.pose(v, "pose", where);
    out.changes.push_back(c);
  }
  const Json& skills = rd.array(modes, "skills");
  for (std::size_t k = 0; k < skills.array.size(); ++k) {
    const Json& v = skills.array[k];
    const std::string where = at("skills", k);
    TpgSkill s;
    s.robot = whole(v, "robot", where);
    s.first = whole(v, "first", where);
    s.last = whole(v, "last", where);
    s.name = rd.member(v, "name", Json::Type::kString, where).string;
    out.skills.push_back(s);
  }
  const Json& touches = rd.array(modes, "touches");
  for (std::size_t k = 0; k < touches.array.size(); ++k) {
    const Json& v = touches.array[k];
    const std::string where = at("touches", k);
    out.touches.push_back({whole(v, "robot", where), whole(v, "first", where),
                           whole(v, "last", where), whole(v, "object", where)});
  }
  const Json& lines = rd.array(modes, "lines");
  for (std::size_t k = 0; k < lines.array.size(); ++k) {
    const Json& v = lines.array[k];
    const std::string where = at("lines", k);
    out.lines.push_back(
        {whole(v, "robot", where), whole(v, "first", where), whole(v, "last", where)});
  }
  const Json& steps = rd.array(modes, "steps");
  for (std::size_t k = 0; k < steps.array.size(); ++k) {
    const Json& v = steps.array[k];
    const std::string where = at("steps", k);
    TpgStepNodes s;
    s.step = whole(v, "step", where);
    s.robot = whole(v, "robot", where);
    s.gate = whole(v, "gate", where);
    s.approach_first = whole(v, "approach_first", where);
    s.attach = whole(v, "attach", where);
    s.detach = whole(v, "detach", where);
    s.descent_first = whole(v, "descent_first", where);
    s.last = whole(v, "last", where);
    out.steps.push_back(s);
  }
  validate_modal_tpg(scene, out, source, "modes.");
  out.step_of = steps_of_nodes(out);
  return out;
}

}  // namespace armada
