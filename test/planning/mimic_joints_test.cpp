// A robot with a mimic joint plans like any other: the Panda with moving fingers has 8 degrees of
// freedom (the right finger follows the left), RRT-Connect and CBS-MP open and close its hands,
// and the certified trajectory passes FCL and the double-precision reference, whose forward
// kinematics come straight from the URDF's <mimic>.
#include <gtest/gtest.h>

#include <cmath>

#include "armada/baseline/fcl_checker.hpp"
#include "armada/collision/simd_checker.hpp"
#include "armada/planning/cbs.hpp"
#include "armada/planning/rrt_connect.hpp"
#include "armada/scene/scene_loader.hpp"
#include "support/moving_fingers.hpp"
#include "support/reference_checker.hpp"
#include "support/temp_files.hpp"

namespace armada {
namespace {

// panda_two's pose `name` with both hands `open` (m).
std::vector<double> pose_with_fingers(const Scene& two, const std::string& name, double open) {
  const Scene shipped = load_scene("panda_two");
  for (const NamedPose& p : load_poses("panda_two", shipped)) {
    if (p.name != name) continue;
    std::vector<double> q;
    for (int r = 0; r < 2; ++r) {
      q.insert(q.end(), p.config.begin() + 7 * r, p.config.begin() + 7 * (r + 1));
      q.push_back(open);
    }
    EXPECT_EQ(q.size(), static_cast<std::size_t>(two.dof()));
    return q;
  }
  ADD_FAILURE() << "no pose " << name;
  return std::vector<double>(two.dof(), 0.0);
}

TEST(MimicJoints, RrtConnectAndCbsMpPlanTheFingers) {
  const armada_test::TempDir dir, cache;
  const Scene scene = armada_test::panda_two_with_moving_fingers(dir);
  ASSERT_EQ(scene.dof(), 16);
  SimdChecker simd(scene);
  FclChecker fcl(scene);
  test::ReferenceChecker reference(scene);
  const auto poses = load_poses("panda_two", load_scene("panda_two"));
  ASSERT_GE(poses.size(), 2u);
  PlanRequest request;
  request.start = pose_with_fingers(scene, poses[0].name, 0.0);
  request.goal = pose_with_fingers(scene, poses[1].name, 0.04);
  ASSERT_TRUE(reference.valid(request.start));
  ASSERT_TRUE(reference.valid(request.goal));
  RrtConnect rrt;
  Cbs::Options options;
  options.roadmap.samples = 600;
  options.cache_dir = cache.path();
  Cbs cbs(options);
  for (Planner* planner : std::initializer_list<Planner*>{&rrt, &cbs}) {
    const PlanOutcome r = planner->plan(simd, request);
    ASSERT_EQ(r.status, PlanStatus::kSuccess) << r.message;
    EXPECT_EQ(r.trajectory.points.front(), request.start);
    EXPECT_EQ(r.trajectory.points.back(), request.goal);
    EXPECT_TRUE(trajectory_valid(fcl, r.trajectory));
    EXPECT_TRUE(trajectory_valid(reference, r.trajectory));
  }
}

}  // namespace
}  // namespace armada
