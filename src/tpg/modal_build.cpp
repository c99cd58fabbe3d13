// The multi-modal TPG of an assembly plan (see modal_tpg.hpp for the graph and its invariant).
#include <algorithm>
#include <chrono>
#include <exception>
#include <limits>
#include <thread>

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

// One thread's share of the search: its checker (its scene as the mode needs it), and the edges
// and counts it finds. `frontier` prunes with the edges this worker found: each holds for every
// later step of the same robot, whichever worker searches it.
struct Worker {
  CollisionChecker* checker = nullptr;
  Scene saved;                  // the checker's scene as given, to restore
  std::vector<int> attached;    // per robot: what the checker's scene holds now
  std::vector<Pose> attached_grasp;
  std::vector<std::vector<int>> frontier;  // [i][j]: latest i node known to precede j's step
  std::vector<TpgEdge> edges;
  std::uint64_t checks = 0, colliding = 0;
  std::size_t robot_edges = 0, task_edges = 0;
};

class ModalBuilder {
 public:
  ModalBuilder(const std::vector<CollisionChecker*>& checkers, const Task& task,
               const AssemblyPlan& plan)
      : checkers_(checkers), task_(task), plan_(plan), scene_(checkers.front()->scene()) {}

  ModalTpg build(ModalBuildStats& stats);

 private:
  void lay_out_nodes();
  void bound_phases();
  // Steps first, first + stride, ... in order.
  void search_steps(Worker& w, int first, int stride);
  // The worker's scene with exactly these runs' parts attached (run.held).
  void set_mode(Worker& w, const Run* a, const Run* b);
  void robot_edges_into(Worker& w, int l);
  bool stretches_meet(Worker& w, const Run& ri, int i_lo, int i_hi, const Run& rj, int j_lo,
                      int j_hi);
  void refine_i(Worker& w, const Run& ri, int i_lo, int i_hi, const std::vector<int>& runs_j,
                int& m_min);
  void refine_j(Worker& w, const Run& ri, int n, const Run& rj, int j_lo, int j_hi, int& found);

