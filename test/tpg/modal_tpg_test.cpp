// The multi-modal TPG of a shipped task against the double-precision reference checker: the
// extended invariant (modal_tpg.hpp) on every pair of phases that can co-occur, arms carrying
// what they carry, and on every phase against every static interval of a part it can co-occur
// with; mode changes where the parts are; skills never entered or left half-way; and a makespan
// below the synchronous plan's. Each task's graph is tested as built and after TPG shortcutting
// (modal_shortcut.hpp), which must keep all of it.
#include <gtest/gtest.h>

#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "armada/collision/simd_checker.hpp"
#include "armada/scene/scene_loader.hpp"
#include "armada/task/assembly_plan.hpp"
#include "armada/tpg/modal_shortcut.hpp"
#include "armada/tpg/modal_tpg.hpp"
#include "support/reference_checker.hpp"
#include "support/tpg_checks.hpp"

namespace armada {
namespace {

struct Bounds {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  void add(const Eigen::Vector3d& c, double r) {
    lo = lo.cwiseMin(c - Eigen::Vector3d::Constant(r));
    hi = hi.cwiseMax(c + Eigen::Vector3d::Constant(r));
  }
  bool meets(const Bounds& b) const {
    return (lo.array() <= b.hi.array()).all() && (b.lo.array() <= hi.array()).all();
  }
};

// One shipped task planned and turned into its multi-modal TPG, once per test binary.
struct Built {
  Scene scene;
  Task task;
  AssemblyPlan plan;
  ModalBuildStats stats;
  ModalTpg tpg;
  TpgShortcutStats shortcut;  // "+shortcut" graphs only
};

constexpr const char* kShortcutSuffix = "+shortcut";

// "NAME" as built, "NAME+shortcut" after 8000 seeded TPG shortcutting attempts, "NAME+threads"
// built on two threads.
const Built& built(const std::string& param) {
  static std::map<std::string, std::unique_ptr<Built>> cache;
  auto& slot = cache[param];
  const std::size_t threads = param.find("+threads");
  if (!slot && threads != std::string::npos) {
    const Built& plain = built(param.substr(0, threads));
    slot = std::make_unique<Built>(plain);
    SimdChecker a(slot->scene), b(slot->scene);
    slot->tpg = build_modal_tpg({&a, &b}, slot->task, slot->plan, &slot->stats);
    EXPECT_EQ(a.scene().obstacles().size(), slot->scene.obstacles().size());  // restored
  }
  const std::size_t suffix = param.find(kShortcutSuffix);
  if (!slot && suffix != std::string::npos) {
    const Built& plain = built(param.substr(0, suffix));
    slot = std::make_unique<Built>(plain);
    SimdChecker checker(slot->scene);
    TpgShortcutOptions options;
    options.time_budget = 1e9;
    options.max_attempts = 8000;
    options.max_velocity = slot->plan.max_velocity;
    slot->shortcut = shortcut_modal_tpg(checker, slot->tpg, options);
    slot->stats.makespan = tpg_makespan(slot->tpg.graph);
  }
  const std::string& name = param;
  if (!slot) {
    slot = std::make_unique<Built>();
    slot->scene = load_scene(task_scene(name));
    slot->task = load_task(name, slot->scene);
    if (name == "cliff") {  // two of its placements as skills, one by each arm
      slot->task.steps[2].skill = "press";
      slot->task.steps[5].skill = "insert";
    }
    SimdChecker checker(slot->scene);
    const auto assignment = assign_steps(checker, slot->task);
    slot->plan = plan_assembly(checker, slot->task, assignment, AssemblyOptions{});
    slot->tpg = build_modal_tpg(checker, slot->task, slot->plan, &slot->stats);
  }
  return *slot;
}

// cliff (with two skills) and fish (two handovers, press skills).
class ModalTasks : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    const Built& b = built(GetParam());
    scene_ = &b.scene;
    task_ = &b.task;
    plan_ = &b.plan;
    stats_ = &b.stats;
    tpg_ = &b.tpg;
  }
  // States k / (samples - 1) along phase n of robot r (its last phase: the node alone).
  std::vector<std::vector<double>> states(int r, int n, int samples) const {
    const auto& nodes = tpg_->graph.nodes[r];
    const auto& a = nodes[n];
    const auto& b = nodes[std::min<std::size_t>(n + 1, nodes.size() - 1)];
    std::vector<std::vector<double>> out;
    for (int k = 0; k < samples; ++k) {
      std::vector<double> q = a;
      for (std::size_t j = 0; j < q.size(); ++j) q[j] += (b[j] - a[j]) * k / (samples - 1.0);
      out.push_back(q);
    }
    return out;
  }
  // Bounds of robot r's spheres, and of the part it holds, over phase n's states.
  Bounds phase_bounds(test::ReferenceChecker& ref, int r, int n, int held, const Pose& grasp) {
    Bounds b;
    const int gripper = scene_->robots()[r].model->link_index(task_->gripper_link);
    for (const auto& q : states(r, n, 3)) {
      for (const auto& s : ref.robot_spheres(r, q.data())) b.add(s.head<3>(), s[3] + 0.002);
      if (held >= 0)
        b.add((ref.link_poses(r, q.data())[gripper] * grasp).translation(),
              0.5 * task_->parts[held].shape.size.norm());
    }
    return b;
  }
  // The grasp a robot holds its part with in phase n.
  Pose grasp_in_phase(int r, int n) const {
    Pose g = Pose::Identity();
    for (const auto& c : tpg_->changes)
      if (c.robot == r && c.node <= n && c.attach) g = c.pose;
    return g;
  }
  // The reference scene with exactly these held parts (robot -> part) and obstacles.
  void set_mode(test::ReferenceChecker& ref, const std::vector<int>& held,
                const std::vector<Pose>& grasps, int object, const Pose& pose) {
    Scene& s = ref.scene();
    while (!s.attachments().empty()) s.detach(s.attachments().back().name);
    while (!s.obstacles().empty()) s.remove_obstacle(s.obstacles().back().name);
    for (std::size_t r = 0; r < held.size(); ++r)
      if (held[r] >= 0)
        s.attach({task_->parts[held[r]].name, static_cast<int>(r), task_->gripper_link,
                  task_->parts[held[r]].shape, grasps[r], task_->gripper_links});
    if (object >= 0) s.add_obstacle({task_->parts[object].name, task_->parts[object].shape, pose});
  }

