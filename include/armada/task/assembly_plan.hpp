#pragma once
// A task planned one arm at a time (the synchronous plan): each step's arm goes from home to
// the part, picks it (attach), carries it to its target, places it (detach) and goes home,
// while every other arm waits at home. Each motion is planned in its mode: parts not yet picked
// stand at their sources, placed parts at their targets, the held one moves with the gripper.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "armada/collision/checker.hpp"
#include "armada/model/inverse_kinematics.hpp"
#include "armada/planning/trajectory.hpp"
#include "armada/task/task.hpp"

namespace armada {

struct AssemblyOptions {
  double motion_time = 5.0;    // seconds of RRT-Connect for each free motion
  double shortcut_time = 0.1;  // seconds of DTS shortcutting for each free motion
  // Work-equal runs (benchmarks): when given, the k-th shortcut motion of the plan runs exactly
  // shortcut_iterations[k] DTS iterations instead of shortcut_time (another backend's
  // AssemblyPlan::shortcut_iterations); motions beyond the list keep shortcut_time.
  std::vector<std::uint64_t> shortcut_iterations;
  std::uint64_t seed = 1;
  double dt = 0.1;
  double max_velocity = 1.0;
};

// What one arm does, in order. Motions carry the arm's joints at every dt; a mode change
// happens at the last state of the motion before it.
enum class ActivityKind {
  kMotion,    // free motion (planned, shortcut)
  kApproach,  // straight down onto the part or the target, or straight up after
  kSkill,     // the placing motion of a skill step, run by the controller as one unit
  kAttach,    // the part becomes fixed to the gripper
  kDetach,    // the part stays where it was released, an obstacle from then on
};
const char* activity_name(ActivityKind kind);

struct Activity {
  ActivityKind kind = ActivityKind::kMotion;
  std::vector<std::vector<double>> path;  // the arm's joints, one row per dt (motions only)
  // Attach / detach: the part. Motions: the part the arm may touch on the way (closing in on
  // it, or leaving it just released), else -1.
  int part = -1;
  Pose pose = Pose::Identity();  // attach: the grasp (part in the gripper frame); detach: world
};

struct StepPlan {
  int step = 0, robot = 0, part = 0;
  Pose placed = Pose::Identity();  // where the part ends (world): FK at release times grasp
  std::vector<Activity> activities;
  double duration = 0;  // seconds of motion
};

struct AssemblyPlan {
  std::vector<int> assignment;  // robot per step (file order)
  std::vector<StepPlan> steps;  // in execution order
  // Every arm's joints over time, one arm moving at a time (composite, dt apart).
  Trajectory synchronous;
  double max_velocity = 1.0;                      // rad/s every joint, as planned
  double assignment_time = 0, planning_time = 0;  // seconds
  // Of planning_time, the seconds of single-arm shortcutting (AssemblyOptions::shortcut_time a
  // motion, less where a motion reaches its straight line sooner): a budget, the same on every
  // backend, so it is reported apart from the planning that does a fixed amount of work.
  double shortcut_time = 0;
  // DTS iterations of each shortcut motion, in planning order (a step planned with one arm and
  // then another counts both attempts' motions).
  std::vector<std::uint64_t> shortcut_iterations;
  int motions = 0;  // planned free motions
};

// Chooses an arm for every "any" step, in step order: among the arms that reach its grasp and
// place collision-free (the parts of earlier steps at their targets, the others at their
// sources, every other arm at home), the one with the fewest steps so far.
// Throws armada::Error naming the step when no arm can.
std::vector<int> assign_steps(CollisionChecker& checker, const Task& task);

// Plans every step in step_order. `checker` holds the task's scene; it is changed while planning
// and restored after. Throws armada::Error naming the step and what failed.
AssemblyPlan plan_assembly(CollisionChecker& checker, const Task& task,
                           const std::vector<int>& assignment, const AssemblyOptions& options);

// Calls `visit` for every activity in the plan's order with `scene` in that activity's mode:
// every part an obstacle where it stands (source or where a step left it), the held one
// attached to its arm's gripper (touching the gripper links allowed), the arm allowed to touch
// the part a motion names. `scene` is the task's scene without parts; it is changed and left as
// after the last activity. Every state of every motion is collision-free in its mode.
void replay_modes(Scene& scene, const Task& task, const AssemblyPlan& plan,
                  const std::function<void(const StepPlan&, const Activity&)>& visit);

// The pose the gripper link must take to hold the part (grasp) at `part_pose`, and `lift`
// metres straight above it.
Pose gripper_pose(const Pose& part_pose, const Pose& grasp, double lift);

}  // namespace armada
