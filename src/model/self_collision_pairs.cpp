// The SRDF generator's sampling, as MoveIt's setup assistant does it: a pair of links that never
// touch over many random configurations (or always do) need not be checked.
#include <algorithm>
#include <map>
#include <random>
#include <sstream>

#include "armada/common/error.hpp"
#include "armada/model/urdf_spherize.hpp"

namespace armada {

std::vector<DisabledPair> disabled_collision_pairs(
    const RobotModel& model, const std::vector<std::pair<std::string, std::string>>& adjacent,
    int samples, uint64_t seed) {
  if (samples < 1 || samples > 10'000'000)
    throw Error("srdf", "samples", "must be between 1 and 10,000,000");
  std::vector<DisabledPair> out;
  std::map<std::pair<int, int>, bool> skip;
  for (const auto& [a, b] : adjacent) {
    const int i = model.link_index(a), j = model.link_index(b);
    if (i < 0 || j < 0) continue;
    out.push_back({a, b, "Adjacent"});
    skip[{std::min(i, j), std::max(i, j)}] = true;
  }
  std::vector<std::pair<int, int>> pairs;
  for (const auto& [i, j] : model.self_pairs)
    if (!skip.count({std::min(i, j), std::max(i, j)})) pairs.emplace_back(i, j);
  std::vector<int> contacts(pairs.size(), 0);
  std::mt19937_64 rng(seed);
  std::vector<double> q(model.joints.size());
  std::vector<std::vector<Sphere>> world(model.links.size());
  for (int s = 0; s < samples; ++s) {
    for (size_t k = 0; k < q.size(); ++k)
      q[k] =
          std::uniform_real_distribution<double>(model.joints[k].lower, model.joints[k].upper)(rng);
    const std::vector<Pose> frames = model.frame_poses(q.data());
    for (size_t l = 0; l < model.links.size(); ++l) {
      world[l].clear();
      for (const Sphere& sp : model.links[l].spheres)
        world[l].push_back({frames[model.links[l].frame] * sp.center, sp.radius});
    }
    for (size_t p = 0; p < pairs.size(); ++p) {
      bool touch = false;
      for (const Sphere& a : world[pairs[p].first]) {
        for (const Sphere& b : world[pairs[p].second])
          if ((a.center - b.center).squaredNorm() < (a.radius + b.radius) * (a.radius + b.radius)) {
            touch = true;
            break;
          }
        if (touch) break;
      }
      contacts[p] += touch;
    }
  }
  for (size_t p = 0; p < pairs.size(); ++p)
    if (contacts[p] == 0 || contacts[p] == samples)
      out.push_back({model.links[pairs[p].first].name, model.links[pairs[p].second].name,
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
