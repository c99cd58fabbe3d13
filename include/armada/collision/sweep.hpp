#pragma once
// How far robot geometry can travel along a straight joint-space motion: the bound that makes a
// motion check hold between the states it checks, not only at them (README, "Between samples").
//
// A body is a link's collision spheres or an attached object. For a body and joint j of its
// robot, rate[j] bounds the distance of any point of the body from joint j's axis, over every
// configuration (metres; 1 for a prismatic joint, whose points all move with it). Along the
// straight motion a -> b a point's speed is at most sum_j |dq_j/dt| times its distance from
// axis j (revolute) or |dq_j/dt| (prismatic), so it travels at most
//   travel = sum_j |b_j - a_j| rate[j],
// and within a part [t - h, t + h] of the motion (t in [0, 1]) no point is further than
// travel * h from where it is at t. A body inflated by that margin and found free at t is free
// over the whole part: the certified motion check (checker.hpp) rests on this alone.
//
// The bound on the distance from an axis walks the chain from the joint to the body: the first
// offset counts only its part across the axis (rotating about the axis does not change it), every
// later offset its whole length (plus a prismatic joint's travel), then the body's own extent.
#include <vector>

#include "armada/scene/scene.hpp"

namespace armada {

struct SweepRates {
  // [robot][link * dof + joint]; zero for joints that do not move the link.
  std::vector<std::vector<double>> link;
  // [scene attachment][joint of its robot].
  std::vector<std::vector<double>> attachment;
};
SweepRates sweep_rates(const Scene& scene);  // bodies grown by the scene's padding

// One robot model's link rates, [link * dof + joint] (links without spheres get zeros), for
// spheres grown by `padding`.
std::vector<double> link_sweep_rates(const RobotModel& model, double padding = 0);

// Distance bound of a point set from joint j's axis: the set is the ball (centre in FK frame
// `frame`, radius) of the model; 0 when joint j does not move that frame, 1 when prismatic.
// Mimic joints that follow j at multiplier m add m times their own rate.
double sweep_rate(const RobotModel& model, int joint, int frame, const Eigen::Vector3d& centre,
                  double radius);

// Per body, the margin by which it is inflated for one checked state (metres).
struct BodyMargins {
  std::vector<std::vector<double>> link;  // [robot][link]
  std::vector<double> attachment;         // [scene attachment]
};

// How far each body travels along a -> b (composite configurations; a robot whose joints do
// not change travels 0). `robot` >= 0 restricts the motion to that robot: a and b then hold
// only its joints, and the other robots' bodies get 0.
void sweep_travel(const Scene& scene, const SweepRates& rates, const double* a, const double* b,
                  int robot, BodyMargins& out);
double largest(const BodyMargins& m);
// out shaped like `like`, all zero.
void zero_margins(const BodyMargins& like, BodyMargins& out);
// out = max(out, travel * h) for every body (out shaped like travel).
void raise_margins(const BodyMargins& travel, double h, BodyMargins& out);

// The bounding radius of a shape about its own origin.
double shape_extent(const Shape& shape);

}  // namespace armada
