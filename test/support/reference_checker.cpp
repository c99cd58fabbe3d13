#include "support/reference_checker.hpp"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>

#include "armada/baseline/fcl_geometry.hpp"
#include "armada/collision/motion.hpp"
#include "armada/collision/simd_checker.hpp"
#include "armada/common/error.hpp"
#include "armada/simd/vector.hpp"

namespace armada::test {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Pose to_pose(const urdf::Pose& p) {
  Pose out = Pose::Identity();
  out.linear() =
      Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  out.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return out;
}

// The URDF's kinematic tree, parents before children, straight from urdfdom.
struct UrdfTree {
  enum class Kind { kFixed, kRevolute, kPrismatic };
  struct Node {
    std::string link;
    int parent = -1;
    Pose origin = Pose::Identity();  // parent link frame -> joint frame (URDF <origin>)
    Kind kind = Kind::kFixed;
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    int q = -1;                            // index in the robot configuration
    double multiplier = 1, offset = 0;     // value = multiplier q + offset (URDF <mimic>)
    std::vector<Eigen::Vector4d> spheres;  // centre in the link frame, radius
  };
  std::vector<Node> nodes;
  std::vector<int> model_to_node;  // RobotModel link index -> node
  std::size_t sphere_count = 0;
};

UrdfTree build_tree(const RobotModel& model) {
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDFFile(model.source);
  if (!urdf || !urdf->getRoot()) throw Error(model.source, "URDF", "reference: cannot parse");
  UrdfTree tree;
  std::vector<urdf::LinkConstSharedPtr> links{urdf->getRoot()};
  tree.nodes.emplace_back();
  for (std::size_t i = 0; i < links.size(); ++i) {
    const urdf::Link& link = *links[i];
    tree.nodes[i].link = link.name;
    for (const auto& c : link.collision_array) {
      if (!c || !c->geometry) continue;
      const auto* sphere = dynamic_cast<const urdf::Sphere*>(c->geometry.get());
      if (!sphere) throw Error(model.source, link.name, "reference: non-sphere collision");
      const Eigen::Vector3d centre = to_pose(c->origin).translation();
      tree.nodes[i].spheres.emplace_back(centre.x(), centre.y(), centre.z(), sphere->radius);
      ++tree.sphere_count;
    }
    for (const auto& child : link.child_links) {
      const urdf::Joint& joint = *child->parent_joint;
      UrdfTree::Node node;
      node.parent = static_cast<int>(i);
      node.origin = to_pose(joint.parent_to_joint_origin_transform);
      const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
      switch (joint.type) {
        case urdf::Joint::FIXED:
          node.kind = UrdfTree::Kind::kFixed;
          break;
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
          node.kind = UrdfTree::Kind::kRevolute;
          break;
        case urdf::Joint::PRISMATIC:
          node.kind = UrdfTree::Kind::kPrismatic;
          break;
        default:
          throw Error(model.source, joint.name, "reference: unsupported joint type");
      }
      if (node.kind != UrdfTree::Kind::kFixed) {
        node.axis = axis.normalized();
        // A mimic joint's value follows its master's (through chains of them).
        urdf::JointConstSharedPtr driver = child->parent_joint;
        for (int hops = 0; driver && driver->mimic && hops < 100; ++hops) {
          node.offset += node.multiplier * driver->mimic->offset;
          node.multiplier *= driver->mimic->multiplier;
          driver = urdf->getJoint(driver->mimic->joint_name);
        }
        for (int j = 0; driver && j < model.dof(); ++j)
          if (model.joints[j].name == driver->name) node.q = j;
        if (node.q < 0) throw Error(model.source, joint.name, "reference: joint not in the model");
      }
      tree.nodes.push_back(node);
      links.push_back(child);
    }
  }
  tree.model_to_node.assign(model.links.size(), -1);
  for (std::size_t l = 0; l < model.links.size(); ++l)
    for (std::size_t n = 0; n < tree.nodes.size(); ++n)
      if (tree.nodes[n].link == model.links[l].name) tree.model_to_node[l] = static_cast<int>(n);
  for (std::size_t l = 0; l < model.links.size(); ++l)
    if (tree.model_to_node[l] < 0)
      throw Error(model.source, model.links[l].name, "reference: link not in the URDF tree");
  return tree;
}

// World pose of every node of the tree.
void tree_fk(const UrdfTree& tree, const Pose& base, const double* q, std::vector<Pose>& poses) {
  poses.assign(tree.nodes.size(), base);
  for (std::size_t i = 1; i < tree.nodes.size(); ++i) {
    const auto& n = tree.nodes[i];
    Pose motion = Pose::Identity();
    const double v = n.q < 0 ? 0 : n.multiplier * q[n.q] + n.offset;
    if (n.kind == UrdfTree::Kind::kRevolute)
      motion.linear() = Eigen::AngleAxisd(v, n.axis).toRotationMatrix();
    else if (n.kind == UrdfTree::Kind::kPrismatic)
      motion.translation() = n.axis * v;
    poses[i] = poses[n.parent] * n.origin * motion;
  }
}
std::vector<Pose> tree_fk(const UrdfTree& tree, const Pose& base, const double* q) {
  std::vector<Pose> poses;
  tree_fk(tree, base, q, poses);
  return poses;
}

Eigen::Vector4d transform(const Pose& pose, const Eigen::Vector4d& s) {
  const Eigen::Vector3d c = pose * s.head<3>();
  return {c.x(), c.y(), c.z(), s.w()};
}

struct WorldShape {
  int index = 0;  // obstacle index (obstacles only)
  ShapeType type = ShapeType::kSphere;
  Pose to_local = Pose::Identity();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  double radius = 0, half_length = 0;
  Shape shape;  // as the scene gives it, for FCL's distance
};

WorldShape world_shape(const Shape& shape, const Pose& pose) {
  WorldShape w;
  w.type = shape.type;
  w.to_local = pose.inverse();
  w.half = shape.size / 2;
  w.radius = shape.radius;
  w.half_length = shape.length / 2;
  w.shape = shape;
  return w;
}

// Exact signed distance from a world point to the shape (negative inside).
double point_distance(const WorldShape& o, const Eigen::Vector3d& p) {
  const Eigen::Vector3d l = o.to_local * p;
  switch (o.type) {
    case ShapeType::kSphere:
      return l.norm() - o.radius;
    case ShapeType::kBox: {
      const Eigen::Vector3d d = l.cwiseAbs() - o.half;
      return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
    }
    case ShapeType::kCylinder: {
      const double dr = std::hypot(l.x(), l.y()) - o.radius;
      const double dz = std::abs(l.z()) - o.half_length;
      return std::hypot(std::max(dr, 0.0), std::max(dz, 0.0)) + std::min(std::max(dr, dz), 0.0);
    }
    case ShapeType::kCapsule: {
      const double t = std::clamp(l.z(), -o.half_length, o.half_length);
      return (l - Eigen::Vector3d(0, 0, t)).norm() - o.radius;
    }
  }
  return kInf;
}

// Half the width of the shape's extent along unit n (world frame).
double support_radius(const WorldShape& w, const Eigen::Vector3d& n) {
  const Eigen::Vector3d l = w.to_local.linear() * n;
  switch (w.type) {
    case ShapeType::kSphere:
      return w.radius;
    case ShapeType::kBox:
      return w.half.dot(l.cwiseAbs());
    case ShapeType::kCylinder:
      return w.half_length * std::abs(l.z()) + w.radius * std::hypot(l.x(), l.y());
    case ShapeType::kCapsule:
      return w.half_length * std::abs(l.z()) + w.radius;
  }
  return 0;
}
// The largest gap between the shapes along any direction, |n.(cB - cA)| - rhoA(n) - rhoB(n):
// their distance when apart, minus the penetration depth when they overlap. Found by trying the
// directions contacts favour and refining the best; any direction gives a lower bound.
double deepest_gap(const WorldShape& a, const WorldShape& b) {
  const Eigen::Vector3d d = b.to_local.inverse().translation() - a.to_local.inverse().translation();
  auto gap = [&](Eigen::Vector3d n) {
    n.normalize();
    return std::abs(n.dot(d)) - support_radius(a, n) - support_radius(b, n);
  };
  Eigen::Vector3d best = Eigen::Vector3d::UnitZ();
  double best_gap = gap(best);
  auto consider = [&](const Eigen::Vector3d& n) {
    if (n.norm() < 1e-12) return;
    const double g = gap(n);
    if (g > best_gap) best_gap = g, best = n.normalized();
  };
  // The shapes' axes and their cross products (face normals, edge-edge and side-side
  // contacts), then a scan of the half sphere (the gap is even in n).
  const Eigen::Matrix3d ra = a.to_local.linear().transpose(), rb = b.to_local.linear().transpose();
  for (int i = 0; i < 3; ++i) {
    consider(ra.col(i));
    consider(rb.col(i));
    for (int j = 0; j < 3; ++j) consider(ra.col(i).cross(rb.col(j)));
  }
  constexpr int kDirections = 4000;
  for (int i = 0; i < kDirections; ++i) {
    const double z = 1 - (i + 0.5) / kDirections, r = std::sqrt(1 - z * z), phi = 2.39996323 * i;
    consider(Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), z));
  }
  // Contacts on an edge (box edge, cylinder side) have their best direction perpendicular to
  // it, on a ridge of the gap where local steps stall: search each such circle of directions
  // on its own, a scan and a golden-section refinement around the best sample.
  for (const Eigen::Matrix3d* axes : {&ra, &rb})
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d u = axes->col(i);
      const Eigen::Vector3d p = u.unitOrthogonal(), q = u.cross(p);
      auto at = [&](double phi) { return Eigen::Vector3d(std::cos(phi) * p + std::sin(phi) * q); };
      constexpr int kSteps = 720;
      const double step = 3.14159265358979 / kSteps;
      double best_phi = 0, best_here = -kInf;
      for (int k = 0; k < kSteps; ++k) {
        const double g = gap(at(k * step));
        if (g > best_here) best_here = g, best_phi = k * step;
      }
      double lo = best_phi - step, hi = best_phi + step;
      for (int it = 0; it < 60; ++it) {
        const double m1 = hi - 0.618034 * (hi - lo), m2 = lo + 0.618034 * (hi - lo);
        if (gap(at(m1)) > gap(at(m2)))
          hi = m2;
        else
          lo = m1;
      }
      consider(at(0.5 * (lo + hi)));
    }
  // Random local search with a shrinking step for the rest (vertex and rim contacts).
  std::mt19937_64 rng(1);
  std::normal_distribution<double> normal(0, 1);
  for (double step = 0.05; step > 1e-10; step *= 0.5)
    for (int miss = 0; miss < 40;) {
      const Eigen::Vector3d n =
          best + step * Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
      const double before = best_gap;
      consider(n);
      miss = best_gap > before ? 0 : miss + 1;
    }
  return best_gap;
}

