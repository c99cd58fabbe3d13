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

bool tpg_json_has_modes(const std::string& text, const std::string& source) {
  const Json doc = parse_json(text, source);
  return doc.type == Json::Type::kObject && doc.find("modes");
}

ModalTpg modal_tpg_from_json(const Scene& scene, const std::string& text,
                             const std::string& source) {
  ModalTpg out;
  out.graph = tpg_from_json(scene, text, source);
  const Json doc = parse_json(text, source);
  const Json* found = doc.find("modes");
  if (!found) throw Error(source, "modes", "is missing (a TPG of one mode: use it as such)");
  if (found->type != Json::Type::kObject) throw Error(source, "modes", "has the wrong type");
  const Json& modes = *found;
  const ModesReader rd(source);
  const int robots = out.graph.robot_count();
  const auto node_max = [&](int r) { return out.graph.node_count(r) - 1; };

  out.gripper_link = rd.member(modes, "gripper_link", Json::Type::kString, "").string;
  for (int r = 0; r < robots; ++r)
    if (scene.robots()[r].model->link_index(out.gripper_link) < 0)
      rd.fail("gripper_link", "'" + out.gripper_link.substr(0, 60) + "' is not a link of " +
                                  scene.robots()[r].name);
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
    if (ob.name.empty() || ob.name.size() > 256)
      rd.fail(where + ".name", "must hold 1 to 256 characters");
    ob.shape = rd.shape(objects.array[k], where);
    ob.source = rd.pose(objects.array[k], "source", where);
    out.objects.push_back(ob);
  }
  const int last_object = static_cast<int>(out.objects.size()) - 1;

  // Each robot takes and releases one part at a time, in node order; a part is in one hand
  // at a time.
  std::vector<int> holding(robots, -1), last_node(robots, -1), held_by(out.objects.size(), -1);
  const Json& changes = rd.array(modes, "changes");
  for (std::size_t k = 0; k < changes.array.size(); ++k) {
    const Json& v = changes.array[k];
    const std::string where = at("changes", k);
    TpgModeChange c;
    c.robot = rd.index(v, "robot", where, 0, robots - 1);
    c.node = rd.index(v, "node", where, 0, node_max(c.robot));
    c.attach = rd.member(v, "attach", Json::Type::kBool, where).boolean;
    if (last_object < 0) rd.fail(where + ".object", "names an object, but there are none");
    c.object = rd.index(v, "object", where, 0, last_object);
    c.pose = rd.pose(v, "pose", where);
    if (c.node < last_node[c.robot]) rd.fail(where + ".node", "goes back along its robot's nodes");
    if (c.attach && (holding[c.robot] >= 0 || held_by[c.object] >= 0))
      rd.fail(where, "attaches a part to a robot that holds one, or a part held already");
    if (!c.attach && holding[c.robot] != c.object)
      rd.fail(where, "detaches a part its robot does not hold");
    holding[c.robot] = c.attach ? c.object : -1;
    held_by[c.object] = c.attach ? c.robot : -1;
    last_node[c.robot] = c.node;
    out.changes.push_back(c);
  }
  const Json& skills = rd.array(modes, "skills");
  for (std::size_t k = 0; k < skills.array.size(); ++k) {
    const Json& v = skills.array[k];
    const std::string where = at("skills", k);
    TpgSkill s;
    s.robot = rd.index(v, "robot", where, 0, robots - 1);
    s.first = rd.index(v, "first", where, 0, node_max(s.robot));
    s.last = rd.index(v, "last", where, 0, node_max(s.robot));
    if (s.last <= s.first) rd.fail(where + ".last", "must come after first");
    s.name = rd.member(v, "name", Json::Type::kString, where).string.substr(0, 256);
    out.skills.push_back(s);
  }
  // No edge enters a skill's middle or leaves it before its end.
  for (const auto& e : out.graph.edges)
    for (const auto& s : out.skills) {
      if ((e.to_robot == s.robot && e.to_node > s.first && e.to_node <= s.last) ||
          (e.from_robot == s.robot && e.from_node >= s.first && e.from_node < s.last))
        throw Error(source, "edges",
                    "an edge enters or leaves the middle of " + scene.robots()[s.robot].name +
                        "'s skill at nodes " + std::to_string(s.first) + ".." +
                        std::to_string(s.last));
    }
  const Json& touches = rd.array(modes, "touches");
  for (std::size_t k = 0; k < touches.array.size(); ++k) {
    const Json& v = touches.array[k];
    const std::string where = at("touches", k);
    TpgTouch t;
    t.robot = rd.index(v, "robot", where, 0, robots - 1);
    t.first = rd.index(v, "first", where, 0, node_max(t.robot));
    t.last = rd.index(v, "last", where, t.first, node_max(t.robot));
    if (last_object < 0) rd.fail(where + ".object", "names an object, but there are none");
    t.object = rd.index(v, "object", where, 0, last_object);
    out.touches.push_back(t);
  }
  const Json& lines = rd.array(modes, "lines");
  for (std::size_t k = 0; k < lines.array.size(); ++k) {
    const Json& v = lines.array[k];
    const std::string where = at("lines", k);
    TpgLine l;
    l.robot = rd.index(v, "robot", where, 0, robots - 1);
    l.first = rd.index(v, "first", where, 0, node_max(l.robot));
    l.last = rd.index(v, "last", where, l.first, node_max(l.robot));
    out.lines.push_back(l);
  }
  const Json& steps = rd.array(modes, "steps");
  out.step_of.resize(robots);
  for (int r = 0; r < robots; ++r) out.step_of[r].assign(out.graph.node_count(r), -1);
  for (std::size_t k = 0; k < steps.array.size(); ++k) {
    const Json& v = steps.array[k];
    const std::string where = at("steps", k);
    TpgStepNodes s;
    s.step = rd.index(v, "step", where, 0, 1 << 20);
    s.robot = rd.index(v, "robot", where, 0, robots - 1);
    const int hi = node_max(s.robot);
    s.gate = rd.index(v, "gate", where, 0, hi);
    s.approach_first = rd.index(v, "approach_first", where, -1, hi);
    s.attach = rd.index(v, "attach", where, -1, hi);
    s.detach = rd.index(v, "detach", where, -1, hi);
    s.descent_first = rd.index(v, "descent_first", where, -1, hi);
    s.last = rd.index(v, "last", where, s.gate, hi);
    for (int n = s.gate; n < s.last; ++n) out.step_of[s.robot][n] = static_cast<int>(k);
    out.steps.push_back(s);
  }
  return out;
}

}  // namespace armada
