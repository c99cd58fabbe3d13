#include "armada/tpg/tpg_file.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "armada/common/error.hpp"
#include "armada/common/json.hpp"

namespace armada {
namespace {

const char* kFormat = "armada-tpg-1";

const Json& member(const Json& object, const std::string& key, Json::Type type,
                   const std::string& source, const std::string& where) {
  const Json* v = object.type == Json::Type::kObject ? object.find(key) : nullptr;
  if (!v) throw Error(source, where.empty() ? key : where + "." + key, "is missing");
  if (v->type != type)
    throw Error(source, where.empty() ? key : where + "." + key, "has the wrong type");
  return *v;
}

int index_of(const Json& v, const std::string& source, const std::string& field) {
  if (v.type != Json::Type::kNumber || !(std::abs(v.number) < 1e9) ||
      v.number != std::floor(v.number))
    throw Error(source, field, "must hold whole numbers");
  return static_cast<int>(v.number);
}

}  // namespace

std::string tpg_json(const Scene& scene, const std::string& scene_label,
                     const Tpg& graph,
                     const std::vector<std::pair<std::string, double>>& stats) {
  std::ostringstream o;
  o << std::setprecision(std::numeric_limits<double>::max_digits10);
  o << "{\"format\": " << json_quote(kFormat) << ", \"scene\": " << json_quote(scene_label)
    << ", \"dt\": " << graph.dt << ",\n \"robots\": [";
  for (int r = 0; r < graph.robot_count(); ++r) {
    const SceneRobot& sr = scene.robots()[r];
    o << (r ? ",\n  " : "\n  ") << "{\"name\": " << json_quote(sr.name) << ", \"joints\": [";
    for (std::size_t j = 0; j < sr.model->joints.size(); ++j)
      o << (j ? ", " : "") << json_quote(sr.model->joints[j].name);
    o << "],\n   \"nodes\": [";
    for (int c = 0; c < graph.node_count(r); ++c) {
      o << (c ? ",\n    " : "\n    ") << "[";
      const auto& q = graph.nodes[r][c];
      for (std::size_t j = 0; j < q.size(); ++j) o << (j ? ", " : "") << q[j];
      o << "]";
    }
    o << "]}";
  }
  o << "],\n \"edges\": [";
  for (std::size_t k = 0; k < graph.edges.size(); ++k) {
    const TpgEdge& e = graph.edges[k];
    o << (k ? ", " : "") << "[" << e.from_robot << ", " << e.from_node << ", " << e.to_robot
      << ", " << e.to_node << "]";
  }
  o << "],\n \"makespan\": " << tpg_makespan(graph) << ",\n \"stats\": {";
  for (std::size_t k = 0; k < stats.size(); ++k)
    o << (k ? ", " : "") << json_quote(stats[k].first) << ": "
      << (std::isfinite(stats[k].second) ? stats[k].second : 0.0);
  o << "}}\n";
  return o.str();
}

Tpg tpg_from_json(const Scene& scene, const std::string& text,
                                const std::string& source) {
  return tpg_from_json(scene, parse_json(text, source), source);
}

Tpg tpg_from_json(const Scene& scene, const Json& doc, const std::string& source) {
  if (doc.type != Json::Type::kObject) throw Error(source, "", "is not a JSON object");
  const Json& format = member(doc, "format", Json::Type::kString, source, "");
  if (format.string != kFormat)
    throw Error(source, "format",
                "is '" + format.string.substr(0, 40) + "', expected '" + kFormat + "'");
  Tpg g;
  g.dt = member(doc, "dt", Json::Type::kNumber, source, "").number;
  const Json& robots = member(doc, "robots", Json::Type::kArray, source, "");
  if (static_cast<int>(robots.array.size()) != scene.robot_count())
    throw Error(source, "robots",
                "has " + std::to_string(robots.array.size()) + " robots, scene '" +
                    scene.name() + "' " + std::to_string(scene.robot_count()));
  std::vector<int> dofs;
  for (int r = 0; r < scene.robot_count(); ++r) {
    const SceneRobot& sr = scene.robots()[r];
    const std::string where = "robots[" + std::to_string(r) + "]";
    const Json& robot = robots.array[r];
    const Json& name = member(robot, "name", Json::Type::kString, source, where);
    if (name.string != sr.name)
      throw Error(source, where + ".name",
                  "is '" + name.string.substr(0, 40) + "', the scene's robot " +
                      std::to_string(r) + " is '" + sr.name + "'");
    const Json& joints = member(robot, "joints", Json::Type::kArray, source, where);
    bool same = joints.array.size() == sr.model->joints.size();
    for (std::size_t j = 0; same && j < joints.array.size(); ++j)
      same = joints.array[j].type == Json::Type::kString &&
             joints.array[j].string == sr.model->joints[j].name;
    if (!same) throw Error(source, where + ".joints", "are not " + sr.name + "'s joints in order");
    dofs.push_back(sr.model->dof());
    const Json& nodes = member(robot, "nodes", Json::Type::kArray, source, where);
    g.nodes.emplace_back();
    for (std::size_t c = 0; c < nodes.array.size(); ++c) {
      const Json& node = nodes.array[c];
      const std::string field = where + ".nodes[" + std::to_string(c) + "]";
      if (node.type != Json::Type::kArray) throw Error(source, field, "is not an array");
      std::vector<double> q;
      for (const Json& v : node.array) {
        if (v.type != Json::Type::kNumber) throw Error(source, field, "must hold numbers");
        q.push_back(v.number);
      }
      g.nodes.back().push_back(std::move(q));
    }
  }
  const Json& edges = member(doc, "edges", Json::Type::kArray, source, "");
  for (std::size_t k = 0; k < edges.array.size(); ++k) {
    const Json& e = edges.array[k];
    const std::string field = "edges[" + std::to_string(k) + "]";
    if (e.type != Json::Type::kArray || e.array.size() != 4)
      throw Error(source, field, "must be [i, a, j, b]");
    g.edges.push_back({index_of(e.array[0], source, field), index_of(e.array[1], source, field),
                       index_of(e.array[2], source, field), index_of(e.array[3], source, field)});
  }
  validate_tpg(g, dofs, source.c_str());
  return g;
}

}  // namespace armada