// Signed distance between two exact shapes (negative: penetration depth), where no closed form
// is at hand. Apart: FCL's GJK distance in double. Overlapping (FCL's collide): deepest_gap,
// clamped to contact. FCL's own signed distance runs EPA, which asserts on some of these pairs.
// Both are independent of the SIMD kernel's separating-axis search, which this is the
// yardstick for.
double shape_distance(const WorldShape& a, const WorldShape& b) {
  const fcl::CollisionObjectd oa(fcl_geometry(a.shape),
                                 fcl::Transform3d(a.to_local.inverse().matrix()));
  const fcl::CollisionObjectd ob(fcl_geometry(b.shape),
                                 fcl::Transform3d(b.to_local.inverse().matrix()));
  fcl::CollisionRequestd collision;
  fcl::CollisionResultd touching;
  if (fcl::collide(&oa, &ob, collision, touching) > 0) return std::min(deepest_gap(a, b), 0.0);
  fcl::DistanceRequestd request;
  request.distance_tolerance = 1e-9;
  fcl::DistanceResultd result;
  fcl::distance(&oa, &ob, request, result);
  // Near touching, GJK's distance sometimes answers "overlapping" (-1) where its collide did
  // not; the direction search settles those.
  return result.min_distance >= 0 ? result.min_distance : deepest_gap(a, b);
}