  const Scene* scene_ = nullptr;
  const Task* task_ = nullptr;
  const AssemblyPlan* plan_ = nullptr;
  const ModalBuildStats* stats_ = nullptr;
  const ModalTpg* tpg_ = nullptr;
};

TEST_P(ModalTasks, AcyclicAndFasterThanOneArmAtATime) {
  EXPECT_TRUE(tpg_acyclic(tpg_->graph));
  EXPECT_GT(stats_->robot_edges, 0u);
  EXPECT_GT(stats_->task_edges, 0u);  // the arms stack bricks on each other's
  EXPECT_LT(stats_->makespan, 0.9 * stats_->synchronous_makespan);
  for (const auto& e : tpg_->graph.edges) EXPECT_NE(e.from_robot, e.to_robot);
}

TEST_P(ModalTasks, ShortcuttingShortensTheGraph) {
  const Built& b = built(GetParam());
  if (std::string(GetParam()).find(kShortcutSuffix) == std::string::npos) GTEST_SKIP();
  const Built& plain = built(std::string(GetParam()).substr(0, std::string(GetParam()).find('+')));
  EXPECT_GT(b.shortcut.accepted, 5u);
  EXPECT_EQ(b.shortcut.makespan_before, plain.stats.makespan);
  EXPECT_LT(b.shortcut.makespan_after, 0.99 * plain.stats.makespan);
  EXPECT_LT(tpg_->graph.total_nodes(), plain.tpg.graph.total_nodes());
  std::printf("makespan %.2f s -> %.2f s after %llu of %llu attempts\n",
              b.shortcut.makespan_before, b.shortcut.makespan_after,
              static_cast<unsigned long long>(b.shortcut.accepted),
              static_cast<unsigned long long>(b.shortcut.attempts));
}

