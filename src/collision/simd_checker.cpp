// FK_CC_Multi (the paper's Alg. 1) over the compiled scene: per robot FK, environment and self
// (reports: self first, as in Alg. 1); then robot-robot pairs in the world frame. Early exit at
// the first colliding lane.
#include "armada/collision/simd_checker.hpp"

#include <algorithm>

#include "armada/collision/motion.hpp"
#include "simd_compile.hpp"
#include "simd_kernel.hpp"
#include "simd_kernels.hpp"
#include "single_kernels.hpp"

namespace armada {

using collision::CompiledRobot;
using collision::Frame;
using collision::SphereBuffer;
using simd::kAllLanes;
using simd::kLanes;
using simd::LaneBits;
using simd::Vf;

namespace {

// Collects contacts for contacts(); absent on the fast paths.
struct Report {
  std::vector<Contact>* out;
  bool all;
  // Returns whether the caller should stop looking.
  bool add(ContactKind kind, const std::string& a, const std::string& b) const {
    out->push_back({kind, a, b});
    return !all;
  }
};

// The kernels over one scene: its robots compiled for the lanes, the working buffers, and the
// version counters that say when to recompile what.
class Kernel final : public collision::SimdKernel {
 public:
  explicit Kernel(const Scene& s) : scene(s) { sync(); }

  int lanes() const override { return kLanes; }
  bool valid(const double* q) override;
  bool valid_batch(const double* qs, std::size_t count) override;
  bool motion_valid(const double* a, const double* b, double resolution) override;
  void inflate(const BodyMargins* margins) override;
  bool robot_valid(int robot, const double* q) override;
  bool robot_valid_batch(int robot, const double* qs, std::size_t count) override;
  bool robot_motion_valid(int robot, const double* a, const double* b, double resolution) override;
  std::vector<char> colliding_pairs(const double* qs, std::size_t count,
                                    const std::vector<RobotPair>& pairs) override;
  bool robot_valid_against(int robot, const double* qs, std::size_t count, const double* others,
                           bool with_self_and_env) override;
  bool groups_collide(int a, const double* qa, std::size_t na, int b, const double* qb,
                      std::size_t nb) override;
  std::vector<Contact> contacts(const double* q, bool all) override;
  std::vector<Eigen::Vector4d> robot_spheres(int robot, const double* q) override;

 private:
  const Scene& scene;
  SceneVersions seen;
  bool compiled = false;
  std::vector<CompiledRobot> robots;
  // Inflation (inflate()): the margins in force, and each robot's exact shapes without them.
  // While inflated, each robot's radii and shapes with the margins are the ones the kernels
  // read, and its exact ones wait in `spare`; turning inflation off or on swaps them (no copy),
  // and new margins rewrite only the parts whose margin changed (`applied`).
  // With the scene's padding, the tables in `robots` carry it (every test against obstacles and
  // other robots reads them); self tests swap in `self_tables`, the same without the padding
  // (`self_spare`: their other inflation state).
  struct Tables {
    std::vector<Vf> sphere_r, bound_r;
    std::vector<collision::ExactShape> exact;
  };
  BodyMargins margins;
  bool inflated = false;
  float padding = 0;
  std::vector<Tables> spare, self_tables, self_spare;
  std::vector<std::vector<collision::ExactShape>> exact_base;  // unpadded, uninflated
  std::vector<std::vector<float>> applied;  // [robot][part]: the margin the inflated radii carry
  // Checked part pairs of robots a < b, at [a * N + b].
  std::vector<collision::PartnerBits> part_pairs;
  std::vector<SphereBuffer> local, world;
  std::vector<std::vector<Frame>> frames;  // per robot, kept while its spheres may be needed
  std::vector<size_t> frames_done;         // per robot: FK steps computed for the batch
  std::vector<Vf> q;                       // composite configuration batch, one Vf per joint
  std::vector<std::uint64_t> near_scratch;
  // Per robot: its part bounds turned into each box orientation (cache.box_orientations), and
  // whether that is done for the current batch.
  std::vector<std::vector<Vf>> turned;
  std::vector<std::vector<char>> turned_ready;
  // Single configurations: spheres in lanes (single_kernels.hpp), when every robot has at
  // most 64 parts (the partner bit masks).
  bool single_ok = false;
  std::vector<collision::SingleLayout> layouts;
  std::vector<collision::SingleBuffer> single_base, single_world;
  std::vector<float> single_frames, single_q;
  // (d): the other robots' world spheres for the last frozen configuration seen.
  std::vector<double> frozen_q;
  std::vector<char> frozen_ready;
  std::vector<SphereBuffer> frozen_world;
  // groups_collide: one robot's batch complete in lanes, and one of its lanes broadcast.
  SphereBuffer group_lanes, group_one;

