// Sub-team planning (PlanRequest::robots): the robots left out hold their start state exactly,
// in every trajectory point, for both planners; the ones that move reach their goals; requests
// that contradict themselves are refused. A control run with the whole team on the same
// instances shows some goal == start robot moving, so the checks would catch a planner that
// ignored the field.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "armada/baseline/fcl_checker.hpp"
#include "armada/collision/simd_checker.hpp"
#include "armada/planning/cbs.hpp"
#include "armada/planning/rrt_connect.hpp"
#include "armada/scene/scene_loader.hpp"
#include "support/plan_checks.hpp"
#include "support/scene_helpers.hpp"
#include "support/temp_files.hpp"

namespace armada {
namespace {

const std::string& cache_dir() {
  static const armada_test::TempDir dir;
  return dir.path();
}

struct Instance {
  std::string name;
  std::vector<double> start, goal;
};

// panda_four: consecutive named poses, robots 0 and 1 going to the next pose, 2 and 3 staying
// where they start; only pairs whose mixed goal both checkers find free.
std::vector<Instance> instances(CollisionChecker& a, CollisionChecker& b) {
  const Scene& scene = a.scene();
  const auto poses = load_poses("panda_four", scene);
  std::vector<Instance> out;
  for (std::size_t i = 0; i + 1 < poses.size(); ++i) {
    std::vector<double> goal = poses[i].config;
    for (int r : {0, 1})
      goal = with_robot(scene, goal, r, robot_part(scene, poses[i + 1].config, r));
    if (!a.valid(poses[i].config) || !a.valid(goal) || !b.valid(goal)) continue;
    out.push_back({poses[i].name + " -> " + poses[i + 1].name, poses[i].config, goal});
  }
  return out;
}

// Robots whose joints change anywhere along the trajectory.
std::vector<int> robots_that_move(const Scene& scene, const Trajectory& t,
                                  const std::vector<double>& start) {
  std::vector<int> out;
  for (int r = 0; r < scene.robot_count(); ++r) {
    const auto& sr = scene.robots()[r];
    bool moved = false;
    for (const auto& q : t.points)
      for (int j = 0; j < sr.model->dof(); ++j) moved |= q[sr.offset + j] != start[sr.offset + j];
    if (moved) out.push_back(r);
  }
  return out;
}

void run(Planner& planner, const char* what) {
  SimdChecker simd(load_scene("panda_four"));
  FclChecker fcl(load_scene("panda_four"));
  const auto list = instances(simd, fcl);
  ASSERT_GE(list.size(), 3u);
  int team_moved_a_still_robot = 0;
  for (std::size_t i = 0; i < list.size(); ++i) {
    SCOPED_TRACE(std::string(what) + " " + list[i].name);
    PlanRequest req;
    req.start = list[i].start;
    req.goal = list[i].goal;
    req.time_budget = 20.0;
    req.seed = 1 + i;
    req.robots = {1, 0};
    const PlanOutcome sub = planner.plan(simd, req);
    expect_solved_with_exact_ends(sub, req.start, req.goal, simd, fcl);
    for (int r : robots_that_move(simd.scene(), sub.trajectory, req.start))
      EXPECT_TRUE(r == 0 || r == 1) << "robot " << r << " is held but moved";
    // Control: the whole team on the same request (CBS does not solve every mixed instance
    // for four free arms within a test's budget; those say nothing either way).
    req.robots.clear();
    req.time_budget = 5.0;
    const PlanOutcome team = planner.plan(simd, req);
    if (team.status != PlanStatus::kSuccess) continue;
    for (int r : robots_that_move(simd.scene(), team.trajectory, req.start))
      team_moved_a_still_robot += r >= 2;
  }
  EXPECT_GT(team_moved_a_still_robot, 0)
      << "no control run moved robot 2 or 3: the instances cannot tell held from free robots";
}

TEST(SubTeam, RrtConnectHoldsTheOthers) {
  RrtConnect rrt;
  run(rrt, "rrt");
}

TEST(SubTeam, CbsHoldsTheOthers) {
  Cbs::Options o;
  o.roadmap.samples = 600;
  o.cache_dir = cache_dir();
  Cbs cbs(o);
  run(cbs, "cbs");
}

TEST(SubTeam, ContradictoryRequestsAreRefused) {
  SimdChecker simd(load_scene("panda_four"));
  const auto list = instances(simd, simd);
  ASSERT_FALSE(list.empty());
  RrtConnect rrt;
  PlanRequest req;
  req.start = list[0].start;
  req.goal = list[0].goal;
  req.robots = {0};  // robot 1 moves in the goal but is held
  PlanOutcome r = rrt.plan(simd, req);
  EXPECT_EQ(r.status, PlanStatus::kInvalidGoal);
  EXPECT_NE(r.message.find("'panda1' does not move"), std::string::npos) << r.message;
  req.robots = {0, 1, 0};
  r = rrt.plan(simd, req);
  EXPECT_EQ(r.status, PlanStatus::kInvalidRequest);
  EXPECT_NE(r.message.find("'panda0' listed twice"), std::string::npos) << r.message;
  req.robots = {0, 4};
  r = rrt.plan(simd, req);
  EXPECT_EQ(r.status, PlanStatus::kInvalidRequest);
  EXPECT_NE(r.message.find("index 4 out of range"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace armada
