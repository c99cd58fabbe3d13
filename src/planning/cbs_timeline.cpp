#include <cmath>

#include "cbs_internal.hpp"

namespace armada::cbs {

Timeline::Timeline(const Scene& scene, const PlanRequest& request,
                   const std::vector<Roadmap>& roadmaps)
    : request_(request), roadmaps_(roadmaps) {
  for (const auto& r : scene.robots()) {
    offset_.push_back(r.offset);
    dof_.push_back(r.model->dof());
    joints_.push_back(&r.model->joints);
  }
}

void Timeline::unwrap_step(const std::vector<double>& from, std::vector<double>& to) const {
  for (int r = 0; r < robots(); ++r)
    unwrap_robot(r, from.data() + offset_[r], to.data() + offset_[r], to.data() + offset_[r]);
}

void Timeline::unwrap_robot(int r, const double* from, const double* to, double* out) const {
  unwrap_toward(*joints_[r], from, to, out);
}

void Timeline::composite(const std::vector<std::vector<int>>& paths, int t,
                         std::vector<double>& q) const {
  q.assign(request_.start.begin(), request_.start.end());
  for (int r = 0; r < robots(); ++r) {
    const double* v = roadmaps_[r].vertex(vertex_at(paths[r], t));
    std::copy(v, v + dof_[r], q.begin() + offset_[r]);
  }
}

std::vector<std::vector<double>> Timeline::waypoints(
    const std::vector<std::vector<int>>& paths) const {
  int length = 0;
  for (const auto& p : paths) length = std::max(length, static_cast<int>(p.size()));
  std::vector<std::vector<double>> out(static_cast<std::size_t>(length));
  for (int t = 0; t < length; ++t) {
    composite(paths, t, out[t]);
    if (t > 0) unwrap_step(out[t - 1], out[t]);
  }
  return out;
}

int Timeline::samples(double worst) const {
  return static_cast<int>(std::ceil(worst / request_.max_velocity / request_.dt - 1e-9));
}

int Timeline::samples(const std::vector<double>& a, const std::vector<double>& b) const {
  double worst = 0;
  for (int r = 0; r < robots(); ++r)
    worst = std::max(worst, l1_distance(a.data() + offset_[r], b.data() + offset_[r], dof_[r]));
  return samples(worst);
}

void Timeline::interpolate(const std::vector<double>& a, const std::vector<double>& b, int n,
                           std::vector<double>& qs) {
  qs.resize(static_cast<std::size_t>(n) * a.size());
  for (int k = 1; k <= n; ++k) {
    const double f = static_cast<double>(k) / n;
    double* q = qs.data() + static_cast<std::size_t>(k - 1) * a.size();
    for (std::size_t j = 0; j < a.size(); ++j) q[j] = k == n ? b[j] : a[j] + f * (b[j] - a[j]);
  }
}

}  // namespace armada::cbs