// A set of spheres in the world with a bounding sphere, for exact culling. Attachments also
// carry their exact shape (the spheres are its cover, which contains it).
struct Body {
  int robot = 0;
  int link = -1;        // RobotModel link index, or -1
  int attachment = -1;  // scene attachment index, or -1
  std::vector<Eigen::Vector4d> spheres;
  WorldShape exact;  // attachments only
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0;
  double margin = 0;  // inflation (ReferenceChecker::inflate)
  void bound() {
    centre.setZero();
    for (const auto& s : spheres) centre += s.head<3>();
    centre /= static_cast<double>(spheres.size());
    radius = 0;
    for (const auto& s : spheres) radius = std::max(radius, (s.head<3>() - centre).norm() + s.w());
  }
};

struct RobotState {
  bool ready = false;
  std::vector<Body> links;        // links carrying spheres
  std::vector<Body> attachments;  // attachments of this robot
};

enum class Mode { kClearance, kFirst, kAll };

}  // namespace

struct ReferenceChecker::Impl {
  ReferenceChecker& self;
  std::map<const RobotModel*, UrdfTree> trees;
  // Attachment covers, refreshed when the attachments change.
  std::uint64_t cover_version = ~std::uint64_t{0};
  std::vector<SimdChecker::Cover> covers;
  // Filter tables and world obstacles (refresh()), and reused buffers.
  bool tables_ready = false;
  SceneVersions seen;
  std::vector<WorldShape> obs;
  std::vector<char> robot_on;                  // [a * n + b]
  std::vector<std::vector<char>> link_on;      // [a * n + b], a <= b: [la * links(b) + lb]
  std::vector<std::vector<char>> obstacle_on;  // [robot][obstacle]
  std::vector<std::vector<char>> may_touch;    // [attachment][link]
  std::vector<RobotState> states;
  std::vector<Pose> nodes;
  const BodyMargins* margins = nullptr;  // inflate()
  BodyMargins margins_copy;

