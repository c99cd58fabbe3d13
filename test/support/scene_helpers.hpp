#pragma once
// Configurations the checker tests share: named poses and per-robot edits of composite ones.
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "armada/collision/checker.hpp"
#include "armada/scene/scene.hpp"

namespace armada {

// Both arms of panda_two reaching forward across the gap between their bases.
inline const std::vector<double> kReach = {0, 1.0, 0, -0.5, 0, 1.5, 0};
// A panda configuration folding link5 into link2 (self-collision only).
inline const std::vector<double> kFolded = {2.03, 0.487, 1.73, -3.0, -1.35, 2.37, 0.575};

// For panda_two: a ball named "barrier" beside panda0's shoulder. panda0's link1 carries spheres
// 0.08 m off the joint-1 axis that move with joint 1 only, so the ball blocks every configuration
// with |q1| below about 0.5 whatever the other joints do: q1 = -1.2 and q1 = +1.2 then lie in
// different components of free space.
Obstacle shoulder_barrier();

// Obstacles by name, unrotated, centred at `centre` (world frame).
Obstacle sphere_obstacle(const std::string& name, const Eigen::Vector3d& centre, double radius);
Obstacle box_obstacle(const std::string& name, const Eigen::Vector3d& size,
                      const Eigen::Vector3d& centre);

// The named pose of a pose file (a test failure, and zeros, when it is missing).
std::vector<double> named_pose(const Scene& scene, const std::string& file,
                               const std::string& name);
// A configuration of one robot, uniform within its joint limits.
std::vector<double> random_robot_config(const RobotModel& model, std::mt19937_64& rng);
// A composite configuration: every robot's, in scene order.
std::vector<double> random_config(const Scene& scene, std::mt19937_64& rng);

// A checker by backend name: "simd", "fcl", else the double-precision reference.
std::unique_ptr<CollisionChecker> make_backend(const std::string& backend, const Scene& scene);

// panda_four_bins plans in the paper's discrete mode in tests: its named poses clear the bins'
// walls by 28 um to 0.3 mm, and certified planning between them rarely succeeds within a test's
// budget (README, "Between samples"). Other scenes keep certified motion checks.
void discrete_for_bins(CollisionChecker& checker);

// Composite configuration q with robot r's joints replaced by q_robot.
std::vector<double> with_robot(const Scene& scene, std::vector<double> q, int r,
                               const std::vector<double>& q_robot);
// Robot r's joints of a composite configuration.
std::vector<double> robot_part(const Scene& scene, const std::vector<double>& q, int r);

}  // namespace armada
