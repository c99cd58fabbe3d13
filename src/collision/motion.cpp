#include "armada/collision/motion.hpp"

#include <algorithm>
#include <cmath>

namespace armada {

int robot_motion_state_count(const RobotModel& model, const double* a, const double* b,
                             double resolution) {
  const double l1 = l1_distance(a, b, model.dof());
  return std::max(1, static_cast<int>(std::ceil(l1 / resolution - 1e-9)));
}

int motion_state_count(const Scene& scene, const double* a, const double* b, double resolution) {
  int n = 1;
  for (const auto& r : scene.robots())
    n = std::max(n, robot_motion_state_count(*r.model, a + r.offset, b + r.offset, resolution));
  return n;
}

std::vector<int> rake_order(int n, int lanes) {
  std::vector<int> order;
  std::vector<char> seen(n + 1, 0);
  for (int p = 0; p < rake_passes(n, lanes); ++p)
    for (int k = 0; k < lanes; ++k) {
      const int s = rake_state(p, k, n, lanes);
      if (s >= 1 && !seen[s]) {
        seen[s] = 1;
        order.push_back(s);
      }
    }
  return order;
}

}  // namespace armada