  explicit Impl(ReferenceChecker& s) : self(s) {
    for (const auto& r : s.scene().robots())
      if (!trees.count(r.model.get())) {
        UrdfTree t = build_tree(*r.model);
        if (t.sphere_count != r.model->sphere_count())
          throw Error(r.model->source, "spheres", "reference: sphere count differs from model");
        trees.emplace(r.model.get(), std::move(t));
      }
  }

  const Scene& scene() const { return self.scene(); }

  void refresh_covers() {
    const Scene& sc = scene();
    if (cover_version == sc.versions().attachments && covers.size() == sc.attachments().size())
      return;
    covers.clear();
    for (const auto& a : sc.attachments()) covers.push_back(SimdChecker::cover_shape(a.shape));
    cover_version = sc.versions().attachments;
  }

  std::vector<Pose> link_poses(int robot, const double* q) const {
    const auto& r = scene().robots()[robot];
    const UrdfTree& tree = trees.at(r.model.get());
    const auto nodes = tree_fk(tree, r.base, q);
    std::vector<Pose> out;
    for (int n : tree.model_to_node) out.push_back(nodes[n]);
    return out;
  }

  // Fills st for robot `robot` at configuration q, reusing its buffers.
  void robot_state(int robot, const double* q, RobotState& st) {
    const Scene& sc = scene();
    const auto& r = sc.robots()[robot];
    const UrdfTree& tree = trees.at(r.model.get());
    tree_fk(tree, r.base, q, nodes);
    st.ready = true;
    std::size_t n = 0;
    for (std::size_t l = 0; l < r.model->links.size(); ++l) {
      const auto& node = tree.nodes[tree.model_to_node[l]];
      if (node.spheres.empty()) continue;
      if (st.links.size() <= n) st.links.emplace_back();
      Body& b = st.links[n++];
      b.robot = robot;
      b.link = static_cast<int>(l);
      b.margin = margins ? margins->link[robot][l] : 0.0;
      b.spheres.clear();
      for (const auto& s : node.spheres)
        b.spheres.push_back(transform(nodes[tree.model_to_node[l]], s));
      b.bound();
    }
    st.links.resize(n);
    n = 0;
    for (std::size_t i = 0; i < sc.attachments().size(); ++i) {
      const auto& a = sc.attachments()[i];
      if (a.robot != robot || covers[i].spheres.empty()) continue;
      const int l = r.model->link_index(a.link);
      const Pose pose = nodes[tree.model_to_node[l]] * a.pose;
      if (st.attachments.size() <= n) st.attachments.emplace_back();
      Body& b = st.attachments[n++];
      b.robot = robot;
      b.attachment = static_cast<int>(i);
      b.margin = margins ? margins->attachment[i] : 0.0;
      b.spheres.clear();
      for (const auto& s : covers[i].spheres) b.spheres.push_back(transform(pose, s));
      b.exact = world_shape(a.shape, pose);
      b.bound();
    }
    st.attachments.resize(n);
  }

