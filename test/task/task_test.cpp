// Assembly tasks: the shipped task files load, bad ones are refused naming the step and field,
// and the synchronous plan is right in its modes (idle arms exactly still, parts attached and
// released where they should be, every state and the motion between samples collision-free for
// the double-precision reference checker, every part at its target).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "armada/baseline/fcl_checker.hpp"
#include "armada/collision/simd_checker.hpp"
#include "armada/scene/scene_loader.hpp"
#include "armada/task/assembly_plan.hpp"
#include "armada/task/task.hpp"
#include "support/reference_checker.hpp"
#include "support/temp_files.hpp"

namespace armada {
namespace {

using armada_test::replace_once;
using armada_test::TempDir;
using armada_test::throws_error_mentioning;

std::vector<std::string> shipped_tasks() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator("config/tasks"))
    if (e.path().extension() == ".yaml") out.push_back(e.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

double angle_between(const Pose& a, const Pose& b) {
  return Eigen::AngleAxisd(a.linear() * b.linear().transpose()).angle();
}

TEST(Tasks, ShippedTasksLoad) {
  const auto names = shipped_tasks();
  ASSERT_FALSE(names.empty());
  for (const auto& name : names) {
    SCOPED_TRACE(name);
    const Scene scene = load_scene(task_scene(name));
    const Task task = load_task(name, scene);
    EXPECT_GT(task.parts.size(), 0u);
    EXPECT_GE(task.steps.size(), task.parts.size());
    EXPECT_EQ(static_cast<int>(task.home.size()), scene.dof());
    const auto order = step_order(task);
    std::vector<int> position(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) position[order[k]] = static_cast<int>(k);
    for (const auto& [a, b] : task.dependencies) EXPECT_LT(position[a], position[b]);
  }
}

TEST(Tasks, StackedPartsDependOnTheOnesBelow) {
  const Scene scene = load_scene("panda_two");
  const Task task = load_task("cliff", scene);
  // cliff: rows of 5, 4 and 2; the first brick of the second row (step 5) rests on steps 0
  // and 1 (it bridges their gap), the top row's first (step 9) on step 6 alone (right above it).
  auto depends = [&](int a, int b) {
    return std::find(task.dependencies.begin(), task.dependencies.end(), std::make_pair(a, b)) !=
           task.dependencies.end();
  };
  EXPECT_TRUE(depends(0, 5));
  EXPECT_TRUE(depends(1, 5));
  EXPECT_FALSE(depends(2, 5));
  EXPECT_TRUE(depends(6, 9));
  EXPECT_FALSE(depends(7, 9));
  EXPECT_FALSE(depends(0, 1));  // side by side
}

class BadTasks : public ::testing::Test {
 protected:
  Scene scene = load_scene("panda_two");
  std::string cliff = armada_test::read_text("config/tasks/cliff.yaml");
  TempDir dir;
  ::testing::AssertionResult refused(const std::string& text,
                                     const std::vector<std::string>& mentions) {
    const std::string path = dir.write("bad.yaml", text);
    return throws_error_mentioning([&] { load_task(path, scene); }, mentions);
  }
};

TEST_F(BadTasks, RefusedNamingTheStepAndField) {
  EXPECT_TRUE(refused(replace_once(cliff, "- {part: b3,", "- {part: b99,"),
                      {"bad.yaml", "steps[3].part", "b99"}));
  EXPECT_TRUE(
      refused(replace_once(cliff, "robot: any}", "robot: panda7}"), {"steps[0].robot", "panda7"}));
  EXPECT_TRUE(refused(replace_once(cliff, "link: panda_hand", "link: panda_claw"),
                      {"gripper", "panda_claw"}));
  EXPECT_TRUE(refused(replace_once(cliff, "home: ready", "home: nowhere"), {"home", "nowhere"}));
  // Two bricks at one target.
  const std::string step1 = "- {part: b1, target: {xyz: [-0.0750, 0.0000, 0.1150]}";
  EXPECT_TRUE(refused(replace_once(cliff, step1,
                                   "- {part: b1, target: {xyz: [-0.1450, 0.0000, "
                                   "0.1150]}"),
                      {"steps[1].target", "overlap"}));
  // A cycle: step 0 after step 5, which rests on step 0.
  EXPECT_TRUE(
      refused(replace_once(cliff, "0.1150]}, robot: any}", "0.1150]}, robot: any, after: [5]}"),
              {"dependency cycle", "0", "5"}));
  EXPECT_TRUE(refused(replace_once(cliff, "robot: any}", "robot: any, skill: glue}"),
                      {"steps[0].skill", "glue"}));
  EXPECT_TRUE(refused(replace_once(cliff, "approach: 0.08", "approach: 3"), {"approach"}));
  EXPECT_TRUE(refused(replace_once(cliff, "retreat: 0.08", "retreat: 0"), {"retreat", "0.01"}));
}

TEST_F(BadTasks, UnreachableTargetNamesTheStep) {
  // Step 2's target 3 m away: no arm reaches it.
  const std::string step2 = "- {part: b2, target: {xyz: [0.0000, 0.0000, 0.1150]}";
  const std::string path = dir.write(
      "far.yaml", replace_once(cliff, step2, "- {part: b2, target: {xyz: [3.0, 0.0, 0.1150]}"));
  const Task task = load_task(path, scene);
  SimdChecker checker(scene);
  EXPECT_TRUE(throws_error_mentioning([&] { assign_steps(checker, task); },
                                      {"steps[2]", "no arm reaches", "b2"}));
}

// The first two steps of cliff without its dependencies: a plan of well under a second.
Task first_two_cliff_steps(const Scene& scene) {
  Task task = load_task("cliff", scene);
  task.steps.resize(2);
  task.dependencies.clear();
  return task;
}

TEST(Assembly, MotionsKeepTheRequestedSpeed) {
  // At half speed every arm moves at most dt * 0.5 (L1) between samples, shortcut motions too.
  const Scene scene = load_scene("panda_two");
  const Task task = first_two_cliff_steps(scene);
  SimdChecker checker(scene);
  AssemblyOptions options;
  options.max_velocity = 0.5;
  const AssemblyPlan plan = plan_assembly(checker, task, assign_steps(checker, task), options);
  EXPECT_EQ(plan.max_velocity, 0.5);
  const auto& pts = plan.synchronous.points;
  for (std::size_t k = 1; k < pts.size(); ++k)
    for (int r = 0; r < scene.robot_count(); ++r) {
      const auto& sr = scene.robots()[r];
      double l1 = 0;
      for (int j = 0; j < sr.model->dof(); ++j)
        l1 += std::abs(pts[k][sr.offset + j] - pts[k - 1][sr.offset + j]);
      EXPECT_LE(l1, plan.synchronous.dt * 0.5 + 1e-9) << "sample " << k;
    }
}

// Single-arm shortcutting is timed apart (a budget a motion, reported beside the planning work)
// and is part of the planning time; with no shortcutting there is none of it.
TEST(Assembly, ShortcutTimeIsPartOfThePlanningTime) {
  const Scene scene = load_scene("panda_two");
  const Task task = first_two_cliff_steps(scene);
  SimdChecker checker(scene);
  const auto assignment = assign_steps(checker, task);
  const AssemblyPlan with = plan_assembly(checker, task, assignment, AssemblyOptions{});
  EXPECT_GT(with.shortcut_time, 0.0);
  EXPECT_LT(with.shortcut_time, with.planning_time);
  AssemblyOptions none;
  none.shortcut_time = 0;
  const AssemblyPlan without = plan_assembly(checker, task, assignment, none);
  EXPECT_EQ(without.shortcut_time, 0.0);
  EXPECT_GT(without.planning_time, 0.0);
}

// Work-equal planning (bench assembly --work-equal): given another plan's DTS iterations, each
// motion runs exactly those, whatever the time; on the same backend and seed that reproduces the
// other plan's motions exactly, and on FCL the same iterations are made.
TEST(Assembly, WorkEqualShortcuttingRepeatsTheIterations) {
  const Scene scene = load_scene("panda_two");
  const Task task = first_two_cliff_steps(scene);
  SimdChecker checker(scene);
  const auto assignment = assign_steps(checker, task);
  const AssemblyPlan timed = plan_assembly(checker, task, assignment, AssemblyOptions{});
  ASSERT_FALSE(timed.shortcut_iterations.empty());
  AssemblyOptions same;
  same.shortcut_iterations = timed.shortcut_iterations;
  same.shortcut_time = 1e-9;  // ignored: the iterations decide
  const AssemblyPlan again = plan_assembly(checker, task, assignment, same);
  EXPECT_EQ(again.shortcut_iterations, timed.shortcut_iterations);
  EXPECT_EQ(again.synchronous.points, timed.synchronous.points);
  FclChecker fcl(scene);
  const AssemblyPlan on_fcl = plan_assembly(fcl, task, assignment, same);
  EXPECT_EQ(on_fcl.shortcut_iterations, timed.shortcut_iterations);
}

TEST(Assembly, CliffPlannedInItsModes) {
  const Scene scene = load_scene("panda_two");
  const Task task = load_task("cliff", scene);
  SimdChecker checker(scene);
  const auto assignment = assign_steps(checker, task);
  const AssemblyPlan plan = plan_assembly(checker, task, assignment, AssemblyOptions{});
  ASSERT_EQ(plan.steps.size(), task.steps.size());
  // Both arms work, and the checker's scene is back as it was.
  EXPECT_NE(std::count(assignment.begin(), assignment.end(), 0), 0);
  EXPECT_NE(std::count(assignment.begin(), assignment.end(), 1), 0);
  EXPECT_TRUE(checker.scene().obstacles().size() == scene.obstacles().size());

  // One arm at a time: every synchronous point has every other arm exactly at home.
  for (const auto& q : plan.synchronous.points) {
    int away = 0;
    for (int r = 0; r < scene.robot_count(); ++r) {
      const auto& sr = scene.robots()[r];
      away += !std::equal(q.begin() + sr.offset, q.begin() + sr.offset + sr.model->dof(),
                          task.home.begin() + sr.offset);
    }
    EXPECT_LE(away, 1);
  }

  const std::vector<ActivityKind> kinds = {
      ActivityKind::kMotion,   ActivityKind::kApproach, ActivityKind::kAttach,
      ActivityKind::kApproach, ActivityKind::kMotion,   ActivityKind::kApproach,
      ActivityKind::kDetach,   ActivityKind::kApproach, ActivityKind::kMotion};
  test::ReferenceChecker reference(scene);
  const RobotModel& model = *scene.robots()[0].model;
  const int gripper = model.link_index(task.gripper_link);
  std::vector<double> last;  // the arm's last state
  int checked = 0;
  replay_modes(reference.scene(), task, plan, [&](const StepPlan& sp, const Activity& a) {
    const auto& robot = scene.robots()[sp.robot];
    const Pose held = last.empty() ? Pose::Identity()
                                   : robot.base * model.link_poses(last.data())[gripper] *
                                         task.steps[sp.step].grasp;
    if (a.kind == ActivityKind::kAttach) {  // where the part stood, within 0.1 mm / 1 mrad
      const Pose& stood = reference.scene().attachments().back().pose;  // (the grasp)
      EXPECT_EQ(stood.matrix(), task.steps[sp.step].grasp.matrix());
      const int s = sp.step;
      const Pose source = [&] {  // the part's last place before this step
        Pose p = task.parts[task.steps[s].part].source;
        for (const auto& earlier : plan.steps)
          if (&earlier == &sp)
            break;
          else if (earlier.part == sp.part)
            p = earlier.placed;
        return p;
      }();
      EXPECT_LE((held.translation() - source.translation()).norm(), 1e-4) << "step " << s;
      EXPECT_LE(angle_between(held, source), 1e-3);
    }
    if (a.kind == ActivityKind::kDetach) {
      EXPECT_LE((held.translation() - a.pose.translation()).norm(), 1e-9);
      const Pose& target = task.steps[sp.step].target;
      EXPECT_LE((a.pose.translation() - target.translation()).norm(), 1e-4) << sp.step;
      EXPECT_LE(angle_between(a.pose, target), 1e-3);
    }
    for (std::size_t k = 0; k < a.path.size(); ++k) {
      std::vector<double> q = task.home;
      std::copy(a.path[k].begin(), a.path[k].end(), q.begin() + robot.offset);
      EXPECT_TRUE(reference.valid(q.data()))
          << "step " << sp.step << " " << activity_name(a.kind) << " sample " << k;
      if (k > 0)  // seven states between consecutive samples
        for (int m = 1; m < 8; ++m) {
          std::vector<double> between = q;
          for (int j = 0; j < model.dof(); ++j)
            between[robot.offset + j] =
                a.path[k - 1][j] + (a.path[k][j] - a.path[k - 1][j]) * m / 8.0;
          EXPECT_TRUE(reference.valid(between.data()))
              << "step " << sp.step << " " << activity_name(a.kind) << " between " << k - 1;
        }
      ++checked;
    }
    if (!a.path.empty()) last = a.path.back();
  });
  EXPECT_GT(checked, 100);
  // Per step: the same nine activities, in order.
  for (const auto& sp : plan.steps) {
    ASSERT_EQ(sp.activities.size(), kinds.size());
    for (std::size_t k = 0; k < kinds.size(); ++k) EXPECT_EQ(sp.activities[k].kind, kinds[k]);
  }
}

}  // namespace
}  // namespace armada