  int n() const { return static_cast<int>(robots.size()); }

  void sync() {
    const SceneVersions& v = scene.versions();
    // Every query syncs; nearly always nothing has changed since the last one.
    if (compiled && v.lineage == seen.lineage && v.obstacles == seen.obstacles &&
        v.attachments == seen.attachments && v.filters == seen.filters && v.bases == seen.bases)
      return;
    if (!compiled || v.lineage != seen.lineage || v.attachments != seen.attachments ||
        v.filters != seen.filters) {
      rebuild();
      if (inflated) {
        swap_tables();
        apply_margins();
      }
    } else {
      for (int r = 0; r < n(); ++r)
        if (v.bases[r] != seen.bases[r] || v.obstacles != seen.obstacles) {
          // Only this robot's base-frame data depends on its base.
          collision::to_rows(scene.robots()[r].base, robots[r].base);
          collision::cache_obstacles(scene, r, robots[r]);
        }
    }
    if (v.bases != seen.bases || v.attachments != seen.attachments || v.filters != seen.filters)
      std::fill(frozen_ready.begin(), frozen_ready.end(), 0);
    seen = v;
  }

  void rebuild() {
    const int count = scene.robot_count();
    robots.clear();
    size_t max_dof = 0;
    for (int r = 0; r < count; ++r) {
      robots.push_back(collision::compile_robot(scene, r));
      collision::cache_obstacles(scene, r, robots.back());
      max_dof = std::max(max_dof, robots.back().steps.size());
    }
    part_pairs.assign(count * count, {});
    for (int a = 0; a < count; ++a)
      for (int b = a + 1; b < count; ++b)
        part_pairs[a * count + b] =
            collision::checked_part_pairs(scene, a, robots[a], b, robots[b]);
    local.assign(count, {});
    world.assign(count, {});
    turned.assign(count, {});
    turned_ready.assign(count, {});
    frozen_world.assign(count, {});
    for (int r = 0; r < count; ++r) {
      const size_t size = robots[r].sx.size() + robots[r].parts.size();
      const size_t exact = robots[r].exact.size();
      const size_t parts = robots[r].parts.size();
      local[r].resize(size, exact, parts);
      world[r].resize(size, exact, parts);
      frozen_world[r].resize(size, exact, parts);
    }
    frames.assign(count, std::vector<Frame>(max_dof + 1));
    frames_done.assign(count, 0);
    q.resize(scene.dof());
    // The single kernels read the compiled radii alone: no padding.
    padding = static_cast<float>(scene.padding());
    single_ok = padding == 0 &&
                std::all_of(robots.begin(), robots.end(),
                            [](const CompiledRobot& r) { return r.parts.size() <= 64; });
    layouts.assign(count, {});
    single_base.assign(count, {});
    single_world.assign(count, {});
    for (int r = 0; r < count; ++r) {
      layouts[r].build(robots[r]);
      single_base[r].resize(robots[r].sx.size(), robots[r].parts.size(), robots[r].exact.size());
      single_world[r] = single_base[r];
    }
    frozen_ready.assign(count, 0);
    exact_base.clear();
    applied.clear();
    spare.clear();
    self_tables.clear();
    self_spare.clear();
    for (const CompiledRobot& cr : robots) {
      exact_base.push_back(cr.exact_unpadded);
      applied.emplace_back(cr.parts.size(), 0.0f);
      spare.push_back({cr.sphere_r, cr.bound_r, cr.exact});
      if (padding > 0) {
        Tables t;
        for (const float r : cr.sr) t.sphere_r.emplace_back(r);
        for (const collision::Part& p : cr.parts) t.bound_r.emplace_back(p.bound[3]);
        t.exact = cr.exact_unpadded;
        self_tables.push_back(t);
        self_spare.push_back(std::move(t));
      }
    }
    swapped = false;
    compiled = true;
  }

  bool swapped = false;  // the inflated tables are the ones in `robots`
  static void swap_in(CompiledRobot& cr, Tables& t) {
    cr.sphere_r.swap(t.sphere_r);
    cr.bound_r.swap(t.bound_r);
    cr.exact.swap(t.exact);
  }
  void swap_tables() {
    for (int r = 0; r < n(); ++r) {
      swap_in(robots[r], spare[r]);
      if (padding > 0) std::swap(self_tables[r], self_spare[r]);
    }
    swapped = !swapped;
  }