  // The Scene's filters as tables, rebuilt when the scene's versions move.
  void refresh() {
    refresh_covers();
    const Scene& sc = scene();
    const SceneVersions& v = sc.versions();
    if (tables_ready && v.filters == seen.filters && v.obstacles == seen.obstacles &&
        v.attachments == seen.attachments)
      return;
    const int n = sc.robot_count();
    obs.clear();
    for (std::size_t i = 0; i < sc.obstacles().size(); ++i) {
      obs.push_back(world_shape(sc.obstacles()[i].shape, sc.obstacles()[i].pose));
      obs.back().index = static_cast<int>(i);
    }
    robot_on.assign(n * n, 0);
    link_on.assign(n * n, {});
    obstacle_on.assign(n, {});
    for (int a = 0; a < n; ++a) {
      const int la = static_cast<int>(sc.robots()[a].model->links.size());
      for (std::size_t o = 0; o < sc.obstacles().size(); ++o)
        obstacle_on[a].push_back(sc.robot_obstacle_enabled(a, static_cast<int>(o)));
      for (int b = a; b < n; ++b) {
        const int lb = static_cast<int>(sc.robots()[b].model->links.size());
        robot_on[a * n + b] = robot_on[b * n + a] = sc.robot_pair_enabled(a, b);
        auto& t = link_on[a * n + b];
        t.assign(la * lb, 0);
        for (int i = 0; i < la; ++i)
          for (int j = 0; j < lb; ++j)
            if (a != b || i != j) t[i * lb + j] = sc.link_pair_enabled(a, i, b, j);
      }
    }
    may_touch.assign(sc.attachments().size(), {});
    for (std::size_t i = 0; i < sc.attachments().size(); ++i) {
      const auto& model = *sc.robots()[sc.attachments()[i].robot].model;
      for (std::size_t l = 0; l < model.links.size(); ++l)
        may_touch[i].push_back(sc.attachment_may_touch(static_cast<int>(i), static_cast<int>(l)));
    }
    seen = v;
    tables_ready = true;
  }
  bool link_enabled(int ra, int la, int rb, int lb) const {
    const int n = scene().robot_count();
    const int nb = static_cast<int>(scene().robots()[rb].model->links.size());
    return link_on[ra * n + rb][la * nb + lb];
  }

  std::string name(const Body& b) const {
    const Scene& sc = scene();
    if (b.attachment >= 0) return "attachment:" + sc.attachments()[b.attachment].name;
    const auto& r = sc.robots()[b.robot];
    return r.name + "/" + r.model->links[b.link].name;
  }

  // One evaluation: the minimum signed distance over the requested pairs, or (kFirst) stop at
  // the first contact, or (kAll) every pair within `margin`. Pairs whose bounding spheres are
  // farther than the cut are skipped: that is exact, since no sphere pair inside can come
  // closer.
  struct Run {
    Impl& impl;
    Mode mode;
    std::vector<ContactDistance>* out;
    double margin = 0;
    double min = kInf;
    bool stopped = false;

    double cut() const {
      return mode == Mode::kClearance ? min : mode == Mode::kAll ? margin : 0.0;
    }

    // b == nullptr: body a against obstacle `obstacle`.
    void record(double d, ContactKind kind, const Body& a, const Body* b, int obstacle) {
      min = std::min(min, d);
      if (d > cut()) return;
      if (out)
        out->push_back(
            {{kind, impl.name(a), b ? impl.name(*b) : impl.scene().obstacles()[obstacle].name}, d});
      if (mode == Mode::kFirst) stopped = true;
    }

