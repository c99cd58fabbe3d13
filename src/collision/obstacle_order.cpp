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

// Per obstacle, per moving part (in cr.moving_parts order): the samples in which the part's
// spheres (an attachment's cover) touch the obstacle.
template <class Obstacle, class Test>
std::vector<std::vector<SampleBits>> part_hits(const CompiledRobot& cr,
                                               const std::vector<SphereBuffer>& poses,
                                               const std::vector<Obstacle>& obs, Test test) {
  std::vector<std::vector<SampleBits>> out;
  for (const Obstacle& o : obs) {
    const auto ob = lanes_of(o);
    std::vector<SampleBits> per_part;
    for (const int p : cr.moving_parts) {
      SampleBits bits{};
      for (int b = 0; b < kBatches; ++b) {
        if (!any(test(bound_at(cr, poses[b], p), ob))) continue;
        simd::LaneBits hit = 0;  // every lane, so no early exit
        for (int s = cr.parts[p].first; s < cr.parts[p].first + cr.parts[p].count; ++s)
          hit |= simd::bits(test(sphere_at(cr, poses[b], s), ob));
        const int bit = b * simd::kLanes;
        bits[bit / 64] |= static_cast<std::uint64_t>(hit) << (bit % 64);
      }
      per_part.push_back(bits);
    }
    out.push_back(per_part);
  }
  return out;
}

int count_new(const SampleBits& hits, const SampleBits& left) {
  int n = 0;
  for (int w = 0; w < kWords; ++w) n += __builtin_popcountll(hits[w] & left[w]);
  return n;
}

SampleBits any_part(const std::vector<SampleBits>& per_part) {
  SampleBits bits{};
  for (const SampleBits& b : per_part)
    for (int w = 0; w < kWords; ++w) bits[w] |= b[w];
  return bits;
}

// Greedy set cover: indices of `hits`, next the one hitting most samples none before it hits,
// until no one adds any (or `limit` are chosen, or one adds fewer than `least`).
std::vector<size_t> greedy_cover(const std::vector<SampleBits>& hits, size_t limit, int least) {
  const size_t n = hits.size();
  SampleBits left;
  left.fill(~std::uint64_t{0});
  std::vector<char> taken(n, 0);
  std::vector<size_t> order;
  while (order.size() < std::min(n, limit)) {
    size_t best = n;
    int best_new = std::max(0, least - 1);
    for (size_t i = 0; i < n; ++i) {
      if (taken[i]) continue;
      const int c = count_new(hits[i], left);
      if (c > best_new) best = i, best_new = c;
    }
    if (best == n) break;
    taken[best] = 1;
    order.push_back(best);
    for (int w = 0; w < kWords; ++w) left[w] &= ~hits[best][w];
  }
  return order;
}

// Greedy order, then the obstacle, its id, its box and its part hits moved together.
template <class Obstacle>
void reorder(std::vector<Obstacle>& obs, std::vector<int>& ids, std::vector<Aabb>& boxes,
             std::vector<std::vector<SampleBits>>& hits) {
  const size_t n = obs.size();
  std::vector<SampleBits> any_hits;
  for (const auto& per_part : hits) any_hits.push_back(any_part(per_part));
  std::vector<size_t> order = greedy_cover(any_hits, n, 1);
  std::vector<char> taken(n, 0);
  for (const size_t i : order) taken[i] = 1;
  for (size_t i = 0; i < n; ++i)  // the rest hit no sample not already hit
    if (!taken[i]) order.push_back(i);
  auto permute = [&](auto& v) {
    std::remove_reference_t<decltype(v)> out;
    for (const size_t i : order) out.push_back(v[i]);
    v.swap(out);
  };
  permute(obs);
  permute(ids);
  permute(boxes);
  permute(hits);
}

// The likely hits: a few (link part, obstacle) pairs, each catching a good share of the
// samples the ones before it miss. Link parts only: an attachment meets an obstacle shape to
// shape, which the full pass does.
constexpr size_t kMostLikely = 4;
constexpr int kLeastShare = kSamples / 16;

}  // namespace

void order_obstacles_by_hits(const RobotModel& model, CompiledRobot& cr) {
  ObstacleCache& c = cr.obstacles;
  c.likely_hits.clear();
  if (c.boxes.size() + c.spheres.size() + c.cylinders.size() + c.capsules.size() == 0) return;
  const std::vector<SphereBuffer> poses = sample_poses(model, cr);
  auto box_hits = part_hits(cr, poses, c.boxes, BoxTest{});
  auto sphere_hits = part_hits(cr, poses, c.spheres, SphereTest{});
  auto cylinder_hits = part_hits(cr, poses, c.cylinders, CylinderTest{});
  auto capsule_hits = part_hits(cr, poses, c.capsules, CapsuleTest{});
  reorder(c.boxes, c.box_ids, c.box_aabbs, box_hits);
  reorder(c.spheres, c.sphere_ids, c.sphere_aabbs, sphere_hits);
  reorder(c.cylinders, c.cylinder_ids, c.cylinder_aabbs, cylinder_hits);
  reorder(c.capsules, c.capsule_ids, c.capsule_aabbs, capsule_hits);

  // Every (link part, obstacle) pair, then the few that cover the most samples.
  std::vector<LikelyHit> pairs;
  std::vector<SampleBits> pair_bits;
  auto add = [&](ObstacleKind kind, const std::vector<std::vector<SampleBits>>& hits) {
    for (size_t o = 0; o < hits.size(); ++o)
      for (size_t k = 0; k < cr.moving_parts.size(); ++k) {
        const int p = cr.moving_parts[k];
        if (cr.parts[p].exact >= 0) continue;
        pairs.push_back({p, kind, static_cast<int>(o)});
        pair_bits.push_back(hits[o][k]);
      }
  };
  add(ObstacleKind::kBox, box_hits);
  add(ObstacleKind::kSphere, sphere_hits);
  add(ObstacleKind::kCylinder, cylinder_hits);
  add(ObstacleKind::kCapsule, capsule_hits);
  for (const size_t i : greedy_cover(pair_bits, kMostLikely, kLeastShare))
    c.likely_hits.push_back(pairs[i]);
}

}  // namespace armada::collision
