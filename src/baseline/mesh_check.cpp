// FCL distance queries on the links' meshes. A pair's exact distance is asked only when its
// bounding boxes are nearer than the best so far, so a state costs a few mesh distances.
#include "armada/baseline/mesh_check.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "armada/baseline/fcl_geometry.hpp"
#include "armada/collision/motion.hpp"
#include "armada/common/error.hpp"
#include "armada/model/solid.hpp"

namespace armada {

namespace {

struct Body {
  int robot = 0, link = 0;                        // link: index in the model's links
  std::unique_ptr<fcl::CollisionObjectd> object;  // the mesh in the link's frame
};

double aabb_distance(const fcl::AABBd& a, const fcl::AABBd& b) {
  const Eigen::Vector3d gap =
      (a.min_ - b.max_).cwiseMax(b.min_ - a.max_).cwiseMax(Eigen::Vector3d::Zero());
  return gap.norm();
}

}  // namespace

struct MeshChecker::Impl {
  const Scene* scene = nullptr;
  std::vector<Body> links;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> obstacles;
  size_t links_without_mesh = 0;

  std::string link_name(const Body& b) const {
    const SceneRobot& r = scene->robots()[b.robot];
    return r.name + "/" + r.model->links[b.link].name;
  }

  // Distance, or 0 and a contact; only below `bound` (else `bound` is returned unchanged).
  static double distance_below(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, double bound,
                               bool& touching) {
    touching = false;
    if (aabb_distance(a->getAABB(), b->getAABB()) >= bound) return bound;
    fcl::CollisionRequestd creq;
    fcl::CollisionResultd cres;
    if (fcl::collide(a, b, creq, cres) > 0) {
      touching = true;
      return 0;
    }
    fcl::DistanceRequestd dreq;
    fcl::DistanceResultd dres;
    return std::min(bound, std::max(0.0, fcl::distance(a, b, dreq, dres)));
  }
};

MeshChecker::MeshChecker(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  impl_->scene = &scene;
  // Robots of one model share its meshes: each file is read once.
  std::map<std::pair<const RobotModel*, int>, std::shared_ptr<fcl::CollisionGeometryd>> read;
  for (int r = 0; r < static_cast<int>(scene.robots().size()); ++r) {
    const RobotModel& model = *scene.robots()[r].model;
    for (int l = 0; l < static_cast<int>(model.links.size()); ++l) {
      const LinkInfo& link = model.links[l];
      if (link.mesh.empty()) {
        impl_->links_without_mesh += !link.spheres.empty();
        continue;
      }
      std::shared_ptr<fcl::CollisionGeometryd>& geometry = read[{&model, l}];
      if (!geometry) {
        const std::string path =
            resolve_mesh_path(model.mesh_source, link.mesh, "link '" + link.name + "' <visual> mesh");
        const TriangleMesh mesh = read_mesh_file(path, link.mesh_scale, link.mesh_origin);
        auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
        bvh->beginModel(static_cast<int>(mesh.triangles.size()),
                        static_cast<int>(mesh.vertices.size()));
        for (const auto& t : mesh.triangles)
          bvh->addTriangle(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
        bvh->endModel();
        geometry = bvh;
      }
      Body body;
      body.robot = r;
      body.link = l;
      body.object = std::make_unique<fcl::CollisionObjectd>(geometry);
      impl_->links.push_back(std::move(body));
    }
  }
  for (const Obstacle& o : scene.obstacles()) {
    auto object = std::make_unique<fcl::CollisionObjectd>(fcl_geometry(o.shape));
    object->setTransform(o.pose);
    object->computeAABB();
    impl_->obstacles.push_back(std::move(object));
  }
}

MeshChecker::~MeshChecker() = default;

double MeshChecker::clearance(const double* q, Contact* nearest) {
  Impl& m = *impl_;
  const Scene& scene = *m.scene;
  std::vector<std::vector<Pose>> poses(scene.robots().size());
  for (size_t r = 0; r < scene.robots().size(); ++r) {
    const SceneRobot& robot = scene.robots()[r];
    poses[r] = robot.model->link_poses(q + robot.offset);
  }
  for (Body& b : m.links) {
    b.object->setTransform(scene.robots()[b.robot].base * poses[b.robot][b.link]);
    b.object->computeAABB();
  }
  double best = std::numeric_limits<double>::infinity();
  Contact pair{ContactKind::kEnvironment, "", ""};
  auto consider = [&](fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, ContactKind kind,
                      const std::string& first, const std::string& second) {
    bool touching = false;
    const double d = Impl::distance_below(a, b, best, touching);
    if (d < best || (touching && best > 0)) {
      best = d;
      pair = {kind, first, second};
    }
    return touching;
  };
  // Stops at the first contact: a trajectory that touches is refused there.
  [&] {
    for (size_t i = 0; i < m.links.size(); ++i) {
      Body& a = m.links[i];
      // A link fixed to the base never moves: its contact with what the arm stands on is the
      // mount, and no motion can change it.
      const bool moves = scene.robots()[a.robot].model->links[a.link].frame != 0;
      for (size_t o = 0; moves && o < m.obstacles.size(); ++o)
        if (scene.robot_obstacle_enabled(a.robot, static_cast<int>(o)) &&
            consider(a.object.get(), m.obstacles[o].get(), ContactKind::kEnvironment,
                     m.link_name(a), scene.obstacles()[o].name))
          return;
      for (size_t j = i + 1; j < m.links.size(); ++j) {
        Body& b = m.links[j];
        const bool same = a.robot == b.robot;
        if (!same && !scene.robot_pair_enabled(a.robot, b.robot)) continue;
        if (!scene.link_pair_enabled(a.robot, a.link, b.robot, b.link)) continue;
        if (consider(a.object.get(), b.object.get(),
                     same ? ContactKind::kSelf : ContactKind::kRobot, m.link_name(a),
                     m.link_name(b)))
          return;
      }
    }
  }();
  if (nearest) *nearest = pair;
  return best;
}

MeshCheckResult MeshChecker::check(const std::vector<std::vector<double>>& states, double dt,
                                   double resolution) {
  if (!(resolution > 0 && resolution <= 1))
    throw Error("mesh check", "resolution", "must be in (0, 1] rad");
  MeshCheckResult result;
  result.links_without_mesh = impl_->links_without_mesh;
  auto visit = [&](const std::vector<double>& q, double t) {
    Contact c{ContactKind::kEnvironment, "", ""};
    const double d = clearance(q.data(), &c);
    ++result.states;
    if (d < result.min_clearance) {
      result.min_clearance = d;
      result.nearest = c;
      result.contact_time = t;
    }
    return d > 0;
  };
  std::vector<double> between(states.empty() ? 0 : states.front().size());
  for (size_t k = 0; k < states.size(); ++k) {
    if (!visit(states[k], k * dt)) {
      result.collision_free = false;
      return result;
    }
    if (k + 1 == states.size()) break;
    const int n =
        motion_state_count(*impl_->scene, states[k].data(), states[k + 1].data(), resolution);
    for (int s = 1; s < n; ++s) {
      const double f = static_cast<double>(s) / n;
      for (size_t j = 0; j < between.size(); ++j)
        between[j] = states[k][j] + f * (states[k + 1][j] - states[k][j]);
      if (!visit(between, (k + f) * dt)) {
        result.collision_free = false;
        return result;
      }
    }
  }
  return result;
}

}  // namespace armada
