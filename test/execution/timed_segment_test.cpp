// The time parametrization: no sample and no interpolated state exceeds a joint's velocity or
// acceleration limit, the motion stays on the polyline and visits its points in order, each
// straight run keeps its planned time where the limits allow it and never runs faster.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "armada/common/error.hpp"
#include "armada/execution/timed_segment.hpp"
#include "armada/scene/scene_loader.hpp"
#include "support/temp_files.hpp"

namespace armada {
namespace {

using armada_test::throws_error_mentioning;

JointLimits limits(int dof, double v, double a) {
  JointLimits l;
  l.max_velocity.assign(dof, v);
  l.max_acceleration.assign(dof, a);
  return l;
}

// Distance from q to the polyline's segment s.
double to_segment(const std::vector<double>& pts, int dof, int s, const double* q) {
  const double* a = &pts[s * dof];
  const double* b = &pts[(s + 1) * dof];
  double along = 0, len = 0;
  for (int j = 0; j < dof; ++j) along += (q[j] - a[j]) * (b[j] - a[j]), len += (b[j] - a[j]) * (b[j] - a[j]);
  const double t = len > 0 ? std::clamp(along / len, 0.0, 1.0) : 0;
  double d = 0;
  for (int j = 0; j < dof; ++j) d += std::pow(q[j] - (a[j] + t * (b[j] - a[j])), 2);
  return std::sqrt(d);
}

// A random polyline: corners, and straight stretches cut into several collinear pieces (as a
// trajectory's dt samples cut a planned segment).
std::vector<double> random_polyline(std::mt19937& rng, int dof, int corners) {
  std::uniform_real_distribution<double> u(-2, 2);
  std::uniform_int_distribution<int> pieces(1, 6);
  std::vector<double> pts(dof);
  for (double& x : pts) x = u(rng);
  for (int c = 0; c < corners; ++c) {
    std::vector<double> from(pts.end() - dof, pts.end()), to(dof);
    for (double& x : to) x = u(rng);
    const int n = pieces(rng);
    for (int k = 1; k <= n; ++k)
      for (int j = 0; j < dof; ++j) pts.push_back(from[j] + (to[j] - from[j]) * k / n);
  }
  return pts;
}

TEST(TimedSegment, NoSampleOrInterpolatedStateExceedsALimit) {
  std::mt19937 rng(7);
  const int dof = 7;
  JointLimits l = limits(dof, 0, 0);
  l.max_velocity = {2.39, 2.39, 2.39, 2.39, 2.87, 2.87, 2.87};
  l.max_acceleration = {15, 7.5, 10, 12.5, 15, 20, 20};
  for (int trial = 0; trial < 50; ++trial) {
    SCOPED_TRACE(trial);
    const std::vector<double> pts = random_polyline(rng, dof, 1 + trial % 6);
    const double dt = trial % 2 ? 0.1 : 0.02;  // generous and impossible planned times
    const TimedSegment s = time_polyline(pts.data(), pts.size() / dof, l, dt, 0.05);
    ASSERT_GE(s.size(), 2u);
    for (std::size_t k = 0; k < s.size(); ++k)
      for (int j = 0; j < dof; ++j) {
        EXPECT_LE(std::abs(s.velocity(k)[j]), l.max_velocity[j] * (1 + 1e-9));
        EXPECT_LE(std::abs(s.acceleration(k)[j]), l.max_acceleration[j] * (1 + 1e-9));
      }
    // Between samples: velocities of the interpolation, and accelerations by differences.
    std::vector<double> q(dof), v(dof), v2(dof);
    const double h = 1e-4;
    for (double t = 0; t + h < s.duration(); t += s.duration() / 997) {
      s.sample(t, q.data(), v.data());
      s.sample(t + h, q.data(), v2.data());
      for (int j = 0; j < dof; ++j) {
        EXPECT_LE(std::abs(v[j]), l.max_velocity[j] * (1 + 1e-6));
        EXPECT_LE(std::abs(v2[j] - v[j]) / h, l.max_acceleration[j] * (1 + 1e-3) + 1e-6);
      }
    }
  }
}

TEST(TimedSegment, StaysOnThePolylineAndVisitsItInOrder) {
  std::mt19937 rng(11);
  const int dof = 3;
  const JointLimits l = limits(dof, 1.5, 4);
  for (int trial = 0; trial < 30; ++trial) {
    SCOPED_TRACE(trial);
    const std::vector<double> pts = random_polyline(rng, dof, 2 + trial % 5);
    const int n = static_cast<int>(pts.size() / dof);
    const TimedSegment s = time_polyline(pts.data(), n, l, 0.1, 0.05);
    // Starts and ends exactly at the polyline's ends, at rest.
    for (int j = 0; j < dof; ++j) {
      EXPECT_EQ(s.position(0)[j], pts[j]);
      EXPECT_EQ(s.position(s.size() - 1)[j], pts[(n - 1) * dof + j]);
      EXPECT_EQ(s.velocity(0)[j], 0);
      EXPECT_EQ(s.velocity(s.size() - 1)[j], 0);
    }
    // Dense states: each on the polyline, on a segment no earlier than the previous state's.
    int segment = 0;
    std::vector<double> q(dof);
    for (int k = 0; k <= 2000; ++k) {
      s.sample(s.duration() * k / 2000, q.data());
      int best = segment;
      double best_d = 1e9;
      for (int seg = segment; seg < n - 1; ++seg) {
        const double d = to_segment(pts, dof, seg, q.data());
        if (d < best_d - 1e-12) best = seg, best_d = d;
        if (d < 1e-9) break;  // the earliest segment it lies on
      }
      ASSERT_LT(best_d, 1e-9) << "state " << k << " is off the path";
      segment = best;
    }
    EXPECT_EQ(segment, n - 2);
  }
}

TEST(TimedSegment, KeepsThePlannedTimeWhereTheLimitsAllowAndNeverRunsFaster) {
  const int dof = 2;
  // One straight run of 1 rad planned over 10 samples of 0.1 s.
  std::vector<double> line;
  for (int k = 0; k <= 10; ++k) line.insert(line.end(), {0.1 * k, 0.0});
  EXPECT_NEAR(time_polyline(line.data(), 11, limits(dof, 0, 20), 0.1, 0.05).duration(), 1.0,
              1e-9);
  // Too little acceleration for 1 s: the fastest triangle, 2 sqrt(L / a).
  EXPECT_NEAR(time_polyline(line.data(), 11, limits(dof, 0, 1), 0.1, 0.05).duration(), 2.0,
              1e-9);
  // Too little velocity: cruise at the limit, L / v + v / a.
  EXPECT_NEAR(time_polyline(line.data(), 11, limits(dof, 0.5, 20), 0.1, 0.05).duration(),
              2.0 + 0.5 / 20, 1e-9);
  // A corner: two runs of 1 rad, each keeping its second.
  std::vector<double> corner = {0, 0, 1, 0, 1, 1};
  EXPECT_NEAR(time_polyline(corner.data(), 3, limits(dof, 0, 20), 1.0, 0.05).duration(), 2.0,
              1e-9);
  // The corner's sample carries no acceleration (a quintic interpolation stays on both lines).
  const TimedSegment turn = time_polyline(corner.data(), 3, limits(dof, 0, 20), 1.0, 0.3);
  int corners = 0;
  for (std::size_t k = 0; k < turn.size(); ++k)
    if (turn.position(k)[0] == 1 && turn.position(k)[1] == 0) {
      ++corners;
      EXPECT_EQ(turn.acceleration(k)[0], 0);
      EXPECT_EQ(turn.acceleration(k)[1], 0);
    }
  EXPECT_EQ(corners, 1);
  // Repeated points and a still polyline.
  std::vector<double> repeated = {0, 0, 0, 0, 1, 0, 1, 0};
  EXPECT_NEAR(time_polyline(repeated.data(), 4, limits(dof, 0, 20), 1.0, 0.05).duration(), 1.0,
              1e-9);
  std::vector<double> still = {0.5, 0.5, 0.5, 0.5};
  const TimedSegment s = time_polyline(still.data(), 2, limits(dof, 0, 20), 1.0, 0.05);
  EXPECT_EQ(s.size(), 1u);
  EXPECT_EQ(s.duration(), 0);
}

TEST(TimedSegment, SamplesOnTheGridAndAtEverySwitch) {
  std::vector<double> line = {0, 1};
  JointLimits l;
  l.max_velocity = {0};
  l.max_acceleration = {1};
  // 1 rad over 4 s at a = 1: cruise v = 2 / (4 + sqrt(16 - 4)) and ramps of v s.
  const TimedSegment s = time_polyline(line.data(), 2, l, 4.0, 0.5);
  const double v = 2 / (4 + std::sqrt(12.0));
  std::vector<double> expected = {0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, v, 4 - v};
  std::sort(expected.begin(), expected.end());
  ASSERT_EQ(s.size(), expected.size());
  for (std::size_t k = 0; k < s.size(); ++k) EXPECT_NEAR(s.times[k], expected[k], 1e-9);
  EXPECT_DOUBLE_EQ(s.acceleration(0)[0], 1);
}

TEST(TimedSegment, OneRobotsShareOfACompositeMotion) {
  std::vector<double> pts = {0, 0, 0, 1, 2, 3};
  const TimedSegment s = time_polyline(pts.data(), 2, limits(3, 0, 10), 1.0, 0.1);
  const TimedSegment part = s.joints(1, 2);
  ASSERT_EQ(part.dof, 2);
  ASSERT_EQ(part.size(), s.size());
  for (std::size_t k = 0; k < s.size(); ++k) {
    EXPECT_EQ(part.position(k)[0], s.position(k)[1]);
    EXPECT_EQ(part.velocity(k)[1], s.velocity(k)[2]);
  }
}

TEST(TimedSegment, ShippedPandaLimits) {
  const Scene scene = load_scene("panda_two");
  const JointLimits l = composite_joint_limits(scene);
  ASSERT_EQ(l.dof(), 14);
  EXPECT_DOUBLE_EQ(l.max_velocity[7], 2.3925);
  EXPECT_DOUBLE_EQ(l.max_acceleration[8], 7.5);
}

TEST(TimedSegment, RefusesBadInput) {
  std::vector<double> pts = {0, 0, 1, 1};
  const JointLimits l = limits(2, 1, 1);
  EXPECT_TRUE(throws_error_mentioning([&] { time_polyline(pts.data(), 2, l, 0, 0.1); }, {"dt"}));
  EXPECT_TRUE(throws_error_mentioning([&] { time_polyline(pts.data(), 2, l, 0.1, -1); },
                                      {"sample_period"}));
  EXPECT_TRUE(throws_error_mentioning([&] { time_polyline(pts.data(), 2, l, 0.1, 1e-300); },
                                      {"sample_period", "million"}));
  EXPECT_TRUE(throws_error_mentioning(
      [&] { time_polyline(pts.data(), 2, limits(2, 1, 0), 0.1, 0.1); }, {"max_acceleration"}));
  EXPECT_TRUE(throws_error_mentioning([&] { time_polyline(pts.data(), 0, l, 0.1, 0.1); },
                                      {"no point"}));
  pts[3] = std::nan("");
  EXPECT_TRUE(throws_error_mentioning([&] { time_polyline(pts.data(), 2, l, 0.1, 0.1); },
                                      {"not finite"}));
  pts[3] = 1e300;  // finite, but no arm's: refused before any norm overflows
  EXPECT_TRUE(throws_error_mentioning([&] { time_polyline(pts.data(), 2, l, 0.1, 0.1); },
                                      {"beyond 1e6"}));
}

}  // namespace
}  // namespace armada
