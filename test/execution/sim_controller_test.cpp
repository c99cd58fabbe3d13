// The simulated controller: it follows the segment with its lag and ends exactly at the last
// sample, its delays come from the seed alone, it refuses what a controller must refuse, and
// the delay specs parse or fail with the key named.
#include <gtest/gtest.h>

#include <algorithm>

#include "armada/execution/sim_controller.hpp"
#include "support/temp_files.hpp"

namespace armada {
namespace {

using armada_test::throws_error_mentioning;

TimedSegment line_segment() {
  std::vector<double> pts = {0, 0, 1, -1};
  JointLimits l;
  l.max_velocity = {0, 0};
  l.max_acceleration = {10, 10};
  return time_polyline(pts.data(), 2, l, 1.0, 0.05);  // 1 s
}

// Ticks until idle with the lag drained (at most `limit`); returns the measured states.
std::vector<std::vector<double>> run(SimulatedController& c, int limit = 100000) {
  std::vector<std::vector<double>> states;
  for (int k = 0; k < limit && (c.state() == ControllerState::kMoving || c.measured() != c.commanded()); ++k) {
    c.tick();
    states.push_back(c.measured());
  }
  return states;
}

TEST(SimulatedController, FollowsTheSegmentWithItsLagAndEndsOnTheLastSample) {
  DelayModel none;  // lag 0.02 s: two ticks
  SimulatedController c({0, 0}, none, 1, 0, 0.01);
  const TimedSegment s = line_segment();
  std::string error;
  ASSERT_TRUE(c.send(s, error)) << error;
  EXPECT_EQ(c.state(), ControllerState::kMoving);
  std::vector<double> expected(2);
  for (int k = 1; k <= 50; ++k) {
    c.tick();
    s.sample((k - 2) * 0.01, expected.data());  // what was commanded two ticks ago
    EXPECT_NEAR(c.measured()[0], expected[0], 1e-12) << k;
    EXPECT_NEAR(c.measured()[1], expected[1], 1e-12) << k;
  }
  run(c);
  EXPECT_EQ(c.state(), ControllerState::kIdle);
  EXPECT_EQ(c.measured(), (std::vector<double>{1, -1}));
  EXPECT_EQ(c.delayed_ticks(), 0u);
}

TEST(SimulatedController, TheSeedAloneDecidesTheDelays) {
  const DelayModel heavy = parse_delay_model("heavy");
  auto trace = [&](std::uint64_t seed, int arm) {
    SimulatedController c({0, 0}, heavy, seed, arm, 0.01);
    std::string error;
    EXPECT_TRUE(c.send(line_segment(), error));
    return run(c);
  };
  EXPECT_EQ(trace(5, 0), trace(5, 0));
  EXPECT_NE(trace(5, 0), trace(6, 0));
  EXPECT_NE(trace(5, 0), trace(5, 1));  // arms of one run draw their own delays
}

TEST(SimulatedController, PausesLatencyAndSpeedSlowItDown) {
  DelayModel m;
  m.latency_min = m.latency_max = 0.3;
  SimulatedController late({0, 0}, m, 1, 0, 0.01);
  std::string error;
  ASSERT_TRUE(late.send(line_segment(), error));
  for (int k = 0; k < 30; ++k) late.tick();
  EXPECT_EQ(late.measured(), (std::vector<double>{0, 0})) << "moved during its start latency";
  m = DelayModel();
  m.pause_rate = 5, m.pause_min = m.pause_max = 0.1;
  SimulatedController paused({0, 0}, m, 1, 0, 0.01);
  ASSERT_TRUE(paused.send(line_segment(), error));
  const std::size_t paused_ticks = run(paused).size();
  EXPECT_GT(paused.delayed_ticks(), 0u);
  m = DelayModel();
  m.speed_min = m.speed_max = 0.5;
  SimulatedController slow({0, 0}, m, 1, 0, 0.01);
  EXPECT_EQ(slow.speed(), 0.5);
  ASSERT_TRUE(slow.send(line_segment(), error));
  const std::size_t slow_ticks = run(slow).size();
  SimulatedController plain({0, 0}, DelayModel(), 1, 0, 0.01);
  ASSERT_TRUE(plain.send(line_segment(), error));
  const std::size_t plain_ticks = run(plain).size();
  EXPECT_GT(paused_ticks, plain_ticks + 20);
  EXPECT_NEAR(static_cast<double>(slow_ticks), 2.0 * plain_ticks, 3);
}

TEST(SimulatedController, RunsASkillForItsOwnRandomDuration) {
  DelayModel m;
  m.skill_min = 1.5, m.skill_max = 3;
  std::string error;
  SimulatedController plain({0, 0}, m, 1, 0, 0.01);
  ASSERT_TRUE(plain.send(line_segment(), error));  // not a skill: the reference timing
  const std::size_t plain_ticks = run(plain).size();
  std::vector<std::size_t> skill_ticks;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    SimulatedController c({0, 0}, m, seed, 0, 0.01);
    TimedSegment press = line_segment();
    press.skill = "press";
    ASSERT_TRUE(c.send(press, error));
    const auto states = run(c);
    skill_ticks.push_back(states.size());
    EXPECT_EQ(states.back(), (std::vector<double>{1, -1}));  // the same path, to its end
  }
  const auto [shortest, longest] = std::minmax_element(skill_ticks.begin(), skill_ticks.end());
  EXPECT_GE(static_cast<double>(*shortest), 1.5 * plain_ticks - 3);
  EXPECT_LE(static_cast<double>(*longest), 3.0 * plain_ticks + 3);
  EXPECT_GT(*longest, *shortest + 10);  // unknown to the plan: it varies
}

TEST(SimulatedController, RefusesASegmentAwayFromTheArmOrOfOtherJoints) {
  SimulatedController c({0.5, 0}, DelayModel(), 1, 0, 0.01);
  std::string error;
  EXPECT_FALSE(c.send(line_segment(), error));
  EXPECT_NE(error.find("from the arm's position"), std::string::npos) << error;
  TimedSegment three = line_segment();
  three.dof = 3;
  EXPECT_FALSE(c.send(three, error));
  EXPECT_NE(error.find("joints"), std::string::npos) << error;
  EXPECT_EQ(c.state(), ControllerState::kIdle);
}

TEST(SimulatedController, StopHoldsWhereTheArmIs) {
  SimulatedController c({0, 0}, DelayModel(), 1, 0, 0.01);
  std::string error;
  ASSERT_TRUE(c.send(line_segment(), error));
  for (int k = 0; k < 30; ++k) c.tick();
  c.stop();
  EXPECT_EQ(c.state(), ControllerState::kIdle);
  for (int k = 0; k < 2; ++k) c.tick();  // the lag drains
  const std::vector<double> held = c.measured();
  EXPECT_GT(held[0], 0);
  EXPECT_LT(held[0], 1);
  for (int k = 0; k < 50; ++k) c.tick();
  EXPECT_EQ(c.measured(), held);
}

TEST(SimulatedController, InjectedFaultFailsAndHolds) {
  const DelayModel m = parse_delay_model("fail_after=0.2");
  SimulatedController c({0, 0}, m, 1, 0, 0.01);
  std::string error;
  ASSERT_TRUE(c.send(line_segment(), error));
  run(c);
  EXPECT_EQ(c.state(), ControllerState::kFailed);
  EXPECT_NE(c.error().find("simulated fault"), std::string::npos);
  EXPECT_FALSE(c.send(line_segment(), error));
}

TEST(DelayModel, PresetsAndSpecs) {
  const DelayModel none = parse_delay_model("none");
  EXPECT_EQ(none.pause_rate, 0);
  EXPECT_EQ(none.speed_min, 1);
  const DelayModel mild = parse_delay_model("mild"), heavy = parse_delay_model("heavy");
  EXPECT_LT(mild.pause_rate, heavy.pause_rate);
  EXPECT_GT(mild.speed_min, heavy.speed_min);
  const DelayModel m = parse_delay_model("latency=0.1:0.2,pause_rate=2,pause=0.3,speed=0.5:0.8,lag=0");
  EXPECT_EQ(m.latency_min, 0.1);
  EXPECT_EQ(m.latency_max, 0.2);
  EXPECT_EQ(m.pause_rate, 2);
  EXPECT_EQ(m.pause_min, 0.3);
  EXPECT_EQ(m.pause_max, 0.3);
  EXPECT_EQ(m.speed_max, 0.8);
  EXPECT_EQ(m.lag, 0);
  EXPECT_EQ(parse_delay_model("skill=1:2").skill_max, 2);
  EXPECT_GT(heavy.skill_max, mild.skill_max);
  EXPECT_EQ(none.skill_max, 1);
  EXPECT_TRUE(throws_error_mentioning([] { parse_delay_model("skill=0.5"); }, {"skill"}));
  EXPECT_TRUE(throws_error_mentioning([] { parse_delay_model("sluggish"); }, {"delays", "mild"}));
  EXPECT_TRUE(throws_error_mentioning([] { parse_delay_model("drift=1"); }, {"drift", "unknown"}));
  EXPECT_TRUE(throws_error_mentioning([] { parse_delay_model("speed=1.5"); }, {"speed"}));
  EXPECT_TRUE(throws_error_mentioning([] { parse_delay_model("pause=0.5:0.1"); }, {"pause", "range"}));
  EXPECT_TRUE(throws_error_mentioning([] { parse_delay_model("latency=1e300"); }, {"latency"}));
  EXPECT_TRUE(throws_error_mentioning([] { parse_delay_model("lag=nan"); }, {"lag", "number"}));
  EXPECT_TRUE(throws_error_mentioning([] { parse_delay_model("pause_rate=" + std::string(2000, '1')); },
                                      {"1000 characters"}));
}

}  // namespace
}  // namespace armada
