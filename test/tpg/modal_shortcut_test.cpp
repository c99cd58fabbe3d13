// TPG shortcutting of a multi-modal TPG keeps clear of parts standing where the graph lets them
// stand: a detour planned around a part is not straightened through it (the shipped tasks' graphs
// are tested after shortcutting in modal_tpg_test.cpp).
#include <gtest/gtest.h>

#include "armada/collision/simd_checker.hpp"
#include "armada/scene/scene_loader.hpp"
#include "armada/tpg/modal_shortcut.hpp"
#include "support/reference_checker.hpp"
#include "support/tpg_checks.hpp"

namespace armada {
namespace {

std::vector<double> ready_with(int joint, double value, int joint2 = -1, double value2 = 0) {
  std::vector<double> q = {0.0, -0.5, 0.0, -1.5, 0.0, 1.0, 0.0};
  q[joint] = value;
  if (joint2 >= 0) q[joint2] = value2;
  return q;
}

// Nodes from a to b at most `step` apart (L1).
void append_line(std::vector<std::vector<double>>& nodes, const std::vector<double>& b,
                 double step) {
  const std::vector<double> a = nodes.back();
  double l1 = 0;
  for (std::size_t j = 0; j < a.size(); ++j) l1 += std::abs(b[j] - a[j]);
  const int n = static_cast<int>(std::ceil(l1 / step));
  for (int s = 1; s <= n; ++s) {
    std::vector<double> q = a;
    for (std::size_t j = 0; j < q.size(); ++j) q[j] += (b[j] - a[j]) * s / n;
    nodes.push_back(q);
  }
}

TEST(ModalShortcut, KeepsADetourAroundAStandingPart) {
  const Scene scene = load_scene("panda_two");
  // panda0 swings from one side to the other over its shoulder (arm raised half-way); panda1
  // stays turned away. A part stands where the straight swing would take panda0's hand.
  const std::vector<double> from = ready_with(0, -1.0), to = ready_with(0, 1.0);
  const std::vector<double> raised = ready_with(0, 0.0, 1, -1.7);
  ModalTpg tpg;
  tpg.graph.dt = 0.1;
  tpg.graph.nodes.resize(2);
  tpg.graph.nodes[0] = {from};
  append_line(tpg.graph.nodes[0], raised, 0.1);
  append_line(tpg.graph.nodes[0], to, 0.1);
  tpg.graph.nodes[1] = {ready_with(0, 2.8)};
  tpg.gripper_link = "panda_hand";
  const SceneRobot& panda0 = scene.robots()[0];
  const int hand = panda0.model->link_index("panda_hand");
  const Pose in_the_way = panda0.base * panda0.model->link_poses(ready_with(0, 0.0).data())[hand];
  Shape box;
  box.type = ShapeType::kBox;
  box.size = Eigen::Vector3d(0.08, 0.08, 0.08);
  tpg.objects.push_back({"block", box, in_the_way});
  tpg.step_of = {std::vector<int>(tpg.graph.nodes[0].size(), -1), {-1}};

  // As planned, the detour is clear of the block; the straight swing is not.
  test::ReferenceChecker ref(scene);
  ref.scene().add_obstacle({"block", box, in_the_way});
  const auto clearance_along = [&](const std::vector<std::vector<double>>& nodes) {
    double worst = 1e9;
    for (std::size_t c = 0; c + 1 < nodes.size(); ++c)
      for (int k = 0; k <= 10; ++k) {
        std::vector<double> q = nodes[c];
        for (std::size_t j = 0; j < q.size(); ++j) q[j] += (nodes[c + 1][j] - q[j]) * k / 10.0;
        worst = std::min(worst, ref.robot_signed_clearance(0, q.data()));
      }
    return worst;
  };
  ASSERT_GT(clearance_along(tpg.graph.nodes[0]), 0.0);
  ASSERT_LT(clearance_along({from, to}), 0.0);

  SimdChecker checker(scene);
  TpgShortcutOptions options;
  options.time_budget = 1e9;
  options.max_attempts = 3000;
  const TpgShortcutStats stats = shortcut_modal_tpg(checker, tpg, options);
  EXPECT_GT(stats.accepted, 0u);  // it shortens what it can
  EXPECT_LT(stats.makespan_after, stats.makespan_before);
  EXPECT_GE(clearance_along(tpg.graph.nodes[0]), -kTpgRounding);
  EXPECT_EQ(checker.scene().obstacles().size(), scene.obstacles().size());  // restored
  EXPECT_EQ(tpg.step_of[0].size(), tpg.graph.nodes[0].size());
}

}  // namespace
}  // namespace armada
