#pragma once
// Splits a request's planning time into its PlanTimes parts: the stage running now gets the time
// since the last change of stage, less what `excluded` grew by meanwhile (CBS: roadmap loads and
// builds, which are not planning time).
#include <chrono>

namespace armada {

class StageTimer {
 public:
  using Clock = std::chrono::steady_clock;
  StageTimer(Clock::time_point started, double* first, const double* excluded = nullptr)
      : mark_(started), stage_(first), excluded_(excluded), excluded_at_mark_(now_excluded()) {}

  // Ends the current stage and starts `next` (nullptr: none).
  void enter(double* next) {
    const auto now = Clock::now();
    const double excluded = now_excluded();
    if (stage_)
      *stage_ +=
          std::chrono::duration<double>(now - mark_).count() - (excluded - excluded_at_mark_);
    mark_ = now;
    excluded_at_mark_ = excluded;
    stage_ = next;
  }

 private:
  double now_excluded() const { return excluded_ ? *excluded_ : 0; }

  Clock::time_point mark_;
  double* stage_;
  const double* excluded_;
  double excluded_at_mark_;
};

}  // namespace armada
