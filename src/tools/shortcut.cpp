// armada shortcut: shortcut a trajectory CSV (as `armada plan --out` writes it) on a scene.
#include <fstream>
#include <iostream>
#include <sstream>

#include "armada/common/error.hpp"
#include "armada/scene/scene_loader.hpp"
#include "armada/shortcut/shortcutter.hpp"
#include "backends.hpp"
#include "cli.hpp"
#include "shortcut_report.hpp"

namespace {

const char* kUsage =
    "usage: armada shortcut --env SCENE --in TRAJ.csv [--time S]\n"
    "                       [--method dts|composite|prioritized|path|rr] [--backend simd|fcl]\n"
    "                       [--seed N] [--out FILE] [--sweep-step M | --discrete [--resolution R]]\n"
    "                       [--padding M]\n"
    "  TRAJ.csv: t, then one column per joint (robot_joint, scene order), samples every dt.\n"
    "  --time: shortcutting budget in seconds (default 1). Prints makespan and path length\n"
    "  before and after; --out writes the shortcut trajectory as CSV.\n"
    "  Motions are checked along their whole length (certified) unless --discrete (see plan).\n";

}  // namespace

int main(int argc, char** argv) {
  armada::cli::Args args(argc, argv, "shortcut",
                         armada::cli::with_motion_options(
                             {"--env", "--in", "--time", "--method", "--backend", "--seed", "--out"}),
                         armada::cli::kMotionFlags);
  if (args.help()) {
    std::cout << kUsage;
    return 0;
  }
  try {
    armada::Scene scene = armada::load_scene(args.require("--env"));
    const std::string path = args.require("--in");
    std::ifstream in(path);
    if (!in) args.fail(path + ": cannot read");
    std::stringstream text;
    text << in.rdbuf();
    const armada::Trajectory input = armada::trajectory_from_csv(scene, text.str(), path);

    armada::ShortcutOptions options;
    options.time_budget = armada::cli::seconds(args, "--time", "1");
    options.seed = static_cast<std::uint64_t>(args.integer("--seed", 1));
    const std::string method = args.get("--method", "dts");
    if (!armada::parse_shortcut_method(method, options.method))
      args.fail("unknown method '" + method + "' (dts, composite, prioritized, path, rr)");
    auto checker = armada::cli::make_checker(args, args.get("--backend", "simd"), std::move(scene));
    armada::cli::configure_motion(args, *checker);

    const armada::ShortcutOutcome result = armada::shortcut_trajectory(*checker, input, options);
    if (result.status == armada::ShortcutStatus::kInvalidInput)
      args.fail(path + ": " + result.message);
    armada::cli::print_shortcut_report(input, result);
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
