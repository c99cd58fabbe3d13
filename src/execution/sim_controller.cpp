// The simulated controller and the delay models' presets and specs.
#include "armada/execution/sim_controller.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "armada/common/error.hpp"

namespace armada {
namespace {

const char* kSource = "delays";
// A command's first sample may lie this far from the arm's commanded state (rad or m per joint).
constexpr double kStartTolerance = 1e-3;
// Delays beyond this are typos, not models (s; rates per s).
constexpr double kLongestDelay = 3600;

double number(const std::string& key, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v))
    throw Error(kSource, key, "expected a number, got '" + text + "'");
  return v;
}

void range(const std::string& key, const std::string& text, double& lo, double& hi) {
  const std::size_t colon = text.find(':');
  lo = number(key, text.substr(0, colon));
  hi = colon == std::string::npos ? lo : number(key, text.substr(colon + 1));
  if (lo > hi) throw Error(kSource, key, "the range's minimum exceeds its maximum");
}

std::uint64_t mix(std::uint64_t x) {  // splitmix64: neighbouring seeds, unrelated streams
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

DelayModel parse_delay_model(const std::string& spec) {
  DelayModel m;
  if (spec == "none" || spec.empty()) return m;
  if (spec == "mild") {
    m.latency_max = 0.1;
    m.pause_rate = 0.1, m.pause_min = 0.05, m.pause_max = 0.2;
    m.speed_min = 0.9;
    m.skill_max = 1.5;
    return m;
  }
  if (spec == "heavy") {
    m.latency_max = 0.5;
    m.pause_rate = 0.4, m.pause_min = 0.1, m.pause_max = 0.6;
    m.speed_min = 0.6;
    m.skill_max = 3;
    return m;
  }
  if (spec.size() > 1000) throw Error(kSource, "spec", "longer than 1000 characters");
  std::stringstream in(spec);
  std::string item;
  while (std::getline(in, item, ',')) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos)
      throw Error(kSource, item, "expected none, mild, heavy or key=value items");
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    if (key == "latency") {
      range(key, value, m.latency_min, m.latency_max);
    } else if (key == "pause_rate") {
      m.pause_rate = number(key, value);
    } else if (key == "pause") {
      range(key, value, m.pause_min, m.pause_max);
    } else if (key == "speed") {
      range(key, value, m.speed_min, m.speed_max);
    } else if (key == "lag") {
      m.lag = number(key, value);
    } else if (key == "fail_after") {
      m.fail_after = number(key, value);
    } else if (key == "skill") {
      range(key, value, m.skill_min, m.skill_max);
    } else {
      throw Error(kSource, key,
                  "unknown key (latency, pause_rate, pause, speed, lag, fail_after, skill)");
    }
  }
  auto within = [](const char* key, double v, double lo, double hi) {
    if (v < lo || v > hi)
      throw Error(kSource, key,
                  "must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  };
  within("latency", m.latency_min, 0, kLongestDelay);
  within("latency", m.latency_max, 0, kLongestDelay);
  within("pause_rate", m.pause_rate, 0, 1000);
  within("pause", m.pause_min, 0, kLongestDelay);
  within("pause", m.pause_max, 0, kLongestDelay);
  within("speed", m.speed_min, 0.01, 1);
  within("speed", m.speed_max, 0.01, 1);
  within("lag", m.lag, 0, 1);
  within("skill", m.skill_min, 1, 100);
  within("skill", m.skill_max, 1, 100);
  if (m.fail_after >= 0) within("fail_after", m.fail_after, 0, kLongestDelay);
  return m;
}

std::string describe_delay_model(const DelayModel& m) {
  std::ostringstream out;
  out << "latency " << m.latency_min << ":" << m.latency_max << " s, pauses " << m.pause_rate
      << "/s of " << m.pause_min << ":" << m.pause_max << " s, speed " << m.speed_min << ":"
      << m.speed_max << ", lag " << m.lag << " s";
  if (m.skill_max > 1) out << ", skills x" << m.skill_min << ":" << m.skill_max;
  if (m.fail_after >= 0) out << ", fails after " << m.fail_after << " s";
  return out.str();
}

SimulatedController::SimulatedController(std::vector<double> start, const DelayModel& delays,
                                         std::uint64_t seed, int arm, double tick)
    : delays_(delays),
      random_(mix(seed ^ mix(static_cast<std::uint64_t>(arm) + 1))),
      tick_(tick),
      commanded_(std::move(start)) {
  // At most 1e4 ticks of lag history (lag <= 1 s): refused before anything is allocated.
  if (!(tick_ >= 1e-4) || !(tick_ <= 1))
    throw Error("simulated controller", "tick", "must lie in [1e-4, 1] s");
  if (!(delays_.lag >= 0) || !(delays_.lag <= 1))
    throw Error("simulated controller", "lag", "must lie in [0, 1] s");
  speed_ = draw(delays_.speed_min, delays_.speed_max);
  const std::size_t lag_ticks = static_cast<std::size_t>(std::lround(delays_.lag / tick_));
  history_.assign(lag_ticks + 1, commanded_);
}

double SimulatedController::draw(double lo, double hi) {
  if (!(hi > lo)) return lo;
  return std::uniform_real_distribution<double>(lo, hi)(random_);
}

bool SimulatedController::send(const TimedSegment& segment, std::string& error) {
  if (state_ == ControllerState::kFailed) {
    error = "the controller has failed: " + error_;
    return false;
  }
  if (segment.dof != dof() || segment.size() == 0) {
    error = "the segment has " + std::to_string(segment.dof) + " joints, the arm " +
            std::to_string(dof());
    return false;
  }
  for (int j = 0; j < dof(); ++j)
    if (std::abs(segment.position(0)[j] - commanded_[j]) > kStartTolerance) {
      error = "the segment starts " + std::to_string(segment.position(0)[j] - commanded_[j]) +
              " from the arm's position on joint " + std::to_string(j);
      return false;
    }
  segment_ = segment;
  clock_ = 0;
  skill_factor_ = segment.skill.empty() ? 1 : draw(delays_.skill_min, delays_.skill_max);
  if (!started_) latency_left_ = draw(delays_.latency_min, delays_.latency_max);
  started_ = true;
  state_ = ControllerState::kMoving;
  return true;
}

void SimulatedController::stop() {
  if (state_ == ControllerState::kMoving) state_ = ControllerState::kIdle;
  segment_ = TimedSegment();
}

void SimulatedController::tick() {
  if (state_ == ControllerState::kMoving) {
    if (latency_left_ > 0) {
      latency_left_ -= tick_;
      ++delayed_ticks_;
    } else if (pause_left_ > 0) {
      pause_left_ -= tick_;
      ++delayed_ticks_;
    } else if (delays_.pause_rate > 0 &&
               std::uniform_real_distribution<double>(0, 1)(random_) <
                   delays_.pause_rate * tick_) {
      pause_left_ = draw(delays_.pause_min, delays_.pause_max) - tick_;
      ++delayed_ticks_;
    } else {
      clock_ += tick_ * speed_ / skill_factor_;
      moving_time_ += tick_;
      segment_.sample(clock_, commanded_.data());
      if (delays_.fail_after >= 0 && moving_time_ >= delays_.fail_after) {
        state_ = ControllerState::kFailed;
        error_ = "simulated fault after " + std::to_string(moving_time_) + " s of motion";
        segment_ = TimedSegment();
      } else if (clock_ >= segment_.duration()) {
        state_ = ControllerState::kIdle;
        segment_ = TimedSegment();
      }
    }
  }
  history_.pop_front();
  history_.push_back(commanded_);
}

}  // namespace armada
