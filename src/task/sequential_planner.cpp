// The synchronous plan: every step in dependency order, one arm at a time, each motion in its
// mode (see assembly_plan.hpp).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <random>

#include "armada/common/error.hpp"
#include "armada/planning/pose_goal.hpp"
#include "armada/planning/rrt_connect.hpp"
#include "armada/shortcut/shortcutter.hpp"
#include "armada/task/assembly_plan.hpp"

namespace armada {

const char* activity_name(ActivityKind kind) {
  switch (kind) {
    case ActivityKind::kMotion:
      return "motion";
    case ActivityKind::kApproach:
      return "approach";
    case ActivityKind::kSkill:
      return "skill";
    case ActivityKind::kAttach:
      return "attach";
    case ActivityKind::kDetach:
      return "detach";
  }
  return "?";
}

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// One step's planning, the arm's joints in and out of the composite configuration.
class StepPlanner {
 public:
  StepPlanner(CollisionChecker& checker, const Task& task, const AssemblyOptions& options, int step,
              int robot, AssemblyPlan& plan)
      : checker_(checker),
        task_(task),
        options_(options),
        step_(task.steps[step]),
        robot_(robot),
        field_("steps[" + std::to_string(step) + "]"),
        part_(task.parts[step_.part].name),
        offset_(checker.scene().robots()[robot].offset),
        dof_(checker.scene().robots()[robot].model->dof()),
        plan_(plan) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw Error(field_, "",
                "part '" + part_ + "' (" + checker_.scene().robots()[robot_].name + "): " + what);
  }

  std::vector<double> composite(const std::vector<double>& joints) const {
    std::vector<double> q = task_.home;
    std::copy(joints.begin(), joints.end(), q.begin() + offset_);
    return q;
  }
  std::vector<double> arm(const std::vector<double>& q) const {
    return {q.begin() + offset_, q.begin() + offset_ + dof_};
  }

  // The gripper moved in a straight line from where `from` holds it to `to` (same orientation):
  // IK every centimetre, each seeded with the one before, so the joints follow the line
  // closely; each piece certified collision-free; sampled at dt. False (and why) when a point
  // has no IK solution near the one before, or a piece collides.
  bool line(const std::vector<double>& from, const Pose& to, ActivityKind kind, const char* what,
            Activity& out, std::vector<double>& end, std::string& why) {
    const RobotModel& model = *checker_.scene().robots()[robot_].model;
    const int link = model.link_index(task_.gripper_link);
    const Pose start = checker_.scene().robots()[robot_].base * model.link_poses(from.data())[link];
    const Eigen::Vector3d move = to.translation() - start.translation();
    const int pieces = std::max(1, static_cast<int>(std::ceil(move.norm() / 0.01)));
    std::vector<std::vector<double>> waypoints{composite(from)};
    std::vector<double> q = from;
    for (int k = 1; k <= pieces; ++k) {
      Pose p = to;
      p.translation() = start.translation() + move * (static_cast<double>(k) / pieces);
      PoseTarget t;
      t.robot = robot_;
      t.link = task_.gripper_link;
      t.pose = p;
      // From the previous point: a random restart would leave the line. Where the search from
      // it stalls (a joint at its limit), from points a few hundredths of a radian away.
      IkOptions ik;
      ik.attempts = 1;
      ik.iterations = 400;
      PoseGoal g = solve_pose_goal(checker_, t, composite(q), ik, what);
      for (int retry = 0; retry < 6 && !g.found; ++retry) {
        std::vector<double> seed = q;
        for (int j = 0; j < dof_; ++j)
          seed[j] += std::uniform_real_distribution<double>(-0.05, 0.05)(nudge_);
        g = solve_pose_goal(checker_, t, composite(seed), ik, what);
      }
      if (!g.found) {
        why = g.message;
        return false;
      }
      const std::vector<double> next = arm(g.state);
      double jump = 0;
      for (int j = 0; j < dof_; ++j) jump = std::max(jump, std::abs(next[j] - q[j]));
      if (jump > 0.3) {
        why = std::string(what) + " needs a large joint move (near a singularity or a limit)";
        return false;
      }
      if (!piece_free(waypoints.back(), g.state, what, why)) return false;
      waypoints.push_back(g.state);
      q = next;
    }
    end = q;
    out = {kind, arm_rows(time_parametrize(waypoints, options_.dt, options_.max_velocity,
                                           checker_.scene()))};
    return true;
  }

