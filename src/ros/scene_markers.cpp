#include "scene_markers.hpp"

#include "scene_conversions.hpp"

namespace armada_ros {

std_msgs::ColorRGBA rgba(float r, float g, float b, float a) {
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

std_msgs::ColorRGBA robot_color(int robot) {
  static const float palette[][3] = {
      {0.95f, 0.55f, 0.15f}, {0.2f, 0.55f, 0.95f}, {0.6f, 0.3f, 0.85f}, {0.9f, 0.25f, 0.35f}};
  const auto& c = palette[robot % 4];
  return rgba(c[0], c[1], c[2], 0.9f);
}

namespace {

using visualization_msgs::Marker;

Marker base_marker(const std::string& ns, int id) {
  Marker m;
  m.header.frame_id = "world";
  m.ns = ns;
  m.id = id;
  m.action = Marker::ADD;
  m.pose.orientation.w = 1;
  m.frame_locked = false;
  return m;
}

}  // namespace

// A shape at a world pose; capsules are a cylinder and two spheres.
void add_shape(visualization_msgs::MarkerArray& out, const std::string& ns, int& id,
               const armada::Shape& shape, const armada::Pose& pose,
               const std_msgs::ColorRGBA& color) {
  Marker m = base_marker(ns, id++);
  m.pose = to_msg(pose);
  m.color = color;
  switch (shape.type) {
    case armada::ShapeType::kBox:
      m.type = Marker::CUBE;
      m.scale.x = shape.size.x();
      m.scale.y = shape.size.y();
      m.scale.z = shape.size.z();
      break;
    case armada::ShapeType::kSphere:
      m.type = Marker::SPHERE;
      m.scale.x = m.scale.y = m.scale.z = 2 * shape.radius;
      break;
    case armada::ShapeType::kCylinder:
    case armada::ShapeType::kCapsule:
      m.type = Marker::CYLINDER;
      m.scale.x = m.scale.y = 2 * shape.radius;
      m.scale.z = shape.length;
      break;
  }
  out.markers.push_back(m);
  if (shape.type != armada::ShapeType::kCapsule) return;
  for (double end : {-0.5, 0.5}) {
    Marker cap = base_marker(ns, id++);
    cap.type = Marker::SPHERE;
    cap.color = color;
    cap.scale.x = cap.scale.y = cap.scale.z = 2 * shape.radius;
    cap.pose = to_msg(pose * Eigen::Translation3d(0, 0, end * shape.length));
    out.markers.push_back(cap);
  }
}

visualization_msgs::MarkerArray state_markers(const armada::Scene& scene,
                                              const std::vector<double>& q,
                                              const std::string& ns_prefix) {
  visualization_msgs::MarkerArray out;
  int id = 0;
  std::vector<std::vector<armada::Pose>> frames;  // per robot, FK frames in the world
  for (int r = 0; r < scene.robot_count(); ++r) {
    const auto& robot = scene.robots()[r];
    std::vector<armada::Pose> f = robot.model->frame_poses(q.data() + robot.offset);
    for (auto& p : f) p = robot.base * p;
    for (const auto& link : robot.model->links)
      for (const auto& s : link.spheres) {
        Marker m = base_marker(ns_prefix + "robots", id++);
        m.type = Marker::SPHERE;
        m.color = robot_color(r);
        m.scale.x = m.scale.y = m.scale.z = 2 * s.radius;
        const Eigen::Vector3d c = f[link.frame] * s.center;
        m.pose.position.x = c.x();
        m.pose.position.y = c.y();
        m.pose.position.z = c.z();
        out.markers.push_back(m);
      }
    frames.push_back(std::move(f));
  }
  id = 0;
  for (const auto& a : scene.attachments()) {
    const auto& model = *scene.robots()[a.robot].model;
    const auto& link = model.links[model.link_index(a.link)];
    add_shape(out, ns_prefix + "attachments", id, a.shape,
              frames[a.robot][link.frame] * link.frame_to_link * a.pose,
              rgba(0.2f, 0.8f, 0.3f, 0.9f));
  }
  return out;
}

visualization_msgs::MarkerArray scene_markers(const armada::Scene& scene,
                                              const std::vector<double>& q) {
  visualization_msgs::MarkerArray out;
  Marker clear = base_marker("", 0);
  clear.action = Marker::DELETEALL;
  out.markers.push_back(clear);
  int id = 0;
  for (const auto& o : scene.obstacles())
    add_shape(out, "obstacles", id, o.shape, o.pose, rgba(0.55f, 0.6f, 0.68f, 0.8f));
  const auto robots = state_markers(scene, q, "");
  out.markers.insert(out.markers.end(), robots.markers.begin(), robots.markers.end());
  return out;
}

}  // namespace armada_ros