    // Two bodies. Link spheres meet an attachment's exact shape; two attachments meet shape to
    // shape.
    // Distances are measured between the bodies as they are and then reduced by their margins
    // (and the scene's padding, except between a robot's own bodies), so the cuts on the way
    // grow by the margins.
    void body_body(const Body& a, const Body& b, ContactKind kind) {
      if (stopped) return;
      const double pad = kind == ContactKind::kSelf ? 0.0 : 2 * impl.scene().padding();
      const double m = a.margin + b.margin + pad, cut_m = cut() + m;
      if ((a.centre - b.centre).norm() - a.radius - b.radius > cut_m) return;
      double d = kInf;
      if (a.attachment >= 0 && b.attachment >= 0) {
        // As against obstacles: the covers first, the exact shapes only within the cut.
        for (const auto& s : a.spheres)
          for (const auto& t : b.spheres)
            d = std::min(d, (s.head<3>() - t.head<3>()).norm() - s.w() - t.w());
        if (d <= cut_m) d = shape_distance(a.exact, b.exact);
      } else if (b.attachment >= 0) {
        for (const auto& s : a.spheres)
          d = std::min(d, point_distance(b.exact, s.head<3>()) - s.w());
      } else if (a.attachment >= 0) {
        for (const auto& s : b.spheres)
          d = std::min(d, point_distance(a.exact, s.head<3>()) - s.w());
      } else {
        for (const auto& s : a.spheres)
          for (const auto& t : b.spheres)
            d = std::min(d, (s.head<3>() - t.head<3>()).norm() - s.w() - t.w());
      }
      record(d - m, kind, a, &b, -1);
    }

    // Link spheres, or an attachment's exact shape, against an obstacle's exact shape.
    void body_obstacle(const Body& a, const WorldShape& o) {
      if (stopped) return;
      const double m = a.margin + impl.scene().padding(), cut_m = cut() + m;
      if (point_distance(o, a.centre) - a.radius > cut_m) return;
      double d = kInf;
      for (const auto& s : a.spheres) d = std::min(d, point_distance(o, s.head<3>()) - s.w());
      // An attachment's cover contains its shape, so the shape is no closer than the cover:
      // only a cover within the cut needs the exact distance.
      if (a.attachment >= 0 && d <= cut_m) d = shape_distance(a.exact, o);
      record(d - m, ContactKind::kEnvironment, a, nullptr, o.index);
    }

    void self_and_env(const RobotState& st, int robot) {
      for (std::size_t i = 0; i < st.links.size(); ++i)
        for (std::size_t j = i + 1; j < st.links.size(); ++j)
          if (impl.link_enabled(robot, st.links[i].link, robot, st.links[j].link))
            body_body(st.links[i], st.links[j], ContactKind::kSelf);
      for (const auto& a : st.attachments) {
        for (const auto& l : st.links)
          if (!impl.may_touch[a.attachment][l.link]) body_body(a, l, ContactKind::kSelf);
      }
      for (std::size_t i = 0; i < st.attachments.size(); ++i)
        for (std::size_t j = i + 1; j < st.attachments.size(); ++j)
          body_body(st.attachments[i], st.attachments[j], ContactKind::kSelf);
      for (const auto& o : impl.obs) {
        if (!impl.obstacle_on[robot][o.index]) continue;
        for (const auto& l : st.links) body_obstacle(l, o);
        for (const auto& a : st.attachments) body_obstacle(a, o);
      }
    }

    void robot_robot(const RobotState& sa, int a, const RobotState& sb, int b) {
      if (a > b) return robot_robot(sb, b, sa, a);
      if (!impl.robot_on[a * impl.scene().robot_count() + b]) return;
      for (const auto& la : sa.links)
        for (const auto& lb : sb.links)
          if (impl.link_enabled(a, la.link, b, lb.link)) body_body(la, lb, ContactKind::kRobot);
      for (const auto& at : sa.attachments) {
        for (const auto& lb : sb.links) body_body(at, lb, ContactKind::kRobot);
        for (const auto& bt : sb.attachments) body_body(at, bt, ContactKind::kRobot);
      }
      for (const auto& bt : sb.attachments)
        for (const auto& la : sa.links) body_body(la, bt, ContactKind::kRobot);
    }
  };

