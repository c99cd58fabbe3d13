// FCL baseline. Everything scene-dependent (collision objects, broadphase trees, filter tables)
// is built once and refreshed only when the scene's version counters move; a query only sets
// transforms, refits the robot trees and lets FCL's broadphase and narrowphase do the rest.
#include "armada/baseline/fcl_checker.hpp"
#include "armada/baseline/fcl_geometry.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <exception>
#include <limits>
#include <tuple>

#include "armada/collision/motion.hpp"

namespace armada {
namespace {

using Manager = fcl::DynamicAABBTreeCollisionManagerd;
using Object = fcl::CollisionObjectd;

// Distance traversal prunes node pairs whose AABB distance is not below the running minimum;
// keeping that bound positive keeps overlapping AABBs (possible penetrations) in the search.
constexpr double kPruneFloor = 1e-9;

// What a collision object stands for; FCL hands it back through the object's user data.
struct Part {
  enum Kind { kLink = 0, kAttachment = 1, kObstacle = 2 };
  Kind kind = kLink;
  int robot = -1;  // owner of a link or attachment
  int index = 0;   // link index in its model, scene attachment index or scene obstacle index
  int slot = -1;   // a link's index in the filter tables
  std::string name;
};

const Part& part_of(const Object* o) {
  return *static_cast<const Part*>(o->getUserData());
}

// Contacts name the robot side first, lower robot index first, links before attachments.
auto report_rank(const Part& p) {
  return std::make_tuple(p.kind == Part::kObstacle, p.robot, static_cast<int>(p.kind), p.index);
}

ContactKind contact_kind(const Part& a, const Part& b) {
  if (a.kind == Part::kObstacle || b.kind == Part::kObstacle) return ContactKind::kEnvironment;
  return a.robot == b.robot ? ContactKind::kSelf : ContactKind::kRobot;
}

// A sphere moves with an FK frame. Its object keeps the identity rotation: FCL bounds a
// rotated object by the sphere around its local AABB, which would inflate every sphere's box.
struct SphereBody {
  std::unique_ptr<Object> object;
  std::shared_ptr<fcl::Sphered> shape;  // its radius grows while inflated
  double radius = 0;
  double applied = 0;  // the margin its radius carries
  int link = 0;
  int frame = 0;
  Eigen::Vector3d centre;
};

struct AttachedBody {
  std::unique_ptr<Object> object;
  std::shared_ptr<fcl::CollisionGeometryd> geometry;  // grows while inflated
  Shape shape;
  double applied = 0;
  int frame = 0;
  Pose local;  // frame -> attached shape
  Part part;
};

// The attached shape grown by m: the same rule as the SIMD kernels' (boxes and cylinders grow
// by m on every side, which contains the shape's m-neighbourhood).
void grow_shape(fcl::CollisionGeometryd& g, const Shape& s, double m) {
  switch (s.type) {
    case ShapeType::kBox:
      static_cast<fcl::Boxd&>(g).side = s.size + Eigen::Vector3d::Constant(2 * m);
      break;
    case ShapeType::kCylinder:
      static_cast<fcl::Cylinderd&>(g).radius = s.radius + m;
      static_cast<fcl::Cylinderd&>(g).lz = s.length + 2 * m;
      break;
    case ShapeType::kCapsule:
      static_cast<fcl::Capsuled&>(g).radius = s.radius + m;
      break;
    case ShapeType::kSphere:
      static_cast<fcl::Sphered&>(g).radius = s.radius + m;
      break;
  }
  g.computeLocalAABB();
}

// One robot's bodies, grown by `padding` (Scene::padding) besides any inflation margins.
struct RobotBodies {
  std::vector<Part> links;  // one per model link, pointed to by the sphere objects
  std::vector<SphereBody> spheres;
  std::vector<AttachedBody> attached;
  Manager manager;  // spheres and attachments
  double padding = 0;
};

// The scene's filters flattened into tables, so the broadphase callback never searches lists.
struct Filters {
  int slots = 0;                       // links over all robots
  std::vector<char> link_pair;         // slot * slots + slot: pair checked
  std::vector<char> robot_obstacle;    // robot * obstacle_count + obstacle: pair checked
  std::vector<char> attachment_touch;  // attachment * slots + slot: own link it may touch
  int obstacle_count = 0;
};

// One question asked of the broadphase; the callbacks' user data.
struct Probe {
  const Filters* filters = nullptr;
  fcl::CollisionRequestd* request = nullptr;
  fcl::CollisionResultd* result = nullptr;
  std::vector<Contact>* out = nullptr;  // contacts wanted
  bool all = false;                     // keep going after the first contact
  bool hit = false;
  double min_distance = std::numeric_limits<double>::infinity();
  bool done() const { return hit && !all; }
};

// The project's filter semantics (shared with the SIMD and reference checkers).
bool pair_checked(const Filters& f, const Part& a, const Part& b) {
  if (a.kind == Part::kObstacle || b.kind == Part::kObstacle) {
    const Part& body = a.kind == Part::kObstacle ? b : a;
    const Part& obstacle = a.kind == Part::kObstacle ? a : b;
    // A robot's attachments share its obstacle filter.
    return f.robot_obstacle[body.robot * f.obstacle_count + obstacle.index];
  }
  if (a.kind == Part::kLink && b.kind == Part::kLink) return f.link_pair[a.slot * f.slots + b.slot];
  // Attachments meet other robots' parts and each other without exemption.
  if (a.robot != b.robot || a.kind == b.kind) return true;
  const Part& held = a.kind == Part::kAttachment ? a : b;
  const Part& link = a.kind == Part::kAttachment ? b : a;
  return !f.attachment_touch[held.index * f.slots + link.slot];
}

bool in_contact(Probe& p, Object* o1, Object* o2) {
  p.result->clear();
  try {
    return fcl::collide(o1, o2, *p.request, *p.result) > 0;
  } catch (const std::exception&) {
    return true;  // a reference checker must not wave through a pair it could not decide
  }
}

void record(const Part& a, const Part& b, std::vector<Contact>& out) {
  const bool swap = report_rank(b) < report_rank(a);
  Contact c{contact_kind(a, b), swap ? b.name : a.name, swap ? a.name : b.name};
  const auto same = [&](const Contact& o) {
    return o.kind == c.kind && o.first == c.first && o.second == c.second;
  };
  if (std::none_of(out.begin(), out.end(), same)) out.push_back(std::move(c));
}

bool on_collision(Object* o1, Object* o2, void* data) {
  Probe& p = *static_cast<Probe*>(data);
  const Part& a = part_of(o1);
  const Part& b = part_of(o2);
  if (!pair_checked(*p.filters, a, b) || !in_contact(p, o1, o2)) return false;
  p.hit = true;
  if (p.out) record(a, b, *p.out);
  return !p.all;
}

// Signed: minus the penetration depth when in contact.
double signed_distance(Object* o1, Object* o2) {
  try {
    fcl::CollisionRequestd creq(1, true);
    fcl::CollisionResultd cres;
    if (fcl::collide(o1, o2, creq, cres) > 0)
      return std::min(0.0, -cres.getContact(0).penetration_depth);
    fcl::DistanceRequestd dreq;
    fcl::DistanceResultd dres;
    return fcl::distance(o1, o2, dreq, dres);
  } catch (const std::exception&) {
    return 0;  // undecided counts as contact, as in in_contact()
  }
}

bool on_distance(Object* o1, Object* o2, void* data, double& dist) {
  Probe& p = *static_cast<Probe*>(data);
  if (!pair_checked(*p.filters, part_of(o1), part_of(o2))) return false;
  p.min_distance = std::min(p.min_distance, signed_distance(o1, o2));
  dist = std::max(p.min_distance, kPruneFloor);
  return false;
}

void rebuild_manager(RobotBodies& rb) {
  rb.manager.clear();
  std::vector<Object*> objects;
  for (auto& s : rb.spheres) objects.push_back(s.object.get());
  for (auto& a : rb.attached) objects.push_back(a.object.get());
  rb.manager.registerObjects(objects);
  rb.manager.setup();
}

}  // namespace

struct FclChecker::Impl {
  explicit Impl(const Scene& s) : scene(s) {}

