// armada ik: collision-free inverse kinematics of one robot link, from the command line.
#include <iomanip>
#include <iostream>

#include "armada/common/error.hpp"
#include "armada/planning/pose_goal.hpp"
#include "armada/scene/scene_loader.hpp"
#include "backends.hpp"
#include "cli.hpp"
#include "configuration_args.hpp"
#include "pose_args.hpp"

namespace {

const char* kUsage =
    "usage: armada ik --env SCENE --target ROBOT/LINK:x,y,z[,qx,qy,qz,qw] [--state NAME|VALUES]\n"
    "                 [--tolerance MM,MRAD] [--attempts N] [--seed N] [--backend simd|fcl]\n"
    "                 [--poses FILE]\n"
    "  Joint values that put LINK (its frame) at the pose, world frame: a position alone or\n"
    "  with a quaternion; within the joint limits and collision-free with the other robots\n"
    "  at --state (a named pose or VALUES, also the first seed; default: the first named pose).\n"
    "  --tolerance: default 0.1,1 (0.1 mm, 1 mrad; 'any' for MRAD: position only).\n"
    "  Prints the composite state as VALUES (for --start/--goal) and the errors; exit 1 when\n"
    "  no collision-free solution was found, with the reason.\n";

}  // namespace

int main(int argc, char** argv) {
  armada::cli::Args args(argc, argv, "ik",
                         {"--env", "--target", "--state", "--tolerance", "--attempts", "--seed",
                          "--backend", "--poses"},
                         {});
  if (args.help()) {
    std::cout << kUsage;
    return 0;
  }
  try {
    armada::Scene scene = armada::load_scene(args.require("--env"));
    const std::string poses = args.get("--poses", scene.name());
    std::vector<double> state;
    if (args.has("--state")) {
      state = armada::cli::resolve_configuration(args.get("--state"), scene, poses, "--state");
    } else {
      const auto named = armada::load_poses(poses, scene);
      if (named.empty()) args.fail("no --state and no named pose in " + poses);
      state = named.front().config;
    }
    const auto targets = armada::cli::parse_pose_targets(args.require("--target"), scene,
                                                         "--target", args.get("--tolerance"));
    if (targets.size() != 1) args.fail("--target: one target (armada plan --goal-link takes more)");
    armada::IkOptions options;
    options.attempts = static_cast<int>(args.integer("--attempts", options.attempts));
    options.seed = static_cast<std::uint64_t>(args.integer("--seed", 1));
    auto checker = armada::cli::make_checker(args, args.get("--backend", "simd"), std::move(scene));
    const armada::PoseGoal g =
        armada::solve_pose_goal(*checker, targets[0], state, options, "--target");
    if (!g.found) {
      std::cerr << "armada ik: " << g.message << "\n";
      return 1;
    }
    std::cout << "state: " << armada::cli::values_text(g.state, checker->scene()) << "\n"
              << std::setprecision(3) << "position_error_mm: " << g.position_error * 1e3 << "\n"
              << "orientation_error_mrad: " << g.orientation_error * 1e3 << "\n"
              << "attempts: " << g.attempts << "\n";
  } catch (const armada::Error& e) {
    args.fail(e.what());
  }
  return 0;
}