TEST_P(ModalTasks, StepNodesMatchTheModeChanges) {
  // Every step's attach and detach nodes are its mode changes, the touches and step_of agree.
  for (std::size_t p = 0; p < tpg_->steps.size(); ++p) {
    const TpgStepNodes& s = tpg_->steps[p];
    const int part = task_->steps[s.step].part;
    int found = 0;
    for (const auto& c : tpg_->changes)
      if (c.robot == s.robot && c.object == part && (c.node == (c.attach ? s.attach : s.detach)))
        ++found;
    EXPECT_EQ(found, 2) << "step " << s.step;
    bool approach = false;
    for (const auto& t : tpg_->touches)
      approach |= t.robot == s.robot && t.object == part && t.first == s.approach_first &&
                  t.last == s.attach;
    EXPECT_TRUE(approach) << "step " << s.step;
    for (int n = s.gate; n < s.last; ++n)
      ASSERT_EQ(tpg_->step_of[s.robot][n], static_cast<int>(p)) << "step " << s.step;
    // Its four straight moves: down to the part, up, down (or the skill), up, node for node
    // as built.
    const auto line_ends = [](const ModalTpg& g, const TpgStepNodes& st) {
      std::vector<int> ends;
      for (const auto& l : g.lines)
        if (l.robot == st.robot && l.first >= st.gate && l.last <= st.last)
          ends.insert(ends.end(), {l.first, l.last});
      return ends;
    };
    const std::vector<int> ends = line_ends(*tpg_, s);
    ASSERT_EQ(ends.size(), 8u) << "step " << s.step;
    EXPECT_EQ(ends[0], s.approach_first);
    EXPECT_EQ(ends[1], s.attach);
    EXPECT_EQ(ends[2], s.attach);
    EXPECT_EQ(ends[4], s.descent_first);
    EXPECT_EQ(ends[5], s.detach);
    EXPECT_EQ(ends[6], s.detach);
    const ModalTpg& plain =
        built(std::string(GetParam()).substr(0, std::string(GetParam()).find('+'))).tpg;
    const std::vector<int> planned = line_ends(plain, plain.steps[p]);
    ASSERT_EQ(planned.size(), 8u);
    for (int k = 0; k < 8; k += 2) {
      ASSERT_EQ(ends[k + 1] - ends[k], planned[k + 1] - planned[k]) << "step " << s.step;
      for (int n = 0; n <= ends[k + 1] - ends[k]; ++n)
        ASSERT_EQ(tpg_->graph.nodes[s.robot][ends[k] + n],
                  plain.graph.nodes[s.robot][planned[k] + n]);
    }
  }
  for (int r = 0; r < 2; ++r)
    EXPECT_EQ(tpg_->step_of[r].size(), tpg_->graph.nodes[r].size());
}

TEST_P(ModalTasks, SkillsRunAsOneUnit) {
  ASSERT_GE(tpg_->skills.size(), 2u);
  for (const auto& k : tpg_->skills) {
    EXPECT_GT(k.last, k.first + 1);
    EXPECT_TRUE(k.name == "press" || k.name == "insert");
    for (const auto& e : tpg_->graph.edges) {
      if (e.to_robot == k.robot) {
        EXPECT_FALSE(e.to_node > k.first && e.to_node <= k.last) << "an edge enters a skill";
      }
      if (e.from_robot == k.robot) {
        EXPECT_FALSE(e.from_node >= k.first && e.from_node < k.last) << "an edge leaves one";
      }
    }
    // It ends where its step lets go of the part.
    bool releases = false;
    for (const auto& c : tpg_->changes)
      releases |= c.robot == k.robot && !c.attach && c.node == k.last;
    EXPECT_TRUE(releases);
  }
}