  const Scene& scene;
  // Bodies with the scene's padding, for obstacles and other robots; with padding, a second
  // set without it for self tests (MoveIt's unpadded self-collision), placed alongside.
  std::vector<std::unique_ptr<RobotBodies>> robots, unpadded;
  double padding = 0;  // what the bodies were built with
  RobotBodies& own(int robot) { return unpadded.empty() ? *robots[robot] : *unpadded[robot]; }
  // Both sets, for the steps that treat them alike.
  template <class F>
  void each_set(F f) {
    for (auto* set : {&robots, &unpadded})
      for (size_t r = 0; r < set->size(); ++r) f(static_cast<int>(r), *(*set)[r]);
  }
  std::vector<const RobotModel*> models;  // the layout the robot bodies were built for
  std::vector<int> slot_offset;           // first filter slot of each robot
  std::vector<Part> obstacle_parts;
  std::vector<std::unique_ptr<Object>> obstacle_objects;
  Manager env;
  Filters filters;
  SceneVersions seen;
  bool built = false;
  fcl::CollisionRequestd request;  // defaults: one contact, no contact points
  fcl::CollisionResultd result;    // reused so its contact buffer keeps its capacity
  std::vector<double> state;       // interpolated configuration
  int rake_lanes = 8;              // set_rake_lanes
  int rake_n = 0;
  std::vector<int> rake;

