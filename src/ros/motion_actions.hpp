#pragma once
// The ~plan, ~shortcut, ~build_tpg and ~plan_task action servers, and the latched ~tpg_markers of
// the last graph built. Goals are queued (job_queue.hpp) and run on one of the worker threads
// against that worker's own checker, synced to the shared scene when a goal starts, so a running
// goal keeps the scene it started with.
#include <actionlib/server/action_server.h>
#include <armada/BuildTpgAction.h>
#include <armada/PlanAction.h>
#include <armada/PlanTaskAction.h>
#include <armada/ShortcutAction.h>
#include <ros/ros.h>

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "armada/collision/simd_checker.hpp"
#include "armada/planning/cbs.hpp"
#include "armada/planning/rrt_connect.hpp"
#include "armada/scene/scene_loader.hpp"
#include "current_states.hpp"
#include "job_queue.hpp"
#include "shared_scene.hpp"

namespace armada_ros {

struct ActionSettings {
  std::string default_planner = "rrt";
  double default_time_budget = 10;
  double max_time_budget = 300;
  std::size_t max_queued_goals = 50;
  std::size_t workers = 1;  // goals run at once, on their own checkers (job_queue.hpp)
  // Checkers a goal builds its temporal plan graph with: the worker's and tpg_threads - 1 more
  // of its own, each on a thread (build_tpg, build_modal_tpg).
  std::size_t tpg_threads = 1;
  // Motion checks (CollisionChecker): certified with this sweep step, or the paper's discrete
  // states `resolution` apart.
  bool discrete = false;
  double sweep_step = 0.04;
  double resolution = 0.1;
  // start_from_current: the arms' controller namespaces (empty: "/ROBOT") and how old their
  // joint_states may be (s).
  std::vector<std::string> controllers;
  double state_timeout = 1.0;
};

class MotionActions {
 public:
  // `planned` is called (worker thread) with each successful plan's goal state.
  MotionActions(ros::NodeHandle& nh, SharedScene& scene, std::vector<armada::NamedPose> poses,
                ActionSettings settings, std::function<void(const std::vector<double>&)> planned);

 private:
  using PlanServer = actionlib::ActionServer<armada::PlanAction>;
  using ShortcutServer = actionlib::ActionServer<armada::ShortcutAction>;
  using BuildTpgServer = actionlib::ActionServer<armada::BuildTpgAction>;
  using PlanTaskServer = actionlib::ActionServer<armada::PlanTaskAction>;

  // What one worker thread plans with: its own checker (synced to the shared scene when a goal
  // starts, so a running goal keeps the scene it started with) and planners (CBS keeps its
  // roadmaps in memory per worker).
  struct Worker {
    explicit Worker(armada::Scene scene) : checker(std::move(scene)) {}
    armada::SimdChecker checker;
    std::vector<std::unique_ptr<armada::SimdChecker>> tpg_helpers;  // ActionSettings::tpg_threads
    std::uint64_t seen_revision = 0;
    armada::RrtConnect rrt;
    armada::Cbs cbs;
  };

  template <class Action>
  void enqueue(actionlib::ServerGoalHandle<Action> gh,
               void (MotionActions::*run)(actionlib::ServerGoalHandle<Action>,
                                          const std::atomic<bool>&, Worker&));
  // Cancels a goal, waiting in the queue or running (see enqueue).
  void cancel(const std::string& goal_id);
  void run_plan(PlanServer::GoalHandle gh, const std::atomic<bool>& stop, Worker& w);
  void run_shortcut(ShortcutServer::GoalHandle gh, const std::atomic<bool>& stop, Worker& w);
  void run_build_tpg(BuildTpgServer::GoalHandle gh, const std::atomic<bool>& stop, Worker& w);
  void run_plan_task(PlanTaskServer::GoalHandle gh, const std::atomic<bool>& stop, Worker& w);
  // Throws `collision_code` when the state is in collision, naming the first contact.
  void require_free(Worker& w, const std::vector<double>& q, const std::string& field,
                    int collision_code);
  // Sets request.robots and request.goal (after request.start) from the Plan goal.
  std::vector<double> plan_goal(Worker& w, const armada::PlanGoal& goal,
                                armada::PlanRequest& request);
  // A start or goal: a named pose, or a state; in limits, and collision-free unless
  // collision_code is 0.
  std::vector<double> end_state(Worker& w, const std::string& pose,
                                const sensor_msgs::JointState& state, const std::string& field,
                                int collision_code);
  double budget(const char* action, double requested, double fallback,
                const std::string& field) const;
  // The worker's checker and its TPG helpers, the helpers given the checker's scene.
  std::vector<armada::CollisionChecker*> tpg_checkers(Worker& w);

  SharedScene& scene_;
  std::vector<armada::NamedPose> poses_;
  ActionSettings settings_;
  std::function<void(const std::vector<double>&)> planned_;
  std::vector<std::unique_ptr<Worker>> workers_;  // workers_[i]: worker thread i's only

  PlanServer plan_server_;
  ShortcutServer shortcut_server_;
  BuildTpgServer build_tpg_server_;
  PlanTaskServer plan_task_server_;
  ros::Publisher tpg_markers_;
  CurrentStates current_;
  std::mutex accept_mutex_;  // a goal's accept and push against a cancel of it
  JobQueue queue_;           // last: destroyed first, so the worker stops before what it uses goes
};

}  // namespace armada_ros