  Activity line_or_fail(const std::vector<double>& from, const Pose& to, ActivityKind kind,
                        const char* what, std::vector<double>& end) {
    Activity out;
    std::string why;
    if (!line(from, to, kind, what, out, end, why)) fail(why);
    return out;
  }

  // The gripper holding the part at `at` and the vertical line up from there by `height`,
  // walked down: tries IK solutions from several seeds (home first, then home perturbed) until
  // one's line is clear. `bottom` and `top` get the line's ends.
  Activity descent(const Pose& at, double height, ActivityKind kind, const char* what,
                   std::vector<double>& bottom, std::vector<double>& top) {
    const std::vector<double> home = arm(task_.home);
    const auto& joints = checker_.scene().robots()[robot_].model->joints;
    std::mt19937_64 rng(options_.seed * 7919 + static_cast<std::uint64_t>(robot_));
    Pose above = at;
    above.translation().z() += height;
    std::string why;
    for (int attempt = 0; attempt < 24; ++attempt) {
      std::vector<double> seed = home;
      for (int j = 0; attempt > 0 && j < dof_; ++j)
        seed[j] = std::clamp(seed[j] + std::uniform_real_distribution<double>(-1, 1)(rng),
                             joints[j].lower, joints[j].upper);
      PoseTarget t;
      t.robot = robot_;
      t.link = task_.gripper_link;
      t.pose = at;
      IkOptions ik;
      ik.seed = options_.seed + static_cast<std::uint64_t>(attempt);
      const PoseGoal g = solve_pose_goal(checker_, t, composite(seed), ik, what);
      if (!g.found) {
        why = g.message;
        continue;
      }
      bottom = arm(g.state);
      Activity up;
      if (line(bottom, above, kind, what, up, top, why)) {
        std::reverse(up.path.begin(), up.path.end());
        return up;
      }
    }
    fail(why);
  }

  bool piece_free(const std::vector<double>& qa, const std::vector<double>& qb, const char* what,
                  std::string& why) {
    if (checker_.motion_valid(qa.data(), qb.data())) return true;
    // Name what it runs into: the first contact of 20 states along the piece, if any shows.
    std::vector<double> q(qa.size());
    std::string contact;
    for (int k = 0; k <= 20 && contact.empty(); ++k) {
      for (std::size_t j = 0; j < q.size(); ++j) q[j] = qa[j] + (qb[j] - qa[j]) * k / 20.0;
      const auto contacts = checker_.contacts(q.data(), false);
      if (!contacts.empty())
        contact = std::string(" (") + contact_kind_name(contacts[0].kind) + " " +
                  contacts[0].first + " - " + contacts[0].second + ")";
    }
    why = std::string(what) + " is blocked" + contact;
    return false;
  }

  // A free motion of this arm alone (every other at home): RRT-Connect, then DTS.
  Activity motion(const std::vector<double>& a, const std::vector<double>& b, const char* what,
                  std::uint64_t seed) {
    PlanRequest request;
    request.start = composite(a);
    request.goal = composite(b);
    request.robots = {robot_};
    request.time_budget = options_.motion_time;
    request.seed = seed;
    request.dt = options_.dt;
    request.max_velocity = options_.max_velocity;
    RrtConnect rrt;
    const PlanOutcome plan = rrt.plan(checker_, request);
    if (plan.status != PlanStatus::kSuccess) fail(std::string(what) + ": " + plan.message);
    Trajectory t = plan.trajectory;
    const std::size_t index = plan_.shortcut_iterations.size();
    const bool work_equal = index < options_.shortcut_iterations.size();
    if (work_equal && options_.shortcut_iterations[index] == 0 && t.points.size() > 2) {
      plan_.shortcut_iterations.push_back(0);  // the other run did none here either
    } else if ((options_.shortcut_time > 0 || work_equal) && t.points.size() > 2) {
      ShortcutOptions s;
      s.time_budget = options_.shortcut_time;
      s.max_velocity = options_.max_velocity;
      s.seed = seed;
      if (work_equal) s.max_iterations = options_.shortcut_iterations[index];
      const auto started = std::chrono::steady_clock::now();
      const ShortcutOutcome out = shortcut_trajectory(checker_, t, s);
      plan_.shortcut_time += seconds_since(started);
      plan_.shortcut_iterations.push_back(out.iterations);
      if (out.status == ShortcutStatus::kInvalidInput) fail("shortcut: " + out.message);
      t = out.trajectory;
    }
    return {ActivityKind::kMotion, arm_rows(t)};
  }