  // inflate(): the margins in force, re-applied when a scene change rebuilds the bodies.
  BodyMargins margins;
  bool inflated = false;
  void apply_margins();

  void sync();
  void build_robots();
  std::unique_ptr<RobotBodies> robot_bodies(int r, int slots, double pad) const;
  void build_attachments();
  void add_attachments(int robot, RobotBodies& rb);
  void place_bodies(RobotBodies& rb, const std::vector<Pose>& frames);
  void build_obstacles();
  void build_filters();
  bool layout_changed() const;

  Probe probe(std::vector<Contact>* out = nullptr, bool all = false) {
    Probe p;
    p.filters = &filters;
    p.request = &request;
    p.result = &result;
    p.out = out;
    p.all = all;
    return p;
  }
  void place(int robot, const double* q);
  // place() in two steps: the FK frames in the world, and the objects moved to them.
  std::vector<Pose> frames_of(int robot, const double* q) const;
  void place_frames(int robot, const std::vector<Pose>& frames);
  void check_robot(int robot, Probe& p);
  void check_pair(int a, int b, Probe& p);
  void check_composite(const double* q, Probe& p);
  bool composite_free(const double* q) {
    Probe p = probe();
    check_composite(q, p);
    return !p.hit;
  }
  bool robot_free(int robot, const double* q) {
    place(robot, q);
    Probe p = probe();
    check_robot(robot, p);
    return !p.hit;
  }
  const std::vector<int>& rake_for(int n) {
    if (n != rake_n) {
      rake = rake_order(n, rake_lanes);
      rake_n = n;
    }
    return rake;
  }
  const double* interpolate(const double* a, const double* b, int s, int n, int dof) {
    const double t = static_cast<double>(s) / n;
    for (int j = 0; j < dof; ++j) state[j] = s == n ? b[j] : a[j] + t * (b[j] - a[j]);
    return state.data();
  }
};

bool FclChecker::Impl::layout_changed() const {
  if (!built || robots.size() != scene.robots().size() || padding != scene.padding()) return true;
  for (size_t r = 0; r < robots.size(); ++r)
    if (models[r] != scene.robots()[r].model.get()) return true;
  return false;
}

// Bases are not cached: every query places the robots from the scene's current base poses.
void FclChecker::Impl::sync() {
  const SceneVersions& v = scene.versions();
  const bool layout = layout_changed();
  size_t held = 0;
  for (const auto& rb : robots) held += rb->attached.size();
  const bool attachments =
      layout || v.attachments != seen.attachments || held != scene.attachments().size();
  const bool obstacles = layout || v.obstacles != seen.obstacles ||
                         obstacle_objects.size() != scene.obstacles().size();
  if (layout) build_robots();
  if (attachments) build_attachments();
  if (obstacles) build_obstacles();
  if (attachments || obstacles || v.filters != seen.filters) build_filters();
  if ((layout || attachments) && inflated) apply_margins();
  seen = v;
  built = true;
}

void FclChecker::Impl::build_robots() {
  robots.clear();
  unpadded.clear();
  models.clear();
  slot_offset.clear();
  padding = scene.padding();
  int slots = 0;
  for (int r = 0; r < scene.robot_count(); ++r) {
    const SceneRobot& sr = scene.robots()[r];
    const RobotModel& model = *sr.model;
    robots.push_back(robot_bodies(r, slots, padding));
    if (padding > 0) unpadded.push_back(robot_bodies(r, slots, 0));
    models.push_back(sr.model.get());
    slot_offset.push_back(slots);
    slots += static_cast<int>(model.links.size());
  }
  filters.slots = slots;
  state.assign(scene.dof(), 0.0);
}

std::unique_ptr<RobotBodies> FclChecker::Impl::robot_bodies(int r, int slots, double pad) const {
  const SceneRobot& sr = scene.robots()[r];
  const RobotModel& model = *sr.model;
  auto rb = std::make_unique<RobotBodies>();
  rb->padding = pad;
  rb->links.resize(model.links.size());
  for (size_t l = 0; l < model.links.size(); ++l) {
    Part& part = rb->links[l];
    part.kind = Part::kLink;
    part.robot = r;
    part.index = static_cast<int>(l);
    part.slot = slots + static_cast<int>(l);
    part.name = sr.name + "/" + model.links[l].name;
    for (const Sphere& s : model.links[l].spheres) {
      SphereBody body;
      body.shape = std::make_shared<fcl::Sphered>(s.radius + pad);
      body.radius = s.radius;
      body.link = static_cast<int>(l);
      body.object = std::make_unique<Object>(body.shape);
      body.object->setUserData(&part);
      body.frame = model.links[l].frame;
      body.centre = s.center;
      rb->spheres.push_back(std::move(body));
    }
  }
  return rb;
}

void FclChecker::Impl::build_attachments() {
  each_set([](int, RobotBodies& rb) {
    rb.manager.clear();  // it holds raw pointers to the objects about to go
    rb.attached.clear();
  });
  each_set([&](int r, RobotBodies& rb) { add_attachments(r, rb); });
}

void FclChecker::Impl::add_attachments(int robot, RobotBodies& rb) {
  const auto& attachments = scene.attachments();
  for (size_t i = 0; i < attachments.size(); ++i) {
    const Attachment& a = attachments[i];
    if (a.robot != robot) continue;
    const RobotModel& model = *scene.robots()[a.robot].model;
    const int link = model.link_index(a.link);
    AttachedBody body;
    body.geometry = fcl_geometry(a.shape);
    if (rb.padding > 0) grow_shape(*body.geometry, a.shape, rb.padding);
    body.shape = a.shape;
    body.object = std::make_unique<Object>(body.geometry);
    body.frame = model.links[link].frame;
    body.local = model.links[link].frame_to_link * a.pose;
    body.part.kind = Part::kAttachment;
    body.part.robot = a.robot;
    body.part.index = static_cast<int>(i);
    body.part.name = "attachment:" + a.name;
    rb.attached.push_back(std::move(body));
  }
  // User data last: the vector above may have moved the parts while growing.
  for (auto& body : rb.attached) body.object->setUserData(&body.part);
  rebuild_manager(rb);
}

void FclChecker::Impl::build_obstacles() {
  env.clear();
  obstacle_objects.clear();
  const auto& obstacles = scene.obstacles();
  obstacle_parts.assign(obstacles.size(), Part());
  std::vector<Object*> objects;
  for (size_t i = 0; i < obstacles.size(); ++i) {
    Part& part = obstacle_parts[i];
    part.kind = Part::kObstacle;
    part.index = static_cast<int>(i);
    part.name = obstacles[i].name;
    obstacle_objects.push_back(
        std::make_unique<Object>(fcl_geometry(obstacles[i].shape), obstacles[i].pose));
    obstacle_objects.back()->setUserData(&part);
    objects.push_back(obstacle_objects.back().get());
  }
  env.registerObjects(objects);
  env.setup();
}

void FclChecker::Impl::build_filters() {
  const int n = filters.slots;
  const int robot_count = scene.robot_count();
  const auto link_count = [&](int r) {
    return static_cast<int>(scene.robots()[r].model->links.size());
  };
  filters.link_pair.assign(static_cast<size_t>(n) * n, 0);
  for (int ra = 0; ra < robot_count; ++ra)
    for (int la = 0; la < link_count(ra); ++la)
      for (int rb = 0; rb < robot_count; ++rb)
        for (int lb = 0; lb < link_count(rb); ++lb)
          if (ra != rb || la != lb)
            filters.link_pair[(slot_offset[ra] + la) * n + slot_offset[rb] + lb] =
                scene.link_pair_enabled(ra, la, rb, lb);

  filters.obstacle_count = static_cast<int>(scene.obstacles().size());
  filters.robot_obstacle.assign(static_cast<size_t>(robot_count) * filters.obstacle_count, 0);
  for (int r = 0; r < robot_count; ++r)
    for (int o = 0; o < filters.obstacle_count; ++o)
      filters.robot_obstacle[r * filters.obstacle_count + o] = scene.robot_obstacle_enabled(r, o);

  const auto& attachments = scene.attachments();
  filters.attachment_touch.assign(attachments.size() * n, 0);
  for (size_t i = 0; i < attachments.size(); ++i) {
    const int r = attachments[i].robot;
    for (int l = 0; l < link_count(r); ++l)
      filters.attachment_touch[i * n + slot_offset[r] + l] =
          scene.attachment_may_touch(static_cast<int>(i), l);
  }
}

void FclChecker::Impl::apply_margins() {
  // Only what changed, as the SIMD kernels do.
  each_set([&](int r, RobotBodies& rb) {
    for (SphereBody& s : rb.spheres) {
      const double m = inflated ? margins.link[r][s.link] : 0.0;
      if (m == s.applied) continue;
      s.applied = m;
      s.shape->radius = s.radius + rb.padding + m;
      s.shape->computeLocalAABB();
    }
    for (AttachedBody& a : rb.attached) {
      const double m = inflated ? margins.attachment[a.part.index] : 0.0;
      if (m == a.applied) continue;
      a.applied = m;
      grow_shape(*a.geometry, a.shape, rb.padding + m);
    }
  });
}

void FclChecker::Impl::place(int robot, const double* q) {
  place_frames(robot, frames_of(robot, q));
}

std::vector<Pose> FclChecker::Impl::frames_of(int robot, const double* q) const {
  const SceneRobot& sr = scene.robots()[robot];
  std::vector<Pose> frames = sr.model->frame_poses(q);
  for (Pose& f : frames) f = sr.base * f;
  return frames;
}

void FclChecker::Impl::place_frames(int robot, const std::vector<Pose>& frames) {
  place_bodies(*robots[robot], frames);
  if (!unpadded.empty()) place_bodies(*unpadded[robot], frames);
}

void FclChecker::Impl::place_bodies(RobotBodies& rb, const std::vector<Pose>& frames) {
  for (SphereBody& s : rb.spheres) {
    s.object->setTranslation(frames[s.frame] * s.centre);
    s.object->computeAABB();
  }
  for (AttachedBody& a : rb.attached) {
    a.object->setTransform(frames[a.frame] * a.local);
    a.object->computeAABB();
  }
  rb.manager.update();
}

// The SIMD checker's order: the environment before self for a verdict (cheaper in a cluttered
// cell, README "FK_CC_Multi"), self first when contacts are reported (Alg. 1's order).
void FclChecker::Impl::check_robot(int robot, Probe& p) {
  Manager& mine = robots[robot]->manager;
  if (p.out) {
    own(robot).manager.collide(&p, on_collision);
    if (!p.done()) mine.collide(&env, &p, on_collision);
    return;
  }
  mine.collide(&env, &p, on_collision);
  if (!p.done()) own(robot).manager.collide(&p, on_collision);
}

void FclChecker::Impl::check_pair(int a, int b, Probe& p) {
  if (!scene.robot_pair_enabled(a, b)) return;
  robots[a]->manager.collide(&robots[b]->manager, &p, on_collision);
}

// Alg. 1's order: per robot FK, its own checks (check_robot); then the robot pairs.
void FclChecker::Impl::check_composite(const double* q, Probe& p) {
  const int n = scene.robot_count();
  for (int r = 0; r < n; ++r) {
    place(r, q + scene.robots()[r].offset);
    check_robot(r, p);
    if (p.done()) return;
  }
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      check_pair(a, b, p);
      if (p.done()) return;
    }
}

