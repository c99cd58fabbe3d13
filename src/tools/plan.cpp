// armada plan: one planning request on a scene, from the command line.
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>

#include "armada/common/error.hpp"
#include "armada/scene/scene_loader.hpp"
#include "armada/baseline/mesh_check.hpp"
#include "armada/shortcut/shortcutter.hpp"
#include "armada/tpg/tpg_file.hpp"
#include "backends.hpp"
#include "cli.hpp"
#include "configuration_args.hpp"
#include "pose_args.hpp"
#include "mesh_check_report.hpp"
#include "shortcut_report.hpp"
#include "tpg_common.hpp"

namespace {

const char* kUsage =
    "usage: armada plan --env SCENE --start NAME|VALUES [--goal NAME|VALUES] [--planner PLANNER]\n"
    "                   [--robots A,B] [--goal-link ROBOT/LINK:x,y,z[,qx,qy,qz,qw][;...]]\n"
    "                   [--tolerance MM,MRAD]\n"
    "                   [--time S] [--seed N] [--backend simd|fcl] [--poses FILE] [--out FILE]\n"
    "                   [--shortcut S [--method dts|composite|prioritized|path|rr]]\n"
    "                   [--sweep-step M | --discrete [--resolution R]] [--padding M]\n"
    "                   [--tpg FILE.json [--method-tpg transit|pointwise] [--group K]]\n"
    "  NAME: a named pose of the scene's pose file (config/poses/SCENE.yaml or --poses).\n"
    "  VALUES: joint values, ',' between joints and ';' between robots, in scene order.\n"
    "  PLANNER: rrt (default), cbs, rrt:KEY=VALUE[:KEY=VALUE..] (RRT-Connect's options: step,\n"
    "  goal_bias, metric l1|l2, sampler uniform|halton, check_samples 0|1, dynamic_domain 0|1,\n"
    "  domain_radius, domain_alpha, domain_min, balance 0|1, tree_ratio), rrt:before (the\n"
    "  earlier settings), cbs:suboptimality=W (focal search, W in [1, 100], default 2).\n"
    "  --robots: only these move; the others hold their start (their part of --goal unused).\n"
    "  --goal-link: a robot's goal as its link's pose in the world frame (position alone, or\n"
    "  with a quaternion), solved by collision-free IK; other robots' goals from --goal, else\n"
    "  their start. --tolerance: of link goals, default 0.1,1 (mm, mrad).\n"
    "  Prints status, planning time and makespan; --out writes the trajectory as CSV.\n"
    "  --shortcut S: then shortcut the trajectory for S seconds (written instead to --out).\n"
    "  Motions are collision-free along their whole length (certified, sweep step M metres,\n"
    "  default 0.04); --discrete checks only states R rad apart (the paper's; default 0.1).\n"
    "  --tpg: also builds the temporal plan graph of the (shortcut) trajectory (armada tpg).\n"
    "  --mesh-check: the final trajectory re-checked with FCL against the links' meshes (their\n"
    "  URDF visuals) at every sample and between samples at the checker's resolution; prints\n"
    "  the smallest clearance, or the contact and exit 1 (nothing written) when one touches.\n";

}  // namespace