  // robot_q[r]: robot r's configuration (nullptr when not needed).
  double evaluate(const std::vector<const double*>& robot_q, const std::vector<int>& self_env,
                  const std::vector<RobotPair>& pairs, Mode mode, std::vector<ContactDistance>* out,
                  double margin = 0) {
    refresh();
    Run run{*this, mode, out, margin};
    states.resize(scene().robots().size());
    for (auto& st : states) st.ready = false;
    auto state = [&](int r) -> const RobotState& {
      if (!states[r].ready) {
        if (!robot_q[r]) throw Error("reference", "robot", "configuration not given");
        robot_state(r, robot_q[r], states[r]);
      }
      return states[r];
    };
    for (int r : self_env) run.self_and_env(state(r), r);
    for (const auto& p : pairs) {
      if (p.a == p.b) continue;
      run.robot_robot(state(p.a), p.a, state(p.b), p.b);
    }
    return run.min;
  }

  std::vector<const double*> split(const double* q) const {
    std::vector<const double*> out;
    for (const auto& r : scene().robots()) out.push_back(q + r.offset);
    return out;
  }
  std::vector<int> all_robots() const {
    std::vector<int> out;
    for (int r = 0; r < scene().robot_count(); ++r) out.push_back(r);
    return out;
  }
  std::vector<RobotPair> all_pairs() const {
    std::vector<RobotPair> out;
    for (int a = 0; a < scene().robot_count(); ++a)
      for (int b = a + 1; b < scene().robot_count(); ++b) out.push_back({a, b});
    return out;
  }

  double full(const double* q, Mode mode, std::vector<ContactDistance>* out, double margin = 0) {
    return evaluate(split(q), all_robots(), all_pairs(), mode, out, margin);
  }
  double robot_alone(int robot, const double* q, Mode mode) {
    std::vector<const double*> rq(scene().robots().size(), nullptr);
    rq[robot] = q;
    return evaluate(rq, {robot}, {}, mode, nullptr);
  }
};

ReferenceChecker::ReferenceChecker(Scene scene)
    : CollisionChecker(std::move(scene)), impl_(std::make_unique<Impl>(*this)) {}
ReferenceChecker::~ReferenceChecker() = default;

bool ReferenceChecker::valid(const double* q) {
  return impl_->full(q, Mode::kFirst, nullptr) > 0;
}

bool ReferenceChecker::valid_batch(const double* qs, std::size_t count) {
  for (std::size_t c = 0; c < count; ++c)
    if (!valid(qs + c * scene().dof())) return false;
  return true;
}

std::vector<std::vector<double>> ReferenceChecker::motion_states(const double* a,
                                                                 const double* b) const {
  const int n = motion_state_count(scene(), a, b, resolution());
  std::vector<std::vector<double>> out;
  for (int s : rake_order(n, simd::kLanes)) {
    std::vector<double> q(scene().dof());
    const double t = static_cast<double>(s) / n;
    for (int j = 0; j < scene().dof(); ++j) q[j] = a[j] + (b[j] - a[j]) * t;
    out.push_back(std::move(q));
  }
  return out;
}

void ReferenceChecker::inflate(const BodyMargins* margins) {
  if (margins) impl_->margins_copy = *margins;
  impl_->margins = margins ? &impl_->margins_copy : nullptr;
}

int ReferenceChecker::sweep_rake_lanes() const {
  return simd::kLanes;
}

bool ReferenceChecker::discrete_motion_valid(const double* a, const double* b) {
  for (const auto& q : motion_states(a, b))
    if (!valid(q.data())) return false;
  return true;
}

bool ReferenceChecker::robot_valid(int robot, const double* q) {
  return impl_->robot_alone(robot, q, Mode::kFirst) > 0;
}

bool ReferenceChecker::robot_valid_batch(int robot, const double* qs, std::size_t count) {
  const int dof = scene().robots()[robot].model->dof();
  for (std::size_t c = 0; c < count; ++c)
    if (!robot_valid(robot, qs + c * dof)) return false;
  return true;
}

