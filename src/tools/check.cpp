// armada check: validity of composite configurations, one per line of a file.
#include <cmath>
#include <fstream>
#include <sstream>

#include "armada/collision/simd_checker.hpp"
#include "armada/common/error.hpp"
#include "armada/scene/scene_loader.hpp"
#include "backends.hpp"
#include "cli.hpp"

namespace {

const char* kUsage =
    "usage: armada check --env SCENE --configs FILE [--all] [--padding M]\n"
    "  FILE: one composite configuration per line (robots in scene order, numbers separated\n"
    "  by spaces or commas; blank lines and lines starting with # are skipped).\n"
    "  Prints 1 (valid) or 0 followed by what collides: self|env|robot PART PART, where a part\n"
    "  is robot/link, attachment:NAME or an obstacle name. --all lists every colliding pair.\n"
    "  --padding: robot geometry grown by M metres against obstacles and other robots (default:\n"
    "  the scene file's padding, else 0).\n";

// Parses one line into numbers; returns an error message or "".
std::string parse_line(const std::string& line, std::vector<double>& out) {
  std::string text = line;
  for (char& c : text)
    if (c == ',' || c == '\t') c = ' ';
  std::istringstream in(text);
  std::string tok;
  out.clear();
  while (in >> tok) {
    char* end = nullptr;
    const double v = std::strtod(tok.c_str(), &end);
    if (*end != '\0') return "'" + tok + "' is not a number";
    if (!std::isfinite(v)) return "'" + tok + "' is not finite";
    out.push_back(v);
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  armada::cli::Args args(argc, argv, "check", {"--env", "--configs", "--padding"}, {"--all"});
  if (args.help()) {
    std::cout << kUsage;
    return 0;
  }
  const std::string env = args.require("--env");
  const std::string file = args.require("--configs");
  try {
    armada::Scene scene = armada::load_scene(env);
    armada::cli::configure_padding(args, scene);
    armada::SimdChecker checker(std::move(scene));
    std::ifstream in(file);
    if (!in) args.fail(file + ": cannot open file");
    const bool all = args.has("--all");
    std::string line;
    std::vector<double> q;
    int number = 0, bad = 0;
    while (std::getline(in, line)) {
      ++number;
      const auto first = line.find_first_not_of(" \t\r");
      if (first == std::string::npos || line[first] == '#') continue;
      std::string problem = parse_line(line, q);
      if (problem.empty()) {
        try {
          checker.scene().check_config(q.data(), static_cast<int>(q.size()), "configuration");
        } catch (const armada::Error& e) {
          problem = e.field() + ": " + e.detail();
        }
      }
      if (!problem.empty()) {
        std::cerr << file << ":" << number << ": " << problem << "\n";
        ++bad;
        continue;
      }
      // Validity from the contact search itself, so a 0 always names what collides.
      const auto contacts = checker.contacts(q.data(), all);
      if (contacts.empty()) {
        std::cout << "1\n";
        continue;
      }
      std::cout << "0";
      for (size_t i = 0; i < contacts.size(); ++i)
        std::cout << (i ? ";" : "") << " " << armada::contact_kind_name(contacts[i].kind) << " "
                  << contacts[i].first << " " << contacts[i].second;
      std::cout << "\n";
    }
    if (bad) {
      std::cerr << "armada check: error: " << bad << " bad line(s) in " << file << "\n";
      return 1;
    }
  } catch (const armada::Error& e) {
    args.fail(e.what());
  }
  return 0;
}