FclChecker::FclChecker(Scene scene)
    : CollisionChecker(std::move(scene)), impl_(std::make_unique<Impl>(this->scene())) {
  impl_->sync();
}

FclChecker::~FclChecker() = default;

bool FclChecker::valid(const double* q) {
  impl_->sync();
  return impl_->composite_free(q);
}

bool FclChecker::valid_batch(const double* qs, std::size_t count) {
  impl_->sync();
  const int dof = scene().dof();
  for (std::size_t c = 0; c < count; ++c)
    if (!impl_->composite_free(qs + c * dof)) return false;
  return true;
}

void FclChecker::set_rake_lanes(int lanes) {
  impl_->rake_lanes = std::max(1, lanes);
  impl_->rake_n = 0;
}

void FclChecker::inflate(const BodyMargins* m) {
  impl_->sync();
  if (!m && !impl_->inflated) return;
  impl_->inflated = m != nullptr;
  if (m) impl_->margins = *m;
  impl_->apply_margins();
}

int FclChecker::sweep_rake_lanes() const {
  return impl_->rake_lanes;
}

bool FclChecker::discrete_motion_valid(const double* a, const double* b) {
  impl_->sync();
  const int n = motion_state_count(scene(), a, b, resolution());
  for (int s : impl_->rake_for(n))
    if (!impl_->composite_free(impl_->interpolate(a, b, s, n, scene().dof()))) return false;
  return true;
}

