// The executor on the crossing whose one edge is known (panda0 reaches into the middle and
// back, then panda1 does): it keeps every edge's order under any delays and never lets the
// reaches meet, while the same motion without the edge, or played by the clock, collides. A
// controller failure and a cancel stop every arm; bad graphs are refused with a message.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "armada/collision/simd_checker.hpp"
#include "armada/execution/executor.hpp"
#include "armada/execution/simulation.hpp"
#include "armada/scene/scene_loader.hpp"
#include "armada/tpg/build.hpp"
#include "support/scene_helpers.hpp"
#include "support/temp_files.hpp"

namespace armada {
namespace {

using armada_test::throws_error_mentioning;

const std::vector<double> kAway = {1.5, -0.5, 0, -2.0, 0, 1.5, 0};
const std::vector<double> kMiddle = {0, 0.4, 0, -2.2, 0, 1.5, 0};

struct Crossing {
  Scene scene = load_scene("panda_two");
  SimdChecker checker{scene};
  Tpg graph;

  Crossing() {
    Trajectory t;
    t.dt = 0.1;
    for (const auto& [r0, r1] : std::vector<std::pair<bool, bool>>{
             {false, false}, {true, false}, {false, false}, {false, true}, {false, false}}) {
      std::vector<double> q(scene.dof());
      q = with_robot(scene, q, 0, r0 ? kMiddle : kAway);
      t.points.push_back(with_robot(scene, q, 1, r1 ? kMiddle : kAway));
    }
    const TpgBuildOutcome b = build_tpg({&checker}, t, {});
    EXPECT_EQ(b.status, TpgBuildStatus::kSuccess) << b.message;
    graph = b.graph;
  }
  std::vector<JointLimits> limits() const {
    return {robot_joint_limits(*scene.robots()[0].model),
            robot_joint_limits(*scene.robots()[1].model)};
  }
};

TEST(TpgExecutor, KeepsEveryEdgesOrderAndNeverCollides) {
  Crossing c;
  ASSERT_EQ(c.graph.edges, (std::vector<TpgEdge>{{0, 2, 1, 2}}));
  int waited = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    SCOPED_TRACE(seed);
    const ExecutionResult r =
        simulate_tpg_execution(c.checker, c.graph, parse_delay_model("heavy"), seed);
    ASSERT_EQ(r.status, ExecutionStatus::kSucceeded) << r.message;
    EXPECT_EQ(r.contact_ticks, 0u);
    EXPECT_GE(r.reached_at[1][2], r.reached_at[0][2]);
    for (int robot = 0; robot < 2; ++robot)
      for (int node = 1; node < c.graph.node_count(robot); ++node)
        EXPECT_GE(r.reached_at[robot][node], r.reached_at[robot][node - 1]);
    waited += r.wait_time[1] > 0;
    // Every arm ends at its goal.
    const std::size_t last = r.log_times.size() - 1;
    for (int robot = 0; robot < 2; ++robot)
      for (int j = 0; j < 7; ++j)
        EXPECT_NEAR(r.log_states[last * 14 + robot * 7 + j], c.graph.nodes[robot].back()[j], 1e-3);
  }
  EXPECT_GT(waited, 0) << "premise: panda1 had to wait in some run";
}

TEST(TpgExecutor, WithoutTheEdgeTheArmsCollide) {
  Crossing c;
  Tpg loose = c.graph;
  loose.edges.clear();
  int contacts = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed)
    contacts += simulate_tpg_execution(c.checker, loose, parse_delay_model("heavy"), seed)
                    .contact_ticks > 0;
  EXPECT_GT(contacts, 0);
  // Without delays the clock replay is the planned motion, and free.
  EXPECT_EQ(simulate_naive_execution(c.checker, c.graph, parse_delay_model("none"), 1)
                .contact_ticks, 0u);
}

ExecutorOptions named() {
  ExecutorOptions o;
  o.robot_names = {"panda0", "panda1"};
  return o;
}

// Steps the executor on two simulated controllers with their own delay models.
struct Loop {
  Crossing c;
  std::vector<std::unique_ptr<SimulatedController>> arms;
  std::vector<ArmController*> raw;
  TpgExecutor executor;
  double t = 0;

