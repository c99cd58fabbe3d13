// armada plan: one planning request on a scene, from the command line.
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>

#include "armada/baseline/fcl_checker.hpp"
#include "armada/collision/simd_checker.hpp"
#include "armada/common/error.hpp"
#include "armada/planning/cbs.hpp"
#include "armada/planning/rrt_connect.hpp"
#include "armada/scene/scene_loader.hpp"
#include "cli.hpp"
#include "configuration_args.hpp"

namespace {

const char* kUsage =
    "usage: armada plan --env SCENE --start NAME|VALUES --goal NAME|VALUES [--planner rrt|cbs]\n"
    "                   [--time S] [--seed N] [--backend simd|fcl] [--poses FILE] [--out FILE]\n"
    "  NAME: a named pose of the scene's pose file (config/poses/SCENE.yaml or --poses).\n"
    "  VALUES: joint values, ',' between joints and ';' between robots, in scene order.\n"
    "  Prints status, planning time and makespan; --out writes the trajectory as CSV.\n";

}  // namespace

int main(int argc, char** argv) {
  armada::cli::Args args(argc, argv, "plan",
                         {"--env", "--start", "--goal", "--planner", "--time", "--seed",
                          "--backend", "--poses", "--out"},
                         {});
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
    request.goal =
        armada::cli::resolve_configuration(args.require("--goal"), scene, poses, "--goal");
    const std::string time = args.get("--time", "10");
    char* end = nullptr;
    request.time_budget = std::strtod(time.c_str(), &end);
    if (*end != '\0' || !(request.time_budget > 0) || !std::isfinite(request.time_budget))
      args.fail("--time needs a positive number of seconds, got '" + time + "'");
    request.seed = static_cast<std::uint64_t>(args.integer("--seed", 1));

    const std::string backend = args.get("--backend", "simd");
    std::unique_ptr<armada::CollisionChecker> checker;
    if (backend == "simd")
      checker = std::make_unique<armada::SimdChecker>(std::move(scene));
    else if (backend == "fcl")
      checker = std::make_unique<armada::FclChecker>(std::move(scene));
    else
      args.fail("unknown backend '" + backend + "' (simd, fcl)");
    const std::string planner_name = args.get("--planner", "rrt");
    if (planner_name != "rrt" && planner_name != "cbs")
      args.fail("unknown planner '" + planner_name + "' (available: rrt, cbs)");
    std::unique_ptr<armada::Planner> planner;
    if (planner_name == "cbs")
      planner = std::make_unique<armada::Cbs>();
    else
      planner = std::make_unique<armada::RrtConnect>();

    const armada::PlanResult result = planner->plan(*checker, request);
    std::cout << "status: " << armada::plan_status_name(result.status) << "\n"
              << "message: " << result.message << "\n"
              << std::fixed << std::setprecision(6) << "planning_time_s: " << result.planning_time
              << "\n";
    if (result.status != armada::PlanStatus::kSuccess) return 1;
    std::cout << std::setprecision(2) << "makespan_s: " << result.trajectory.makespan() << "\n"
              << "waypoints: " << result.path.size() << "\n"
              << "iterations: " << result.stats.iterations << "\n";
    if (args.has("--out")) {
      std::ofstream out(args.get("--out"));
      if (!out) args.fail(args.get("--out") + ": cannot write");
      out << armada::trajectory_csv(checker->scene(), result.trajectory);
    }
  } catch (const armada::Error& e) {
    args.fail(e.what());
  }
  return 0;
}
