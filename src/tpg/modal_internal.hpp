#pragma once
// Internal to the tpg layer: what the multi-modal TPG's construction and its shortcutting share:
// axis-aligned boxes that pass pairs of phases over before the certified checks, and what an arm
// carries in each phase.
#include <limits>
#include <vector>

#include "armada/scene/scene.hpp"
#include "armada/tpg/modal_tpg.hpp"

namespace armada::tpg {

struct Box {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  void add(const Eigen::Vector3d& c, double r) {
    lo = lo.cwiseMin(c - Eigen::Vector3d::Constant(r));
    hi = hi.cwiseMax(c + Eigen::Vector3d::Constant(r));
  }
  void add(const Box& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  bool meets(const Box& b) const {
    return (lo.array() <= b.hi.array()).all() && (b.lo.array() <= hi.array()).all();
  }
};

// How far a sphere may leave the straight line between its positions at two consecutive nodes,
// whose joints differ by at most theta = dt * max_velocity (L1) of one arm: about R theta^2 / 8
// for a radius R up to 1.2 m, taken generously (5 mm at 0.1 rad). The boxes only pass pairs
// over before the certified checks, so they must not be too small.
double phase_bulge(double dt, double max_velocity);

// A bounding radius of a part about its pose's origin.
double part_radius(const Shape& s);

// What robot r carries in each of its phases (one entry per node; the last phase lasts for
// ever): the part (-1: none) and its grasp in the gripper frame.
struct PhaseModes {
  std::vector<int> held;
  std::vector<Pose> grasp;
};
PhaseModes phase_modes(const ModalTpg& tpg, int robot);

// One box per phase of `nodes` (a single node: one box), holding the robot's spheres at both of
// its ends and the bounding sphere of the part it carries there, grown by `bulge`. held and
// grasp give the phase's part as PhaseModes does (-1: none); parts index `objects`.
std::vector<Box> phase_boxes(const SceneRobot& robot, const std::string& gripper_link,
                             const std::vector<TpgObject>& objects,
                             const std::vector<std::vector<double>>& nodes,
                             const std::vector<int>& held, const std::vector<Pose>& grasp,
                             double bulge);

}  // namespace armada::tpg