int main(int argc, char** argv) {
  armada::cli::Args args(argc, argv, "plan",
                         armada::cli::with_motion_options(
                             {"--env", "--start", "--goal", "--planner", "--time", "--seed",
                              "--backend", "--poses", "--out", "--shortcut", "--method", "--tpg",
                              "--method-tpg", "--group", "--robots", "--goal-link", "--tolerance"}),
                         armada::cli::with_motion_flags({"--mesh-check"}));
  if (args.help()) {
    std::cout << kUsage;
    return 0;
  }
  try {
    armada::Scene scene = armada::load_scene(args.require("--env"));
    const std::string poses = args.get("--poses", scene.name());
    armada::PlanRequest request;
    request.start =
        armada::cli::resolve_configuration(args.require("--start"), scene, poses, "--start");
    if (!args.has("--goal") && !args.has("--goal-link"))
      args.fail("give --goal, --goal-link or both");
    request.goal = args.has("--goal") ? armada::cli::resolve_configuration(args.get("--goal"),
                                                                           scene, poses, "--goal")
                                      : request.start;
    if (args.has("--robots"))
      request.robots = armada::cli::parse_robots(args.get("--robots"), scene, "--robots");
    if (request.start.size() == request.goal.size()) armada::hold_unlisted_at_start(request, scene);
    request.time_budget = armada::cli::seconds(args, "--time", "10");
    request.seed = static_cast<std::uint64_t>(args.integer("--seed", 1));
    armada::ShortcutOptions shortcut;
    if (args.has("--shortcut")) shortcut.time_budget = armada::cli::seconds(args, "--shortcut", "");
    shortcut.seed = request.seed;
    const std::string method = args.get("--method", "dts");
    if (!armada::parse_shortcut_method(method, shortcut.method))
      args.fail("unknown method '" + method + "' (dts, composite, prioritized, path, rr)");

    auto checker = armada::cli::make_checker(args, args.get("--backend", "simd"), std::move(scene));
    armada::cli::configure_motion(args, *checker);
    auto planner = armada::cli::make_planner(args, args.get("--planner", "rrt"));
    if (args.has("--goal-link")) {
      const auto targets = armada::cli::parse_pose_targets(
          args.get("--goal-link"), checker->scene(), "--goal-link", args.get("--tolerance"));
      const std::vector<char> moving =
          armada::moving_robots(request, checker->scene().robot_count());
      for (const auto& t : targets)
        if (!moving[t.robot])
          args.fail("--goal-link: robot '" + checker->scene().robots()[t.robot].name +
                    "' is not in --robots");
      armada::IkOptions ik;
      ik.seed = request.seed;
      const armada::PoseGoal g =
          armada::solve_pose_goals(*checker, targets, request.goal, ik, "--goal-link");
      if (!g.found) args.fail(g.message);
      request.goal = g.state;
      std::cout << "goal_from_ik: " << armada::cli::values_text(g.state, checker->scene()) << "\n";
    }

    const armada::PlanOutcome result = planner->plan(*checker, request);
    std::cout << "status: " << armada::plan_status_name(result.status) << "\n"
              << "message: " << result.message << "\n"
              << std::fixed << std::setprecision(6) << "planning_time_s: " << result.planning_time
              << "\n";
    const armada::PlanTimes& parts = result.stats.times;
    std::cout << "planning_parts_s: validation " << parts.validation << ", preparation "
              << parts.preparation << ", search " << parts.search << ", parametrization "
              << parts.parametrization << ", recheck " << parts.recheck << "\n";
    if (result.status != armada::PlanStatus::kSuccess) return 1;
    std::cout << std::setprecision(2) << "makespan_s: " << result.trajectory.makespan() << "\n"
              << "waypoints: " << result.path.size() << "\n"
              << "iterations: " << result.stats.iterations << "\n";
    armada::Trajectory trajectory = result.trajectory;
    if (args.has("--shortcut")) {
      const armada::ShortcutOutcome s =
          armada::shortcut_trajectory(*checker, result.trajectory, shortcut);
      if (s.status == armada::ShortcutStatus::kInvalidInput)
        args.fail("shortcut: " + s.message);  // a planner bug: its trajectories are valid
      armada::cli::print_shortcut_report(result.trajectory, s);
      trajectory = s.trajectory;
    }
    if (args.has("--mesh-check")) {
      armada::MeshChecker meshes(checker->scene());
      const armada::MeshCheckResult m =
          meshes.check(trajectory.points, trajectory.dt, checker->resolution());
      armada::cli::print_mesh_check(m);
      if (!m.collision_free) return 1;
    }
    if (args.has("--out")) {
      std::ofstream out(args.get("--out"));
      if (!out) args.fail(args.get("--out") + ": cannot write");
      out << armada::trajectory_csv(checker->scene(), trajectory);
    }
    if (args.has("--tpg")) {
      const armada::TpgBuildOptions o =
          armada::cli::tpg_options(args, checker->scene(), "--method-tpg");
      const armada::TpgBuildOutcome b = armada::build_tpg({checker.get()}, trajectory, o);
      if (b.status != armada::TpgBuildStatus::kSuccess) args.fail("tpg: " + b.message);
      armada::cli::print_tpg_build(checker->scene(), b);
      std::ofstream out(args.get("--tpg"));
      if (!out) args.fail(args.get("--tpg") + ": cannot write");
      out << armada::tpg_json(checker->scene(), args.require("--env"), b.graph,
                              armada::cli::tpg_file_stats(b.stats));
    }
  } catch (const armada::Error& e) {
    args.fail(e.what());
  }
  return 0;
}
