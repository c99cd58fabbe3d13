#pragma once
// An assembly task: a scene, parts at their supply poses, and steps that each move one part to
// a target pose (config/tasks/NAME.yaml). Loading validates everything a planner would trip on
// later, naming the step and field: unknown robots, links and parts, parts that overlap at
// their targets or sources, dependency cycles.
#include <string>
#include <vector>

#include "armada/scene/scene.hpp"

namespace armada {

struct TaskPart {
  std::string name;
  Shape shape;  // a box
  Pose source;  // world frame, where it waits to be picked
};

struct TaskStep {
  int part = 0;  // index into Task::parts
  Pose target;   // world frame, where this step leaves the part
  // The part's pose in the gripper link's frame while it is held.
  Pose grasp = Pose::Identity();
  double approach = 0.08;  // m: the gripper comes down onto the part, and onto the target,
  double retreat = 0.08;   //    vertically from this high, and leaves upward by `retreat`
  int robot = -1;          // a scene robot, or -1 for "any" (the assignment chooses)
  std::string skill;       // "" or the skill that places the part ("press", "insert")
};

struct Task {
  std::string name, file;
  std::string scene;         // as given (a scene name or path), resolved by load_scene
  std::string gripper_link;  // the link that holds parts
  std::vector<std::string> gripper_links;  // links a held part may touch (gripper_link too)
  std::vector<double> home;                // composite: each arm waits here between steps
  std::vector<TaskPart> parts;
  std::vector<TaskStep> steps;
  // Step a before step b: explicit ones and those the poses imply (a part resting on another's
  // target needs that one placed first; a part lying on another at the supply is picked first;
  // a later step of a part follows its earlier).
  std::vector<std::pair<int, int>> dependencies;
};

// Gap the targets and sources must leave between parts (m): held parts are checked with a
// conservative sphere cover that sticks out of a brick's faces by a few millimetres.
constexpr double kPartGap = 0.004;

// A task name (config/tasks/NAME.yaml) or path, checked against `scene` (the task's scene,
// loaded by the caller with load_scene(task_scene(...))). Throws armada::Error naming the file,
// the step and the field.
Task load_task(const std::string& name_or_path, const Scene& scene);
// The scene a task file names, without loading the rest.
std::string task_scene(const std::string& name_or_path);
// The steps in an order that honours every dependency (stable: file order where free).
std::vector<int> step_order(const Task& task);

}  // namespace armada
