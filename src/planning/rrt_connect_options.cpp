// RRT-Connect's options from text (the tools' --planner rrt:KEY=VALUE), and the earlier
// settings kept for the benchmark's comparison.
#include <cmath>
#include <cstdlib>

#include "armada/planning/rrt_connect.hpp"

namespace armada {
namespace {

bool number(const std::string& text, double lo, double hi, double& out) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || text.size() > 32 || *end != '\0' || !std::isfinite(v) || v < lo || v > hi)
    return false;
  out = v;
  return true;
}

bool flag(const std::string& text, bool& out) {
  if (text != "0" && text != "1") return false;
  out = text == "1";
  return true;
}

}  // namespace

RrtConnect::Options RrtConnect::Options::before() {
  Options o;
  o.step = 2.0;
  o.goal_bias = 0.05;
  o.metric = Metric::kL1;
  o.sampler = Sampler::kUniform;
  o.check_samples = true;
  o.dynamic_domain = false;
  o.balance = false;
  return o;
}

bool RrtConnect::Options::set(const std::string& key, const std::string& value,
                              std::string& error) {
  bool ok = false;
  if (key == "step") {
    ok = number(value, 1e-3, 100, step);
  } else if (key == "goal_bias") {
    ok = number(value, 0, 1, goal_bias);
  } else if (key == "metric") {
    ok = value == "l1" || value == "l2";
    if (ok) metric = value == "l1" ? Metric::kL1 : Metric::kL2;
  } else if (key == "sampler") {
    ok = value == "uniform" || value == "halton";
    if (ok) sampler = value == "uniform" ? Sampler::kUniform : Sampler::kHalton;
  } else if (key == "check_samples") {
    ok = flag(value, check_samples);
  } else if (key == "dynamic_domain") {
    ok = flag(value, dynamic_domain);
  } else if (key == "domain_radius") {
    ok = number(value, 1e-3, 1000, domain_radius);
  } else if (key == "domain_alpha") {
    ok = number(value, 0, 0.5, domain_alpha);
  } else if (key == "domain_min") {
    ok = number(value, 1e-3, 1000, domain_min);
  } else if (key == "balance") {
    ok = flag(value, balance);
  } else if (key == "tree_ratio") {
    ok = number(value, 1e-3, 1000, tree_ratio);
  } else {
    error = "unknown RRT-Connect option '" + key.substr(0, 64) +
            "' (step, goal_bias, metric, sampler, check_samples, dynamic_domain, domain_radius, "
            "domain_alpha, domain_min, balance, tree_ratio)";
    return false;
  }
  if (!ok) error = "RRT-Connect option " + key + ": bad value '" + value.substr(0, 64) + "'";
  return ok;
}

}  // namespace armada
