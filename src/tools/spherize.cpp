// armada spherize: a URDF's collision meshes and shapes as collision spheres our loader reads,
// with a per-link report of how well they fit, and optionally the SRDF of pairs to skip.
#include <cstdio>
#include <fstream>
#include <iostream>

#include "armada/common/error.hpp"
#include "armada/model/urdf_spherize.hpp"
#include "cli.hpp"

namespace {

const char* kUsage =
    "usage: armada spherize --urdf IN.urdf --out OUT.urdf [--srdf OUT.srdf] [--tolerance MM]\n"
    "                       [--max-spheres N] [--samples N] [--check-points N]\n"
    "       armada spherize --urdf IN.urdf --check SPHERES.urdf [--check-points N]\n"
    "  Replaces every link's collision geometry (meshes: STL, OBJ, DAE...; boxes, cylinders,\n"
    "  spheres) by spheres that contain its surface, none sticking out by more than\n"
    "  --tolerance (default 10 mm). --max-spheres: per link; the tolerance grows until the\n"
    "  cover fits. Other elements are kept. Prints per link the sphere count, how far the\n"
    "  spheres reach outside the geometry (largest and median over spheres) and the coverage\n"
    "  check: --check-points random surface points (default 20000) that must all lie in a\n"
    "  sphere. --srdf: adjacent links and pairs never or always in contact over --samples\n"
    "  random configurations (default 10000). Exit 1 when a check point is uncovered.\n"
    "  --check: no output; the same report for an existing sphere model (its links matched\n"
    "  by name) against IN's geometry, e.g. how much of the Panda VAMP's spheres hold.\n";

double millimetres(const armada::cli::Args& args, const std::string& flag, double fallback) {
  if (!args.has(flag)) return fallback;
  const std::string v = args.get(flag);
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || !(x >= 0.1 && x <= 1000))
    args.fail(flag + " needs millimetres between 0.1 and 1000, got '" + v + "'");
  return x / 1000;
}

}  // namespace

int main(int argc, char** argv) {
  armada::cli::Args args(
      argc, argv, "spherize",
      {"--urdf", "--out", "--srdf", "--tolerance", "--max-spheres", "--samples", "--check-points",
       "--check"},
      {});
  if (args.help()) {
    std::cout << kUsage;
    return 0;
  }
  const std::string in = args.require("--urdf");
  const bool check = args.has("--check");
  if (check && (args.has("--out") || args.has("--srdf")))
    args.fail("--check writes nothing: drop --out and --srdf");
  const std::string out = check ? in : args.require("--out");
  armada::SpherizeOptions options;
  options.tolerance = millimetres(args, "--tolerance", 0.01);
  const long max_spheres = args.integer("--max-spheres", 0);
  if (max_spheres > 10000) args.fail("--max-spheres must be at most 10000");
  options.max_spheres = static_cast<int>(max_spheres);
  const long samples = args.integer("--samples", 10000);
  if (samples > 10'000'000) args.fail("--samples must be at most 10000000");
  const long check_points = args.integer("--check-points", 20000);
  if (check_points > 10'000'000) args.fail("--check-points must be at most 10000000");
  try {
    std::shared_ptr<const armada::RobotModel> existing;
    if (check) existing = armada::load_robot_model(args.get("--check"), "");
    const armada::SpherizedUrdf result = armada::spherize_urdf(
        in, out, options, static_cast<size_t>(check_points), existing.get());
    if (!check) {
      std::ofstream file(out);
      if (!(file << result.xml)) args.fail(out + ": cannot write");
    }
    std::printf("%-28s %-8s %7s %9s %13s %13s %s\n", "link", "geometry", "spheres", "tol_mm",
                "max_out_mm", "median_out_mm", "coverage");
    size_t uncovered = 0, total = 0;
    for (const auto& l : result.links) {
      char coverage[64];
      std::snprintf(coverage, sizeof coverage, "%zu/%zu covered%s",
                    l.quality.checked_points - l.quality.uncovered_points, l.quality.checked_points,
                    l.open_edges ? " (mesh not closed)" : "");
      std::printf("%-28s %-8s %7zu %9.2f %13.2f %13.2f %s\n", l.link.c_str(), l.geometry.c_str(),
                  l.spheres.size(), l.tolerance * 1e3, l.quality.max_protrusion * 1e3,
                  l.quality.median_protrusion * 1e3, coverage);
      uncovered += l.quality.uncovered_points;
      total += l.spheres.size();
    }
    if (check)
      std::printf("%zu spheres on %zu links of %s\n", total, result.links.size(),
                  args.get("--check").c_str());
    else
      std::printf("%zu spheres on %zu links; wrote %s\n", total, result.links.size(), out.c_str());
    if (args.has("--srdf")) {
      const auto model = armada::load_robot_model(out, "");
      const auto pairs =
          armada::disabled_collision_pairs(*model, result.links, result.adjacent,
                                           static_cast<int>(samples), 1);
      std::ofstream file(args.get("--srdf"));
      if (!(file << armada::srdf_text(model->name, pairs, static_cast<int>(samples))))
        args.fail(args.get("--srdf") + ": cannot write");
      size_t adjacent = 0, never = 0;
      for (const auto& p : pairs) adjacent += p.reason == "Adjacent", never += p.reason == "Never";
      std::printf(
          "wrote %s: %zu pairs disabled (%zu adjacent, %zu never in contact, %zu always) "
          "over %ld configurations\n",
          args.get("--srdf").c_str(), pairs.size(), adjacent, never,
          pairs.size() - adjacent - never, samples);
    }
    if (uncovered) {
      std::fprintf(stderr, "armada spherize: error: %zu check points lie outside every sphere\n",
                   uncovered);
      return 1;
    }
  } catch (const armada::Error& e) {
    args.fail(e.what());
  }
  return 0;
}
