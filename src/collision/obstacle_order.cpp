#include "obstacle_order.hpp"

#include <array>
#include <cmath>
#include <cstdint>

#include "simd_kernels.hpp"

namespace armada::collision {
namespace {

// The same 256 configurations for every build: 32 batches of 8 lanes or 16 of 16.
constexpr int kSamples = 256;
constexpr int kBatches = kSamples / simd::kLanes;
constexpr int kWords = kSamples / 64;
using SampleBits = std::array<std::uint64_t, kWords>;

// A fixed generator rather than <random>'s distributions, whose output the standard leaves
// to the library: the order must not depend on the platform.
struct Sampler {
  std::uint64_t state = 0x9e3779b97f4a7c15ull;
  float uniform(double lo, double hi) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const double u = static_cast<double>(state >> 11) * 0x1.0p-53;
    return static_cast<float>(lo + (hi - lo) * u);
  }
};

// Every part of the robot placed, for each batch of samples (sample b * kLanes + l in lane l).
std::vector<SphereBuffer> sample_poses(const RobotModel& model, const CompiledRobot& cr) {
  Sampler sampler;
  std::vector<float> samples;  // sample-major, so that the samples do not depend on kLanes
  for (int i = 0; i < kSamples; ++i)
    for (int j = 0; j < cr.dof; ++j) {
      double lo = model.joints[j].lower, hi = model.joints[j].upper;
      if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi)) lo = -M_PI, hi = M_PI;
      samples.push_back(sampler.uniform(lo, hi));
    }
  std::vector<Frame> frames(cr.steps.size() + 1);
  std::vector<Vf> q(cr.dof);
  std::vector<SphereBuffer> out(kBatches);
  alignas(64) float lanes[simd::kLanes];
  for (int b = 0; b < kBatches; ++b) {
    for (int j = 0; j < cr.dof; ++j) {
      for (int l = 0; l < simd::kLanes; ++l)
        lanes[l] = samples[(b * simd::kLanes + l) * cr.dof + j];
      q[j] = Vf::load(lanes);
    }
    compute_frames(cr, q.data(), frames.data());
    SphereBuffer& buf = out[b];
    buf.resize(cr.sx.size() + cr.parts.size(), cr.exact.size(), cr.parts.size());
    place_bounds(cr, frames.data(), buf);
    for (size_t p = 0; p < cr.parts.size(); ++p)
      place_part(cr, frames.data(), static_cast<int>(p), buf);
  }
  return out;
}

// The samples in which a moving part's spheres (an attachment's cover) touch the obstacle.
template <class Obstacle, class Test>
SampleBits hits_of(const CompiledRobot& cr, const std::vector<SphereBuffer>& poses,
                   const Obstacle& o, Test test) {
  SampleBits bits{};
  const auto ob = lanes_of(o);
  for (int b = 0; b < kBatches; ++b) {
    simd::LaneBits hit = 0;  // every lane, so no early exit
    for (const int p : cr.moving_parts) {
      if (!any(test(bound_at(cr, poses[b], p), ob))) continue;
      for (int s = cr.parts[p].first; s < cr.parts[p].first + cr.parts[p].count; ++s)
        hit |= simd::bits(test(sphere_at(cr, poses[b], s), ob));
    }
    const int bit = b * simd::kLanes;
    bits[bit / 64] |= static_cast<std::uint64_t>(hit) << (bit % 64);
  }
  return bits;
}

int count_new(const SampleBits& hits, const SampleBits& left) {
  int n = 0;
  for (int w = 0; w < kWords; ++w) n += __builtin_popcountll(hits[w] & left[w]);
  return n;
}

// Greedy order, then the obstacle, its id and its box moved together.
template <class Obstacle, class Test>
void reorder(const CompiledRobot& cr, const std::vector<SphereBuffer>& poses,
             std::vector<Obstacle>& obs, std::vector<int>& ids, std::vector<Aabb>& boxes,
             Test test) {
  const size_t n = obs.size();
  std::vector<SampleBits> hits;
  for (const Obstacle& o : obs) hits.push_back(hits_of(cr, poses, o, test));
  SampleBits left;
  left.fill(~std::uint64_t{0});
  std::vector<char> taken(n, 0);
  std::vector<size_t> order;
  while (order.size() < n) {
    size_t best = n;
    int best_new = 0;
    for (size_t i = 0; i < n; ++i) {
      if (taken[i]) continue;
      const int c = count_new(hits[i], left);
      if (c > best_new) best = i, best_new = c;
    }
    if (best == n) break;  // the rest hit no sample not already hit
    taken[best] = 1;
    order.push_back(best);
    for (int w = 0; w < kWords; ++w) left[w] &= ~hits[best][w];
  }
  for (size_t i = 0; i < n; ++i)
    if (!taken[i]) order.push_back(i);
  std::vector<Obstacle> o2;
  std::vector<int> i2;
  std::vector<Aabb> b2;
  for (const size_t i : order) {
    o2.push_back(obs[i]);
    i2.push_back(ids[i]);
    b2.push_back(boxes[i]);
  }
  obs.swap(o2);
  ids.swap(i2);
  boxes.swap(b2);
}

}  // namespace

void order_obstacles_by_hits(const RobotModel& model, CompiledRobot& cr) {
  ObstacleCache& c = cr.obstacles;
  if (c.boxes.size() + c.spheres.size() + c.cylinders.size() + c.capsules.size() < 2) return;
  const std::vector<SphereBuffer> poses = sample_poses(model, cr);
  reorder(cr, poses, c.boxes, c.box_ids, c.box_aabbs,
          [](const SphereBatch& s, const BoxLanes& o) { return sphere_vs_box(s, o); });
  reorder(cr, poses, c.spheres, c.sphere_ids, c.sphere_aabbs,
          [](const SphereBatch& s, const SphereObstacle& o) { return sphere_vs(s, o); });
  reorder(cr, poses, c.cylinders, c.cylinder_ids, c.cylinder_aabbs,
          [](const SphereBatch& s, const AxisLanes& o) { return sphere_vs_cylinder(s, o); });
  reorder(cr, poses, c.capsules, c.capsule_ids, c.capsule_aabbs,
          [](const SphereBatch& s, const AxisLanes& o) { return sphere_vs_capsule(s, o); });
}

}  // namespace armada::collision