bool FclChecker::robot_valid(int robot, const double* q) {
  if (robot < 0 || robot >= scene().robot_count()) return false;
  impl_->sync();
  return impl_->robot_free(robot, q);
}

bool FclChecker::robot_valid_batch(int robot, const double* qs, std::size_t count) {
  if (robot < 0 || robot >= scene().robot_count()) return false;
  impl_->sync();
  const int dof = scene().robots()[robot].model->dof();
  for (std::size_t c = 0; c < count; ++c)
    if (!impl_->robot_free(robot, qs + c * dof)) return false;
  return true;
}

bool FclChecker::discrete_robot_motion_valid(int robot, const double* a, const double* b) {
  if (robot < 0 || robot >= scene().robot_count()) return false;
  impl_->sync();
  const RobotModel& model = *scene().robots()[robot].model;
  const int n = robot_motion_state_count(model, a, b, resolution());
  for (int s : impl_->rake_for(n))
    if (!impl_->robot_free(robot, impl_->interpolate(a, b, s, n, model.dof()))) return false;
  return true;
}

std::vector<char> FclChecker::colliding_pairs(const double* qs, std::size_t count,
                                              const std::vector<RobotPair>& pairs) {
  impl_->sync();
  const int n = scene().robot_count();
  const auto usable = [n](const RobotPair& p) {
    return p.a >= 0 && p.a < n && p.b >= 0 && p.b < n && p.a != p.b;
  };
  std::vector<char> used(n, 0);
  for (const RobotPair& p : pairs)
    if (usable(p)) used[p.a] = used[p.b] = 1;
  std::vector<char> out(count * pairs.size(), 0);
  for (std::size_t c = 0; c < count; ++c) {
    const double* q = qs + c * scene().dof();
    for (int r = 0; r < n; ++r)
      if (used[r]) impl_->place(r, q + scene().robots()[r].offset);
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      if (!usable(pairs[k])) continue;
      Probe p = impl_->probe();
      impl_->check_pair(pairs[k].a, pairs[k].b, p);
      out[c * pairs.size() + k] = p.hit;
    }
  }
  return out;
}