  // The inflated tables (in place): compiled radius and shape plus the part's margin (and the
  // padding, but not in the self tables).
  void apply_margins() {
    for (int r = 0; r < n(); ++r) {
      CompiledRobot& cr = robots[r];
      for (size_t p = 0; p < cr.parts.size(); ++p) {
        const collision::Part& part = cr.parts[p];
        const float m = static_cast<float>(part.link >= 0 ? margins.link[r][part.link]
                                                          : margins.attachment[part.attachment]);
        if (m == applied[r][p]) continue;
        applied[r][p] = m;
        write_part(r, p, m + padding, cr.sphere_r, cr.bound_r, cr.exact);
        if (padding > 0)
          write_part(r, p, m, self_tables[r].sphere_r, self_tables[r].bound_r,
                     self_tables[r].exact);
      }
    }
  }
  // Part p of robot r's tables: its compiled radii and shape grown by `grow`.
  void write_part(int r, size_t p, float grow, std::vector<Vf>& sphere_r, std::vector<Vf>& bound_r,
                  std::vector<collision::ExactShape>& exact) const {
    const CompiledRobot& cr = robots[r];
    const collision::Part& part = cr.parts[p];
    for (int s = part.first; s < part.first + part.count; ++s) sphere_r[s] = Vf(cr.sr[s] + grow);
    bound_r[p] = Vf(part.bound[3] + grow);
    if (part.exact >= 0) exact[part.exact] = collision::grown(exact_base[r][part.exact], grow);
  }

  // Lanes take configurations 0..count-1; spare lanes repeat the last one.
  void load(const double* qs, size_t count, int stride, int first, int size) {
    alignas(64) float lanes[kLanes];
    for (int j = 0; j < size; ++j) {
      for (int l = 0; l < kLanes; ++l)
        lanes[l] = static_cast<float>(qs[std::min<size_t>(l, count - 1) * stride + j]);
      q[first + j] = Vf::load(lanes);
    }
  }
  void load_composite(const double* qs, size_t count) {
    load(qs, count, scene.dof(), 0, scene.dof());
  }
  void load_robot(int r, const double* qs, size_t count) {
    load(qs, count, robots[r].dof, robots[r].offset, robots[r].dof);
  }

  // FK of a new batch for robot r: frames as far as a test needs them (need_frames), all of them
  // and the bounds after finish_fk; a part's spheres when a test first needs them.
  void begin_fk(int r) {
    collision::set_base_frame(frames[r][0]);
    frames_done[r] = 0;
    local[r].forget_spheres();
    world[r].forget_spheres();
    std::fill(turned_ready[r].begin(), turned_ready[r].end(), 0);
  }
  void need_frames(int r, size_t frame) {
    if (frame <= frames_done[r]) return;
    collision::compute_frames_between(robots[r], &q[robots[r].offset], frames[r].data(),
                                      frames_done[r], frame);
    frames_done[r] = frame;
  }
  void finish_fk(int r) {
    need_frames(r, robots[r].steps.size());
    collision::place_bounds(robots[r], frames[r].data(), local[r]);
  }
  void fk(int r) {
    begin_fk(r);
    finish_fk(r);
  }
  // The part's frame must be computed (need_frames).
  [[gnu::always_inline]] void need_local(int r, int p) {
    if (!local[r].ready[p]) place_local(r, p);
  }
  [[gnu::noinline]] void place_local(int r, int p) {
    collision::place_part(robots[r], frames[r].data(), p, local[r]);
    local[r].ready[p] = 1;
  }
  void need_world(int r, int p, SphereBuffer& w) {
    if (w.ready[p]) return;
    need_local(r, p);
    collision::part_to_world(robots[r], local[r], w, p);
    w.ready[p] = 1;
  }
  // Robot r complete in `w`, world frame (frozen robots, robot_spheres).
  void complete_world(int r, SphereBuffer& w) {
    collision::bounds_to_world(robots[r], local[r], w);
    w.forget_spheres();
    for (size_t p = 0; p < robots[r].parts.size(); ++p) need_world(r, static_cast<int>(p), w);
  }

