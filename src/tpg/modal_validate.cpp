// The rules a multi-modal TPG from outside must keep (modal_tpg.hpp, validate_modal_tpg).
#include <algorithm>
#include <string>

#include "armada/common/error.hpp"
#include "armada/tpg/modal_tpg.hpp"

namespace armada {
namespace {

std::string item(const std::string& list, std::size_t k) {
  return list + "[" + std::to_string(k) + "]";
}

}  // namespace

void validate_modal_tpg(const Scene& scene, const ModalTpg& tpg, const std::string& source,
                        const std::string& prefix) {
  const auto fail = [&](const std::string& field, const std::string& what) {
    throw Error(source, prefix + field, what);
  };
  const int robots = tpg.graph.robot_count();
  const auto name_of = [&](int r) { return scene.robots()[r].name; };
  const auto robot_in_range = [&](int r, const std::string& where) {
    if (r < 0 || r >= robots)
      fail(where + ".robot", "is not a robot index (0.." + std::to_string(robots - 1) + ")");
  };
  const auto node_in_range = [&](int r, int node, const std::string& field) {
    if (node < 0 || node >= tpg.graph.node_count(r))
      fail(field, std::to_string(node) + " is not a node of " + name_of(r) + " (0.." +
                      std::to_string(tpg.graph.node_count(r) - 1) + ")");
  };
  const int objects = static_cast<int>(tpg.objects.size());
  const auto object_in_range = [&](int o, const std::string& field) {
    if (o < 0 || o >= objects)
      fail(field, "is not an object index (the graph has " + std::to_string(objects) + ")");
  };

  for (int r = 0; r < robots; ++r)
    if (scene.robots()[r].model->link_index(tpg.gripper_link) < 0)
      fail("gripper_link",
           "'" + tpg.gripper_link.substr(0, 60) + "' is not a link of " + name_of(r));
  // Names, shapes and poses as the scene will take them when the parts stand in it (each name
  // checked against those before it: bounded, so that the check stays cheap).
  if (tpg.objects.size() > kMaxModalObjects)
    fail("objects", "more than " + std::to_string(kMaxModalObjects) + " parts");
  Scene probe = scene;
  for (std::size_t k = 0; k < tpg.objects.size(); ++k) {
    try {
      probe.add_obstacle({tpg.objects[k].name, tpg.objects[k].shape, tpg.objects[k].source});
    } catch (const Error& e) {
      fail(item("objects", k), e.what());
    }
  }
  std::vector<int> holding(robots, -1), last_node(robots, -1), held_by(objects, -1);
  for (std::size_t k = 0; k < tpg.changes.size(); ++k) {
    const TpgModeChange& c = tpg.changes[k];
    const std::string where = item("changes", k);
    robot_in_range(c.robot, where);
    node_in_range(c.robot, c.node, where + ".node");
    object_in_range(c.object, where + ".object");
    if (c.node < last_node[c.robot]) fail(where + ".node", "goes back along its robot's nodes");
    if (c.attach && (holding[c.robot] >= 0 || held_by[c.object] >= 0))
      fail(where, "attaches a part to a robot that holds one, or a part held already");
    if (!c.attach && holding[c.robot] != c.object)
      fail(where, "detaches a part its robot does not hold");
    holding[c.robot] = c.attach ? c.object : -1;
    held_by[c.object] = c.attach ? c.robot : -1;
    last_node[c.robot] = c.node;
  }
  // Each list's spans come per robot in node order without overlapping (as the construction
  // writes them), so that a reader's work per node stays bounded by the nodes.
  std::vector<int> span_end;  // per robot: where its previous span of this list ended
  const auto span = [&](const std::string& where, int r, int first, int last) {
    robot_in_range(r, where);
    node_in_range(r, first, where + ".first");
    node_in_range(r, last, where + ".last");
    if (last <= first) fail(where + ".last", "must come after first");
    if (first < span_end[r]) fail(where + ".first", "overlaps the robot's span before it");
    span_end[r] = last;
  };
  span_end.assign(robots, 0);
  for (std::size_t k = 0; k < tpg.skills.size(); ++k) {
    const TpgSkill& s = tpg.skills[k];
    span(item("skills", k), s.robot, s.first, s.last);
    if (s.name.size() > 256) fail(item("skills", k) + ".name", "longer than 256 characters");
  }
  span_end.assign(robots, 0);
  for (std::size_t k = 0; k < tpg.touches.size(); ++k) {
    const TpgTouch& t = tpg.touches[k];
    span(item("touches", k), t.robot, t.first, t.last);
    object_in_range(t.object, item("touches", k) + ".object");
  }
  span_end.assign(robots, 0);
  for (std::size_t k = 0; k < tpg.lines.size(); ++k)
    span(item("lines", k), tpg.lines[k].robot, tpg.lines[k].first, tpg.lines[k].last);
  span_end.assign(robots, 0);
  for (std::size_t k = 0; k < tpg.steps.size(); ++k) {
    const TpgStepNodes& s = tpg.steps[k];
    const std::string where = item("steps", k);
    robot_in_range(s.robot, where);
    span(where, s.robot, s.gate, s.last);
    for (const auto& [node, key] :
         {std::pair{s.approach_first, "approach_first"}, std::pair{s.attach, "attach"},
          std::pair{s.detach, "detach"}, std::pair{s.descent_first, "descent_first"}})
      if (node != -1) node_in_range(s.robot, node, where + "." + key);
  }
  // Skills run as one unit: per node, the skill (disjoint, above) an edge may not enter there
  // (first + 1 .. last) or leave from there (first .. last - 1).
  std::vector<std::vector<int>> no_entry(robots), no_exit(robots);
  for (int r = 0; r < robots; ++r) {
    no_entry[r].assign(tpg.graph.node_count(r), -1);
    no_exit[r].assign(tpg.graph.node_count(r), -1);
  }
  for (std::size_t k = 0; k < tpg.skills.size(); ++k) {
    const TpgSkill& s = tpg.skills[k];
    for (int n = s.first; n <= s.last; ++n) {
      if (n > s.first) no_entry[s.robot][n] = static_cast<int>(k);
      if (n < s.last) no_exit[s.robot][n] = static_cast<int>(k);
    }
  }
  for (const auto& e : tpg.graph.edges) {
    const int k = std::max(no_entry[e.to_robot][e.to_node], no_exit[e.from_robot][e.from_node]);
    if (k < 0) continue;
    const TpgSkill& s = tpg.skills[k];
    throw Error(source, "edges",
                "an edge enters or leaves the middle of " + name_of(s.robot) + "'s skill at nodes " +
                    std::to_string(s.first) + ".." + std::to_string(s.last));
  }
}

std::vector<std::vector<int>> steps_of_nodes(const ModalTpg& tpg) {
  std::vector<std::vector<int>> out(tpg.graph.robot_count());
  for (int r = 0; r < tpg.graph.robot_count(); ++r) out[r].assign(tpg.graph.node_count(r), -1);
  for (std::size_t p = 0; p < tpg.steps.size(); ++p)
    for (int n = tpg.steps[p].gate; n < tpg.steps[p].last; ++n)
      out[tpg.steps[p].robot][n] = static_cast<int>(p);
  return out;
}

}  // namespace armada