TEST_P(ModalTasks, DependenciesOnTheOtherArmAreOrdered) {
  // A brick resting on one the other arm placed starts down only after that one's release.
  const TpgReach reach(tpg_->graph);
  std::vector<int> position(task_->steps.size());
  for (std::size_t p = 0; p < tpg_->steps.size(); ++p)
    position[tpg_->steps[p].step] = static_cast<int>(p);
  int across = 0;
  for (const auto& [a, b] : task_->dependencies) {
    const TpgStepNodes& sa = tpg_->steps[position[a]];
    const TpgStepNodes& sb = tpg_->steps[position[b]];
    if (sa.robot == sb.robot) continue;
    ++across;
    EXPECT_TRUE(reach.reaches(sa.robot, sa.detach, sb.robot, sb.descent_first)) << a << " -> " << b;
  }
  EXPECT_GT(across, 0);
  for (const auto& s : tpg_->steps) {
    EXPECT_LE(s.gate, s.approach_first);  // equal once a shortcut leaves out the way home
    EXPECT_LT(s.approach_first, s.attach);
    EXPECT_LT(s.attach, s.descent_first);
    EXPECT_LT(s.descent_first, s.detach);
    EXPECT_LT(s.detach, s.last);
  }
}

TEST_P(ModalTasks, RobotPhasesThatCanCoOccurAreApart) {
  test::ReferenceChecker ref(*scene_);
  const TpgReach reach(tpg_->graph);
  const int samples = 3;
  std::size_t sampled = 0;
  std::vector<int> held(2, -1);
  std::vector<Pose> grasps(2, Pose::Identity());
  std::vector<std::vector<Bounds>> bounds(2);
  for (int r = 0; r < 2; ++r)
    for (int n = 0; n < tpg_->graph.node_count(r); ++n)
      bounds[r].push_back(
          phase_bounds(ref, r, n, held_in_phase(*tpg_, r, n), grasp_in_phase(r, n)));
  for (int n = 0; n < tpg_->graph.node_count(0); ++n)
    for (int m = 0; m < tpg_->graph.node_count(1); ++m) {
      if (!reach.can_co_occur(0, n, 1, m) || !bounds[0][n].meets(bounds[1][m])) continue;
      const std::vector<int> want = {held_in_phase(*tpg_, 0, n), held_in_phase(*tpg_, 1, m)};
      const std::vector<Pose> g = {grasp_in_phase(0, n), grasp_in_phase(1, m)};
      if (want != held || !(g[0].matrix() == grasps[0].matrix()) ||
          !(g[1].matrix() == grasps[1].matrix())) {
        set_mode(ref, want, g, -1, Pose::Identity());
        held = want;
        grasps = g;
      }
      for (const auto& a : states(0, n, samples))
        for (const auto& b : states(1, m, samples)) {
          std::vector<double> q = a;
          q.insert(q.end(), b.begin(), b.end());
          const double clearance = ref.query_clearance(q.data(), {}, {{0, 1}});
          EXPECT_GE(clearance, -kTpgRounding) << "phases (0, " << n << ") and (1, " << m << ")";
          ++sampled;
        }
    }
  EXPECT_GT(sampled, 1000u);
  std::printf("robot phase pairs sampled: %zu states\n", sampled);
}