  // A robot's own parts meet unpadded (Scene::padding).
  bool self_collides(int r, const Report* rep) {
    if (padding == 0) return self_parts_collide(r, rep);
    swap_in(robots[r], self_tables[r]);
    const bool hit = self_parts_collide(r, rep);
    swap_in(robots[r], self_tables[r]);
    return hit;
  }
  bool self_parts_collide(int r, const Report* rep) {
    const CompiledRobot& cr = robots[r];
    bool found = false;
    for (const auto& [a, b] : cr.self_pairs) {
      const simd::Mask bounds = collision::bounds_meet(cr, local[r], a, cr, local[r], b);
      if (!any(bounds)) continue;
      // Spheres where parts_hit reads them: links, and the cover of the first of two
      // attachments; an attachment's shape is placed with the bounds.
      if (cr.parts[a].exact < 0 || cr.parts[b].exact >= 0) need_local(r, a);
      if (cr.parts[b].exact < 0) need_local(r, b);
      if (collision::parts_hit(cr, local[r], a, cr, local[r], b, bounds, false, kAllLanes)) {
        found = true;
        if (!rep || rep->add(ContactKind::kSelf, cr.parts[a].name, cr.parts[b].name)) return true;
      }
    }
    return found;
  }

  // Obstacles outer, so that one no lane's arm box reaches costs a single test. Link parts
  // meet an obstacle sphere by sphere, attachments shape to shape (`shape` gives the
  // obstacle's convex form). `bound_test(o, ob)` gives the test of a part's bound against
  // obstacle o (`ob`, its lanes).
  template <class Obstacle, class Test, class BoundTest, class Shape>
  bool obstacles_collide(int r, const std::vector<Obstacle>& obs, const std::vector<int>& ids,
                         const std::vector<collision::Aabb>& boxes, const collision::LaneBox& arm,
                         Test test, BoundTest bound_test, Shape shape, const Report* rep,
                         bool& found) {
    const CompiledRobot& cr = robots[r];
    for (size_t o = 0; o < obs.size(); ++o) {
      if (!collision::overlaps(arm, boxes[o])) continue;
      // Broadcast once: the part loop tests many bounds and spheres against it.
      const auto ob = collision::lanes_of(obs[o]);
      const auto near_bound = bound_test(o, ob);
      for (const int p : cr.moving_parts) {
        const simd::Mask near = near_bound(p);
        if (!any(near)) continue;
        if (cr.parts[p].exact >= 0) {
          // The cover contains the shape: lanes it keeps clear of the obstacle are clear, and
          // only the rest need the shape-to-shape test.
          need_local(r, p);
          const LaneBits covered = collision::cover_lanes(cr, local[r], p, ob, test, near);
          if (!covered ||
              !collision::convex_overlap(collision::convex_of(cr, local[r], p), shape(obs[o]),
                                         collision::kConvexSlack, covered))
            continue;
        } else {
          need_local(r, p);
          if (!collision::part_obstacle_hit(cr, local[r], p, ob, test, kAllLanes)) continue;
        }
        found = true;
        if (!rep ||
            rep->add(ContactKind::kEnvironment, cr.parts[p].name, scene.obstacles()[ids[o]].name))
          return true;
      }
    }
    return false;
  }

  bool env_collides(int r, const Report* rep) {
    const CompiledRobot& cr = robots[r];
    const auto& c = cr.obstacles;
    bool found = false;
    for (const auto& [p, o] : c.static_hits) {
      found = true;
      if (!rep || rep->add(ContactKind::kEnvironment, cr.parts[p].name, scene.obstacles()[o].name))
        return true;
    }
    const collision::LaneBox arm = collision::moving_parts_box(cr, local[r]);
    const collision::SphereTest sphere;
    const collision::BoxTest box;
    const collision::CylinderTest cylinder;
    const collision::CapsuleTest capsule;
    auto bound = [&](auto test) {
      return [&, test](size_t, const auto& ob) {
        return [&, test, ob](int p) { return test(collision::bound_at(cr, local[r], p), ob); };
      };
    };
    // Boxes: the bounds turned into the box's orientation, once per orientation and batch.
    auto box_bound = [&](size_t o, const collision::BoxLanes&) {
      const int k = c.box_orientation[o];
      std::vector<Vf>& t = turned[r];
      std::vector<char>& ready = turned_ready[r];
      if (ready.size() != c.box_orientations.size()) {
        t.resize(c.box_orientations.size() * 3 * cr.parts.size());
        ready.assign(c.box_orientations.size(), 0);
      }
      Vf* tk = &t[k * 3 * cr.parts.size()];
      if (!ready[k]) {
        collision::turn_bounds(cr, local[r], c.box_orientations[k], tk);
        ready[k] = 1;
      }
      const collision::AlignedBox& a = c.aligned_boxes[o];
      const Vf centre[3] = {Vf(a.c[0]), Vf(a.c[1]), Vf(a.c[2])};
      const Vf half[3] = {Vf(a.half[0]), Vf(a.half[1]), Vf(a.half[2])};
      return [&cr, tk, centre, half](int p) {
        return collision::sphere_vs_aligned_box(tk + 3 * p, cr.bound_r[p], centre, half);
      };
    };
    auto solid = [](const auto& o) { return collision::convex_of(o); };
    auto solid_cylinder = [](const collision::AxisObstacle& o) {
      return collision::convex_of(o, true);
    };
    auto solid_capsule = [](const collision::AxisObstacle& o) {
      return collision::convex_of(o, false);
    };
    return obstacles_collide(r, c.boxes, c.box_ids, c.box_aabbs, arm, box, box_bound, solid, rep,
                             found) ||
           obstacles_collide(r, c.spheres, c.sphere_ids, c.sphere_aabbs, arm, sphere, bound(sphere),
                             solid, rep, found) ||
           obstacles_collide(r, c.cylinders, c.cylinder_ids, c.cylinder_aabbs, arm, cylinder,
                             bound(cylinder), solid_cylinder, rep, found) ||
           obstacles_collide(r, c.capsules, c.capsule_ids, c.capsule_aabbs, arm, capsule,
                             bound(capsule), solid_capsule, rep, found) ||
           found;
  }

