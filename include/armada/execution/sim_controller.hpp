#pragma once
// A simulated arm controller: integrates the commanded segment on a fixed tick, lags behind it,
// and injects delays from a seeded model (the same seed gives the same run, tick for tick).
#include <cstdint>
#include <deque>
#include <random>
#include <string>
#include <vector>

#include "armada/execution/controller.hpp"

namespace armada {

// How a controller falls behind its commands. Every draw is uniform in [min, max].
struct DelayModel {
  double latency_min = 0, latency_max = 0;  // s from the arm's first segment to its first motion
  double pause_rate = 0;                    // pauses per second of motion
  double pause_min = 0, pause_max = 0;      // s each pause lasts
  double speed_min = 1, speed_max = 1;      // the arm's speed factor (<= 1), drawn once per arm
  // Tracking lag: the measured state is the commanded one this long ago (s). A pure delay, so
  // the arm stays on the commanded path; a low-pass filter would cut the corners a TPG certified.
  double lag = 0.02;
  double fail_after = -1;  // fault injection: fails after this many s of motion (< 0: never)
  // A skill (a segment marked TimedSegment::skill) takes this factor (>= 1) times its
  // reference duration, drawn per skill: its duration is unknown to the plan.
  double skill_min = 1, skill_max = 1;
};

// "none", "mild", "heavy", or a spec of comma-separated key=value (ranges as MIN:MAX):
// latency, pause_rate, pause, speed, lag, fail_after, skill; e.g. "latency=0:0.2,pause_rate=0.5,
// pause=0.1:0.4,speed=0.7:1". Keys not given keep the "none" values. Throws armada::Error
// (source "delays") naming the key.
DelayModel parse_delay_model(const std::string& spec);
std::string describe_delay_model(const DelayModel& model);

class SimulatedController : public ArmController {
 public:
  // `seed` and `arm` (the arm's index) together choose the arm's random stream.
  SimulatedController(std::vector<double> start, const DelayModel& delays, std::uint64_t seed,
                      int arm, double tick);

  int dof() const override { return static_cast<int>(commanded_.size()); }
  bool send(const TimedSegment& segment, std::string& error) override;
  void stop() override;
  ControllerState state() const override { return state_; }
  std::string error() const override { return error_; }
  std::vector<double> measured() const override { return history_.front(); }

  // Advances one tick of simulated time.
  void tick();
  double tick_seconds() const { return tick_; }
  double speed() const { return speed_; }
  // Ticks spent paused or in start latency so far.
  std::size_t delayed_ticks() const { return delayed_ticks_; }
  // A command of the arm's own (a pose to hold): for the ROS node's start and tests.
  const std::vector<double>& commanded() const { return commanded_; }

 private:
  double draw(double lo, double hi);

  DelayModel delays_;
  std::mt19937_64 random_;
  double tick_;
  double speed_ = 1;
  double skill_factor_ = 1;  // of the segment being run
  std::vector<double> commanded_;
  std::deque<std::vector<double>> history_;  // commanded states, the oldest is measured
  TimedSegment segment_;
  double clock_ = 0;          // time along the segment
  double latency_left_ = 0;   // s before the first segment starts
  bool started_ = false;      // the start latency has been drawn
  double pause_left_ = 0;     // s of the current pause
  double moving_time_ = 0;    // s of motion, for fail_after
  std::size_t delayed_ticks_ = 0;
  ControllerState state_ = ControllerState::kIdle;
  std::string error_;
};

}  // namespace armada
