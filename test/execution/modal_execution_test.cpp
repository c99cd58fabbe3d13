// Multi-modal TPGs executed on simulated controllers under heavy delays: 100 seeds per shipped task
// with zero contacts (arms, held parts, parts at rest, by the full check every tick), every arm
// done, every part at its target; the same after TPG shortcutting; the same graph replayed with
// its edges dropped collides.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>

#include "armada/collision/simd_checker.hpp"
#include "armada/execution/modal_execution.hpp"
#include "armada/scene/scene_loader.hpp"
#include "armada/task/assembly_plan.hpp"
#include "armada/tpg/modal_shortcut.hpp"

namespace armada {
namespace {

struct Planned {
  Scene scene;
  Task task;
  ModalTpg tpg;
};

// `shortcut_attempts` > 0: the graph after that many TPG shortcutting attempts.
Planned planned(const std::string& name, std::uint64_t shortcut_attempts = 0) {
  Scene scene = load_scene(task_scene(name));
  Task task = load_task(name, scene);
  SimdChecker checker(scene);
  const AssemblyPlan plan =
      plan_assembly(checker, task, assign_steps(checker, task), AssemblyOptions{});
  ModalTpg tpg = build_modal_tpg(checker, task, plan);
  if (shortcut_attempts > 0) {
    TpgShortcutOptions options;
    options.time_budget = 1e9;
    options.max_attempts = shortcut_attempts;
    options.max_velocity = plan.max_velocity;
    const TpgShortcutStats stats = shortcut_modal_tpg(checker, tpg, options);
    EXPECT_GT(stats.accepted, 0u);
  }
  return {std::move(scene), std::move(task), std::move(tpg)};
}

void expect_parts_at_targets(const Task& task, const ModalExecutionResult& r, std::uint64_t seed) {
  std::vector<int> last(task.parts.size(), -1);
  for (std::size_t s = 0; s < task.steps.size(); ++s)
    last[task.steps[s].part] = static_cast<int>(s);
  for (std::size_t p = 0; p < task.parts.size(); ++p) {
    const Pose& want = task.steps[last[p]].target;
    const Pose& got = r.final_poses[p];
    // Within the executor's reach threshold of the planned release (1e-3 rad per joint).
    EXPECT_LE((got.translation() - want.translation()).norm(), 2e-3)
        << task.parts[p].name << " seed " << seed;
    EXPECT_LE(Eigen::AngleAxisd(got.linear() * want.linear().transpose()).angle(), 5e-3);
  }
}

void run_seeds(const std::string& name, int seeds, std::uint64_t shortcut_attempts = 0) {
  const Planned p = planned(name, shortcut_attempts);
  SimdChecker checker(p.scene);
  const DelayModel heavy = parse_delay_model("heavy");  // skills take 1 to 3 times their time
  SimulationOptions options;
  options.log = false;
  std::vector<double> skill_seconds;  // the first skill's executed duration per seed
  for (int seed = 1; seed <= seeds; ++seed) {
    const ModalExecutionResult r = simulate_modal_execution(checker, p.tpg, heavy, seed, options);
    if (!p.tpg.skills.empty()) {
      const TpgSkill& k = p.tpg.skills[0];
      const auto& at = r.run.reached_at[k.robot];
      skill_seconds.push_back(at[k.last] - at[k.first]);
    }
    ASSERT_EQ(r.run.status, ExecutionStatus::kSucceeded)
        << name << " seed " << seed << ": " << r.run.message;
    ASSERT_EQ(r.run.contact_ticks, 0u)
        << name << " seed " << seed << ": " << contact_kind_name(r.run.contacts[0].contact.kind)
        << " " << r.run.contacts[0].contact.first << " - " << r.run.contacts[0].contact.second
        << " at " << r.run.contacts[0].time << " s";
    EXPECT_EQ(r.attaches, static_cast<int>(p.task.steps.size()));
    EXPECT_EQ(r.detaches, r.attaches);
    expect_parts_at_targets(p.task, r, seed);
  }
  if (skill_seconds.size() >= 10) {  // a skill's duration is the controller's, not the plan's
    const auto [shortest, longest] =
        std::minmax_element(skill_seconds.begin(), skill_seconds.end());
    EXPECT_GT(*longest, 1.5 * *shortest) << name;
  }
  // The scene is back as it was.
  EXPECT_EQ(checker.scene().obstacles().size(), p.scene.obstacles().size());
}

TEST(ModalExecution, CliffUnderHeavyDelays) {
  run_seeds("cliff", 100);
}
TEST(ModalExecution, FishWithHandoversAndSkillsUnderHeavyDelays) {
  run_seeds("fish", 100);
}

TEST(ModalExecution, VesselUnderHeavyDelays) {
  run_seeds("vessel", 100);
}
TEST(ModalExecution, ChairUnderHeavyDelays) {
  // 258 parts, about 6200 s of execution per seed (3.5 s of computing): 25 seeds, or 100 with
  // ARMADA_FULL_TESTS=1.
  const char* full = std::getenv("ARMADA_FULL_TESTS");
  run_seeds("chair", full && std::string(full) == "1" ? 100 : 25);
}

TEST(ModalExecution, ShortcutCliffAndFishUnderHeavyDelays) {
  run_seeds("cliff", 40, 3000);
  run_seeds("fish", 40, 3000);
}

TEST(ModalExecution, WithoutItsEdgesTheSameGraphCollides) {
  // The edges are what keeps the arms apart: dropped, some heavy-delay seed collides.
  Planned p = planned("cliff");
  p.tpg.graph.edges.clear();
  SimdChecker checker(p.scene);
  const DelayModel heavy = parse_delay_model("heavy");
  SimulationOptions options;
  options.log = false;
  int collided = 0;
  for (int seed = 1; seed <= 20 && collided == 0; ++seed)
    collided +=
        simulate_modal_execution(checker, p.tpg, heavy, seed, options).run.contact_ticks > 0;
  EXPECT_GT(collided, 0);
}

}  // namespace
}  // namespace armada
