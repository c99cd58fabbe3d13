#pragma once
// The three shortcut strategies, each applied to a working copy of a trajectory. A try_ function
// either applies a collision-checked change that does not lengthen the trajectory and returns
// true, or leaves the trajectory untouched and returns false. Indices a < b are samples of the
// common timeline; `robot` is a scene robot index.
#include <cstdint>
#include <vector>

#include "armada/collision/checker.hpp"
#include "armada/planning/trajectory.hpp"

namespace armada {

// A trajectory stored flat (sample k's composite configuration at data() + k * dof), with the
// scratch space the strategies reuse so that an attempt allocates nothing once warmed up.
class WorkingTrajectory {
 public:
  WorkingTrajectory(const Scene& scene, const Trajectory& trajectory, double max_velocity);

  int dof() const { return dof_; }
  int steps() const { return static_cast<int>(q_.size()) / dof_ - 1; }  // samples - 1
  double dt() const { return dt_; }
  double makespan() const { return steps() * dt_; }
  // The most a robot may move (L1) from one sample to the next.
  double step_limit() const { return step_limit_; }
  const double* state(int k) const { return q_.data() + static_cast<std::size_t>(k) * dof_; }
  Trajectory to_trajectory() const;
  double path_length() const;  // sum over joints of the distance travelled

  // Replaces samples first..last (inclusive) with `count` states from `states`.
  void replace(int first, int last, const double* states, int count);
  // Drops trailing samples equal to the goal, so that the last sample is where the makespan ends.
  void trim();
  std::vector<double>& scratch() { return scratch_; }

  // Continuous joints: a shortcut from state a toward state b takes the shortest way round, to
  // b moved by whole turns (robot_model.hpp, unwrap_toward), and the samples after it move by
  // the same turns so that the trajectory stays continuous (they are the same poses).
  // short_way writes b's joints [first, first + n) so moved into target() and the turns into
  // turns(); false when nothing moved (no continuous joint, or already within half a turn).
  bool short_way(const double* a, const double* b, int first, int n);
  const std::vector<double>& target() const { return target_; }
  const std::vector<double>& turns() const { return turns_; }
  // Adds turns() to joints [first_joint, first_joint + n) of samples from..steps().
  void turn_samples(int from, int first_joint, int n);
  // States handed to the checker so far: the cost of attempts in a unit that does not depend on
  // the backend or the machine's load, so that a seed fixes the strategy choices.
  std::uint64_t checked_states() const { return checked_; }
  void count_checked(int states) { checked_ += static_cast<std::uint64_t>(states); }

 private:
  int dof_;
  double dt_, step_limit_;
  std::vector<double> q_, scratch_, target_, turns_;
  std::vector<JointInfo> joints_;  // every robot's, in composite order
  std::uint64_t checked_ = 0;
};

// Composite: every robot moves straight from its pose at a to its pose at b, at the velocity
// limit; taken when that needs fewer steps than b - a.
bool try_composite(CollisionChecker& checker, WorkingTrajectory& w, int a, int b);

// Prioritized: only `robot` moves straight from a to b at the velocity limit; the rest of its
// trajectory moves earlier by the steps saved (it waits at its goal at the end). Checked against
// the other robots from a to the end.
bool try_prioritized(CollisionChecker& checker, WorkingTrajectory& w, int robot, int a, int b);

// Path: `robot`'s a..b segment becomes a straight line over the same b - a steps, when that is
// shorter in L1; then the whole trajectory is retimed (see retime).
bool try_path(CollisionChecker& checker, WorkingTrajectory& w, int robot, int a, int b);

// Resamples the composite path by its arc length (the slowest robot's L1 per step) at the
// velocity limit: the robots keep their coordination and the same composite path, only faster
// where no robot was at the limit. Applied when it removes a step and its samples are valid.
bool retime(CollisionChecker& checker, WorkingTrajectory& w);

// Fewest steps any trajectory from the first to the last sample can take (the short way round).
int makespan_lower_bound(const Scene& scene, const WorkingTrajectory& w);

}  // namespace armada
