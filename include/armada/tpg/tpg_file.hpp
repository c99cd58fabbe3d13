#pragma once
// The TPG file format, "armada-tpg-1" (JSON; README, "Temporal plan graphs"):
//   {"format": "armada-tpg-1", "scene": "<as given>", "dt": 0.1,
//    "robots": [{"name": "panda0", "joints": ["panda_joint1", ...], "nodes": [[q...], ...]}, ...],
//    "edges": [[i, a, j, b], ...],   type-2 only: robot j may not reach node b before robot i
//                                    has reached node a
//    "makespan": 8.8, "stats": {...}}
// Readers need format, dt, robots and edges; makespan and stats are informative.
#include <string>
#include <utility>
#include <vector>

#include "armada/common/json.hpp"
#include "armada/scene/scene.hpp"
#include "armada/tpg/graph.hpp"

namespace armada {

// `stats`: name and value pairs written into "stats" (numbers).
std::string tpg_json(const Scene& scene, const std::string& scene_label,
                     const Tpg& graph,
                     const std::vector<std::pair<std::string, double>>& stats = {});

// Reads the format back for `scene`: robots and joints must be the scene's, in its order, and the
// graph must pass validate_tpg. Throws armada::Error naming `source` and the field.
Tpg tpg_from_json(const Scene& scene, const std::string& text,
                                const std::string& source);
// The same from the parsed document (a reader that also reads other members parses once).
Tpg tpg_from_json(const Scene& scene, const Json& doc, const std::string& source);

}  // namespace armada