TEST_P(ModalTasks, PhasesStayClearOfStandingParts) {
  test::ReferenceChecker ref(*scene_);
  const TpgReach reach(tpg_->graph);
  const auto intervals = object_intervals(*tpg_);
  EXPECT_GE(intervals.size(), task_->parts.size());
  std::size_t sampled = 0;
  // Per phase: what the arm holds (and how), the part it may touch, and its bounds.
  struct Phase {
    int held = -1, touch = -1;
    Pose grasp = Pose::Identity();
    Bounds bounds;
  };
  std::vector<std::vector<Phase>> phases(2);
  for (int r = 0; r < 2; ++r)
    for (int n = 0; n < tpg_->graph.node_count(r); ++n) {
      Phase ph;
      ph.held = held_in_phase(*tpg_, r, n);
      ph.grasp = grasp_in_phase(r, n);
      for (const auto& t : tpg_->touches)
        if (t.robot == r && n >= t.first && n < t.last) ph.touch = t.object;
      ph.bounds = phase_bounds(ref, r, n, ph.held, ph.grasp);
      phases[r].push_back(ph);
    }
  for (const auto& iv : intervals) {
    Bounds part;
    part.add(iv.pose.translation(), 0.5 * task_->parts[iv.object].shape.size.norm());
    std::vector<int> mode = {-2, -2};  // what the reference scene holds now (-2: not set)
    std::vector<Pose> mode_grasps(2, Pose::Identity());
    for (int r = 0; r < 2; ++r)
      for (int n = 0; n < tpg_->graph.node_count(r); ++n) {
        const int last = tpg_->graph.node_count(r) - 1;
        // Can phase (r, n) co-occur with the interval?
        if (iv.start_node >= 0 && n < last &&
            reach.reaches(r, n + 1, iv.start_robot, iv.start_node))
          continue;
        if (iv.end_node >= 0 && reach.reaches(iv.end_robot, iv.end_node, r, n)) continue;
        const Phase& ph = phases[r][n];
        if (ph.held == iv.object || ph.touch == iv.object) continue;
        if (!ph.bounds.meets(part)) continue;
        std::vector<int> want(2, -1);
        std::vector<Pose> grasps(2, Pose::Identity());
        want[r] = ph.held;
        grasps[r] = ph.grasp;
        if (want != mode || !(grasps[r].matrix() == mode_grasps[r].matrix())) {
          set_mode(ref, want, grasps, iv.object, iv.pose);
          mode = want;
          mode_grasps = grasps;
        }
        for (const auto& q : states(r, n, 3)) {
          EXPECT_GE(ref.robot_signed_clearance(r, q.data()), -kTpgRounding)
              << "robot " << r << " phase " << n << " vs part " << iv.object;
          ++sampled;
        }
      }
  }
  EXPECT_GT(sampled, 10u);
  std::printf("phase-part states sampled: %zu\n", sampled);
}

TEST_P(ModalTasks, ModeChangesWhereThePartsAre) {
  test::ReferenceChecker ref(*scene_);
  int attaches = 0, detaches = 0;
  std::vector<Pose> where;
  for (const auto& p : task_->parts) where.push_back(p.source);
  for (const auto& c : tpg_->changes) {
    const auto& q = tpg_->graph.nodes[c.robot][c.node];
    const int gripper = scene_->robots()[c.robot].model->link_index(task_->gripper_link);
    const Pose gripper_pose = ref.link_poses(c.robot, q.data())[gripper];
    if (c.attach) {
      ++attaches;
      const Pose part = gripper_pose * c.pose;
      EXPECT_LE((part.translation() - where[c.object].translation()).norm(), 1e-4);
    } else {
      ++detaches;
      EXPECT_LE(
          (gripper_pose.translation() - (c.pose * task_->steps[0].grasp.inverse()).translation())
              .norm(),
          1e-9);
      where[c.object] = c.pose;
    }
  }
  EXPECT_EQ(attaches, static_cast<int>(task_->steps.size()));
  EXPECT_EQ(detaches, attaches);
  // Every part ends at the target of its last step (a handed-over one went through a spot).
  std::vector<int> last(task_->parts.size(), -1);
  for (std::size_t s = 0; s < task_->steps.size(); ++s)
    last[task_->steps[s].part] = static_cast<int>(s);
  for (std::size_t p = 0; p < task_->parts.size(); ++p)
    EXPECT_LE((where[p].translation() - task_->steps[last[p]].target.translation()).norm(), 1e-4)
        << task_->parts[p].name;
}

INSTANTIATE_TEST_SUITE_P(Shipped, ModalTasks,
                         ::testing::Values("cliff", "fish", "vessel", "chair", "cliff+shortcut",
                                           "fish+shortcut", "vessel+shortcut", "fish+threads"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           std::string name = info.param;
                           const std::size_t plus = name.find('+');
                           if (plus != std::string::npos)
                             name = name.substr(0, plus) + "_" + name.substr(plus + 1);
                           return name;
                         });

}  // namespace
}  // namespace armada
