#include "tpg_conversions.hpp"

#include <cmath>
#include <unordered_map>

#include "conversions.hpp"
#include "request_error.hpp"
#include "scene_conversions.hpp"
#include "scene_markers.hpp"

namespace armada_ros {
namespace {

using visualization_msgs::Marker;

// The world position of robot r's end effector (its link furthest down the chain) at q.
geometry_msgs::Point tip(const armada::Scene& scene, int r, const std::vector<double>& q) {
  const armada::SceneRobot& robot = scene.robots()[r];
  const std::vector<armada::Pose> links = robot.model->link_poses(q.data());
  std::size_t best = 0;
  for (std::size_t l = 0; l < links.size(); ++l)
    if (robot.model->links[l].frame >= robot.model->links[best].frame) best = l;
  const Eigen::Vector3d p = (robot.base * links[best]).translation();
  geometry_msgs::Point out;
  out.x = p.x();
  out.y = p.y();
  out.z = p.z();
  return out;
}

}  // namespace

armada::Tpg from_msg(const armada::TemporalPlanGraph& msg, const armada::Scene& scene,
                     const std::string& source) {
  using Codes = armada::ErrorCodes;
  constexpr std::size_t kMaxNodes = 100000;  // per robot; refused before any work
  armada::Tpg graph;
  if (!(msg.dt > 0) || !(msg.dt <= 10))
    throw RequestError(Codes::INVALID_REQUEST, source, "graph.dt", "must lie in (0, 10] s");
  graph.dt = msg.dt;
  std::string expected;
  for (const auto& r : scene.robots()) expected += (expected.empty() ? "" : ", ") + r.name;
  bool same =
      msg.robot_names.size() == scene.robots().size() && msg.robots.size() == scene.robots().size();
  for (std::size_t r = 0; same && r < msg.robot_names.size(); ++r)
    same = msg.robot_names[r] == scene.robots()[r].name;
  if (!same)
    throw RequestError(
        Codes::INVALID_ROBOT_OR_JOINT, source, "graph.robot_names",
        "expected the scene's robots in scene order [" + expected + "], one trajectory each");
  for (int r = 0; r < scene.robot_count(); ++r) {
    const armada::SceneRobot& robot = scene.robots()[r];
    const auto& t = msg.robots[r];
    const std::string field = "graph.robots[" + std::to_string(r) + "]";
    const int dof = robot.model->dof();
    std::vector<int> column(dof, -1);
    if (static_cast<int>(t.joint_names.size()) != dof)
      throw RequestError(Codes::INVALID_ROBOT_OR_JOINT, source, field + ".joint_names",
                         "expected " + std::to_string(dof) + " joints of " + robot.name);
    for (int k = 0; k < dof; ++k) {
      int j = 0;
      while (j < dof && robot.name + "/" + robot.model->joints[j].name != t.joint_names[k]) ++j;
      if (j == dof || column[j] >= 0)
        throw RequestError(Codes::INVALID_ROBOT_OR_JOINT, source, field + ".joint_names",
                           "'" + t.joint_names[k].substr(0, 100) + "' is not a joint of " +
                               robot.name + " (\"robot/joint\"), or is named twice");
      column[j] = k;
    }
    if (t.points.empty() || t.points.size() > kMaxNodes)
      throw RequestError(Codes::INVALID_REQUEST, source, field + ".points",
                         "expected 1 to 100000 nodes");
    graph.nodes.emplace_back();
    for (std::size_t c = 0; c < t.points.size(); ++c) {
      const auto& p = t.points[c].positions;
      const std::string pf = field + ".points[" + std::to_string(c) + "]";
      if (static_cast<int>(p.size()) != dof)
        throw RequestError(Codes::INVALID_REQUEST, source, pf, "needs one position per joint");
      std::vector<double> q(dof);
      for (int j = 0; j < dof; ++j) {
        q[j] = p[column[j]];
        const auto& limits = robot.model->joints[j];
        if (!std::isfinite(q[j]) || q[j] < limits.lower - 1e-9 || q[j] > limits.upper + 1e-9)
          throw RequestError(Codes::INVALID_REQUEST, source, pf,
                             "joint " + limits.name + " not finite or outside its limits");
      }
      graph.nodes.back().push_back(std::move(q));
    }
  }
  // A graph must fit one controller goal per run (the simulated controller takes 100000
  // points, sampled every 0.05 s): an hour of plan, refused before anything moves.
  for (const auto& nodes : graph.nodes)
    if ((nodes.size() - 1) * graph.dt > 3600)
      throw RequestError(Codes::INVALID_REQUEST, source, "graph",
                         "a robot's nodes last longer than an hour of plan (dt x nodes)");
  if (msg.edges.size() % 4 != 0)
    throw RequestError(Codes::INVALID_REQUEST, source, "graph.edges",
                       "four numbers per edge (i, a, j, b)");
  if (msg.edges.size() / 4 > kMaxNodes)
    throw RequestError(Codes::INVALID_REQUEST, source, "graph.edges", "more than 100000 edges");
  for (std::size_t e = 0; e < msg.edges.size(); e += 4)
    graph.edges.push_back({msg.edges[e], msg.edges[e + 1], msg.edges[e + 2], msg.edges[e + 3]});
  std::vector<int> dofs;
  for (const auto& r : scene.robots()) dofs.push_back(r.model->dof());
  try {
    armada::validate_tpg(graph, dofs, source.c_str());
  } catch (const armada::Error& e) {
    throw RequestError(Codes::INVALID_REQUEST, e.source(), e.field(), e.detail());
  }
  return graph;
}

armada::TemporalPlanGraph to_msg(const armada::Tpg& graph, const armada::Scene& scene) {
  armada::TemporalPlanGraph msg;
  msg.dt = graph.dt;
  const auto ticks = armada::earliest_ticks(graph);
  for (int r = 0; r < graph.robot_count(); ++r) {
    const armada::SceneRobot& robot = scene.robots()[r];
    msg.robot_names.push_back(robot.name);
    trajectory_msgs::JointTrajectory t;
    t.header.frame_id = "world";
    for (const auto& j : robot.model->joints) t.joint_names.push_back(robot.name + "/" + j.name);
    for (int c = 0; c < graph.node_count(r); ++c) {
      trajectory_msgs::JointTrajectoryPoint p;
      p.positions = graph.nodes[r][c];
      p.time_from_start = ros::Duration(ticks[r][c] * graph.dt);
      t.points.push_back(std::move(p));
    }
    msg.robots.push_back(std::move(t));
  }
  for (const armada::TpgEdge& e : graph.edges)
    msg.edges.insert(msg.edges.end(), {e.from_robot, e.from_node, e.to_robot, e.to_node});
  msg.makespan = armada::tpg_makespan(graph);
  return msg;
}

visualization_msgs::MarkerArray tpg_markers(const armada::Tpg& graph, const armada::Scene& scene) {
  visualization_msgs::MarkerArray out;
  Marker clear;
  clear.header.frame_id = "world";
  clear.action = Marker::DELETEALL;
  out.markers.push_back(clear);
  std::vector<std::vector<geometry_msgs::Point>> tips(graph.robot_count());
  for (int r = 0; r < graph.robot_count(); ++r) {
    Marker m;
    m.header.frame_id = "world";
    m.ns = "tpg_paths";
    m.id = r;
    m.type = Marker::LINE_STRIP;
    m.action = Marker::ADD;
    m.pose.orientation.w = 1;
    m.scale.x = 0.006;
    m.color = robot_color(r);
    for (const auto& q : graph.nodes[r]) tips[r].push_back(tip(scene, r, q));
    m.points = tips[r];
    if (m.points.size() == 1) m.points.push_back(m.points[0]);  // a strip needs two points
    out.markers.push_back(std::move(m));
  }
  int id = 0;
  for (const armada::TpgEdge& e : graph.edges) {
    Marker m;
    m.header.frame_id = "world";
    m.ns = "tpg_edges";
    m.id = id++;
    m.type = Marker::ARROW;
    m.action = Marker::ADD;
    m.pose.orientation.w = 1;
    m.scale.x = 0.004;  // shaft diameter
    m.scale.y = 0.012;  // head diameter
    m.scale.z = 0.02;   // head length
    m.color = rgba(0.1f, 0.1f, 0.1f, 0.8f);
    m.points = {tips[e.from_robot][e.from_node], tips[e.to_robot][e.to_node]};
    out.markers.push_back(std::move(m));
  }
  return out;
}

armada::ModalPlanGraph to_msg(const armada::ModalTpg& tpg, const armada::Scene& scene) {
  armada::ModalPlanGraph msg;
  msg.graph = to_msg(tpg.graph, scene);
  for (const auto& o : tpg.objects)
    msg.objects.push_back(to_msg(armada::Obstacle{o.name, o.shape, o.source}));
  for (const auto& c : tpg.changes) {
    armada::GraphModeChange m;
    m.robot = c.robot;
    m.node = c.node;
    m.attach = c.attach;
    m.object = tpg.objects[c.object].name;
    m.pose = to_msg(c.pose);
    msg.changes.push_back(m);
  }
  for (const auto& k : tpg.skills) {
    armada::GraphSkill m;
    m.robot = k.robot;
    m.first = k.first;
    m.last = k.last;
    m.name = k.name;
    msg.skills.push_back(m);
  }
  const auto span = [&](int robot, int first, int last, int object) {
    armada::GraphSpan m;
    m.robot = robot;
    m.first = first;
    m.last = last;
    if (object >= 0) m.object = tpg.objects[object].name;
    return m;
  };
  for (const auto& t : tpg.touches) msg.touches.push_back(span(t.robot, t.first, t.last, t.object));
  for (const auto& l : tpg.lines) msg.lines.push_back(span(l.robot, l.first, l.last, -1));
  msg.gripper_link = tpg.gripper_link;
  msg.gripper_links = tpg.gripper_links;
  return msg;
}

armada::ModalTpg from_msg(const armada::ModalPlanGraph& msg, const armada::Scene& scene,
                          const std::string& source) {
  using Codes = armada::ErrorCodes;
  constexpr std::size_t kMaxItems = 100000;  // per list; refused before any work
  armada::ModalTpg out;
  out.graph = from_msg(msg.graph, scene, source);
  if (msg.objects.size() > armada::kMaxModalObjects)
    throw RequestError(Codes::INVALID_REQUEST, source, "graph.objects",
                       "more than " + std::to_string(armada::kMaxModalObjects) + " parts");
  if (msg.objects.size() > kMaxItems || msg.changes.size() > kMaxItems ||
      msg.skills.size() > kMaxItems || msg.touches.size() > kMaxItems ||
      msg.lines.size() > kMaxItems || msg.gripper_links.size() > 1000)
    throw RequestError(Codes::INVALID_REQUEST, source, "graph",
                       "more than 100000 objects, changes, skills, touches or lines");
  for (std::size_t k = 0; k < msg.objects.size(); ++k) {
    const armada::Obstacle o = to_obstacle(msg.objects[k], source);
    out.objects.push_back({o.name, o.shape, o.pose});
  }
  std::unordered_map<std::string, int> index_of;  // a part's first entry (names checked below)
  for (std::size_t k = 0; k < out.objects.size(); ++k)
    index_of.emplace(out.objects[k].name, static_cast<int>(k));
  const auto object_index = [&](const std::string& name, const std::string& field) {
    const auto it = index_of.find(name);
    if (it == index_of.end())
      throw RequestError(Codes::INVALID_REQUEST, source, field,
                         "'" + name.substr(0, 60) + "' is none of graph.objects");
    return it->second;
  };
  for (std::size_t k = 0; k < msg.changes.size(); ++k) {
    const auto& c = msg.changes[k];
    const std::string field = "graph.changes[" + std::to_string(k) + "]";
    out.changes.push_back({c.robot, c.node, static_cast<bool>(c.attach),
                           object_index(c.object, field + ".object"),
                           to_pose(c.pose, source, field + ".pose")});
  }
  for (const auto& s : msg.skills) out.skills.push_back({s.robot, s.first, s.last, s.name});
  for (std::size_t k = 0; k < msg.touches.size(); ++k) {
    const auto& t = msg.touches[k];
    const std::string field = "graph.touches[" + std::to_string(k) + "].object";
    out.touches.push_back({t.robot, t.first, t.last, object_index(t.object, field)});
  }
  for (const auto& l : msg.lines) out.lines.push_back({l.robot, l.first, l.last});
  out.gripper_link = msg.gripper_link;
  out.gripper_links = msg.gripper_links;
  armada::validate_modal_tpg(scene, out, source, "graph.");  // the core's Error: INVALID_REQUEST
  out.step_of = armada::steps_of_nodes(out);
  return out;
}

}  // namespace armada_ros