bool FclChecker::robot_valid_against(int robot, const double* qs, std::size_t count,
                                     const double* others, bool with_self_and_env) {
  const int n = scene().robot_count();
  if (robot < 0 || robot >= n) return false;
  impl_->sync();
  for (int k = 0; k < n; ++k)
    if (scene().robot_pair_enabled(robot, k)) impl_->place(k, others + scene().robots()[k].offset);
  const int dof = scene().robots()[robot].model->dof();
  for (std::size_t c = 0; c < count; ++c) {
    impl_->place(robot, qs + c * dof);
    Probe p = impl_->probe();
    if (with_self_and_env) impl_->check_robot(robot, p);
    for (int k = 0; k < n && !p.hit; ++k) impl_->check_pair(robot, k, p);
    if (p.hit) return false;
  }
  return true;
}

bool FclChecker::groups_collide(int a, const double* qa, std::size_t na, int b,
                                const double* qb, std::size_t nb) {
  const int n = scene().robot_count();
  if (a == b || a < 0 || b < 0 || a >= n || b >= n || na == 0 || nb == 0) return false;
  impl_->sync();
  if (!scene().robot_pair_enabled(a, b)) return false;
  const int da = scene().robots()[a].model->dof(), db = scene().robots()[b].model->dof();
  std::vector<std::vector<Pose>> frames_b(nb);
  for (std::size_t y = 0; y < nb; ++y) frames_b[y] = impl_->frames_of(b, qb + y * db);
  for (std::size_t x = 0; x < na; ++x) {
    impl_->place(a, qa + x * da);
    for (std::size_t y = 0; y < nb; ++y) {
      impl_->place_frames(b, frames_b[y]);
      Probe p = impl_->probe();
      impl_->check_pair(a, b, p);
      if (p.hit) return true;
    }
  }
  return false;
}

