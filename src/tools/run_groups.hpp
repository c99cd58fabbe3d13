#pragma once
// Benchmark runs grouped for the summary tables: by (scene, planner) in the order first seen,
// each group split by backend; and the median the tables report.
#include <algorithm>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace armada::cli {

template <class Run>
struct RunGroups {
  using Key = std::pair<std::string, std::string>;  // scene, planner
  std::vector<Key> order;
  std::map<Key, std::map<std::string, std::vector<const Run*>>> by;
};

template <class Run>
RunGroups<Run> group_runs(const std::vector<Run>& runs) {
  RunGroups<Run> g;
  for (const auto& r : runs) {
    // Discrete-mode runs apart from certified ones, labelled "planner/d".
    const auto key = std::make_pair(r.scene, r.mode == "discrete" ? r.planner + "/d" : r.planner);
    if (!g.by.count(key)) g.order.push_back(key);
    g.by[key][r.backend].push_back(&r);
  }
  return g;
}

// The median of `v` (0 when empty).
inline double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace armada::cli
