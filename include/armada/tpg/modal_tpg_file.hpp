#pragma once
// The multi-modal TPG in a file: the "armada-tpg-1" format (tpg_file.hpp) with one more member,
// "modes", that readers of the plain format pass over:
//   "modes": {"gripper_link": "panda_hand", "gripper_links": ["panda_leftfinger", ...],
//     "objects": [{"name": "brick_0", "shape": {"type": "box", "size": [x, y, z]},
//                  "source": [x, y, z, qx, qy, qz, qw]}, ...],
//     "changes": [{"robot": 0, "node": 12, "attach": true, "object": 3,
//                  "pose": [x, y, z, qx, qy, qz, qw]}, ...],   attach: the part in the gripper
//                                                               frame; detach: its world pose
//     "skills": [{"robot": 0, "first": 40, "last": 52, "name": "press"}, ...],
//     "touches": [{"robot": 0, "first": 5, "last": 12, "object": 3}, ...],   phases first..last-1
//     "lines": [{"robot": 0, "first": 5, "last": 12}, ...],   the straight moves, phases as above
//     "steps": [{"step": 0, "robot": 0, "gate": 1, "approach_first": 5, "attach": 12,
//                "detach": 30, "descent_first": 22, "last": 40}, ...]}   plan order; -1: none
// modal_tpg.hpp says what each field means.
#include <string>
#include <utility>
#include <vector>

#include "armada/common/json.hpp"
#include "armada/scene/scene.hpp"
#include "armada/tpg/modal_tpg.hpp"

namespace armada {

std::string modal_tpg_json(const Scene& scene, const std::string& label, const ModalTpg& tpg,
                           const std::vector<std::pair<std::string, double>>& stats = {});

// Whether a parsed TPG file holds the "modes" member (a multi-modal graph).
bool tpg_json_has_modes(const Json& doc);

// Reads the file back for `scene` (as tpg_from_json) and its modes: indices in range, every
// robot's changes in node order taking and releasing one part at a time, skills and touches
// within their robot's nodes, shapes and poses valid. Throws armada::Error naming `source` and
// the field.
ModalTpg modal_tpg_from_json(const Scene& scene, const std::string& text,
                             const std::string& source);
ModalTpg modal_tpg_from_json(const Scene& scene, const Json& doc, const std::string& source);

}  // namespace armada
