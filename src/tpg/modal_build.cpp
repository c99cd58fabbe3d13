// The multi-modal TPG of an assembly plan (see modal_tpg.hpp for the graph and its invariant).
#include <algorithm>
#include <chrono>
#include <limits>

#include "armada/common/error.hpp"
#include "armada/tpg/modal_tpg.hpp"
#include "modal_internal.hpp"

namespace armada {
namespace {

using tpg::Box;

// A stretch of one robot's nodes within one activity: the same part held throughout, and the
// part (if any) it may touch.
struct Run {
  int robot = 0, position = 0;  // position: the step's index in the plan's order
  int first = 0, last = 0;      // nodes; phases first .. last - 1
  int held = -1, touch = -1;
  Pose grasp = Pose::Identity();  // of the held part
};

class ModalBuilder {
 public:
  ModalBuilder(CollisionChecker& checker, const Task& task, const AssemblyPlan& plan)
      : checker_(checker), task_(task), plan_(plan), scene_(checker.scene()) {}

  ModalTpg build(ModalBuildStats& stats);

 private:
  void lay_out_nodes();
  void bound_phases();
  // The checker's scene with exactly these runs' parts attached (run.held).
  void set_mode(const Run* a, const Run* b);
  void robot_edges_into(int l);
  bool stretches_meet(const Run& ri, int i_lo, int i_hi, const Run& rj, int j_lo, int j_hi);
  void refine_i(const Run& ri, int i_lo, int i_hi, const std::vector<int>& runs_j, int& m_min);
  void refine_j(const Run& ri, int n, const Run& rj, int j_lo, int j_hi, int& found);
  void add_edge(int fr, int fn, int tr, int tn, std::size_t& counter);

