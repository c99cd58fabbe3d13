// The SRDF generator's sampling, as MoveIt's setup assistant does it: a pair of links whose
// geometry never touches over many random configurations (or always does) need not be checked.
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/narrowphase/collision.h>

#include <algorithm>
#include <memory>
#include <random>
#include <set>
#include <sstream>

#include "armada/common/error.hpp"
#include "armada/model/urdf_spherize.hpp"

namespace armada {

std::vector<DisabledPair> disabled_collision_pairs(
    const RobotModel& model, const std::vector<LinkSphereReport>& links,
    const std::vector<std::pair<std::string, std::string>>& adjacent, int samples,
    uint64_t seed) {
  if (samples < 1 || samples > 10'000'000)
    throw Error("srdf", "samples", "must be between 1 and 10,000,000");
  std::vector<DisabledPair> out;
  std::set<std::pair<std::string, std::string>> skip;
  for (const auto& [a, b] : adjacent) {
    out.push_back({a, b, "Adjacent"});
    skip.insert({a, b});
    skip.insert({b, a});
  }
  // Each link's geometry once, as an FCL mesh in its link frame.
  struct Body {
    int link;  // in model.links
    std::unique_ptr<fcl::CollisionObjectd> object;
  };
  std::vector<Body> bodies;
  for (const LinkSphereReport& l : links) {
    const int index = model.link_index(l.link);
    if (index < 0 || l.surface.triangles.empty()) continue;
    auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    bvh->beginModel(static_cast<int>(l.surface.triangles.size()),
                    static_cast<int>(l.surface.vertices.size()));
    for (const auto& t : l.surface.triangles)
      bvh->addTriangle(l.surface.vertices[t[0]], l.surface.vertices[t[1]],
                       l.surface.vertices[t[2]]);
    bvh->endModel();
    bodies.push_back({index, std::make_unique<fcl::CollisionObjectd>(bvh)});
  }
  std::vector<std::pair<size_t, size_t>> pairs;
  for (size_t i = 0; i < bodies.size(); ++i)
    for (size_t j = i + 1; j < bodies.size(); ++j)
      if (!skip.count({model.links[bodies[i].link].name, model.links[bodies[j].link].name}))
        pairs.emplace_back(i, j);
  std::vector<int> contacts(pairs.size(), 0);
  std::mt19937_64 rng(seed);
  std::vector<double> q(model.joints.size());
  const fcl::CollisionRequestd request;
  for (int s = 0; s < samples; ++s) {
    for (size_t k = 0; k < q.size(); ++k)
      q[k] = std::uniform_real_distribution<double>(model.joints[k].lower,
                                                    model.joints[k].upper)(rng);
    const std::vector<Pose> poses = model.link_poses(q.data());
    for (Body& b : bodies) {
      b.object->setTransform(poses[b.link]);
      b.object->computeAABB();
    }
    for (size_t p = 0; p < pairs.size(); ++p) {
      fcl::CollisionResultd result;
      contacts[p] += fcl::collide(bodies[pairs[p].first].object.get(),
                                  bodies[pairs[p].second].object.get(), request, result) > 0;
    }
  }
  for (size_t p = 0; p < pairs.size(); ++p)
    if (contacts[p] == 0 || contacts[p] == samples)
      out.push_back({model.links[bodies[pairs[p].first].link].name,
                     model.links[bodies[pairs[p].second].link].name,
                     contacts[p] == 0 ? "Never" : "Always"});
  return out;
}

namespace {
std::string xml_escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '"')
      out += "&quot;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}
}  // namespace

std::string srdf_text(const std::string& robot, const std::vector<DisabledPair>& pairs,
                      int samples) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n"
      << "<!-- Written by armada spherize: adjacent links, and link pairs never or always in\n"
      << "     contact over " << samples << " random configurations within the joint limits. -->\n"
      << "<robot name=\"" << xml_escaped(robot) << "\">\n";
  for (const auto& p : pairs)
    out << "  <disable_collisions link1=\"" << xml_escaped(p.link1) << "\" link2=\""
        << xml_escaped(p.link2) << "\" reason=\"" << p.reason << "\"/>\n";
  out << "</robot>\n";
  return out.str();
}

}  // namespace armada
