#include "motion_actions.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "armada/baseline/mesh_check.hpp"
#include "armada/planning/pose_goal.hpp"
#include "armada/shortcut/shortcutter.hpp"
#include "armada/task/assembly_plan.hpp"
#include "armada/tpg/build.hpp"
#include "armada/tpg/modal_shortcut.hpp"
#include "armada/tpg/modal_tpg.hpp"
#include "armada/tpg/tpg_shortcut.hpp"
#include "conversions.hpp"
#include "pose_goal_conversions.hpp"
#include "request_error.hpp"
#include "tpg_conversions.hpp"
#include "trajectory_conversions.hpp"

namespace armada_ros {
namespace {

using Codes = armada::ErrorCodes;

// Answers a goal that ended, by outcome: succeeded, cancelled (PREEMPTED) or refused/failed.
template <class GoalHandle, class Result>
void finish(GoalHandle& gh, Result& result, int code, const std::string& message) {
  result.error_code.val = code;
  result.message = message;
  if (code == Codes::SUCCESS)
    gh.setSucceeded(result, message);
  else if (code == Codes::PREEMPTED)
    gh.setCanceled(result, message);
  else
    gh.setAborted(result, message);
}

// Inside a catch block: answers the goal with the code of whatever its handler threw.
template <class GoalHandle, class Result>
void finish_with_current_exception(GoalHandle& gh, Result& result) {
  std::string message;
  const int code = current_error(Codes::INVALID_REQUEST, message);
  if (code == Codes::FAILURE) ROS_ERROR_STREAM("armada_planner: " << message);
  finish(gh, result, code, message);
}

// The result code of a build that did not succeed.
int tpg_code(armada::TpgBuildStatus s) {
  switch (s) {
    case armada::TpgBuildStatus::kSuccess:
      return Codes::SUCCESS;
    case armada::TpgBuildStatus::kInvalidTrajectory:
      return Codes::INVALID_REQUEST;
    case armada::TpgBuildStatus::kCollision:
      return Codes::INVALID_MOTION_PLAN;
    case armada::TpgBuildStatus::kCancelled:
      return Codes::PREEMPTED;
    case armada::TpgBuildStatus::kTargetConflict:
    case armada::TpgBuildStatus::kStartConflict:
    case armada::TpgBuildStatus::kUnorderable:
      break;
  }
  return Codes::PLANNING_FAILED;
}

}  // namespace

MotionActions::MotionActions(ros::NodeHandle& nh, SharedScene& scene,
                             std::vector<armada::NamedPose> poses, ActionSettings settings,
                             std::function<void(const std::vector<double>&)> planned)
    : scene_(scene),
      poses_(std::move(poses)),
      settings_(std::move(settings)),
      planned_(std::move(planned)),
      plan_server_(nh, "plan", false),
      shortcut_server_(nh, "shortcut", false),
      build_tpg_server_(nh, "build_tpg", false),
      plan_task_server_(nh, "plan_task", false),
      tpg_markers_(nh.advertise<visualization_msgs::MarkerArray>("tpg_markers", 1, true)),
      current_(nh, scene.snapshot(), settings_.controllers, settings_.state_timeout),
      queue_(settings_.max_queued_goals, std::max<std::size_t>(settings_.workers, 1)) {
  // Every checker the node holds checks motions the same way.
  const auto configure = [this](armada::SimdChecker& c) {
    c.set_discrete(settings_.discrete);
    c.set_sweep_step(settings_.sweep_step);  // throws Error on a bad value
    c.set_resolution(settings_.resolution);
  };
  // One checker and planner set per worker, each synced to the shared scene at its next goal.
  for (std::size_t i = 0; i < queue_.workers(); ++i) {
    auto w = std::make_unique<Worker>(scene.snapshot());
    configure(w->checker);
    for (std::size_t k = 1; k < settings_.tpg_threads; ++k) {
      w->tpg_helpers.push_back(std::make_unique<armada::SimdChecker>(scene.snapshot()));
      configure(*w->tpg_helpers.back());
    }
    workers_.push_back(std::move(w));
  }
  plan_server_.registerGoalCallback(
      [this](PlanServer::GoalHandle gh) { enqueue(gh, &MotionActions::run_plan); });
  plan_server_.registerCancelCallback(
      [this](PlanServer::GoalHandle gh) { cancel(gh.getGoalID().id); });
  shortcut_server_.registerGoalCallback(
      [this](ShortcutServer::GoalHandle gh) { enqueue(gh, &MotionActions::run_shortcut); });
  shortcut_server_.registerCancelCallback(
      [this](ShortcutServer::GoalHandle gh) { cancel(gh.getGoalID().id); });
  build_tpg_server_.registerGoalCallback(
      [this](BuildTpgServer::GoalHandle gh) { enqueue(gh, &MotionActions::run_build_tpg); });
  build_tpg_server_.registerCancelCallback(
      [this](BuildTpgServer::GoalHandle gh) { cancel(gh.getGoalID().id); });
  plan_task_server_.registerGoalCallback(
      [this](PlanTaskServer::GoalHandle gh) { enqueue(gh, &MotionActions::run_plan_task); });
  plan_task_server_.registerCancelCallback(
      [this](PlanTaskServer::GoalHandle gh) { cancel(gh.getGoalID().id); });
  // actionlib's goal subscriber keeps 50 messages by default: a burst of goals behind a long
  // one would lose goals before they reach the queue, leaving their clients waiting for ever.
  // Room for every goal the queue may refuse at once, and for their results.
  const int queue =
      static_cast<int>(std::min<std::size_t>(settings_.max_queued_goals, 100000)) + 1000;
  for (const char* action : {"plan", "shortcut", "build_tpg", "plan_task"}) {
    nh.setParam(std::string(action) + "/actionlib_server_sub_queue_size", queue);
    nh.setParam(std::string(action) + "/actionlib_server_pub_queue_size", queue);
  }
  plan_server_.start();
  shortcut_server_.start();
  build_tpg_server_.start();
  plan_task_server_.start();
}

template <class Action>
void MotionActions::enqueue(actionlib::ServerGoalHandle<Action> gh,
                            void (MotionActions::*run)(actionlib::ServerGoalHandle<Action>,
                                                       const std::atomic<bool>&, Worker&)) {
  using Result = typename Action::_action_result_type::_result_type;
  // actionlib calls the goal and cancel callbacks unlocked, from different spinner threads: the
  // lock keeps a cancel from landing between the accept and the push, where the queue would not
  // know the goal yet.
  std::lock_guard<std::mutex> lock(accept_mutex_);
  // Accepted first: the worker may finish the goal before push() even returns.
  gh.setAccepted("queued");
  if (gh.getGoalStatus().status == actionlib_msgs::GoalStatus::PREEMPTING) {
    Result result;  // its cancel came before its goal callback ran
    finish(gh, result, Codes::PREEMPTED, "cancelled before it was queued");
    return;
  }
  auto job = std::make_shared<Job>();
  job->id = gh.getGoalID().id;
  job->client = client_of_goal(job->id);
  job->run = [this, gh, run](const std::atomic<bool>& stop, std::size_t worker) {
    (this->*run)(gh, stop, *workers_[worker]);
  };
  job->cancel_waiting = [gh]() mutable {
    Result result;
    finish(gh, result, Codes::PREEMPTED, "cancelled while waiting in the queue");
  };
  if (!queue_.push(job)) {
    Result result;
    finish(gh, result, Codes::INVALID_REQUEST,
           "queue full: " + std::to_string(settings_.max_queued_goals) +
               " goals are already waiting; try again later");
  }
}

void MotionActions::cancel(const std::string& goal_id) {
  std::lock_guard<std::mutex> lock(accept_mutex_);
  queue_.cancel(goal_id);
}

double MotionActions::budget(const char* action, double requested, double fallback,
                             const std::string& field) const {
  if (requested == 0) return fallback;
  if (!std::isfinite(requested) || requested < 0 || requested > settings_.max_time_budget)
    throw RequestError(Codes::INVALID_REQUEST, action, field,
                       "must be between 0 and " + std::to_string(settings_.max_time_budget) +
                           " s (~max_time_budget), got " + std::to_string(requested));
  return requested;
}

std::vector<double> MotionActions::end_state(Worker& w, const std::string& pose,
                                             const sensor_msgs::JointState& state,
                                             const std::string& field, int collision_code) {
  const armada::Scene& scene = w.checker.scene();
  std::vector<double> q;
  if (!pose.empty() && (!state.position.empty() || !state.name.empty()))
    throw RequestError(Codes::INVALID_REQUEST, "plan", field,
                       "give " + field + "_pose or " + field + ", not both");
  if (!pose.empty()) {
    for (const auto& p : poses_)
      if (p.name == pose) q = p.config;
    if (q.empty()) {
      std::string names;
      for (const auto& p : poses_) names += (names.empty() ? "" : ", ") + p.name;
      throw RequestError(
          Codes::INVALID_ROBOT_OR_JOINT, "plan", field + "_pose",
          "no named pose '" + pose + "' (" + (names.empty() ? "no pose file loaded" : names) + ")");
    }
    try {
      scene.check_config(q.data(), static_cast<int>(q.size()), field + "_pose");
    } catch (const armada::Error& e) {  // a pose file that does not fit this scene's limits
      throw RequestError(Codes::INVALID_ROBOT_STATE, "plan", "", e.what());
    }
  } else {
    q = to_checked_configuration(state, scene, "plan", field);
  }
  if (collision_code != 0) require_free(w, q, field, collision_code);
  return q;
}

void MotionActions::require_free(Worker& w, const std::vector<double>& q, const std::string& field,
                                 int collision_code) {
  const auto contacts = w.checker.contacts(q.data(), false);
  if (!contacts.empty())
    throw RequestError(collision_code, "plan", field,
                       std::string("in collision: ") + armada::contact_kind_name(contacts[0].kind) +
                           " " + contacts[0].first + " - " + contacts[0].second);
}

// The composite goal: goal / goal_pose (or the start), held robots at their start, link pose
// goals solved by IK around it; collision-free.
std::vector<double> MotionActions::plan_goal(Worker& w, const armada::PlanGoal& goal,
                                             armada::PlanRequest& request) {
  const armada::Scene& scene = w.checker.scene();
  std::vector<char> listed(static_cast<std::size_t>(scene.robot_count()), 0);
  for (std::size_t i = 0; i < goal.robots.size(); ++i) {
    const std::string field = "robots[" + std::to_string(i) + "]";
    const int r = scene.robot_index(goal.robots[i]);
    if (r < 0)
      throw RequestError(Codes::INVALID_ROBOT_OR_JOINT, "plan", field,
                         "unknown robot '" + goal.robots[i] + "'");
    if (listed[r]++)
      throw RequestError(Codes::INVALID_REQUEST, "plan", field,
                         "'" + goal.robots[i] + "' listed twice");
    request.robots.push_back(r);
  }
  const bool composite =
      !goal.goal_pose.empty() || !goal.goal.name.empty() || !goal.goal.position.empty();
  if (!composite && goal.goal_link_poses.empty())
    throw RequestError(Codes::INVALID_REQUEST, "plan", "goal",
                       "give goal_pose, goal or goal_link_poses");
  request.goal = composite ? end_state(w, goal.goal_pose, goal.goal, "goal", 0) : request.start;
  armada::hold_unlisted_at_start(request, scene);
  if (!goal.goal_link_poses.empty()) {
    const std::vector<char> moving = armada::moving_robots(request, scene.robot_count());
    std::vector<armada::PoseTarget> targets;
    for (std::size_t i = 0; i < goal.goal_link_poses.size(); ++i) {
      const std::string field = "goal_link_poses[" + std::to_string(i) + "]";
      targets.push_back(to_pose_target(goal.goal_link_poses[i], scene, "plan", field));
      if (!moving[targets.back().robot])
        throw RequestError(
            Codes::INVALID_REQUEST, "plan", field + ".robot",
            "'" + goal.goal_link_poses[i].robot + "' is not in robots: it holds its start");
    }
    armada::IkOptions ik;
    ik.seed = request.seed;
    armada::PoseGoal solved;
    try {
      solved = armada::solve_pose_goals(w.checker, targets, request.goal, ik, "goal_link_poses");
    } catch (const armada::Error& e) {  // two goals for one robot
      throw RequestError(Codes::INVALID_REQUEST, "plan", "", e.what());
    }
    if (!solved.found) throw RequestError(Codes::NO_IK_SOLUTION, "plan", "", solved.message);
    request.goal = solved.state;
  }
  require_free(w, request.goal, "goal", Codes::GOAL_IN_COLLISION);
  return request.goal;
}

void MotionActions::run_plan(PlanServer::GoalHandle gh, const std::atomic<bool>& stop, Worker& w) {
  armada::PlanResult result;
  try {
    scene_.sync(w.checker, w.seen_revision);
    const armada::PlanGoal& goal = *gh.getGoal();
    const std::string planner_name =
        goal.planner.empty() ? settings_.default_planner : goal.planner;
    armada::Planner* planner = nullptr;
    if (planner_name == "rrt") planner = &w.rrt;
    if (planner_name == "cbs") planner = &w.cbs;
    if (!planner)
      throw RequestError(Codes::INVALID_REQUEST, "plan", "planner",
                         "unknown planner '" + planner_name + "' (rrt, cbs)");
    armada::PlanRequest request;
    request.time_budget =
        budget("plan", goal.time_budget, settings_.default_time_budget, "time_budget");
    const double shortcut_budget = budget("plan", goal.shortcut_time, 0, "shortcut_time");
    request.seed = goal.seed == 0 ? 1 : goal.seed;
    if (goal.start_from_current) {
      if (!goal.start_pose.empty() || !goal.start.name.empty() || !goal.start.position.empty())
        throw RequestError(Codes::INVALID_REQUEST, "plan", "start_from_current",
                           "give start_from_current, start_pose or start, not two of them");
      sensor_msgs::JointState now;
      now.position = current_.composite(w.checker.scene());
      request.start = end_state(w, "", now, "start", Codes::START_STATE_IN_COLLISION);
    } else {
      request.start =
          end_state(w, goal.start_pose, goal.start, "start", Codes::START_STATE_IN_COLLISION);
    }
    plan_goal(w, goal, request);
    const bool cbs = planner == &w.cbs;
    request.progress = [&](double elapsed, const armada::PlanStats& stats) {
      armada::PlanFeedback feedback;
      feedback.stage = "planning";
      feedback.elapsed = elapsed;
      feedback.iterations = cbs ? stats.ct_expansions : stats.iterations;
      gh.publishFeedback(feedback);
    };

    const armada::PlanOutcome plan = planner->plan(w.checker, request, &stop);
    result.planning_time = plan.planning_time;
    result.iterations = cbs ? plan.stats.ct_expansions : plan.stats.iterations;
    if (stop) return finish(gh, result, Codes::PREEMPTED, "cancelled while planning");
    switch (plan.status) {
      case armada::PlanStatus::kSuccess:
        break;
      case armada::PlanStatus::kTimedOut:
        return finish(gh, result, Codes::TIMED_OUT, plan.message);
      case armada::PlanStatus::kInvalidStart:
        return finish(gh, result, Codes::START_STATE_IN_COLLISION, plan.message);
      case armada::PlanStatus::kInvalidGoal:
        return finish(gh, result, Codes::GOAL_IN_COLLISION, plan.message);
      case armada::PlanStatus::kInvalidRequest:
        return finish(gh, result, Codes::INVALID_REQUEST, plan.message);
      case armada::PlanStatus::kFailed:
        return finish(gh, result, Codes::PLANNING_FAILED, plan.message);
    }
    armada::Trajectory trajectory = plan.trajectory;
    result.makespan_before_shortcut = trajectory.makespan();
    std::string message = plan.message;
    if (shortcut_budget > 0) {
      armada::ShortcutOptions options;
      options.time_budget = shortcut_budget;
      options.seed = request.seed;
      const auto shortcut = armada::shortcut_trajectory(w.checker, trajectory, options, &stop,
                                                        [&](const armada::ShortcutProgress& p) {
                                                          armada::PlanFeedback feedback;
                                                          feedback.stage = "shortcutting";
                                                          feedback.elapsed = p.time;
                                                          feedback.iterations = result.iterations;
                                                          feedback.makespan = p.makespan;
                                                          gh.publishFeedback(feedback);
                                                        });
      if (shortcut.status == armada::ShortcutStatus::kInvalidInput)
        return finish(gh, result, Codes::FAILURE, "internal error: " + shortcut.message);
      trajectory = shortcut.trajectory;
      result.shortcut_time = shortcut.log.back().time;
      message += "; shortcut for " + std::to_string(result.shortcut_time) + " s";
    }
    if (goal.mesh_check && !stop) {
      armada::PlanFeedback feedback;
      feedback.stage = "mesh_check";
      feedback.iterations = result.iterations;
      feedback.makespan = trajectory.makespan();
      gh.publishFeedback(feedback);
      armada::MeshChecker meshes(w.checker.scene());
      const armada::MeshCheckResult m =
          meshes.check(trajectory.points, trajectory.dt, w.checker.resolution());
      result.mesh_clearance = m.min_clearance;
      result.mesh_states = m.states;
      const std::string pair = std::string(armada::contact_kind_name(m.nearest.kind)) + " " +
                               m.nearest.first + " - " + m.nearest.second;
      char at[64];
      std::snprintf(at, sizeof at, " at t = %.2f s", m.contact_time);
      if (!m.collision_free)
        return finish(gh, result, Codes::INVALID_MOTION_PLAN,
                      "mesh check: the links' meshes touch (" + pair + at +
                          "); the spheres let the trajectory pass");
      char clearance[96];
      std::snprintf(clearance, sizeof clearance, "; mesh check: min clearance %.2f mm (",
                    m.min_clearance * 1e3);
      message += clearance + pair + at + ")";
    }
    result.trajectory = to_msg(trajectory, w.checker.scene());
    result.makespan = trajectory.makespan();
    if (stop)  // during shortcutting: the trajectory so far is valid and goes back with the code
      return finish(gh, result, Codes::PREEMPTED, "cancelled while shortcutting");
    if (goal.build_tpg) {
      armada::PlanFeedback feedback;
      feedback.stage = "building_tpg";
      feedback.iterations = result.iterations;
      feedback.makespan = result.makespan;
      gh.publishFeedback(feedback);
      armada::TpgBuildOptions options;
      options.group = w.checker.lanes();
      const armada::TpgBuildOutcome b =
          armada::build_tpg(tpg_checkers(w), trajectory, options, &stop);
      result.tpg_build_time = b.stats.build_seconds;
      result.tpg_build_threads = b.stats.threads;
      if (b.status != armada::TpgBuildStatus::kSuccess)
        return finish(gh, result, tpg_code(b.status), "tpg: " + b.message);
      result.tpg = to_msg(b.graph, w.checker.scene());
      tpg_markers_.publish(tpg_markers(b.graph, w.checker.scene()));
      message += "; temporal plan graph built in " + std::to_string(result.tpg_build_time) + " s";
    }
    if (planned_) planned_(request.goal);
    finish(gh, result, Codes::SUCCESS, message);
  } catch (...) {
    finish_with_current_exception(gh, result);
  }
}

void MotionActions::run_shortcut(ShortcutServer::GoalHandle gh, const std::atomic<bool>& stop,
                                 Worker& w) {
  armada::ShortcutResult result;
  try {
    scene_.sync(w.checker, w.seen_revision);
    const armada::ShortcutGoal& goal = *gh.getGoal();
    armada::ShortcutOptions options;
    options.time_budget = budget("shortcut", goal.time_budget, 1.0, "time_budget");
    options.seed = goal.seed == 0 ? 1 : goal.seed;
    const std::string method = goal.method.empty() ? "dts" : goal.method;
    if (!armada::parse_shortcut_method(method, options.method))
      throw RequestError(Codes::INVALID_REQUEST, "shortcut", "method",
                         "unknown method '" + method + "' (dts, composite, prioritized, path, rr)");
    const armada::Trajectory input = to_trajectory(goal.trajectory, w.checker.scene(), "shortcut");
    const auto out = armada::shortcut_trajectory(w.checker, input, options, &stop,
                                                 [&](const armada::ShortcutProgress& p) {
                                                   armada::ShortcutFeedback feedback;
                                                   feedback.elapsed = p.time;
                                                   feedback.makespan = p.makespan;
                                                   feedback.path_length = p.path_length;
                                                   gh.publishFeedback(feedback);
                                                 });
    if (out.status == armada::ShortcutStatus::kInvalidInput)
      throw RequestError(Codes::INVALID_REQUEST, "shortcut", "", out.message);
    result.trajectory = to_msg(out.trajectory, w.checker.scene());
    result.makespan_before = input.makespan();
    result.makespan = out.trajectory.makespan();
    result.shortcut_time = out.log.back().time;
    if (out.status == armada::ShortcutStatus::kPreempted)
      return finish(gh, result, Codes::PREEMPTED, "cancelled while shortcutting");
    finish(gh, result, Codes::SUCCESS,
           "makespan " + std::to_string(result.makespan_before) + " s -> " +
               std::to_string(result.makespan) + " s");
  } catch (...) {
    finish_with_current_exception(gh, result);
  }
}

std::vector<armada::CollisionChecker*> MotionActions::tpg_checkers(Worker& w) {
  std::vector<armada::CollisionChecker*> out{&w.checker};
  for (auto& helper : w.tpg_helpers) {
    helper->scene() = w.checker.scene();  // the goal's scene, whatever changed since it started
    out.push_back(helper.get());
  }
  return out;
}

void MotionActions::run_build_tpg(BuildTpgServer::GoalHandle gh, const std::atomic<bool>& stop,
                                  Worker& w) {
  armada::BuildTpgResult result;
  try {
    scene_.sync(w.checker, w.seen_revision);
    const armada::BuildTpgGoal& goal = *gh.getGoal();
    armada::TpgBuildOptions options;
    const std::string method = goal.method.empty() ? "transit" : goal.method;
    if (!armada::parse_tpg_method(method, options.method))
      throw RequestError(Codes::INVALID_REQUEST, "build_tpg", "method",
                         "unknown method '" + method + "' (transit, pointwise)");
    if (goal.group_size < 0 || goal.group_size > 4096)
      throw RequestError(
          Codes::INVALID_REQUEST, "build_tpg", "group_size",
          "must be in [0, 4096] (0: the SIMD lane count), got " + std::to_string(goal.group_size));
    options.group = goal.group_size == 0 ? w.checker.lanes() : goal.group_size;
    const double shortcut_budget = budget("build_tpg", goal.shortcut_time, 0, "shortcut_time");
    const armada::Trajectory input = to_trajectory(goal.trajectory, w.checker.scene(), "build_tpg");
    const auto started = std::chrono::steady_clock::now();
    const auto feedback = [&](const char* stage) {
      armada::BuildTpgFeedback f;
      f.stage = stage;
      f.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      gh.publishFeedback(f);
    };
    feedback("building");
    const armada::TpgBuildOutcome b = armada::build_tpg(tpg_checkers(w), input, options, &stop);
    result.build_time = b.stats.build_seconds;
    result.build_threads = b.stats.threads;
    if (b.status != armada::TpgBuildStatus::kSuccess)
      return finish(gh, result, tpg_code(b.status), b.message);
    armada::Tpg graph = b.graph;
    result.makespan_before_shortcut = b.stats.makespan;
    std::string message = "built: " + std::to_string(b.graph.edges.size()) + " edges, makespan " +
                          std::to_string(b.stats.makespan) + " s";
    if (shortcut_budget > 0) {
      feedback("shortcutting");
      armada::TpgShortcutOptions so;
      so.time_budget = shortcut_budget;
      so.seed = goal.seed == 0 ? 1 : goal.seed;
      const armada::TpgShortcutStats s = armada::shortcut_tpg(w.checker, graph, so, &stop);
      result.shortcut_time = s.seconds;
      message += "; shortcut to " + std::to_string(s.makespan_after) + " s";
    }
    result.graph = to_msg(graph, w.checker.scene());
    tpg_markers_.publish(tpg_markers(graph, w.checker.scene()));
    if (stop)  // during shortcutting: the graph so far is valid and goes back with the code
      return finish(gh, result, Codes::PREEMPTED, "cancelled while shortcutting");
    finish(gh, result, Codes::SUCCESS, message);
  } catch (...) {
    finish_with_current_exception(gh, result);
  }
}

void MotionActions::run_plan_task(PlanTaskServer::GoalHandle gh, const std::atomic<bool>& stop,
                                  Worker& w) {
  armada::PlanTaskResult result;
  try {
    scene_.sync(w.checker, w.seen_revision);
    const armada::PlanTaskGoal& goal = *gh.getGoal();
    const armada::Scene& scene = w.checker.scene();
    if (goal.task.empty() || goal.task.size() > 4096)
      throw RequestError(Codes::INVALID_REQUEST, "plan_task", "task",
                         "a task name (config/tasks/NAME.yaml) or a path, at most 4096 characters");
    // The task plans on this node's scene (with its changes so far), which must be the one the
    // task was written for. A file the loader refuses is the request's fault.
    std::string wanted;
    armada::Task task;
    try {
      wanted = armada::load_scene(armada::task_scene(goal.task)).name();
      if (wanted == scene.name()) task = armada::load_task(goal.task, scene);
    } catch (const armada::Error& e) {
      throw RequestError(Codes::INVALID_REQUEST, "plan_task", "", e.what());
    }
    if (wanted != scene.name())
      throw RequestError(Codes::INVALID_REQUEST, "plan_task", "task",
                         "'" + goal.task + "' is a task for scene " + wanted +
                             "; this node plans " + scene.name());
    armada::AssemblyOptions options;
    options.seed = goal.seed == 0 ? 1 : goal.seed;
    options.motion_time = budget("plan_task", goal.motion_time, 5.0, "motion_time");
    options.shortcut_time = budget("plan_task", goal.shortcut_time, 0.1, "shortcut_time");
    const double tpg_shortcut_time =
        budget("plan_task", goal.tpg_shortcut_time, 0, "tpg_shortcut_time");
    const auto started = std::chrono::steady_clock::now();
    const auto feedback = [&](const char* stage) {
      armada::PlanTaskFeedback f;
      f.stage = stage;
      f.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      gh.publishFeedback(f);
    };
    auto seconds = [](std::chrono::steady_clock::time_point t) {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    };
    feedback("assignment");
    auto t = std::chrono::steady_clock::now();
    const std::vector<int> assignment = armada::assign_steps(w.checker, task);
    result.assignment_time = seconds(t);
    if (stop) return finish(gh, result, Codes::PREEMPTED, "cancelled after the assignment");
    feedback("planning");
    t = std::chrono::steady_clock::now();
    const armada::AssemblyPlan plan = armada::plan_assembly(w.checker, task, assignment, options);
    result.planning_time = seconds(t);
    if (stop) return finish(gh, result, Codes::PREEMPTED, "cancelled after planning");
    feedback("tpg");
    armada::ModalBuildStats stats;
    const auto builders = tpg_checkers(w);
    armada::ModalTpg tpg = armada::build_modal_tpg(builders, task, plan, &stats);
    result.tpg_time = stats.build_seconds;
    result.tpg_threads = static_cast<int>(builders.size());
    result.synchronous_makespan = stats.synchronous_makespan;
    result.built_makespan = result.makespan = stats.makespan;
    if (stop) return finish(gh, result, Codes::PREEMPTED, "cancelled after building the graph");
    if (tpg_shortcut_time > 0) {
      feedback("tpg_shortcut");
      armada::TpgShortcutOptions o;
      o.time_budget = tpg_shortcut_time;
      o.seed = options.seed;
      o.max_velocity = plan.max_velocity;
      const armada::TpgShortcutStats s = armada::shortcut_modal_tpg(w.checker, tpg, o, &stop);
      result.tpg_shortcut_time = s.seconds;
      result.makespan = s.makespan_after;
    }
    result.graph = to_msg(tpg, scene);
    for (int r : plan.assignment) result.step_robots.push_back(scene.robots()[r].name);
    char text[200];
    std::snprintf(text, sizeof text,
                  "%zu steps planned, graph of %zu edges; makespan %.1f s one arm at a time, "
                  "%.1f s with the graph%s",
                  plan.steps.size(), tpg.graph.edges.size(), result.synchronous_makespan,
                  result.makespan, tpg_shortcut_time > 0 ? " (shortcut)" : "");
    finish(gh, result, Codes::SUCCESS, text);
  } catch (const RequestError&) {
    finish_with_current_exception(gh, result);
    return;
  } catch (const armada::Error& e) {  // a step no arm can do, with the step and the reason
    finish(gh, result, Codes::PLANNING_FAILED, std::string("plan_task: ") + e.what());
    return;
  } catch (...) {
    finish_with_current_exception(gh, result);
  }
}

}  // namespace armada_ros