  // Lanes in which robots a and b touch (world spheres in wa, wb).
  LaneBits pair_hit(int a, SphereBuffer& wa, int b, SphereBuffer& wb, bool all_lanes,
                    LaneBits active, const Report* rep) {
    if (a > b) return pair_hit(b, wb, a, wa, all_lanes, active, rep);
    const CompiledRobot &ra = robots[a], &rb = robots[b];
    // Parts of one robot outside the other's box (over its part bounds, per lane) meet
    // nothing of it: only pairs of near parts are visited, distal parts (high indices) first,
    // so that a colliding batch exits early.
    const collision::LaneBox &box_a = wa.box, &box_b = wb.box;
    // Arms whose boxes are apart in every lane cannot touch.
    if (!(collision::overlap_lanes(box_a, box_b) & active)) return 0;
    const collision::PartnerBits& partners = part_pairs[a * n() + b];
    std::vector<std::uint64_t>& near_b = near_scratch;
    near_b.assign(partners.words, 0);
    for (size_t j = 0; j < rb.parts.size(); ++j)
      if (collision::touches(collision::bound_at(rb, wb, static_cast<int>(j)), box_a))
        near_b[j / 64] |= std::uint64_t{1} << (j % 64);
    LaneBits hit = 0;
    for (int i = static_cast<int>(ra.parts.size()) - 1; i >= 0; --i) {
      if (!collision::touches(collision::bound_at(ra, wa, i), box_b)) continue;
      const std::uint64_t* row = partners.row(i);
      for (int w = partners.words - 1; w >= 0; --w)
        for (std::uint64_t m = row[w] & near_b[w]; m;) {
          const int top = 63 - __builtin_clzll(m);
          m ^= std::uint64_t{1} << top;
          const int j = w * 64 + top;
          // The bound test inline: most part pairs are far apart.
          const simd::Mask bounds = collision::bounds_meet(ra, wa, i, rb, wb, j);
          if (!any(bounds)) continue;
          if (ra.parts[i].exact < 0 || rb.parts[j].exact >= 0) need_world(a, i, wa);
          if (rb.parts[j].exact < 0) need_world(b, j, wb);
          const LaneBits h = collision::parts_hit(ra, wa, i, rb, wb, j, bounds, all_lanes, active);
          if (!h) continue;
          hit |= h;
          if (rep) {
            if (rep->add(ContactKind::kRobot, ra.parts[i].name, rb.parts[j].name)) return hit;
          } else if (!all_lanes || hit == active) {
            return hit;
          }
        }
    }
    return hit;
  }

  // Self and environment of robot r, after fk(r). The environment goes first: either order
  // gives the same answer, but in a cluttered cell the environment is hit far more often, so
  // a colliding batch exits sooner (see README, "What keeps the batch cheap").
  bool own_collides(int r) { return env_collides(r, nullptr) || self_collides(r, nullptr); }

  template <class Obstacle, class Test>
  bool part_hits_obstacle(int r, int p, const Obstacle& o, Test test) {
    const CompiledRobot& cr = robots[r];
    const auto ob = collision::lanes_of(o);
    if (!any(test(collision::bound_at(cr, local[r], p), ob))) return false;
    need_local(r, p);
    return collision::part_obstacle_hit(cr, local[r], p, ob, test, kAllLanes) != 0;
  }

