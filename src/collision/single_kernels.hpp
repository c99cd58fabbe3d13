#pragma once
// Internal: the single-configuration kernels. One configuration fills no batch, so here the
// lanes hold spheres instead: a robot's sphere centres lie in plain float arrays and every test
// takes eight spheres at once. Same geometry and same pair rules as the batch kernels.
#include <cstdint>
#include <vector>

#include "armada/simd/trig.hpp"
#include "simd_robot.hpp"

namespace armada::collision {

// A robot at one configuration: sphere centres and part bounds, padded by one register of
// far-away entries so that loads past the end never collide.
struct SingleBuffer {
  std::vector<float> x, y, z;     // spheres
  std::vector<float> bx, by, bz;  // part bounds
  std::vector<float> shapes;      // exact shapes: 12 floats (row-major 3x4 pose) each
  // The box around every part bound; set by single_to_world (world frame), which every
  // robot-robot pair of the configuration then shares.
  Aabb box{};
  void resize(size_t spheres, size_t parts, size_t exact) {
    for (auto* v : {&x, &y, &z}) v->assign(spheres + simd::kLanes, kFar);
    for (auto* v : {&bx, &by, &bz}) v->assign(parts + simd::kLanes, kFar);
    shapes.assign(exact * 12, 0.0f);
  }
  static constexpr float kFar = 1e6f;
};

// Padded copies of the robot's constant sphere data for lane-wise loads.
struct SingleLayout {
  std::vector<float> lx, ly, lz, r;          // spheres in their part's frame, radii
  std::vector<float> br;                     // part bound radii
  std::vector<std::uint64_t> self_partners;  // per part i: parts j > i checked against it
  std::uint64_t moving = 0;                  // parts not fixed to the base
  std::vector<int> all_parts;                // 0, 1, ..., parts - 1
  void build(const CompiledRobot& cr);
};

// Pose of every FK frame, row-major 3x4, for one configuration q (floats, robot's joints).
void single_frames(const CompiledRobot& cr, const float* q, std::vector<float>& frames);
// Sphere centres, bounds and exact shapes in the base frame.
void single_place(const CompiledRobot& cr, const SingleLayout& layout,
                  const std::vector<float>& frames, SingleBuffer& out);
// Also sets out.box (needs `layout` for the bound radii).
void single_to_world(const CompiledRobot& cr, const SingleLayout& layout, const SingleBuffer& in,
                     SingleBuffer& out);

bool single_self_collides(const CompiledRobot& cr, const SingleLayout& layout,
                          const SingleBuffer& b);
bool single_env_collides(const CompiledRobot& cr, const SingleLayout& layout,
                         const SingleBuffer& b);
// partners[i]: parts of robot b checked against part i of robot a. a and b come from
// single_to_world (their boxes are read).
bool single_pair_collides(const CompiledRobot& ra, const SingleLayout& la, const SingleBuffer& a,
                          const CompiledRobot& rb, const SingleLayout& lb, const SingleBuffer& b,
                          const std::vector<std::uint64_t>& partners);

}  // namespace armada::collision