  CollisionChecker& checker_;
  const Task& task_;
  const AssemblyPlan& plan_;
  const Scene scene_;  // as given, to restore
  ModalTpg out_;
  ModalBuildStats stats_;
  std::vector<Run> runs_;
  std::vector<std::vector<int>> runs_of_step_;   // [position] -> runs
  std::vector<std::vector<int>> runs_of_robot_;  // [robot] -> runs in order
  std::vector<std::vector<double>> flat_;        // [robot]: nodes, dof values each
  std::vector<std::vector<Box>> phase_box_;      // [robot][phase]
  std::vector<std::vector<int>> held_;           // [robot][phase]
  std::vector<std::vector<Pose>> grasp_;         // [robot][phase], of the held part
  std::vector<TpgStepNodes>& step_nodes_ = out_.steps;
  std::vector<int> position_of_step_;       // task step -> plan position
  std::vector<std::vector<int>> frontier_;  // [i][j]: latest i node known to precede j's step
  std::vector<TpgEdge> edges_;
  // What the checker's scene holds now.
  std::vector<int> attached_;  // per robot
  std::vector<Pose> attached_grasp_;
};

void ModalBuilder::lay_out_nodes() {
  const int robots = scene_.robot_count();
  out_.graph.dt = plan_.synchronous.dt;
  out_.graph.nodes.resize(robots);
  out_.step_of.resize(robots);
  held_.resize(robots);
  grasp_.resize(robots);
  std::vector<Pose> holding_grasp(robots, Pose::Identity());
  runs_of_robot_.resize(robots);
  runs_of_step_.resize(plan_.steps.size());
  step_nodes_.resize(plan_.steps.size());
  std::vector<int> holding(robots, -1);
  auto home_of = [&](int r) {
    const auto& sr = scene_.robots()[r];
    return std::vector<double>(task_.home.begin() + sr.offset,
                               task_.home.begin() + sr.offset + sr.model->dof());
  };
  for (int r = 0; r < robots; ++r) {
    out_.graph.nodes[r].push_back(home_of(r));
    out_.step_of[r].push_back(-1);
  }
  for (std::size_t p = 0; p < plan_.steps.size(); ++p) {
    const StepPlan& sp = plan_.steps[p];
    const int r = sp.robot;
    auto& nodes = out_.graph.nodes[r];
    nodes.push_back(home_of(r));  // the gate: waiting for the step is standing at home
    step_nodes_[p].step = sp.step;
    step_nodes_[p].robot = r;
    step_nodes_[p].gate = static_cast<int>(nodes.size()) - 1;
    out_.step_of[r].back() = -1;
    out_.step_of[r].push_back(static_cast<int>(p));
    held_[r].push_back(-1);  // the stationary phase into the gate
    grasp_[r].push_back(Pose::Identity());
    for (const Activity& a : sp.activities) {
      const int here = static_cast<int>(nodes.size()) - 1;
      if (a.kind == ActivityKind::kAttach) {
        step_nodes_[p].attach = here;
        out_.changes.push_back({r, here, true, a.part, a.pose});
        holding[r] = a.part;
        holding_grasp[r] = a.pose;
        continue;
      }
      if (a.kind == ActivityKind::kDetach) {
        step_nodes_[p].detach = here;
        out_.changes.push_back({r, here, false, a.part, a.pose});
        holding[r] = -1;
        continue;
      }
      if (a.path.size() < 2) continue;
      Run run;
      run.robot = r;
      run.position = static_cast<int>(p);
      run.first = here;
      run.last = here + static_cast<int>(a.path.size()) - 1;
      run.held = holding[r];
      run.touch = a.part;
      run.grasp = holding_grasp[r];
      for (std::size_t k = 1; k < a.path.size(); ++k) {
        nodes.push_back(a.path[k]);
        out_.step_of[r].push_back(static_cast<int>(p));
        held_[r].push_back(holding[r]);
        grasp_[r].push_back(holding_grasp[r]);
      }
      if (run.touch >= 0 && holding[r] < 0 && step_nodes_[p].attach < 0)
        step_nodes_[p].approach_first = run.first;
      if (a.kind == ActivityKind::kSkill || a.kind == ActivityKind::kApproach)
        if (holding[r] >= 0) step_nodes_[p].descent_first = run.first;  // the last one wins
      if (a.kind == ActivityKind::kSkill || a.kind == ActivityKind::kApproach)
        out_.lines.push_back({r, run.first, run.last});
      if (a.kind == ActivityKind::kSkill)
        out_.skills.push_back({r, run.first, run.last, task_.steps[sp.step].skill});
      if (run.touch >= 0) out_.touches.push_back({r, run.first, run.last, run.touch});
      runs_of_step_[p].push_back(static_cast<int>(runs_.size()));
      runs_of_robot_[r].push_back(static_cast<int>(runs_.size()));
      runs_.push_back(run);
    }
    out_.step_of[r].back() = -1;  // back home: its phase waits
    step_nodes_[p].last = static_cast<int>(nodes.size()) - 1;
  }
  for (int r = 0; r < robots; ++r) {
    held_[r].push_back(-1);  // the last phase, for ever
    grasp_[r].push_back(Pose::Identity());
    flat_.emplace_back();
    for (const auto& q : out_.graph.nodes[r])
      flat_.back().insert(flat_.back().end(), q.begin(), q.end());
  }
}

void ModalBuilder::bound_phases() {
  const double bulge = tpg::phase_bulge(plan_.synchronous.dt, plan_.max_velocity);
  for (int r = 0; r < scene_.robot_count(); ++r)
    phase_box_.push_back(tpg::phase_boxes(scene_.robots()[r], task_.gripper_link, out_.objects,
                                          out_.graph.nodes[r], held_[r], grasp_[r], bulge));
}

void ModalBuilder::set_mode(const Run* a, const Run* b) {
  Scene& scene = checker_.scene();
  std::vector<int> want(scene.robot_count(), -1);
  std::vector<Pose> grasp(scene.robot_count(), Pose::Identity());
  for (const Run* run : {a, b})
    if (run) want[run->robot] = run->held, grasp[run->robot] = run->grasp;
  for (int r = 0; r < scene.robot_count(); ++r) {
    if (attached_[r] == want[r] &&
        (want[r] < 0 || attached_grasp_[r].matrix() == grasp[r].matrix()))
      continue;
    if (attached_[r] >= 0) scene.detach(task_.parts[attached_[r]].name);
    if (want[r] >= 0)
      scene.attach({task_.parts[want[r]].name, r, task_.gripper_link, task_.parts[want[r]].shape,
                    grasp[r], task_.gripper_links});
    attached_[r] = want[r];
    attached_grasp_[r] = grasp[r];
  }
}

void ModalBuilder::add_edge(int fr, int fn, int tr, int tn, std::size_t& counter) {
  edges_.push_back({fr, fn, tr, tn});
  ++counter;
}

bool ModalBuilder::stretches_meet(const Run& ri, int i_lo, int i_hi, const Run& rj, int j_lo,
                                  int j_hi) {
  if (i_lo >= i_hi || j_lo >= j_hi) return false;
  const int i = ri.robot, j = rj.robot;
  Box bi, bj;
  for (int n = i_lo; n < i_hi; ++n) bi.add(phase_box_[i][n]);
  for (int m = j_lo; m < j_hi; ++m) bj.add(phase_box_[j][m]);
  if (!bi.meets(bj)) return false;
  set_mode(&ri, &rj);
  const int di = scene_.robots()[i].model->dof(), dj = scene_.robots()[j].model->dof();
  ++stats_.checks;
  const bool hit =
      checker_.stretches_collide(i, flat_[i].data() + static_cast<std::size_t>(i_lo) * di,
                                 static_cast<std::size_t>(i_hi - i_lo + 1), j,
                                 flat_[j].data() + static_cast<std::size_t>(j_lo) * dj,
                                 static_cast<std::size_t>(j_hi - j_lo + 1));
  stats_.colliding += hit;
  return hit;
}

// Phases [i_lo, i_hi) of ri against the phases of step l's runs below m_min. Later phases of i
// first: an edge (i, n + 1) -> (j, m) orders every earlier phase of i before every phase of j
// from m on, so m_min (the earliest target so far) bounds what the earlier phases still check.
void ModalBuilder::refine_i(const Run& ri, int i_lo, int i_hi, const std::vector<int>& runs_j,
                            int& m_min) {
  bool any = false;
  for (int k : runs_j) {
    const Run& rj = runs_[k];
    if (rj.first >= m_min) break;
    if (stretches_meet(ri, i_lo, i_hi, rj, rj.first, std::min(rj.last, m_min))) {
      any = true;
      break;
    }
  }
  if (!any) return;
  if (i_hi - i_lo > 1) {
    const int mid = (i_lo + i_hi) / 2;
    refine_i(ri, mid, i_hi, runs_j, m_min);
    refine_i(ri, i_lo, mid, runs_j, m_min);
    return;
  }
  // One phase of i: its earliest colliding phase of j; the later ones follow from that edge.
  for (int k : runs_j) {
    const Run& rj = runs_[k];
    if (rj.first >= m_min) break;
    int found = -1;
    refine_j(ri, i_lo, rj, rj.first, std::min(rj.last, m_min), found);
    if (found >= 0) {
      add_edge(ri.robot, i_lo + 1, rj.robot, found, stats_.robot_edges);
      m_min = found;
      return;
    }
  }
}

// The earliest phase of [j_lo, j_hi) of rj that phase n of ri collides with, into `found`.
void ModalBuilder::refine_j(const Run& ri, int n, const Run& rj, int j_lo, int j_hi, int& found) {
  if (found >= 0 || !stretches_meet(ri, n, n + 1, rj, j_lo, j_hi)) return;
  if (j_hi - j_lo == 1) {
    found = j_lo;
    return;
  }
  const int mid = (j_lo + j_hi) / 2;
  refine_j(ri, n, rj, j_lo, mid, found);
  if (found < 0) refine_j(ri, n, rj, mid, j_hi, found);
}

void ModalBuilder::robot_edges_into(int l) {
  const int j = plan_.steps[l].robot;
  for (int i = 0; i < scene_.robot_count(); ++i) {
    if (i == j) continue;
    const int known = frontier_[i][j];
    int m_min = std::numeric_limits<int>::max();
    const auto& mine = runs_of_robot_[i];
    for (auto it = mine.rbegin(); it != mine.rend(); ++it) {
      const Run& ri = runs_[*it];
      if (ri.position >= l) continue;
      if (ri.last <= known) break;  // phases n with n + 1 <= known are ordered already
      refine_i(ri, std::max(ri.first, known), ri.last, runs_of_step_[l], m_min);
    }
  }
}

ModalTpg ModalBuilder::build(ModalBuildStats& stats) {
  const auto started = std::chrono::steady_clock::now();
  const int robots = scene_.robot_count();
  out_.gripper_link = task_.gripper_link;
  out_.gripper_links = task_.gripper_links;
  for (const auto& p : task_.parts) out_.objects.push_back({p.name, p.shape, p.source});
  lay_out_nodes();
  bound_phases();
  position_of_step_.assign(task_.steps.size(), -1);
  for (std::size_t p = 0; p < plan_.steps.size(); ++p)
    position_of_step_[plan_.steps[p].step] = static_cast<int>(p);
  frontier_.assign(robots, std::vector<int>(robots, 0));
  attached_.assign(robots, -1);
  attached_grasp_.assign(robots, Pose::Identity());

  // Only robots and the parts they hold are checked here (parts at rest need no checks of
  // their own: see modal_tpg.hpp).
  Scene& scene = checker_.scene();
  while (!scene.attachments().empty()) scene.detach(scene.attachments().back().name);
  while (!scene.obstacles().empty()) scene.remove_obstacle(scene.obstacles().back().name);
  try {
    for (int l = 0; l < static_cast<int>(plan_.steps.size()); ++l) {
      const std::size_t first_edge = edges_.size();
      const int j = plan_.steps[l].robot;
      robot_edges_into(l);
      // Task dependencies on other arms' steps.
      for (const auto& [a, b] : task_.dependencies) {
        if (b != plan_.steps[l].step) continue;
        const int pa = position_of_step_[a];
        const int ra = plan_.steps[pa].robot;
        if (ra == j) continue;
        const bool same_part = task_.steps[a].part == task_.steps[b].part;
        const int target = same_part ? step_nodes_[l].approach_first : step_nodes_[l].descent_first;
        if (target < 0 || step_nodes_[pa].detach < 0)
          throw Error(
              "modal tpg", "steps",
              "internal error: step " + std::to_string(b) + " has no approach or release node");
        add_edge(ra, step_nodes_[pa].detach, j, target, stats_.task_edges);
      }
      for (std::size_t e = first_edge; e < edges_.size(); ++e)
        frontier_[edges_[e].from_robot][j] =
            std::max(frontier_[edges_[e].from_robot][j], edges_[e].from_node);
    }
  } catch (...) {
    checker_.scene() = scene_;
    throw;
  }
  checker_.scene() = scene_;

  // Skills run as one unit: nothing waits on their middle, and they wait only at their start.
  for (auto& e : edges_)
    for (const auto& k : out_.skills) {
      if (e.to_robot == k.robot && e.to_node > k.first && e.to_node <= k.last) e.to_node = k.first;
      if (e.from_robot == k.robot && e.from_node >= k.first && e.from_node < k.last)
        e.from_node = k.last;
    }
  out_.graph.edges = edges_;
  if (!tpg_acyclic(out_.graph))
    throw Error("modal tpg", "edges", "internal error: the edges close a cycle");
  reduce_transitively(out_.graph);
  stats_.edges_after = out_.graph.edges.size();
  stats_.synchronous_makespan = plan_.synchronous.makespan();
  stats_.makespan = tpg_makespan(out_.graph);
  stats_.build_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  stats = stats_;
  return out_;
}

}  // namespace

ModalTpg build_modal_tpg(CollisionChecker& checker, const Task& task, const AssemblyPlan& plan,
                         ModalBuildStats* stats) {
  ModalBuildStats local;
  ModalBuilder builder(checker, task, plan);
  return builder.build(stats ? *stats : local);
}

std::vector<TpgObjectInterval> object_intervals(const ModalTpg& tpg) {
  std::vector<TpgObjectInterval> out, open(tpg.objects.size());
  std::vector<char> active(tpg.objects.size(), 1);
  for (std::size_t o = 0; o < tpg.objects.size(); ++o) {
    open[o].object = static_cast<int>(o);
    open[o].pose = tpg.objects[o].source;
  }
  for (const auto& c : tpg.changes) {  // in the plan's order
    if (c.attach) {
      open[c.object].end_robot = c.robot;
      open[c.object].end_node = c.node;
      out.push_back(open[c.object]);
      active[c.object] = 0;
    } else {
      open[c.object] = TpgObjectInterval{c.object, c.pose, c.robot, c.node, -1, -1};
      active[c.object] = 1;
    }
  }
  for (std::size_t o = 0; o < tpg.objects.size(); ++o)
    if (active[o]) out.push_back(open[o]);
  return out;
}

int held_in_phase(const ModalTpg& tpg, int robot, int node) {
  int held = -1;
  for (const auto& c : tpg.changes) {
    if (c.robot != robot || c.node > node) continue;
    held = c.attach ? c.object : -1;
  }
  return held;
}

}  // namespace armada
