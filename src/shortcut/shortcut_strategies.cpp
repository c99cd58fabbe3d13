#include "armada/shortcut/shortcut_strategies.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "armada/collision/motion.hpp"
#include "armada/model/robot_model.hpp"

namespace armada {
namespace {

// New states first..first+count-1 of a candidate, between the unchanged samples `prev` and (when
// given) `next`: every state with the full check, then the motions between consecutive states
// (certified: all of them; discrete: where consecutive states are further apart than the
// checker's resolution, since otherwise the state checks cover the motion).
bool states_valid(CollisionChecker& checker, WorkingTrajectory& w, const double* prev,
                  const double* states, int count, const double* next) {
  const Scene& scene = checker.scene();
  const int dof = scene.dof();
  w.count_checked(count);
  if (count > 0 && !checker.valid_batch(states, count)) return false;
  const double res = checker.resolution();
  if (!checker.discrete()) {
    // Certified: prev, the new states and next as one path, whose parts share batches. The
    // cost counted is the discrete one, so that DTS makes the same choices in both modes.
    std::vector<double> path(prev, prev + dof);
    path.insert(path.end(), states, states + static_cast<std::ptrdiff_t>(count) * dof);
    if (next) path.insert(path.end(), next, next + dof);
    const std::size_t points = path.size() / dof;
    for (std::size_t i = 0; i + 1 < points; ++i)
      w.count_checked(motion_state_count(scene, &path[i * dof], &path[(i + 1) * dof], res));
    return checker.path_valid(path.data(), points);
  }
  for (int i = 0; i <= count; ++i) {
    const double* from = i == 0 ? prev : states + (i - 1) * dof;
    const double* to = i < count ? states + i * dof : next;
    if (to == nullptr) break;
    const int n = motion_state_count(scene, from, to, res);
    if (n == 1) continue;
    w.count_checked(n);
    if (!checker.motion_valid(from, to)) return false;
  }
  return true;
}

bool robot_line_valid(CollisionChecker& checker, WorkingTrajectory& w, int robot, const double* a,
                      const double* b) {
  w.count_checked(
      robot_motion_state_count(*checker.scene().robots()[robot].model, a, b, checker.resolution()));
  return checker.robot_motion_valid(robot, a, b);
}

// out[j] for j in [0, n): a + f (b - a), exactly b at f == 1.
void lerp(const double* a, const double* b, double f, int n, double* out) {
  for (int j = 0; j < n; ++j) out[j] = f >= 1.0 ? b[j] : a[j] + f * (b[j] - a[j]);
}

}  // namespace

WorkingTrajectory::WorkingTrajectory(const Scene& scene, const Trajectory& trajectory,
                                     double max_velocity)
    : dof_(scene.dof()), dt_(trajectory.dt), step_limit_(max_velocity * trajectory.dt) {
  q_.reserve(trajectory.points.size() * dof_);
  for (const auto& p : trajectory.points) q_.insert(q_.end(), p.begin(), p.end());
  scratch_.reserve(q_.size());
  for (const SceneRobot& r : scene.robots())
    joints_.insert(joints_.end(), r.model->joints.begin(), r.model->joints.end());
  target_.resize(dof_);
  turns_.resize(dof_);
  trim();
}

bool WorkingTrajectory::short_way(const double* a, const double* b, int first, int n) {
  return turns_toward(joints_.data() + first, n, a, b, target_.data(), turns_.data());
}

void WorkingTrajectory::turn_samples(int from, int first_joint, int n) {
  for (int k = from; k <= steps(); ++k) {
    double* q = q_.data() + static_cast<std::size_t>(k) * dof_ + first_joint;
    for (int j = 0; j < n; ++j) q[j] += turns_[j];
  }
}

Trajectory WorkingTrajectory::to_trajectory() const {
  Trajectory t;
  t.dt = dt_;
  for (int k = 0; k <= steps(); ++k) t.points.emplace_back(state(k), state(k) + dof_);
  return t;
}

double WorkingTrajectory::path_length() const {
  double d = 0;
  for (int k = 0; k < steps(); ++k) d += l1_distance(state(k), state(k + 1), dof_);
  return d;
}

void WorkingTrajectory::replace(int first, int last, const double* states, int count) {
  const auto begin = q_.begin() + static_cast<std::ptrdiff_t>(first) * dof_;
  const auto end = q_.begin() + static_cast<std::ptrdiff_t>(last + 1) * dof_;
  const std::ptrdiff_t old_count = last + 1 - first;
  if (count == old_count) {
    std::copy(states, states + count * dof_, begin);
    return;
  }
  const auto at = q_.erase(begin, end);
  q_.insert(at, states, states + count * dof_);
}

void WorkingTrajectory::trim() {
  int keep = steps();
  const double* goal = state(keep);
  while (keep > 0 && std::memcmp(state(keep - 1), goal, sizeof(double) * dof_) == 0) --keep;
  q_.resize(static_cast<std::size_t>(keep + 1) * dof_);
}

int makespan_lower_bound(const Scene& scene, const WorkingTrajectory& w) {
  if (w.steps() == 0) return 0;
  std::vector<double> goal(w.state(w.steps()), w.state(w.steps()) + w.dof());
  for (const SceneRobot& r : scene.robots())
    unwrap_toward(r.model->joints, w.state(0) + r.offset, goal.data() + r.offset,
                  goal.data() + r.offset);
  return motion_state_count(scene, w.state(0), goal.data(), w.step_limit());
}

bool try_composite(CollisionChecker& checker, WorkingTrajectory& w, int a, int b) {
  if (b - a < 2) return false;
  const Scene& scene = checker.scene();
  const int dof = w.dof();
  const double *qa = w.state(a), *qb = w.state(b);
  const bool turned = w.short_way(qa, qb, 0, dof);
  if (turned) qb = w.target().data();
  const int n = motion_state_count(scene, qa, qb, w.step_limit());
  if (n >= b - a) return false;
  auto& buf = w.scratch();
  buf.resize(static_cast<std::size_t>(n) * dof);
  for (int k = 1; k <= n; ++k) lerp(qa, qb, static_cast<double>(k) / n, dof, &buf[(k - 1) * dof]);
  // When the checker's states are the samples (or it certifies the whole line, which covers
  // them), one motion check: its rake finds a collision sooner.
  if (!checker.discrete() || motion_state_count(scene, qa, qb, checker.resolution()) == n) {
    w.count_checked(n);
    if (!checker.motion_valid(qa, qb)) return false;
  } else if (!states_valid(checker, w, qa, buf.data(), n, nullptr)) {
    return false;
  }
  w.replace(a + 1, b, buf.data(), n);
  if (turned) w.turn_samples(a + n + 1, 0, dof);
  return true;
}

bool try_prioritized(CollisionChecker& checker, WorkingTrajectory& w, int robot, int a, int b) {
  if (b - a < 2) return false;
  const Scene& scene = checker.scene();
  const auto& info = scene.robots()[robot];
  const int dof = w.dof(), off = info.offset, rdof = info.model->dof();
  const int steps = w.steps();
  const double *ra = w.state(a) + off, *rb = w.state(b) + off;
  const bool turned = w.short_way(ra, rb, off, rdof);
  if (turned) rb = w.target().data();
  const int n = robot_motion_state_count(*info.model, ra, rb, w.step_limit());
  if (n >= b - a) return false;
  // Its own straight line against itself and the scene first: the likeliest failure, and cheap.
  if (!robot_line_valid(checker, w, robot, ra, rb)) return false;
  const int saved = b - a - n;
  const int count = steps - a;
  auto& buf = w.scratch();
  buf.resize(static_cast<std::size_t>(count) * dof);
  for (int t = a + 1; t <= steps; ++t) {
    double* q = &buf[(t - a - 1) * dof];
    std::copy(w.state(t), w.state(t) + dof, q);
    if (t <= a + n) {
      lerp(ra, rb, static_cast<double>(t - a) / n, rdof, q + off);
    } else {
      std::copy_n(w.state(std::min(t + saved, steps)) + off, rdof, q + off);
      for (int j = 0; turned && j < rdof; ++j) q[off + j] += w.turns()[j];
    }
  }
  if (!states_valid(checker, w, w.state(a), buf.data(), count, nullptr)) return false;
  w.replace(a + 1, steps, buf.data(), count);
  w.trim();
  return true;
}

bool try_path(CollisionChecker& checker, WorkingTrajectory& w, int robot, int a, int b) {
  if (b - a < 2) return false;
  const auto& info = checker.scene().robots()[robot];
  const int dof = w.dof(), off = info.offset, rdof = info.model->dof();
  const double *ra = w.state(a) + off, *rb = w.state(b) + off;
  const bool turned = w.short_way(ra, rb, off, rdof);
  if (turned) rb = w.target().data();
  double travelled = 0;
  for (int t = a; t < b; ++t)
    travelled += l1_distance(w.state(t) + off, w.state(t + 1) + off, rdof);
  if (l1_distance(ra, rb, rdof) >= travelled - 1e-9) return false;
  if (!robot_line_valid(checker, w, robot, ra, rb)) return false;
  const int count = b - a - 1;
  auto& buf = w.scratch();
  // The new states, then sample b as the turned line ends it (when it turned).
  buf.resize(static_cast<std::size_t>(count + 1) * dof);
  for (int t = a + 1; t <= b; ++t) {
    double* q = &buf[(t - a - 1) * dof];
    std::copy(w.state(t), w.state(t) + dof, q);
    if (t < b) lerp(ra, rb, static_cast<double>(t - a) / (b - a), rdof, q + off);
    else std::copy_n(rb, rdof, q + off);
  }
  const double* end = turned ? &buf[static_cast<std::size_t>(count) * dof] : w.state(b);
  if (!states_valid(checker, w, w.state(a), buf.data(), count, end)) return false;
  w.replace(a + 1, b - 1, buf.data(), count);
  if (turned) w.turn_samples(b, off, rdof);
  retime(checker, w);
  return true;
}

bool retime(CollisionChecker& checker, WorkingTrajectory& w) {
  const Scene& scene = checker.scene();
  const int dof = w.dof(), steps = w.steps();
  if (steps < 2) return false;
  // Cumulative composite arc length at each sample: the slowest robot's L1 per step.
  std::vector<double> arc(steps + 1, 0.0);
  for (int k = 0; k < steps; ++k) {
    double d = 0;
    for (const auto& r : scene.robots())
      d = std::max(d,
                   l1_distance(w.state(k) + r.offset, w.state(k + 1) + r.offset, r.model->dof()));
    arc[k + 1] = arc[k] + d;
  }
  const int n = static_cast<int>(std::ceil(arc[steps] / w.step_limit() - 1e-9));
  if (n >= steps || n < 1) return false;
  const int count = n - 1;  // new samples between the unchanged start and goal
  auto& buf = w.scratch();
  buf.resize(static_cast<std::size_t>(count) * dof);
  int k = 0;
  for (int i = 1; i <= count; ++i) {
    const double s = arc[steps] * i / n;
    while (k + 1 < steps && arc[k + 1] <= s) ++k;
    const double len = arc[k + 1] - arc[k];
    const double f = len > 0 ? std::min(1.0, (s - arc[k]) / len) : 1.0;
    lerp(w.state(k), w.state(k + 1), f, dof, &buf[(i - 1) * dof]);
  }
  if (!states_valid(checker, w, w.state(0), buf.data(), count, w.state(steps))) return false;
  w.replace(1, steps - 1, buf.data(), count);
  return true;
}

}  // namespace armada
