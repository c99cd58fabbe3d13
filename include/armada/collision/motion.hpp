#pragma once
// Where the states of an edge go: shared by every backend so they check the same states.
#include <cmath>
#include <cstddef>
#include <vector>

#include "armada/scene/scene.hpp"

namespace armada {

// The motion metric of one robot: the L1 distance between two of its configurations (n joints).
inline double l1_distance(const double* a, const double* b, int n) {
  double d = 0;
  for (int j = 0; j < n; ++j) d += std::abs(b[j] - a[j]);
  return d;
}

// Number of states after the start so that no robot moves more than `resolution` (L1) between
// consecutive ones; at least 1 (the end state).
int motion_state_count(const Scene& scene, const double* a, const double* b, double resolution);
int robot_motion_state_count(const RobotModel& model, const double* a, const double* b,
                             double resolution);

// The rake: states 1..n are split into `lanes` contiguous runs of m = ceil(n / lanes); pass p
// checks, in every lane k, state k*m + m - p (clamped to n). The first pass thus samples the
// whole edge evenly, and each later pass steps all lanes back by one state.
inline int rake_passes(int n, int lanes) {
  return (n + lanes - 1) / lanes;
}
inline int rake_state(int pass, int lane, int n, int lanes) {
  const int m = rake_passes(n, lanes);
  const int s = lane * m + m - pass;
  return s > n ? n : s;
}
// The order a one-state-at-a-time backend visits the same states (pass by pass, lane by lane,
// skipping the repeats the clamping produces).
std::vector<int> rake_order(int n, int lanes);

}  // namespace armada