  Loop(const DelayModel& first, const DelayModel& second)
      : executor(c.graph, c.limits(), named()) {
    arms.push_back(std::make_unique<SimulatedController>(c.graph.nodes[0][0], first, 1, 0, 0.01));
    arms.push_back(std::make_unique<SimulatedController>(c.graph.nodes[1][0], second, 1, 1, 0.01));
    raw = {arms[0].get(), arms[1].get()};
  }
  ExecutionStatus step() {
    const ExecutionStatus s = executor.step(t, 0.01, raw);
    for (auto& a : arms) a->tick();
    t += 0.01;
    return s;
  }
  // Ticks the arms `ticks` more times and returns whether any measured state changed.
  bool moves_during(int ticks) {
    const auto before0 = arms[0]->measured(), before1 = arms[1]->measured();
    for (int k = 0; k < ticks; ++k)
      for (auto& a : arms) a->tick();
    return arms[0]->measured() != before0 || arms[1]->measured() != before1;
  }
};

TEST(TpgExecutor, AControllerFailureStopsEveryArm) {
  // panda1 fails 0.1 s into its motion; panda0 is moving then.
  DelayModel fails = parse_delay_model("fail_after=0.1");
  Loop loop(DelayModel(), fails);
  ExecutionStatus s = ExecutionStatus::kRunning;
  for (int k = 0; k < 1000 && s == ExecutionStatus::kRunning; ++k) s = loop.step();
  EXPECT_EQ(s, ExecutionStatus::kControlFailed);
  EXPECT_NE(loop.executor.message().find("panda1"), std::string::npos) << loop.executor.message();
  EXPECT_NE(loop.executor.message().find("simulated fault"), std::string::npos);
  EXPECT_EQ(loop.arms[0]->state(), ControllerState::kIdle);
  loop.moves_during(2);  // the tracking lag drains
  EXPECT_FALSE(loop.moves_during(100));
  EXPECT_LT(loop.executor.finish_time(), 0);
}

TEST(TpgExecutor, CancelStopsEveryArmWithinTheLag) {
  Loop loop{DelayModel(), DelayModel()};
  for (int k = 0; k < 20; ++k) ASSERT_EQ(loop.step(), ExecutionStatus::kRunning);
  ASSERT_TRUE(loop.arms[0]->state() == ControllerState::kMoving);
  loop.executor.abort(loop.raw, ExecutionStatus::kCancelled, "cancelled");
  EXPECT_EQ(loop.executor.status(), ExecutionStatus::kCancelled);
  EXPECT_EQ(loop.step(), ExecutionStatus::kCancelled);
  // The lag is 0.02 s: after two ticks nothing moves any more (cancel within 100 ms).
  loop.moves_during(2);
  EXPECT_FALSE(loop.moves_during(100));
}

TEST(TpgExecutor, ARefusedSegmentIsAControlFailure) {
  Loop loop{DelayModel(), DelayModel()};
  // The arm is not where the graph starts: its controller refuses the first segment.
  loop.arms[0] = std::make_unique<SimulatedController>(kMiddle, DelayModel(), 1, 0, 0.01);
  loop.raw[0] = loop.arms[0].get();
  EXPECT_EQ(loop.step(), ExecutionStatus::kControlFailed);
  EXPECT_NE(loop.executor.message().find("panda0's controller refused"), std::string::npos)
      << loop.executor.message();
}

// panda0 from away to the middle in 20 equal steps; panda1 stands away.
Tpg straight_line() {
  Tpg line;
  line.dt = 0.1;
  line.nodes.resize(2);
  for (int k = 0; k <= 20; ++k) {
    std::vector<double> q = kAway;
    for (std::size_t j = 0; j < q.size(); ++j) q[j] += (kMiddle[j] - kAway[j]) * k / 20.0;
    line.nodes[0].push_back(q);
  }
  line.nodes[1] = {kAway};
  return line;
}

// One arm on a straight line of 21 nodes: with a stop half-way, its run ends there and the node
// counts as reached only with the arm standing on it; without, the arm passes it at speed.
double distance_when_reached(bool stop) {
  Crossing c;
  const Tpg line = straight_line();
  ExecutorOptions o = named();
  if (stop) o.stops = {{10}};
  TpgExecutor executor(line, c.limits(), o);
  std::vector<std::unique_ptr<SimulatedController>> arms;
  arms.push_back(std::make_unique<SimulatedController>(kAway, DelayModel(), 1, 0, 0.01));
  arms.push_back(std::make_unique<SimulatedController>(kAway, DelayModel(), 1, 1, 0.01));
  const std::vector<ArmController*> raw = {arms[0].get(), arms[1].get()};
  double t = 0;
  for (int k = 0; k < 2000 && executor.progress()[0].reached < 10; ++k) {
    EXPECT_EQ(executor.step(t, 0.01, raw), ExecutionStatus::kRunning);
    if (stop && executor.progress()[0].reached < 10) {
      EXPECT_LE(executor.progress()[0].target, 10);  // the run ends at the stop
    }
    for (auto& a : arms) a->tick();
    t += 0.01;
  }
  EXPECT_GE(executor.progress()[0].reached, 10);
  const std::vector<double> q = arms[0]->measured();
  double d = 0;
  for (std::size_t j = 0; j < q.size(); ++j) d += std::pow(q[j] - line.nodes[0][10][j], 2);
  return std::sqrt(d);
}

