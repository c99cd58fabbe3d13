#include "simd_compile.hpp"

#include <algorithm>
#include <cmath>

#include "armada/collision/simd_checker.hpp"
#include "attachment_shapes.hpp"
#include "obstacle_order.hpp"

namespace armada::collision {
void to_rows(const Pose& p, float* m) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m[r * 4 + c] = static_cast<float>(p.linear()(r, c));
    m[r * 4 + 3] = static_cast<float>(p.translation()[r]);
  }
}

namespace {

// Adds a part from sphere centres given in its FK frame; computes the enclosing sphere.
void add_part(CompiledRobot& cr, Part part, const std::vector<Eigen::Vector4d>& spheres) {
  part.first = static_cast<int>(cr.sx.size());
  part.count = static_cast<int>(spheres.size());
  Eigen::Vector3d lo = spheres[0].head<3>(), hi = lo;
  for (const auto& s : spheres) {
    lo = lo.cwiseMin(s.head<3>());
    hi = hi.cwiseMax(s.head<3>());
  }
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  double radius = 0;
  for (const auto& s : spheres) {
    radius = std::max(radius, (s.head<3>() - centre).norm() + s[3]);
    cr.sx.push_back(static_cast<float>(s[0]));
    cr.sy.push_back(static_cast<float>(s[1]));
    cr.sz.push_back(static_cast<float>(s[2]));
    cr.sr.push_back(static_cast<float>(s[3]));
  }
  // Float rounding of the centres must not let a sphere poke out of its bound.
  radius = radius * (1 + 1e-6) + 1e-6;
  part.bound[0] = static_cast<float>(centre.x());
  part.bound[1] = static_cast<float>(centre.y());
  part.bound[2] = static_cast<float>(centre.z());
  part.bound[3] = static_cast<float>(radius);
  cr.parts.push_back(std::move(part));
}

// Bounding box in the base frame of a shape posed at p, widened a little for float rounding.
Aabb obstacle_aabb(const Shape& shape, const Pose& p) {
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  const Eigen::Matrix3d& r = p.linear();
  switch (shape.type) {
    case ShapeType::kSphere:
      half.setConstant(shape.radius);
      break;
    case ShapeType::kBox:
      half = r.cwiseAbs() * (0.5 * shape.size);
      break;
    case ShapeType::kCylinder:
    case ShapeType::kCapsule:
      for (int i = 0; i < 3; ++i) {
        const double a = r(i, 2);
        const double disc = shape.type == ShapeType::kCylinder
                                ? shape.radius * std::sqrt(std::max(0.0, 1 - a * a))
                                : shape.radius;
        half[i] = std::abs(a) * 0.5 * shape.length + disc;
      }
      break;
  }
  half.array() += 1e-5;
  Aabb box;
  for (int i = 0; i < 3; ++i) {
    box.lo[i] = static_cast<float>(p.translation()[i] - half[i]);
    box.hi[i] = static_cast<float>(p.translation()[i] + half[i]);
  }
  return box;
}

// Base-fixed parts against one obstacle, once, with the kernels' own tests: sphere by sphere,
// or shape to shape for attachments (`solid`: the obstacle's convex form).
template <class Obstacle, class Test>
void add_static_hits(const CompiledRobot& cr, const Obstacle& o, int id, ObstacleCache& cache,
                     Test test, const ConvexLanes& solid) {
  for (size_t p = 0; p < cr.parts.size(); ++p) {
    const Part& part = cr.parts[p];
    if (part.frame != 0) continue;
    if (part.exact >= 0) {
      // Frame 0 is the base frame itself, so the shape's pose in it is its FK-frame pose.
      const ExactShape& e = cr.exact[part.exact];
      if (convex_overlap(convex_of(e, e.m), solid, kConvexSlack, 1))
        cache.static_hits.emplace_back(static_cast<int>(p), id);
      continue;
    }
    for (int s = part.first; s < part.first + part.count; ++s) {
      const SphereBatch sphere{Vf(cr.sx[s]), Vf(cr.sy[s]), Vf(cr.sz[s]), Vf(cr.sr[s] + cr.padding)};
      if (any(test(sphere, o))) {
        cache.static_hits.emplace_back(static_cast<int>(p), id);
        break;
      }
    }
  }
}

}  // namespace