 private:
  std::vector<std::vector<double>> arm_rows(const Trajectory& t) const {
    std::vector<std::vector<double>> rows;
    for (const auto& q : t.points) rows.push_back(arm(q));
    return rows;
  }

  CollisionChecker& checker_;
  const Task& task_;
  const AssemblyOptions& options_;
  std::mt19937_64 nudge_{7};
  const TaskStep& step_;
  int robot_;
  std::string field_, part_;
  int offset_, dof_;
  AssemblyPlan& plan_;  // its shortcut_time and shortcut_iterations accumulate
};

// One step by arm r, in the mode `scene` holds; `where` has every part's pose and is updated.
StepPlan plan_step(CollisionChecker& checker, const Task& task, const AssemblyOptions& options,
                   int i, int r, std::vector<Pose>& where, std::uint64_t& seed,
                   AssemblyPlan& out) {
  Scene& scene = checker.scene();
  const TaskStep& s = task.steps[i];
  const std::string& part = task.parts[s.part].name;
  StepPlanner plan(checker, task, options, i, r, out);
  const std::vector<double> home = plan.arm(task.home);
  StepPlan sp;
  sp.step = i;
  sp.robot = r;
  sp.part = s.part;

  // Pick: the arm may touch the part while it closes in on it. The approach is the line
  // from the grasp straight up, walked down.
  scene.set_robot_obstacle_enabled(r, part, false);
  std::vector<double> grasp, above;
  Activity approach =
      plan.descent(where[s.part] * s.grasp.inverse(), s.approach, ActivityKind::kApproach,
                   "the approach to the part", grasp, above);
  scene.set_robot_obstacle_enabled(r, part, true);
  approach.part = s.part;
  sp.activities.push_back(plan.motion(home, above, "home -> above the part", ++seed));
  sp.activities.push_back(std::move(approach));
  scene.remove_obstacle(part);
  Attachment held;
  held.name = part;
  held.robot = r;
  held.link = task.gripper_link;
  held.shape = task.parts[s.part].shape;
  held.pose = s.grasp;
  held.allowed_contacts = task.gripper_links;
  scene.attach(held);
  sp.activities.push_back({ActivityKind::kAttach, {}, s.part, s.grasp});

  // Carry and place.
  std::vector<double> lift;
  sp.activities.push_back(plan.line_or_fail(grasp, gripper_pose(where[s.part], s.grasp, s.retreat),
                                            ActivityKind::kApproach, "the lift", lift));
  std::vector<double> placed, above_target;
  Activity down = plan.descent(s.target * s.grasp.inverse(), s.approach,
                               s.skill.empty() ? ActivityKind::kApproach : ActivityKind::kSkill,
                               "the approach to the target", placed, above_target);
  sp.activities.push_back(plan.motion(lift, above_target, "carrying to the target", ++seed));
  sp.activities.push_back(std::move(down));
  const RobotModel& model = *scene.robots()[r].model;
  sp.placed = scene.robots()[r].base *
              model.link_poses(placed.data())[model.link_index(task.gripper_link)] * s.grasp;
  scene.detach(part);
  scene.add_obstacle({part, task.parts[s.part].shape, sp.placed});
  where[s.part] = sp.placed;
  sp.activities.push_back({ActivityKind::kDetach, {}, s.part, sp.placed});

  // Leave and go home; the arm may touch the part until it is clear of it.
  scene.set_robot_obstacle_enabled(r, part, false);
  std::vector<double> retreat;
  sp.activities.push_back(plan.line_or_fail(placed, gripper_pose(s.target, s.grasp, s.retreat),
                                            ActivityKind::kApproach, "the retreat", retreat));
  sp.activities.back().part = s.part;
  scene.set_robot_obstacle_enabled(r, part, true);
  sp.activities.push_back(plan.motion(retreat, home, "the way home", ++seed));
  for (const auto& a : sp.activities)
    if (!a.path.empty()) sp.duration += options.dt * static_cast<double>(a.path.size() - 1);
  return sp;
}

}  // namespace

