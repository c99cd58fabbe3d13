// armada execute: a temporal plan graph run on simulated controllers under delays (ROS-free),
// or the naive clock replay of the same motion, with the safety monitor on every tick.
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "armada/collision/simd_checker.hpp"
#include "armada/common/error.hpp"
#include "armada/execution/modal_execution.hpp"
#include "armada/execution/simulation.hpp"
#include "armada/scene/scene_loader.hpp"
#include "armada/tpg/modal_tpg_file.hpp"
#include "armada/tpg/tpg_file.hpp"
#include "backends.hpp"
#include "cli.hpp"

namespace {

const char* kUsage =
    "usage: armada execute --env SCENE --tpg GRAPH.json [--delays none|mild|heavy|SPEC]\n"
    "                      [--seed N] [--naive] [--log OUT.csv] [--tick S] [--threshold R]\n"
    "  Runs the temporal plan graph (as armada tpg --out, plan --tpg or assemble --out write\n"
    "  it) on one simulated controller per arm, in simulated time, with the safety monitor's\n"
    "  full collision check on every tick. --naive plays the same motion by the clock\n"
    "  instead, as one composite trajectory (what you get without a TPG). Prints the status,\n"
    "  planned and executed makespans, each arm's wait and every contact; exit 1 unless the run\n"
    "  succeeded without contact. A multi-modal TPG (assemble --out DIR writes DIR/tpg.json;\n"
    "  --env is then the task's scene) runs with its parts: each stands at its source, is\n"
    "  attached at its attach node and released where the arm lets go; prints how many were\n"
    "  taken and released.\n"
    "  --delays: none, mild (default), heavy, or key=value items: latency=MIN:MAX (s before\n"
    "    an arm's first motion), pause_rate=R (per s of motion), pause=MIN:MAX (s),\n"
    "    speed=MIN:MAX (factor per arm, <= 1), lag=S (tracking lag), fail_after=S (a fault\n"
    "    after S s of motion). mild: latency 0:0.1, pause_rate 0.1, pause 0.05:0.2,\n"
    "    speed 0.9:1; heavy: latency 0:0.5, pause_rate 0.4, pause 0.1:0.6, speed 0.6:1.\n"
    "  --seed: the delays' seed (default 1); the same seed gives the same run.\n"
    "  --log: every tick's composite state as CSV (t, robot_joint, ...).\n"
    "  --tick: the simulation's tick (more than 1e-4 s, default 0.01 s); --threshold: reach\n"
    "    threshold (rad, Euclidean per arm, at most and by default 0.001).\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace armada;
  cli::Args args(argc, argv, "execute",
                 {"--env", "--tpg", "--delays", "--seed", "--log", "--tick", "--threshold"},
                 {"--naive"});
  if (args.help()) {
    std::cout << kUsage;
    return 0;
  }
  ExecutionResult r;
  Scene scene;
  try {
    scene = load_scene(args.require("--env"));
    const std::string path = args.require("--tpg");
    const Json doc = parse_json(cli::read_text(args, path), path);
    const bool modal = tpg_json_has_modes(doc);
    if (modal && args.has("--naive"))
      args.fail("--naive replays a TPG of one mode; " + path + " holds a multi-modal one");
    ModalTpg modal_graph;
    if (modal) modal_graph = modal_tpg_from_json(scene, doc, path);
    const Tpg graph = modal ? modal_graph.graph : tpg_from_json(scene, doc, path);
    const DelayModel delays = parse_delay_model(args.get("--delays", "mild"));
    SimulationOptions o;
    if (args.has("--tick")) o.tick = cli::number_in(args, "--tick", 1e-4, 1);
    if (args.has("--threshold"))
      o.executor.reach_threshold = cli::number_in(args, "--threshold", 0, kMaxReachThreshold);
    o.log = args.has("--log");
    const auto seed = static_cast<std::uint64_t>(args.integer("--seed", 1));
    SimdChecker checker(scene);
    std::cout << (args.has("--naive") ? "naive clock replay" : "TPG execution") << ", delays "
              << describe_delay_model(delays) << ", seed " << seed << "\n";
    if (modal) {
      const ModalExecutionResult m =
          simulate_modal_execution(checker, modal_graph, delays, seed, o);
      r = m.run;
      std::cout << "parts: " << modal_graph.objects.size() << ", attached " << m.attaches
                << ", released " << m.detaches << "\n";
    } else {
      r = args.has("--naive") ? simulate_naive_execution(checker, graph, delays, seed, o)
                              : simulate_tpg_execution(checker, graph, delays, seed, o);
    }
    if (args.has("--log")) {
      std::ofstream out(args.get("--log"));
      if (!out) args.fail(args.get("--log") + ": cannot write");
      out << execution_log_csv(scene, r);
    }
  } catch (const Error& e) {
    args.fail(e.what());
  }
  std::cout << "status: " << execution_status_name(r.status)
            << (r.message.empty() ? "" : " (" + r.message + ")") << "\n"
            << std::fixed << std::setprecision(2) << "planned_makespan_s: " << r.planned_makespan
            << "\n"
            << "executed_makespan_s: " << r.executed_makespan << "\n"
            << "waits_s:";
  for (int i = 0; i < scene.robot_count(); ++i)
    std::cout << (i ? ", " : " ") << scene.robots()[i].name << " " << r.wait_time[i];
  std::cout << "\n"
            << "ticks: " << r.ticks << ", " << std::setprecision(1)
            << 1e6 * r.compute_seconds / std::max<std::size_t>(1, r.ticks)
            << " us of executor and monitor per tick\n"
            << "collisions: " << r.contact_ticks << "\n";
  for (std::size_t k = 0; k < r.contacts.size() && k < 10; ++k)
    std::cout << "  t=" << std::setprecision(2) << r.contacts[k].time << " "
              << contact_kind_name(r.contacts[k].contact.kind) << " "
              << r.contacts[k].contact.first << " - " << r.contacts[k].contact.second << "\n";
  if (r.contacts.size() > 10) std::cout << "  (" << r.contacts.size() - 10 << " more)\n";
  return r.status == ExecutionStatus::kSucceeded && r.contact_ticks == 0 ? 0 : 1;
}
