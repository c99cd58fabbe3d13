// The multi-modal TPG file (armada-tpg-1 plus "modes"): a planned and shortcut task graph reads
// back the same, a plain reader reads its graph, and broken modes are refused naming the field.
#include <gtest/gtest.h>

#include "armada/collision/simd_checker.hpp"
#include "armada/scene/scene_loader.hpp"
#include "armada/task/assembly_plan.hpp"
#include "armada/tpg/modal_shortcut.hpp"
#include "armada/tpg/modal_tpg_file.hpp"
#include "armada/tpg/tpg_file.hpp"
#include "support/temp_files.hpp"

namespace armada {
namespace {

using armada_test::replace_once;
using armada_test::throws_error_mentioning;

struct Planned {
  Scene scene = load_scene(task_scene("cliff"));
  ModalTpg tpg;
  Planned() {
    Task task = load_task("cliff", scene);
    task.steps[2].skill = "press";
    SimdChecker checker(scene);
    const AssemblyPlan plan =
        plan_assembly(checker, task, assign_steps(checker, task), AssemblyOptions{});
    tpg = build_modal_tpg(checker, task, plan);
    TpgShortcutOptions options;
    options.max_attempts = 300;
    options.time_budget = 1e9;
    options.max_velocity = plan.max_velocity;
    shortcut_modal_tpg(checker, tpg, options);
  }
};

const Planned& planned() {
  static const Planned p;
  return p;
}

void expect_same_pose(const Pose& a, const Pose& b) {
  EXPECT_LE((a.translation() - b.translation()).norm(), 1e-12);
  EXPECT_LE((a.linear() - b.linear()).norm(), 1e-12);
}

TEST(ModalTpgFile, RoundTrips) {
  const Planned& p = planned();
  const ModalTpg& g = p.tpg;
  ASSERT_FALSE(g.skills.empty());
  const std::string text = modal_tpg_json(p.scene, "cliff", g, {{"build_s", 0.5}});
  EXPECT_TRUE(tpg_json_has_modes(parse_json(text, "m.json")));
  const ModalTpg back = modal_tpg_from_json(p.scene, text, "m.json");
  EXPECT_EQ(back.graph.nodes, g.graph.nodes);
  EXPECT_EQ(back.graph.edges, g.graph.edges);
  EXPECT_EQ(back.gripper_link, g.gripper_link);
  EXPECT_EQ(back.gripper_links, g.gripper_links);
  ASSERT_EQ(back.objects.size(), g.objects.size());
  for (std::size_t k = 0; k < g.objects.size(); ++k) {
    EXPECT_EQ(back.objects[k].name, g.objects[k].name);
    EXPECT_EQ(back.objects[k].shape.type, g.objects[k].shape.type);
    EXPECT_EQ(back.objects[k].shape.size, g.objects[k].shape.size);
    expect_same_pose(back.objects[k].source, g.objects[k].source);
  }
  ASSERT_EQ(back.changes.size(), g.changes.size());
  for (std::size_t k = 0; k < g.changes.size(); ++k) {
    EXPECT_EQ(back.changes[k].robot, g.changes[k].robot);
    EXPECT_EQ(back.changes[k].node, g.changes[k].node);
    EXPECT_EQ(back.changes[k].attach, g.changes[k].attach);
    EXPECT_EQ(back.changes[k].object, g.changes[k].object);
    expect_same_pose(back.changes[k].pose, g.changes[k].pose);
  }
  ASSERT_EQ(back.skills.size(), g.skills.size());
  for (std::size_t k = 0; k < g.skills.size(); ++k) {
    EXPECT_EQ(back.skills[k].first, g.skills[k].first);
    EXPECT_EQ(back.skills[k].last, g.skills[k].last);
    EXPECT_EQ(back.skills[k].name, g.skills[k].name);
  }
  ASSERT_EQ(back.touches.size(), g.touches.size());
  for (std::size_t k = 0; k < g.touches.size(); ++k) {
    EXPECT_EQ(back.touches[k].first, g.touches[k].first);
    EXPECT_EQ(back.touches[k].last, g.touches[k].last);
    EXPECT_EQ(back.touches[k].object, g.touches[k].object);
  }
  ASSERT_EQ(back.lines.size(), g.lines.size());
  for (std::size_t k = 0; k < g.lines.size(); ++k) {
    EXPECT_EQ(back.lines[k].robot, g.lines[k].robot);
    EXPECT_EQ(back.lines[k].first, g.lines[k].first);
    EXPECT_EQ(back.lines[k].last, g.lines[k].last);
  }
  ASSERT_EQ(back.steps.size(), g.steps.size());
  for (std::size_t k = 0; k < g.steps.size(); ++k) {
    EXPECT_EQ(back.steps[k].step, g.steps[k].step);
    EXPECT_EQ(back.steps[k].gate, g.steps[k].gate);
    EXPECT_EQ(back.steps[k].attach, g.steps[k].attach);
    EXPECT_EQ(back.steps[k].detach, g.steps[k].detach);
    EXPECT_EQ(back.steps[k].last, g.steps[k].last);
  }
  EXPECT_EQ(back.step_of, g.step_of);
  // A reader of the plain format reads the graph and passes over the modes.
  const Tpg plain = tpg_from_json(p.scene, text, "m.json");
  EXPECT_EQ(plain.nodes, g.graph.nodes);
  EXPECT_FALSE(tpg_json_has_modes(parse_json(tpg_json(p.scene, "cliff", g.graph), "p.json")));
}

TEST(ModalTpgFile, RefusesBrokenModesNamingTheField) {
  const Planned& p = planned();
  const std::string good = modal_tpg_json(p.scene, "cliff", p.tpg);
  const auto refused = [&](const std::string& text, const std::vector<std::string>& parts) {
    return throws_error_mentioning([&] { modal_tpg_from_json(p.scene, text, "m.json"); }, parts);
  };
  EXPECT_TRUE(refused(tpg_json(p.scene, "cliff", p.tpg.graph), {"modes", "missing"}));
  EXPECT_TRUE(refused(replace_once(good, "\"gripper_link\": \"" + p.tpg.gripper_link + "\"",
                                   "\"gripper_link\": \"nose\""),
                      {"modes.gripper_link", "'nose' is not a link"}));
  EXPECT_TRUE(
      refused(replace_once(good, "\"touches\"", "\"touchez\""), {"modes.touches", "missing"}));
  EXPECT_TRUE(refused(replace_once(good, "\"attach\": true", "\"attach\": false"),
                      {"modes.changes[0]", "does not hold"}));
  EXPECT_TRUE(refused(replace_once(good, "\"node\": ", "\"node\": 999999, \"old\": "),
                      {"modes.changes[0].node", "is not a node of"}));
  EXPECT_TRUE(
      refused(replace_once(good, "\"source\": [", "\"source\": [0, 0, 0, 0, 0, 0, 2], \"old\": ["),
              {"modes.objects[0].source", "unit norm"}));
  EXPECT_TRUE(refused(replace_once(good, "\"size\": [", "\"size\": [1e300, 1, 1], \"old\": ["),
                      {"modes.objects[0].shape.size", "positive"}));
  // An edge into the middle of a skill.
  ModalTpg broken = p.tpg;
  const TpgSkill& k = broken.skills[0];
  broken.graph.edges.push_back({1 - k.robot, 1, k.robot, k.first + 1});
  ASSERT_TRUE(tpg_acyclic(broken.graph));
  EXPECT_TRUE(throws_error_mentioning(
      [&] { modal_tpg_from_json(p.scene, modal_tpg_json(p.scene, "cliff", broken), "m.json"); },
      {"edges", "middle", "skill"}));
  // Spans of one robot that overlap (a reader's work per node must stay bounded).
  ModalTpg overlapping = p.tpg;
  ASSERT_GE(overlapping.touches.size(), 2u);
  ASSERT_EQ(overlapping.touches[1].robot, overlapping.touches[0].robot);
  overlapping.touches[1].first = overlapping.touches[0].first;
  EXPECT_TRUE(throws_error_mentioning(
      [&] {
        modal_tpg_from_json(p.scene, modal_tpg_json(p.scene, "cliff", overlapping), "m.json");
      },
      {"modes.touches[1].first", "overlaps"}));
}

}  // namespace
}  // namespace armada