  // The cache's likely hits, FK only as far as each pair's part needs.
  bool likely_env_hit(int r) {
    const CompiledRobot& cr = robots[r];
    const auto& c = cr.obstacles;
    for (const collision::LikelyHit& h : c.likely_hits) {
      need_frames(r, cr.parts[h.part].frame);
      collision::place_bound(cr, frames[r].data(), h.part, local[r]);
      bool hit = false;
      switch (h.kind) {
        case collision::ObstacleKind::kBox:
          hit = part_hits_obstacle(r, h.part, c.boxes[h.index], collision::BoxTest{});
          break;
        case collision::ObstacleKind::kSphere:
          hit = part_hits_obstacle(r, h.part, c.spheres[h.index], collision::SphereTest{});
          break;
        case collision::ObstacleKind::kCylinder:
          hit = part_hits_obstacle(r, h.part, c.cylinders[h.index], collision::CylinderTest{});
          break;
        case collision::ObstacleKind::kCapsule:
          hit = part_hits_obstacle(r, h.part, c.capsules[h.index], collision::CapsuleTest{});
          break;
      }
      if (hit) return true;
    }
    return false;
  }

  // Robot r's new batch against itself and the environment: the likely hits first, before the
  // rest of its FK; then the full check. Leaves FK complete when it finds nothing.
  bool robot_collides(int r) {
    begin_fk(r);
    if (likely_env_hit(r)) return true;
    finish_fk(r);
    return own_collides(r);
  }

  // The full check of the loaded batch.
  bool batch_collides(const Report* rep) {
    bool found = false;
    for (int r = 0; r < n(); ++r) {
      if (!rep) {
        if (robot_collides(r)) return true;
        continue;
      }
      fk(r);
      // Reports in Alg. 1's order: self, then environment.
      if (self_collides(r, rep)) {
        found = true;
        if (!rep->all) return true;
      }
      if (env_collides(r, rep)) {
        found = true;
        if (!rep->all) return true;
      }
    }
    for (int r = 0; r < n(); ++r) collision::bounds_to_world(robots[r], local[r], world[r]);
    for (int a = 0; a < n(); ++a)
      for (int b = a + 1; b < n(); ++b) {
        if (!scene.robot_pair_enabled(a, b)) continue;
        if (pair_hit(a, world[a], b, world[b], false, kAllLanes, rep)) {
          found = true;
          if (!rep || !rep->all) return true;
        }
      }
    return found;
  }

  void single_fk(int r, const double* q) {
    const CompiledRobot& cr = robots[r];
    single_q.assign(q, q + cr.dof);
    collision::single_frames(cr, single_q.data(), single_frames);
    collision::single_place(cr, layouts[r], single_frames, single_base[r]);
  }

  // Environment first, as in own_collides.
  bool single_robot_collides(int r, const double* q) {
    single_fk(r, q);
    return collision::single_env_collides(robots[r], layouts[r], single_base[r]) ||
           collision::single_self_collides(robots[r], layouts[r], single_base[r]);
  }

  // The full check of one composite configuration, same order as batch_collides.
  bool single_collides(const double* q) {
    for (int r = 0; r < n(); ++r)
      if (single_robot_collides(r, q + robots[r].offset)) return true;
    for (int r = 0; r < n(); ++r)
      collision::single_to_world(robots[r], layouts[r], single_base[r], single_world[r]);
    for (int a = 0; a < n(); ++a)
      for (int b = a + 1; b < n(); ++b)
        if (scene.robot_pair_enabled(a, b) &&
            collision::single_pair_collides(robots[a], layouts[a], single_world[a], robots[b],
                                            layouts[b], single_world[b],
                                            part_pairs[a * n() + b].bits))
          return true;
    return false;
  }

  // Interpolated states of a -> b for `first..first+size` joints, rake order, lane by lane.
  template <class Check>
  bool motion(const double* a, const double* b, int first, int size, int states, Check collides) {
    alignas(64) float t[kLanes];
    for (int pass = 0; pass < rake_passes(states, kLanes); ++pass) {
      for (int l = 0; l < kLanes; ++l)
        t[l] = static_cast<float>(rake_state(pass, l, states, kLanes)) / static_cast<float>(states);
      const Vf tv = Vf::load(t);
      for (int j = 0; j < size; ++j) {
        const float aj = static_cast<float>(a[j]);
        q[first + j] = fma(tv, Vf(static_cast<float>(b[j]) - aj), Vf(aj));
      }
      if (collides()) return false;
    }
    return true;
  }