std::vector<Contact> FclChecker::contacts(const double* q, bool all) {
  impl_->sync();
  std::vector<Contact> out;
  Probe p = impl_->probe(&out, all);
  impl_->check_composite(q, p);
  return out;
}

double FclChecker::clearance(const double* q) {
  impl_->sync();
  Impl& im = *impl_;
  Probe p = im.probe();
  const int n = scene().robot_count();
  for (int r = 0; r < n; ++r) {
    im.place(r, q + scene().robots()[r].offset);
    im.own(r).manager.distance(&p, on_distance);
    im.robots[r]->manager.distance(&im.env, &p, on_distance);
  }
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      if (scene().robot_pair_enabled(a, b))
        im.robots[a]->manager.distance(&im.robots[b]->manager, &p, on_distance);
  return p.min_distance;
}

std::shared_ptr<fcl::CollisionGeometryd> fcl_geometry(const Shape& s) {
  switch (s.type) {
    case ShapeType::kBox:
      return std::make_shared<fcl::Boxd>(s.size);
    case ShapeType::kCylinder:
      return std::make_shared<fcl::Cylinderd>(s.radius, s.length);
    case ShapeType::kCapsule:
      return std::make_shared<fcl::Capsuled>(s.radius, s.length);
    case ShapeType::kSphere:
      break;
  }
  return std::make_shared<fcl::Sphered>(s.radius);
}

}  // namespace armada