  const std::vector<CollisionChecker*>& checkers_;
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
  std::vector<int> position_of_step_;  // task step -> plan position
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

void ModalBuilder::set_mode(Worker& w, const Run* a, const Run* b) {
  Scene& scene = w.checker->scene();
  std::vector<int> want(scene.robot_count(), -1);
  std::vector<Pose> grasp(scene.robot_count(), Pose::Identity());
  for (const Run* run : {a, b})
    if (run) want[run->robot] = run->held, grasp[run->robot] = run->grasp;
  for (int r = 0; r < scene.robot_count(); ++r) {
    if (w.attached[r] == want[r] &&
        (want[r] < 0 || w.attached_grasp[r].matrix() == grasp[r].matrix()))
      continue;
    if (w.attached[r] >= 0) scene.detach(task_.parts[w.attached[r]].name);
    if (want[r] >= 0)
      scene.attach({task_.parts[want[r]].name, r, task_.gripper_link, task_.parts[want[r]].shape,
                    grasp[r], task_.gripper_links});
    w.attached[r] = want[r];
    w.attached_grasp[r] = grasp[r];
  }
}

bool ModalBuilder::stretches_meet(Worker& w, const Run& ri, int i_lo, int i_hi, const Run& rj,
                                  int j_lo, int j_hi) {
  if (i_lo >= i_hi || j_lo >= j_hi) return false;
  const int i = ri.robot, j = rj.robot;
  Box bi, bj;
  for (int n = i_lo; n < i_hi; ++n) bi.add(phase_box_[i][n]);
  for (int m = j_lo; m < j_hi; ++m) bj.add(phase_box_[j][m]);
  if (!bi.meets(bj)) return false;
  set_mode(w, &ri, &rj);
  const int di = scene_.robots()[i].model->dof(), dj = scene_.robots()[j].model->dof();
  ++w.checks;
  const bool hit =
      w.checker->stretches_collide(i, flat_[i].data() + static_cast<std::size_t>(i_lo) * di,
                                 static_cast<std::size_t>(i_hi - i_lo + 1), j,
                                 flat_[j].data() + static_cast<std::size_t>(j_lo) * dj,
                                 static_cast<std::size_t>(j_hi - j_lo + 1));
  w.colliding += hit;
  return hit;
}

// Phases [i_lo, i_hi) of ri against the phases of step l's runs below m_min. Later phases of i
// first: an edge (i, n + 1) -> (j, m) orders every earlier phase of i before every phase of j
// from m on, so m_min (the earliest target so far) bounds what the earlier phases still check.
void ModalBuilder::refine_i(Worker& w, const Run& ri, int i_lo, int i_hi,
                            const std::vector<int>& runs_j, int& m_min) {
  bool any = false;
  for (int k : runs_j) {
    const Run& rj = runs_[k];
    if (rj.first >= m_min) break;
    if (stretches_meet(w, ri, i_lo, i_hi, rj, rj.first, std::min(rj.last, m_min))) {
      any = true;
      break;
    }
  }
  if (!any) return;
  if (i_hi - i_lo > 1) {
    const int mid = (i_lo + i_hi) / 2;
    refine_i(w, ri, mid, i_hi, runs_j, m_min);
    refine_i(w, ri, i_lo, mid, runs_j, m_min);
    return;
  }
  // One phase of i: its earliest colliding phase of j; the later ones follow from that edge.
  for (int k : runs_j) {
    const Run& rj = runs_[k];
    if (rj.first >= m_min) break;
    int found = -1;
    refine_j(w, ri, i_lo, rj, rj.first, std::min(rj.last, m_min), found);
    if (found >= 0) {
      w.edges.push_back({ri.robot, i_lo + 1, rj.robot, found});
      ++w.robot_edges;
      m_min = found;
      return;
    }
  }
}

// The earliest phase of [j_lo, j_hi) of rj that phase n of ri collides with, into `found`.
void ModalBuilder::refine_j(Worker& w, const Run& ri, int n, const Run& rj, int j_lo, int j_hi,
                            int& found) {
  if (found >= 0 || !stretches_meet(w, ri, n, n + 1, rj, j_lo, j_hi)) return;
  if (j_hi - j_lo == 1) {
    found = j_lo;
    return;
  }
  const int mid = (j_lo + j_hi) / 2;
  refine_j(w, ri, n, rj, j_lo, mid, found);
  if (found < 0) refine_j(w, ri, n, rj, mid, j_hi, found);
}

void ModalBuilder::robot_edges_into(Worker& w, int l) {
  const int j = plan_.steps[l].robot;
  for (int i = 0; i < scene_.robot_count(); ++i) {
    if (i == j) continue;
    const int known = w.frontier[i][j];
    int m_min = std::numeric_limits<int>::max();
    const auto& mine = runs_of_robot_[i];
    for (auto it = mine.rbegin(); it != mine.rend(); ++it) {
      const Run& ri = runs_[*it];
      if (ri.position >= l) continue;
      if (ri.last <= known) break;  // phases n with n + 1 <= known are ordered already
      refine_i(w, ri, std::max(ri.first, known), ri.last, runs_of_step_[l], m_min);
    }
  }
}

void ModalBuilder::search_steps(Worker& w, int first, int stride) {
  for (int l = first; l < static_cast<int>(plan_.steps.size()); l += stride) {
    const std::size_t first_edge = w.edges.size();
    const int j = plan_.steps[l].robot;
    robot_edges_into(w, l);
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
      w.edges.push_back({ra, step_nodes_[pa].detach, j, target});
      ++w.task_edges;
    }
    for (std::size_t e = first_edge; e < w.edges.size(); ++e)
      w.frontier[w.edges[e].from_robot][j] =
          std::max(w.frontier[w.edges[e].from_robot][j], w.edges[e].from_node);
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
  // Only robots and the parts they hold are checked here (parts at rest need no checks of
  // their own: see modal_tpg.hpp): each worker's scene without obstacles and attachments.
  std::vector<Worker> workers(checkers_.size());
  for (std::size_t k = 0; k < workers.size(); ++k) {
    Worker& w = workers[k];
    w.checker = checkers_[k];
    w.saved = w.checker->scene();
    w.attached.assign(robots, -1);
    w.attached_grasp.assign(robots, Pose::Identity());
    w.frontier.assign(robots, std::vector<int>(robots, 0));
    Scene& scene = w.checker->scene();
    while (!scene.attachments().empty()) scene.detach(scene.attachments().back().name);
    while (!scene.obstacles().empty()) scene.remove_obstacle(scene.obstacles().back().name);
  }
  const auto restore = [&] {
    for (Worker& w : workers) w.checker->scene() = w.saved;
  };
  try {
    const int stride = static_cast<int>(workers.size());
    if (stride == 1) {
      search_steps(workers[0], 0, 1);
    } else {
      // Steps dealt out in turn, so that each worker's frontier follows the plan closely.
      std::vector<std::exception_ptr> failed(workers.size());
      std::vector<std::thread> threads;
      for (int k = 0; k < stride; ++k)
        threads.emplace_back([&, k] {
          try {
            search_steps(workers[k], k, stride);
          } catch (...) {
            failed[k] = std::current_exception();
          }
        });
      for (auto& t : threads) t.join();
      for (auto& f : failed)
        if (f) std::rethrow_exception(f);
    }
  } catch (...) {
    restore();
    throw;
  }
  restore();
  std::vector<TpgEdge> edges;
  for (const Worker& w : workers) {
    edges.insert(edges.end(), w.edges.begin(), w.edges.end());
    stats_.checks += w.checks;
    stats_.colliding += w.colliding;
    stats_.robot_edges += w.robot_edges;
    stats_.task_edges += w.task_edges;
  }

  // Skills run as one unit: nothing waits on their middle, and they wait only at their start.
  for (auto& e : edges)
    for (const auto& k : out_.skills) {
      if (e.to_robot == k.robot && e.to_node > k.first && e.to_node <= k.last) e.to_node = k.first;
      if (e.from_robot == k.robot && e.from_node >= k.first && e.from_node < k.last)
        e.from_node = k.last;
    }
  out_.graph.edges = std::move(edges);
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

ModalTpg build_modal_tpg(const std::vector<CollisionChecker*>& checkers, const Task& task,
                         const AssemblyPlan& plan, ModalBuildStats* stats) {
  if (checkers.empty() || std::find(checkers.begin(), checkers.end(), nullptr) != checkers.end())
    throw Error("modal tpg", "checkers", "needs at least one checker (one per thread)");
  ModalBuildStats local;
  ModalBuilder builder(checkers, task, plan);
  return builder.build(stats ? *stats : local);
}

ModalTpg build_modal_tpg(CollisionChecker& checker, const Task& task, const AssemblyPlan& plan,
                         ModalBuildStats* stats) {
  return build_modal_tpg(std::vector<CollisionChecker*>{&checker}, task, plan, stats);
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