  // Lane `lane` of a complete buffer (complete_world) in every lane of `out`.
  static void broadcast_lane(const SphereBuffer& in, int lane, SphereBuffer& out) {
    alignas(64) float t[kLanes];
    const auto pick = [&](const Vf& v) {
      v.store(t);
      return Vf(t[lane]);
    };
    out.x.resize(in.x.size());
    out.y.resize(in.y.size());
    out.z.resize(in.z.size());
    for (size_t i = 0; i < in.x.size(); ++i) {
      out.x[i] = pick(in.x[i]);
      out.y[i] = pick(in.y[i]);
      out.z[i] = pick(in.z[i]);
    }
    out.shapes.resize(in.shapes.size());
    for (size_t e = 0; e < in.shapes.size(); ++e)
      for (int k = 0; k < 3; ++k) {
        out.shapes[e].c[k] = pick(in.shapes[e].c[k]);
        for (int m = 0; m < 3; ++m) out.shapes[e].axes[k][m] = pick(in.shapes[e].axes[k][m]);
      }
    for (int k = 0; k < 3; ++k) {
      out.box.lo[k] = pick(in.box.lo[k]);
      out.box.hi[k] = pick(in.box.hi[k]);
    }
    out.ready.assign(in.ready.size(), 1);
  }

  void freeze_others(int robot, const double* others) {
    if (frozen_q.size() != static_cast<size_t>(scene.dof())) frozen_q.assign(scene.dof(), 0.0);
    for (int r = 0; r < n(); ++r) {
      if (r == robot || !scene.robot_pair_enabled(robot, r)) continue;
      const CompiledRobot& cr = robots[r];
      const bool same =
          frozen_ready[r] &&
          std::equal(others + cr.offset, others + cr.offset + cr.dof, frozen_q.begin() + cr.offset);
      if (same) continue;
      std::copy(others + cr.offset, others + cr.offset + cr.dof, frozen_q.begin() + cr.offset);
      load(others + cr.offset, 1, cr.dof, cr.offset, cr.dof);
      fk(r);
      complete_world(r, frozen_world[r]);
      frozen_ready[r] = 1;
    }
  }
};

void Kernel::inflate(const BodyMargins* m) {
  sync();
  if (!m) {
    if (swapped) swap_tables();
    inflated = false;
    return;
  }
  if (&margins != m) margins = *m;
  inflated = true;
  if (!swapped) swap_tables();
  apply_margins();
}

bool Kernel::valid(const double* q) {
  sync();
  if (single_ok && !inflated) return !single_collides(q);
  return valid_batch(q, 1);
}

bool Kernel::valid_batch(const double* qs, std::size_t count) {
  sync();
  for (size_t i = 0; i < count; i += kLanes) {
    load_composite(qs + i * scene.dof(), std::min<size_t>(kLanes, count - i));
    if (batch_collides(nullptr)) return false;
  }
  return true;
}

bool Kernel::motion_valid(const double* a, const double* b, double resolution) {
  sync();
  const int states = motion_state_count(scene, a, b, resolution);
  return motion(a, b, 0, scene.dof(), states, [&] { return batch_collides(nullptr); });
}

bool Kernel::robot_valid(int robot, const double* q) {
  sync();
  if (single_ok && !inflated) return !single_robot_collides(robot, q);
  return robot_valid_batch(robot, q, 1);
}

bool Kernel::robot_valid_batch(int robot, const double* qs, std::size_t count) {
  sync();
  const int dof = robots[robot].dof;
  for (size_t i = 0; i < count; i += kLanes) {
    load_robot(robot, qs + i * dof, std::min<size_t>(kLanes, count - i));
    if (robot_collides(robot)) return false;
  }
  return true;
}

bool Kernel::robot_motion_valid(int robot, const double* a, const double* b, double resolution) {
  sync();
  const auto& cr = robots[robot];
  const int states = robot_motion_state_count(*scene.robots()[robot].model, a, b, resolution);
  return motion(a, b, cr.offset, cr.dof, states, [&] { return robot_collides(robot); });
}

std::vector<char> Kernel::colliding_pairs(const double* qs, std::size_t count,
                                          const std::vector<RobotPair>& pairs) {
  sync();
  std::vector<char> out(count * pairs.size(), 0);
  std::vector<char> needed(n(), 0);
  for (const auto& p : pairs) needed[p.a] = needed[p.b] = 1;
  for (size_t i = 0; i < count; i += kLanes) {
    const size_t lanes = std::min<size_t>(kLanes, count - i);
    const LaneBits active =
        lanes == static_cast<size_t>(kLanes) ? kAllLanes : static_cast<LaneBits>((1u << lanes) - 1);
    load_composite(qs + i * scene.dof(), lanes);
    for (int r = 0; r < n(); ++r)
      if (needed[r]) {
        fk(r);
        collision::bounds_to_world(robots[r], local[r], world[r]);
      }
    for (size_t p = 0; p < pairs.size(); ++p) {
      const auto [a, b] = pairs[p];
      if (a == b || !scene.robot_pair_enabled(a, b)) continue;
      const LaneBits hit = pair_hit(a, world[a], b, world[b], true, active, nullptr);
      for (size_t l = 0; l < lanes; ++l)
        if (hit & (1u << l)) out[(i + l) * pairs.size() + p] = 1;
    }
  }
  return out;
}

bool Kernel::robot_valid_against(int robot, const double* qs, std::size_t count,
                                 const double* others, bool with_self_and_env) {
  sync();
  freeze_others(robot, others);
  const int dof = robots[robot].dof;
  for (size_t i = 0; i < count; i += kLanes) {
    load_robot(robot, qs + i * dof, std::min<size_t>(kLanes, count - i));
    if (with_self_and_env) {
      if (robot_collides(robot)) return false;
    } else {
      fk(robot);
    }
    collision::bounds_to_world(robots[robot], local[robot], world[robot]);
    for (int r = 0; r < n(); ++r) {
      if (r == robot || !scene.robot_pair_enabled(robot, r)) continue;
      if (pair_hit(robot, world[robot], r, frozen_world[r], false, kAllLanes, nullptr))
        return false;
    }
  }
  return true;
}

bool Kernel::groups_collide(int a, const double* qa, std::size_t na, int b, const double* qb,
                            std::size_t nb) {
  sync();
  if (a == b || a < 0 || b < 0 || a >= n() || b >= n() || na == 0 || nb == 0 ||
      !scene.robot_pair_enabled(a, b))
    return false;
  if (nb > na) {
    std::swap(a, b);
    std::swap(qa, qb);
    std::swap(na, nb);
  }
  const int da = robots[a].dof, db = robots[b].dof;
  group_lanes.resize(world[b].x.size(), world[b].shapes.size(), world[b].ready.size());
  for (size_t j = 0; j < nb; j += kLanes) {
    const size_t count_b = std::min<size_t>(kLanes, nb - j);
    load_robot(b, qb + j * db, count_b);
    fk(b);
    complete_world(b, group_lanes);
    for (size_t i = 0; i < na; i += kLanes) {
      load_robot(a, qa + i * da, std::min<size_t>(kLanes, na - i));
      fk(a);
      collision::bounds_to_world(robots[a], local[a], world[a]);
      for (size_t l = 0; l < count_b; ++l) {
        broadcast_lane(group_lanes, static_cast<int>(l), group_one);
        // Spare lanes repeat a's last state: a hit there is a hit of that state.
        if (pair_hit(a, world[a], b, group_one, false, kAllLanes, nullptr)) return true;
      }
    }
  }
  return false;
}

std::vector<Contact> Kernel::contacts(const double* q, bool all) {
  sync();
  std::vector<Contact> out;
  const Report rep{&out, all};
  load_composite(q, 1);
  batch_collides(&rep);
  return out;
}

std::vector<Eigen::Vector4d> Kernel::robot_spheres(int robot, const double* q) {
  sync();
  load_robot(robot, q, 1);
  fk(robot);
  const auto& cr = robots[robot];
  complete_world(robot, world[robot]);
  std::vector<Eigen::Vector4d> out;
  alignas(64) float x[kLanes], y[kLanes], z[kLanes];
  for (const auto& part : cr.parts) {
    if (part.link < 0) continue;
    for (int s = part.first; s < part.first + part.count; ++s) {
      world[robot].x[s].store(x);
      world[robot].y[s].store(y);
      world[robot].z[s].store(z);
      out.emplace_back(x[0], y[0], z[0], cr.sr[s]);
    }
  }
  return out;
}

}  // namespace

std::unique_ptr<collision::SimdKernel> collision::make_simd_kernel(const Scene& scene) {
  return std::make_unique<Kernel>(scene);
}

}  // namespace armada

#ifdef ARMADA_SIMD_PLUGIN
extern "C" __attribute__((visibility("default"))) armada::collision::SimdKernel*
armada_simd_kernel_create(const armada::Scene* scene, std::size_t layout) {
  if (layout != armada::collision::layout_fingerprint()) return nullptr;
  return armada::collision::make_simd_kernel(*scene).release();
}
#endif