CompiledRobot compile_robot(const Scene& scene, int r) {
  const SceneRobot& robot = scene.robots()[r];
  const RobotModel& model = *robot.model;
  CompiledRobot cr;
  cr.dof = model.dof();
  cr.offset = robot.offset;
  to_rows(robot.base, cr.base);
  for (const auto& st : model.steps) {
    FkStepF f;
    f.parent = st.parent_frame;
    f.joint = st.joint;
    f.prismatic = st.type == JointType::kPrismatic;
    f.mimic = st.mimic;
    f.multiplier = static_cast<float>(st.multiplier);
    f.offset = static_cast<float>(st.offset);
    f.multiplier_lanes = Vf(f.multiplier);
    f.offset_lanes = Vf(f.offset);
    to_rows(st.fixed, f.m);
    for (int i = 0; i < 12; ++i) f.lanes[i] = Vf(f.m[i]);
    cr.steps.push_back(f);
  }
  for (size_t l = 0; l < model.links.size(); ++l) {
    const LinkInfo& link = model.links[l];
    if (link.spheres.empty()) continue;
    std::vector<Eigen::Vector4d> spheres;
    for (const auto& s : link.spheres)
      spheres.emplace_back(s.center.x(), s.center.y(), s.center.z(), s.radius);
    Part p;
    p.name = robot.name + "/" + link.name;
    p.frame = link.frame;
    p.link = static_cast<int>(l);
    add_part(cr, std::move(p), spheres);
  }
  const int link_parts = static_cast<int>(cr.parts.size());
  for (size_t a = 0; a < scene.attachments().size(); ++a) {
    const Attachment& att = scene.attachments()[a];
    if (att.robot != r) continue;
    const LinkInfo& link = model.links[model.link_index(att.link)];
    const Pose frame_to_shape = link.frame_to_link * att.pose;
    std::vector<Eigen::Vector4d> spheres;
    for (const auto& s : SimdChecker::cover_shape(att.shape).spheres) {
      const Eigen::Vector3d c = frame_to_shape * Eigen::Vector3d(s.head<3>());
      spheres.emplace_back(c.x(), c.y(), c.z(), s[3]);
    }
    ExactShape e;
    e.type = att.shape.type;
    to_rows(frame_to_shape, e.m);
    for (int k = 0; k < 3; ++k) e.half[k] = static_cast<float>(0.5 * att.shape.size[k]);
    if (e.type == ShapeType::kCylinder || e.type == ShapeType::kCapsule)
      e.half[2] = static_cast<float>(0.5 * att.shape.length);
    e.r = static_cast<float>(att.shape.radius);
    Part p;
    p.name = "attachment:" + att.name;
    p.frame = link.frame;
    p.attachment = static_cast<int>(a);
    p.exact = static_cast<int>(cr.exact.size());
    cr.exact.push_back(e);
    add_part(cr, std::move(p), spheres);
  }

  // Self pairs: link pairs the scene enables; attachments against every own part they may not
  // touch (other attachments included).
  for (int i = 0; i < static_cast<int>(cr.parts.size()); ++i)
    for (int j = i + 1; j < static_cast<int>(cr.parts.size()); ++j) {
      const Part &pi = cr.parts[i], &pj = cr.parts[j];
      bool checked;
      if (i < link_parts && j < link_parts)
        checked = scene.link_pair_enabled(r, pi.link, r, pj.link);
      else if (i < link_parts)
        checked = !scene.attachment_may_touch(pj.attachment, pi.link);
      else
        checked = true;
      if (checked) cr.self_pairs.emplace_back(i, j);
    }

  for (size_t p = 0; p < cr.parts.size(); ++p)
    if (cr.parts[p].frame != 0) cr.moving_parts.push_back(static_cast<int>(p));
  // Padding grows every body against obstacles and other robots (self tests swap it out).
  cr.padding = static_cast<float>(scene.padding());
  for (const Part& p : cr.parts) cr.bound_r.emplace_back(p.bound[3] + cr.padding);
  for (const float r : cr.sr) cr.sphere_r.emplace_back(r + cr.padding);
  cr.exact_unpadded = cr.exact;
  for (ExactShape& e : cr.exact) e = grown(e, cr.padding);

  // Reach: a frame origin is at most the summed joint offsets (plus prismatic travel) away
  // from the base; a part reaches its frame origin's distance plus its bound.
  std::vector<double> origin_bound(model.steps.size() + 1, 0.0);
  for (size_t j = 0; j < model.steps.size(); ++j) {
    const auto& st = model.steps[j];
    double travel = 0;
    if (st.type == JointType::kPrismatic) {
      const auto [lo, hi] = model.step_range(static_cast<int>(j));
      travel = std::max(std::abs(lo), std::abs(hi));
    }
    origin_bound[j + 1] = origin_bound[st.parent_frame] + st.fixed.translation().norm() + travel;
  }
  double reach = 0;
  for (const Part& p : cr.parts) {
    const double c = Eigen::Vector3d(p.bound[0], p.bound[1], p.bound[2]).norm();
    reach = std::max(reach, origin_bound[p.frame] + c + p.bound[3]);
  }
  // Certified motion checks inflate the moving parts by up to half a sweep step.
  cr.reach = static_cast<float>(reach + cr.padding + 0.5 * CollisionChecker::kMaxSweepStep + 1e-3);
  return cr;
}

