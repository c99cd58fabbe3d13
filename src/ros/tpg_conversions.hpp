#pragma once
// Temporal plan graphs -> armada/TemporalPlanGraph messages and RViz markers.
#include <armada/ModalPlanGraph.h>
#include <armada/TemporalPlanGraph.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>

#include "armada/scene/scene.hpp"
#include "armada/tpg/graph.hpp"
#include "armada/tpg/modal_tpg.hpp"

namespace armada_ros {

// Per robot its nodes as a JointTrajectory (joints "robot/joint"; time_from_start = the node's
// time in the earliest schedule), the edges flattened four numbers each.
armada::TemporalPlanGraph to_msg(const armada::Tpg& graph, const armada::Scene& scene);

// The graph as above, with its parts, mode changes, skills, touches and lines.
armada::ModalPlanGraph to_msg(const armada::ModalTpg& tpg, const armada::Scene& scene);

// The message back to a modal graph of `scene`: its graph as below; objects as obstacles the
// scene takes; changes, touches naming the objects; then the core's rules (validate_modal_tpg).
// Throws RequestError or armada::Error (both INVALID_REQUEST) naming the field.
armada::ModalTpg from_msg(const armada::ModalPlanGraph& msg, const armada::Scene& scene,
                          const std::string& source);

// The message back to a graph of `scene`: robot_names in scene order, each robot's joints
// "robot/joint" once (any order), finite positions within the joints' limits, edges four numbers
// each; then the core's structural rules (validate_tpg: no cycle, ...). Anything else throws a
// RequestError (INVALID_REQUEST, or INVALID_ROBOT_OR_JOINT for names) naming the field.
armada::Tpg from_msg(const armada::TemporalPlanGraph& msg, const armada::Scene& scene,
                     const std::string& source);

// Each robot's end-effector path through its nodes as a line strip (namespace "tpg_paths"), and
// every type-2 edge as an arrow from the source node's end-effector position to the target's
// ("tpg_edges"); the first marker deletes the previous graph's.
visualization_msgs::MarkerArray tpg_markers(const armada::Tpg& graph, const armada::Scene& scene);

}  // namespace armada_ros