TEST(TpgExecutor, AStopIsReachedOnlyStandingOnIt) {
  EXPECT_LE(distance_when_reached(true), 1e-5);
  EXPECT_GT(distance_when_reached(false), 1e-4);  // premise: passed on the way, not stood on
}

TEST(TpgExecutor, ASkillIsOneSegmentTheControllerPaces) {
  // Nodes 5..12 of the line are a skill; controllers that take three times a skill's time.
  Crossing c;
  const Tpg line = straight_line();
  const DelayModel slow_skills = parse_delay_model("skill=3:3,lag=0");
  const auto skill_seconds = [&](bool skill) {
    SimulationOptions o;
    if (skill) o.executor.skills = {{0, 5, 12, "press"}};
    const ExecutionResult r = simulate_tpg_execution(c.checker, line, slow_skills, 1, o);
    EXPECT_EQ(r.status, ExecutionStatus::kSucceeded) << r.message;
    return r.reached_at[0][12] - r.reached_at[0][5];
  };
  const double plain = skill_seconds(false), paced = skill_seconds(true);
  EXPECT_GT(paced, 2.5 * plain) << plain << " s as part of the run, " << paced << " as a skill";
  // A skill's middle is the controller's: no edge may wait on it.
  Tpg waits = line;
  waits.nodes[1] = {kAway, kAway};
  waits.edges = {{0, 8, 1, 1}};
  ExecutorOptions o;
  o.skills = {{0, 5, 12, "press"}};
  EXPECT_TRUE(throws_error_mentioning([&] { TpgExecutor(waits, c.limits(), o); },
                                      {"skills", "press", "middle"}));
}

TEST(TpgExecutor, RefusesBadGraphsWithAMessage) {
  Crossing c;
  Tpg cycle = c.graph;
  cycle.edges = {{0, 2, 1, 1}, {1, 2, 0, 1}};
  EXPECT_TRUE(throws_error_mentioning([&] { TpgExecutor(cycle, c.limits()); }, {"cycle"}));
  Tpg joints = c.graph;
  joints.nodes[1][2].pop_back();
  EXPECT_TRUE(throws_error_mentioning([&] { TpgExecutor(joints, c.limits()); }, {"execute"}));
  EXPECT_TRUE(throws_error_mentioning(
      [&] { TpgExecutor(c.graph, {c.limits()[0]}); }, {"2 robots", "the scene 1"}));
  ExecutorOptions far;
  far.reach_threshold = 5;
  EXPECT_TRUE(throws_error_mentioning([&] { TpgExecutor(c.graph, c.limits(), far); },
                                      {"reach_threshold"}));
  ExecutorOptions nowhere;
  nowhere.stops = {{99}};
  EXPECT_TRUE(throws_error_mentioning([&] { TpgExecutor(c.graph, c.limits(), nowhere); },
                                      {"stops", "99"}));
  // A graph of another scene (three robots) for the simulation.
  Tpg three = c.graph;
  three.nodes.push_back(three.nodes[0]);
  EXPECT_TRUE(throws_error_mentioning(
      [&] { simulate_tpg_execution(c.checker, three, DelayModel(), 1); }, {"3 robots"}));
}

TEST(TpgExecutor, TheSameSeedGivesTheSameRun) {
  Crossing c;
  const DelayModel heavy = parse_delay_model("heavy");
  const ExecutionResult a = simulate_tpg_execution(c.checker, c.graph, heavy, 9);
  const ExecutionResult b = simulate_tpg_execution(c.checker, c.graph, heavy, 9);
  EXPECT_EQ(a.log_states, b.log_states);
  EXPECT_EQ(a.executed_makespan, b.executed_makespan);
  const std::string csv = execution_log_csv(c.scene, a);
  EXPECT_EQ(csv.rfind("t,panda0_panda_joint1,", 0), 0u);
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')),
            a.log_times.size() + 1);
}

}  // namespace
}  // namespace armada
