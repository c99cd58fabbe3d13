#pragma once
// armada/LinkPoseGoal -> armada::PoseTarget, checked: a known robot and link, a finite pose
// within the workspace, tolerances finite and non-negative (0: the defaults).
#include <armada/LinkPoseGoal.h>

#include <string>

#include "armada/planning/pose_goal.hpp"

namespace armada_ros {

armada::PoseTarget to_pose_target(const armada::LinkPoseGoal& msg, const armada::Scene& scene,
                                  const std::string& source, const std::string& field);

}  // namespace armada_ros