bool ReferenceChecker::discrete_robot_motion_valid(int robot, const double* a, const double* b) {
  const auto& model = *scene().robots()[robot].model;
  const int n = robot_motion_state_count(model, a, b, resolution());
  std::vector<double> q(model.dof());
  for (int s : rake_order(n, simd::kLanes)) {
    const double t = static_cast<double>(s) / n;
    for (int j = 0; j < model.dof(); ++j) q[j] = a[j] + (b[j] - a[j]) * t;
    if (!robot_valid(robot, q.data())) return false;
  }
  return true;
}

std::vector<char> ReferenceChecker::colliding_pairs(const double* qs, std::size_t count,
                                                    const std::vector<RobotPair>& pairs) {
  std::vector<char> out(count * pairs.size(), 0);
  for (std::size_t c = 0; c < count; ++c) {
    const auto rq = impl_->split(qs + c * scene().dof());
    for (std::size_t p = 0; p < pairs.size(); ++p)
      out[c * pairs.size() + p] = impl_->evaluate(rq, {}, {pairs[p]}, Mode::kFirst, nullptr) <= 0;
  }
  return out;
}

bool ReferenceChecker::robot_valid_against(int robot, const double* qs, std::size_t count,
                                           const double* others, bool with_self_and_env) {
  const int dof = scene().robots()[robot].model->dof();
  auto rq = impl_->split(others);
  std::vector<RobotPair> pairs;
  for (int r = 0; r < scene().robot_count(); ++r)
    if (r != robot) pairs.push_back({robot, r});
  std::vector<int> self_env;
  if (with_self_and_env) self_env.push_back(robot);
  for (std::size_t c = 0; c < count; ++c) {
    rq[robot] = qs + c * dof;
    if (impl_->evaluate(rq, self_env, pairs, Mode::kFirst, nullptr) <= 0) return false;
  }
  return true;
}

bool ReferenceChecker::groups_collide(int a, const double* qa, std::size_t na, int b,
                                      const double* qb, std::size_t nb) {
  const int n = scene().robot_count();
  if (a == b || a < 0 || b < 0 || a >= n || b >= n || !scene().robot_pair_enabled(a, b))
    return false;
  const int da = scene().robots()[a].model->dof(), db = scene().robots()[b].model->dof();
  std::vector<const double*> rq(n, nullptr);
  for (std::size_t x = 0; x < na; ++x)
    for (std::size_t y = 0; y < nb; ++y) {
      rq[a] = qa + x * da;
      rq[b] = qb + y * db;
      if (impl_->evaluate(rq, {}, {{a, b}}, Mode::kFirst, nullptr) <= 0) return true;
    }
  return false;
}

std::vector<Contact> ReferenceChecker::contacts(const double* q, bool all) {
  std::vector<ContactDistance> found;
  impl_->full(q, all ? Mode::kAll : Mode::kFirst, &found);
  std::vector<Contact> out;
  for (const auto& c : found) out.push_back(c.contact);
  return out;
}

std::vector<ReferenceChecker::ContactDistance> ReferenceChecker::near_contacts(const double* q,
                                                                               double margin) {
  std::vector<ContactDistance> out;
  impl_->full(q, Mode::kAll, &out, margin);
  return out;
}

double ReferenceChecker::signed_clearance(const double* q) {
  return impl_->full(q, Mode::kClearance, nullptr);
}

double ReferenceChecker::query_clearance(const double* q, const std::vector<int>& self_env,
                                         const std::vector<RobotPair>& pairs) {
  return impl_->evaluate(impl_->split(q), self_env, pairs, Mode::kClearance, nullptr);
}

double ReferenceChecker::robot_signed_clearance(int robot, const double* q) {
  return impl_->robot_alone(robot, q, Mode::kClearance);
}

std::vector<Eigen::Vector4d> ReferenceChecker::robot_spheres(int robot, const double* q) {
  const auto& r = scene().robots()[robot];
  const UrdfTree& tree = impl_->trees.at(r.model.get());
  const auto nodes = tree_fk(tree, r.base, q);
  std::vector<Eigen::Vector4d> out;
  for (int n : tree.model_to_node)
    for (const auto& s : tree.nodes[n].spheres) out.push_back(transform(nodes[n], s));
  return out;
}

std::vector<Pose> ReferenceChecker::link_poses(int robot, const double* q) {
  return impl_->link_poses(robot, q);
}

}  // namespace armada::test
