// armada tpg: the temporal plan graph of a trajectory (or a TPG file), optionally shortcut.
#include <fstream>
#include <iostream>
#include <sstream>

#include "armada/common/error.hpp"
#include "armada/scene/scene_loader.hpp"
#include "armada/tpg/tpg_file.hpp"
#include "cli.hpp"
#include "tpg_common.hpp"

namespace {

const char* kUsage =
    "usage: armada tpg --env SCENE --in TRAJ.csv|GRAPH.json [--method transit|pointwise]\n"
    "                  [--group K] [--backend simd|fcl] [--threads N] [--shortcut S]\n"
    "                  [--seed N] [--out FILE.json] [--sweep-step M | --discrete [--resolution R]]\n"
    "                  [--padding M]\n"
    "  Builds the temporal plan graph of a trajectory (as armada plan --out writes it): what\n"
    "  each arm must wait for so that any delays stay collision-free. Prints nodes per robot,\n"
    "  type-2 edges before and after reduction, build time and the makespans of the\n"
    "  trajectory, of the graph and (--shortcut S: TPG shortcutting for S seconds) after it.\n"
    "  --in GRAPH.json: a graph this command wrote (armada-tpg-1), to shortcut it again.\n"
    "  --method: transit nodes of K phases (default K = the SIMD lanes) or pointwise.\n"
    "  --threads: builder threads (default 1 for simd, all cores for fcl).\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace armada;
  std::set<std::string> options = cli::with_motion_options(
      {"--env", "--in", "--backend", "--shortcut", "--seed", "--out"});
  options.insert(cli::kTpgOptions.begin(), cli::kTpgOptions.end());
  cli::Args args(argc, argv, "tpg", options, cli::kMotionFlags);
  if (args.help()) {
    std::cout << kUsage;
    return 0;
  }
  try {
    const std::string label = args.require("--env");
    const Scene scene = load_scene(label);
    const std::string path = args.require("--in");
    const std::string text = cli::read_text(args, path);
    const std::string backend = args.get("--backend", "simd");
    const TpgBuildOptions build = cli::tpg_options(args, scene);
    const auto checkers = cli::make_checkers(args, backend, scene, cli::tpg_threads(args, backend));
    TpgShortcutOptions shortcut;
    if (args.has("--shortcut")) shortcut.time_budget = cli::seconds(args, "--shortcut", "");
    shortcut.seed = static_cast<std::uint64_t>(args.integer("--seed", 1));

    Tpg graph;
    TpgBuildStats stats;
    const std::size_t first = text.find_first_not_of(" \t\r\n");
    if (first != std::string::npos && text[first] == '{') {
      graph = tpg_from_json(scene, text, path);
      std::cout << "nodes:";
      for (int r = 0; r < scene.robot_count(); ++r)
        std::cout << (r ? ", " : " ") << scene.robots()[r].name << " " << graph.node_count(r);
      std::cout << "\nedges: " << graph.edges.size() << "\n"
                << std::fixed << std::setprecision(2) << "tpg_makespan_s: " << tpg_makespan(graph)
                << "\n";
    } else {
      const Trajectory trajectory = trajectory_from_csv(scene, text, path);
      const TpgBuildOutcome b = build_tpg(cli::raw(checkers), trajectory, build);
      if (b.status != TpgBuildStatus::kSuccess) args.fail(path + ": " + b.message);
      cli::print_tpg_build(scene, b);
      graph = b.graph;
      stats = b.stats;
    }
    if (args.has("--shortcut")) {
      const TpgShortcutStats s = shortcut_tpg(*checkers[0], graph, shortcut);
      cli::print_tpg_shortcut(s);
    }
    if (args.has("--out")) {
      std::ofstream out(args.get("--out"));
      if (!out) args.fail(args.get("--out") + ": cannot write");
      out << tpg_json(scene, label, graph, cli::tpg_file_stats(stats));
    }
  } catch (const Error& e) {
    args.fail(e.what());
  }
  return 0;
}
