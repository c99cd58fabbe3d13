#include "tpg_conversions.hpp"

#include "conversions.hpp"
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

}  // namespace armada_ros
