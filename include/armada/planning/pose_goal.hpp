#pragma once
// Goals given as a link pose, as MoveIt users give them: collision-free inverse kinematics of one
// robot of the scene, the other robots where a composite state puts them.
#include <string>
#include <vector>

#include "armada/collision/checker.hpp"
#include "armada/model/inverse_kinematics.hpp"

namespace armada {

struct PoseTarget {
  int robot = 0;
  std::string link;
  Pose pose = Pose::Identity();         // of the link's frame, in the world frame
  double position_tolerance = 1e-4;     // m
  double orientation_tolerance = 1e-3;  // rad; pi or more: position only
};

struct PoseGoal {
  bool found = false;
  std::vector<double> state;  // composite: `around` with the robot's joints solved
  double position_error = 0, orientation_error = 0;
  int attempts = 0;
  std::string message;  // why not, naming the field
};

// `around`: a composite state giving the other robots (and the robot's own seed, tried first).
// Throws armada::Error (source `field`) on a bad robot, link, pose or tolerance; an unreachable
// or only-in-collision target is a PoseGoal with found == false and the reason. A target
// farther from the robot's base than its chain reaches is refused before any search.
PoseGoal solve_pose_goal(CollisionChecker& checker, const PoseTarget& target,
                         const std::vector<double>& around, IkOptions options,
                         const std::string& field);

// Every target in turn, each robot solved around `goal` with the robots of earlier targets at
// their solutions. The message of a failure names the target (`field`[i]).
PoseGoal solve_pose_goals(CollisionChecker& checker, const std::vector<PoseTarget>& targets,
                          const std::vector<double>& goal, const IkOptions& options,
                          const std::string& field);

}  // namespace armada