namespace {

// Boxes share an orientation only when their axes are bit for bit the same, so that the
// aligned test is the rotated one up to rounding.
void group_box_orientations(ObstacleCache& c) {
  for (const BoxObstacle& b : c.boxes) {
    auto same = [&](const BoxAxes& o) {
      return std::equal(&o.axes[0][0], &o.axes[0][0] + 9, &b.axes[0][0]);
    };
    auto it = std::find_if(c.box_orientations.begin(), c.box_orientations.end(), same);
    if (it == c.box_orientations.end()) {
      BoxAxes o;
      std::copy(&b.axes[0][0], &b.axes[0][0] + 9, &o.axes[0][0]);
      it = c.box_orientations.insert(it, o);
    }
    c.box_orientation.push_back(static_cast<int>(it - c.box_orientations.begin()));
    AlignedBox a;
    for (int k = 0; k < 3; ++k) {
      a.c[k] = b.axes[k][0] * b.cx + b.axes[k][1] * b.cy + b.axes[k][2] * b.cz;
      a.half[k] = b.half[k];
    }
    c.aligned_boxes.push_back(a);
  }
}

}  // namespace

void cache_obstacles(const Scene& scene, int r, CompiledRobot& cr) {
  ObstacleCache cache;
  const Pose to_base = scene.robots()[r].base.inverse();
  // Nearest to the base first: the order obstacles keep where sampling cannot tell them
  // apart (order_obstacles_by_hits below).
  std::vector<std::pair<float, size_t>> by_distance;
  for (size_t i = 0; i < scene.obstacles().size(); ++i) {
    const Obstacle& o = scene.obstacles()[i];
    const Aabb b = obstacle_aabb(o.shape, to_base * o.pose);
    float d2 = 0;
    for (int k = 0; k < 3; ++k) {
      const float gap = std::max({0.0f, b.lo[k], -b.hi[k]});
      d2 += gap * gap;
    }
    by_distance.emplace_back(d2, i);
  }
  std::stable_sort(by_distance.begin(), by_distance.end());
  for (const auto& entry : by_distance) {
    const size_t i = entry.second;
    if (!scene.robot_obstacle_enabled(r, static_cast<int>(i))) continue;
    const Obstacle& o = scene.obstacles()[i];
    const Pose p = to_base * o.pose;
    const Eigen::Vector3d c = p.translation();
    const Eigen::Vector3d axis = p.linear().col(2);
    double extent = 0;  // enclosing radius of the obstacle about its centre
    switch (o.shape.type) {
      case ShapeType::kSphere:
        extent = o.shape.radius;
        break;
      case ShapeType::kBox:
        extent = 0.5 * o.shape.size.norm();
        break;
      case ShapeType::kCylinder:
        extent = std::hypot(o.shape.radius, 0.5 * o.shape.length);
        break;
      case ShapeType::kCapsule:
        extent = o.shape.radius + 0.5 * o.shape.length;
        break;
    }
    if (c.norm() - extent > cr.reach) continue;  // out of this arm's reach: never collides
    const float cx = static_cast<float>(c.x()), cy = static_cast<float>(c.y()),
                cz = static_cast<float>(c.z());
    const Aabb box = obstacle_aabb(o.shape, p);
    switch (o.shape.type) {
      case ShapeType::kSphere:
        cache.spheres.push_back({cx, cy, cz, static_cast<float>(o.shape.radius)});
        cache.sphere_ids.push_back(static_cast<int>(i));
        cache.sphere_aabbs.push_back(box);
        add_static_hits(
            cr, cache.spheres.back(), static_cast<int>(i), cache,
            [](const SphereBatch& s, const SphereObstacle& o) { return sphere_vs(s, o); },
            convex_of(cache.spheres.back()));
        break;
      case ShapeType::kBox: {
        BoxObstacle b{};
        b.cx = cx;
        b.cy = cy;
        b.cz = cz;
        for (int k = 0; k < 3; ++k) {
          for (int d = 0; d < 3; ++d) b.axes[k][d] = static_cast<float>(p.linear()(d, k));
          b.half[k] = static_cast<float>(0.5 * o.shape.size[k]);
        }
        cache.boxes.push_back(b);
        cache.box_ids.push_back(static_cast<int>(i));
        cache.box_aabbs.push_back(box);
        add_static_hits(
            cr, b, static_cast<int>(i), cache,
            [](const SphereBatch& s, const BoxObstacle& o) { return sphere_vs(s, o); },
            convex_of(b));
        break;
      }
      case ShapeType::kCylinder:
      case ShapeType::kCapsule: {
        const AxisObstacle a{cx,
                             cy,
                             cz,
                             static_cast<float>(axis.x()),
                             static_cast<float>(axis.y()),
                             static_cast<float>(axis.z()),
                             static_cast<float>(0.5 * o.shape.length),
                             static_cast<float>(o.shape.radius)};
        if (o.shape.type == ShapeType::kCylinder) {
          cache.cylinders.push_back(a);
          cache.cylinder_ids.push_back(static_cast<int>(i));
          cache.cylinder_aabbs.push_back(box);
          add_static_hits(
              cr, a, static_cast<int>(i), cache,
              [](const SphereBatch& s, const AxisObstacle& o) { return sphere_vs_cylinder(s, o); },
              convex_of(a, true));
        } else {
          cache.capsules.push_back(a);
          cache.capsule_ids.push_back(static_cast<int>(i));
          cache.capsule_aabbs.push_back(box);
          add_static_hits(
              cr, a, static_cast<int>(i), cache,
              [](const SphereBatch& s, const AxisObstacle& o) { return sphere_vs_capsule(s, o); },
              convex_of(a, false));
        }
        break;
      }
    }
  }
  cr.obstacles = std::move(cache);
  order_obstacles_by_hits(*scene.robots()[r].model, cr);
  group_box_orientations(cr.obstacles);
}

PartnerBits checked_part_pairs(const Scene& scene, int a, const CompiledRobot& ra, int b,
                               const CompiledRobot& rb) {
  PartnerBits out;
  // At least one word, so that with up to 64 parts `bits` is the single kernel's mask per part.
  out.words = static_cast<int>(std::max<size_t>(1, (rb.parts.size() + 63) / 64));
  out.bits.assign(ra.parts.size() * out.words, 0);
  for (size_t i = 0; i < ra.parts.size(); ++i)
    for (size_t j = 0; j < rb.parts.size(); ++j) {
      const int li = ra.parts[i].link, lj = rb.parts[j].link;
      if (li < 0 || lj < 0 || scene.link_pair_enabled(a, li, b, lj))
        out.bits[i * out.words + j / 64] |= std::uint64_t{1} << (j % 64);
    }
  return out;
}

}  // namespace armada::collision