AssemblyPlan plan_assembly(CollisionChecker& checker, const Task& task,
                           const std::vector<int>& assignment, const AssemblyOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  const Scene original = checker.scene();
  Scene& scene = checker.scene();
  AssemblyPlan out;
  out.assignment = assignment;
  try {
    for (const auto& p : task.parts) scene.add_obstacle({p.name, p.shape, p.source});
    std::vector<Pose> where(task.parts.size());
    for (std::size_t k = 0; k < task.parts.size(); ++k) where[k] = task.parts[k].source;
    std::uint64_t seed = options.seed;
    for (int i : step_order(task)) {
      // The assigned arm first; an "any" step the assignment's reach test let through but that
      // cannot be planned with it goes to another arm.
      std::vector<int> arms{assignment[i]};
      if (task.steps[i].robot < 0)
        for (int r = 0; r < scene.robot_count(); ++r)
          if (r != assignment[i]) arms.push_back(r);
      std::optional<Error> first_failure;
      bool planned = false;
      for (int r : arms) {
        const Scene before = scene;
        const std::vector<Pose> where_before = where;
        try {
          out.steps.push_back(
              plan_step(checker, task, options, i, r, where, seed, out));
          out.assignment[i] = r;
          out.motions += 3;
          planned = true;
          break;
        } catch (const Error& e) {
          scene = before;
          where = where_before;
          if (!first_failure) first_failure = e;
        }
      }
      if (!planned) throw *first_failure;  // the assigned arm's reason
    }
  } catch (...) {
    scene = original;
    throw;
  }
  scene = original;

  // The synchronous trajectory: the steps' motions one after another, the other arms at home.
  out.synchronous.dt = options.dt;
  out.max_velocity = options.max_velocity;
  out.synchronous.points.push_back(task.home);
  for (const auto& sp : out.steps) {
    const int offset = original.robots()[sp.robot].offset;
    for (const auto& a : sp.activities)
      for (std::size_t k = 1; k < a.path.size(); ++k) {
        std::vector<double> q = task.home;
        std::copy(a.path[k].begin(), a.path[k].end(), q.begin() + offset);
        out.synchronous.points.push_back(q);
      }
  }
  out.planning_time = seconds_since(started);
  return out;
}

void replay_modes(Scene& scene, const Task& task, const AssemblyPlan& plan,
                  const std::function<void(const StepPlan&, const Activity&)>& visit) {
  for (const auto& p : task.parts) scene.add_obstacle({p.name, p.shape, p.source});
  for (const StepPlan& sp : plan.steps)
    for (const Activity& a : sp.activities) {
      const std::string& part = a.part >= 0 ? task.parts[a.part].name : std::string();
      if (a.kind == ActivityKind::kAttach) {
        scene.remove_obstacle(part);
        scene.attach({part, sp.robot, task.gripper_link, task.parts[a.part].shape, a.pose,
                      task.gripper_links});
      } else if (a.kind == ActivityKind::kDetach) {
        scene.detach(part);
        scene.add_obstacle({part, task.parts[a.part].shape, a.pose});
      }
      const bool touching = !a.path.empty() && a.part >= 0;
      if (touching) scene.set_robot_obstacle_enabled(sp.robot, part, false);
      visit(sp, a);
      if (touching) scene.set_robot_obstacle_enabled(sp.robot, part, true);
    }
}

}  // namespace armada
