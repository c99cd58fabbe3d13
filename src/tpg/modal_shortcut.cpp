// TPG shortcutting of a multi-modal TPG (see modal_shortcut.hpp for the rules and why they keep
// the extended invariant).
#include "armada/tpg/modal_shortcut.hpp"

#include <chrono>
#include <cmath>
#include <random>
#include <string>

#include "modal_internal.hpp"
#include "tpg_internal.hpp"

namespace armada {
namespace {

using tpg::Box;

// Per robot, refreshed when one of its stretches is replaced.
struct RobotCache {
  tpg::PhaseModes modes;
  std::vector<int> stretch_end;  // [node]: the furthest node a stretch from it may reach
  std::vector<double> flat;      // its nodes back to back
  std::vector<Box> boxes;        // [phase]
};

class ModalShortcutter {
 public:
  ModalShortcutter(CollisionChecker& checker, ModalTpg& tpg, const TpgShortcutOptions& options)
      : checker_(checker),
        tpg_(tpg),
        options_(options),
        bulge_(tpg::phase_bulge(tpg.graph.dt, options.max_velocity)),
        step_length_(options.max_velocity * tpg.graph.dt) {}

  TpgShortcutStats run(const std::atomic<bool>* stop);

 private:
  void refresh(int r);
  void attempt(std::mt19937_64& rng);
  bool robots_clear(const TpgReach& reach, int i, int ni, int end, const std::vector<double>& line,
                    const Box& line_box, int held, const Pose& grasp);
  bool parts_clear(const TpgReach& reach, int i, int ni, int nj, int steps,
                   const std::vector<Box>& line_boxes, int held, const Pose& grasp);
  void accept(std::vector<TpgEdge> edges, std::vector<TpgSkill> skills, int i, int ni, int nj,
              std::vector<std::vector<double>> line_nodes);
  // The checker's scene: robot r holding `part` (-1: nothing), and exactly these intervals'
  // parts standing.
  void set_held(int r, int part, const Pose& grasp);
  void set_standing(const std::vector<int>& intervals);

  CollisionChecker& checker_;
  ModalTpg& tpg_;
  const TpgShortcutOptions options_;
  const double bulge_, step_length_;
  TpgShortcutStats stats_;
  double makespan_ = 0;
  std::vector<RobotCache> cache_;
  // The graph's shape (node counts, edges) without configurations: what the candidates' order
  // checks need, copied per attempt.
  Tpg skeleton_;
  std::vector<TpgObjectInterval> intervals_;
  std::vector<char> standing_;  // per interval: its part is in the scene
  std::vector<int> attached_;   // per robot
  std::vector<Pose> attached_grasp_;
};

void ModalShortcutter::refresh(int r) {
  RobotCache& c = cache_[r];
  const auto& nodes = tpg_.graph.nodes[r];
  const int n = static_cast<int>(nodes.size());
  c.modes = tpg::phase_modes(tpg_, r);
  std::vector<char> free_phase(n, 1), change_node(n, 0);
  free_phase[n - 1] = 0;
  for (const auto& t : tpg_.touches)
    if (t.robot == r)
      for (int p = t.first; p < t.last; ++p) free_phase[p] = 0;
  for (const auto& k : tpg_.skills)
    if (k.robot == r)
      for (int p = k.first; p < k.last; ++p) free_phase[p] = 0;
  for (const auto& l : tpg_.lines)
    if (l.robot == r)
      for (int p = l.first; p < l.last; ++p) free_phase[p] = 0;
  for (const auto& m : tpg_.changes)
    if (m.robot == r) change_node[m.node] = 1;
  c.stretch_end.assign(n, n - 1);
  for (int p = n - 2; p >= 0; --p) {
    if (!free_phase[p])
      c.stretch_end[p] = p;
    else if (free_phase[p + 1] && !change_node[p + 1])
      c.stretch_end[p] = c.stretch_end[p + 1];  // node p + 1 may be an inner node
    else
      c.stretch_end[p] = p + 1;
  }
  c.flat.clear();
  for (const auto& q : nodes) c.flat.insert(c.flat.end(), q.begin(), q.end());
  c.boxes = tpg::phase_boxes(checker_.scene().robots()[r], tpg_.gripper_link, tpg_.objects, nodes,
                             c.modes.held, c.modes.grasp, bulge_);
}

void ModalShortcutter::set_held(int r, int part, const Pose& grasp) {
  if (attached_[r] == part && (part < 0 || attached_grasp_[r].matrix() == grasp.matrix())) return;
  Scene& scene = checker_.scene();
  if (attached_[r] >= 0) scene.detach(tpg_.objects[attached_[r]].name);
  attached_[r] = -1;
  for (std::size_t o = 0; o < attached_.size(); ++o)
    if (part >= 0 && attached_[o] == part) {  // left on the arm that hands it over
      scene.detach(tpg_.objects[part].name);
      attached_[o] = -1;
    }
  if (part >= 0)
    scene.attach({tpg_.objects[part].name, r, tpg_.gripper_link, tpg_.objects[part].shape, grasp,
                  tpg_.gripper_links});
  attached_[r] = part;
  attached_grasp_[r] = grasp;
}

void ModalShortcutter::set_standing(const std::vector<int>& intervals) {
  Scene& scene = checker_.scene();
  std::vector<char> want(intervals_.size(), 0);
  for (int k : intervals) want[k] = 1;
  for (std::size_t k = 0; k < intervals_.size(); ++k) {
    if (want[k] == standing_[k]) continue;
    const TpgObject& o = tpg_.objects[intervals_[k].object];
    const std::string name = o.name + "@" + std::to_string(k);  // one part may stand twice
    if (want[k])
      scene.add_obstacle({name, o.shape, intervals_[k].pose});
    else
      scene.remove_obstacle(name);
    standing_[k] = want[k];
  }
}

// The line against the scene and every part standing where the graph lets it co-occur with
// the line's phases ni .. ni + steps - 1 (in the spliced graph `reach` describes).
bool ModalShortcutter::parts_clear(const TpgReach& reach, int i, int ni, int nj, int steps,
                                   const std::vector<Box>& line_boxes, int held,
                                   const Pose& grasp) {
  const int end = ni + steps;
  std::vector<int> near;
  for (std::size_t k = 0; k < intervals_.size(); ++k) {
    const TpgObjectInterval& iv = intervals_[k];
    const auto at = [&](int robot, int node) {
      return robot == i ? tpg::spliced_node(node, ni, nj, steps) : node;
    };
    if (iv.start_node >= 0 &&
        reach.reaches(i, end, iv.start_robot, at(iv.start_robot, iv.start_node)))
      continue;  // the line is over before the part arrives
    if (iv.end_node >= 0 && reach.reaches(iv.end_robot, at(iv.end_robot, iv.end_node), i, ni))
      continue;  // the part is gone before the line starts
    Box part;
    part.add(iv.pose.translation(), tpg::part_radius(tpg_.objects[iv.object].shape));
    for (const Box& b : line_boxes)
      if (b.meets(part)) {
        near.push_back(static_cast<int>(k));
        break;
      }
  }
  set_standing(near);
  set_held(i, held, grasp);
  ++stats_.checks;
  const auto& nodes = tpg_.graph.nodes[i];
  return checker_.robot_motion_valid(i, nodes[ni].data(), nodes[nj].data());
}

// The line against every phase of the other robots that the spliced graph does not order
// before or after it, runs of phases in one mode at a time.
bool ModalShortcutter::robots_clear(const TpgReach& reach, int i, int ni, int end,
                                    const std::vector<double>& line, const Box& line_box, int held,
                                    const Pose& grasp) {
  for (int k = 0; k < tpg_.graph.robot_count(); ++k) {
    if (k == i) continue;
    const RobotCache& c = cache_[k];
    const int nk = tpg_.graph.node_count(k), dk = static_cast<int>(tpg_.graph.nodes[k][0].size());
    // lo: the last node of k that must be reached before the line starts, found by halving
    // (whether (k, x) reaches (i, ni) only turns from true to false as x grows).
    int lo = 0, up = nk - 1;
    while (lo < up) {
      const int mid = (lo + up + 1) / 2;
      if (reach.reaches(k, mid, i, ni))
        lo = mid;
      else
        up = mid - 1;
    }
    const int hi = reach.first(i, end, k);
    if (lo >= hi) continue;
    const int last = std::min(hi, nk - 1);
    for (int a = lo; a < last || a == lo;) {
      int b = a + 1;
      while (b < last && c.modes.held[b] == c.modes.held[a]) ++b;
      b = std::min(b, last);
      Box kb;
      for (int p = a; p < std::max(b, a + 1); ++p)
        kb.add(c.boxes[std::min<std::size_t>(p, c.boxes.size() - 1)]);
      if (kb.meets(line_box)) {
        set_held(i, held, grasp);
        set_held(k, c.modes.held[a], c.modes.grasp[a]);
        ++stats_.checks;
        if (checker_.stretches_collide(i, line.data(), line.size() / tpg_.graph.nodes[i][0].size(),
                                       k, c.flat.data() + static_cast<std::size_t>(a) * dk,
                                       static_cast<std::size_t>(b - a + 1)))
          return false;
      }
      if (b == a) break;  // a single node (lo == last)
      a = b;
    }
  }
  return true;
}

void ModalShortcutter::attempt(std::mt19937_64& rng) {
  std::vector<int> movable;
  for (int r = 0; r < tpg_.graph.robot_count(); ++r)
    if (tpg_.graph.node_count(r) >= 3) movable.push_back(r);
  if (movable.empty()) return;
  const int i = movable[std::uniform_int_distribution<std::size_t>(0, movable.size() - 1)(rng)];
  const RobotCache& c = cache_[i];
  const int ni = std::uniform_int_distribution<int>(0, tpg_.graph.node_count(i) - 1)(rng);
  const int reach_end = c.stretch_end[ni];
  if (reach_end - ni < 2) return;
  const int nj = std::uniform_int_distribution<int>(ni + 2, reach_end)(rng);
  const auto& qa = tpg_.graph.nodes[i][ni];
  const auto& qb = tpg_.graph.nodes[i][nj];
  const int steps =
      std::max(1, static_cast<int>(std::ceil(tpg::l1_distance(qa, qb) / step_length_ - 1e-9)));
  if (steps >= nj - ni) return;

  const int end = ni + steps;
  const int held = c.modes.held[ni];
  const Pose grasp = c.modes.grasp[ni];
  // The line's nodes, as tpg::splice lays them.
  std::vector<double> line;
  std::vector<std::vector<double>> line_nodes;
  for (int s = 0; s <= steps; ++s) {
    std::vector<double> q = s == steps ? qb : qa;
    if (s > 0 && s < steps)
      for (std::size_t j = 0; j < q.size(); ++j)
        q[j] = qa[j] + static_cast<double>(s) / steps * (qb[j] - qa[j]);
    line.insert(line.end(), q.begin(), q.end());
    line_nodes.push_back(std::move(q));
  }
  const std::vector<Box> line_boxes = tpg::phase_boxes(
      checker_.scene().robots()[i], tpg_.gripper_link, tpg_.objects, line_nodes,
      std::vector<int>(steps + 1, held), std::vector<Pose>(steps + 1, grasp), bulge_);
  Box line_box;
  for (const Box& b : line_boxes) line_box.add(b);

  // First with the others waiting for the line's end; when that closes a cycle or makes the
  // schedule longer, with them waiting only for its start (then more of their phases co-occur
  // with the line, a superset of the first try's: a line that meets one there would meet it
  // again, so a collision ends the attempt).
  for (tpg::InnerEdges policy : {tpg::InnerEdges::kToEnd, tpg::InnerEdges::kOutToStart}) {
    Tpg graph = tpg::splice(skeleton_, i, ni, nj, steps, policy);
    // Skills run as one unit: edges off their middles, as the construction leaves them.
    std::vector<TpgSkill> skills = tpg_.skills;
    for (auto& k : skills)
      if (k.robot == i) {
        k.first = tpg::spliced_node(k.first, ni, nj, steps);
        k.last = tpg::spliced_node(k.last, ni, nj, steps);
      }
    for (auto& e : graph.edges)
      for (const auto& k : skills) {
        if (e.to_robot == k.robot && e.to_node > k.first && e.to_node <= k.last)
          e.to_node = k.first;
        if (e.from_robot == k.robot && e.from_node >= k.first && e.from_node < k.last)
          e.from_node = k.last;
      }
    const double m = tpg_makespan_if_acyclic(graph);
    if (m < 0 || m > makespan_ + 1e-9) continue;
    const TpgReach reach(graph);
    if (!parts_clear(reach, i, ni, nj, steps, line_boxes, held, grasp)) return;
    if (!robots_clear(reach, i, ni, end, line, line_box, held, grasp)) return;
    makespan_ = m;
    accept(std::move(graph.edges), std::move(skills), i, ni, nj, std::move(line_nodes));
    return;
  }
}

void ModalShortcutter::accept(std::vector<TpgEdge> edges, std::vector<TpgSkill> skills, int i,
                              int ni, int nj, std::vector<std::vector<double>> line_nodes) {
  const int steps = static_cast<int>(line_nodes.size()) - 1;
  const auto at = [&](int& node) {
    if (node >= 0) node = tpg::spliced_node(node, ni, nj, steps);
  };
  auto& nodes = tpg_.graph.nodes[i];
  nodes.erase(nodes.begin() + ni, nodes.begin() + nj + 1);
  nodes.insert(nodes.begin() + ni, std::make_move_iterator(line_nodes.begin()),
               std::make_move_iterator(line_nodes.end()));
  tpg_.graph.edges = std::move(edges);
  reduce_transitively(tpg_.graph);
  skeleton_.nodes[i].resize(nodes.size());
  skeleton_.edges = tpg_.graph.edges;
  tpg_.skills = std::move(skills);
  for (auto& m : tpg_.changes)
    if (m.robot == i) at(m.node);
  for (auto& t : tpg_.touches)
    if (t.robot == i) at(t.first), at(t.last);
  for (auto& l : tpg_.lines)
    if (l.robot == i) at(l.first), at(l.last);
  for (auto& s : tpg_.steps)
    if (s.robot == i) {
      for (int* node :
           {&s.gate, &s.approach_first, &s.attach, &s.detach, &s.descent_first, &s.last})
        at(*node);
    }
  for (auto& iv : intervals_) {
    if (iv.start_robot == i) at(iv.start_node);
    if (iv.end_robot == i) at(iv.end_node);
  }
  tpg_.step_of = steps_of_nodes(tpg_);  // a line may join two steps
  refresh(i);
  ++stats_.accepted;
}

TpgShortcutStats ModalShortcutter::run(const std::atomic<bool>* stop) {
  const auto started = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  };
  const Scene original = checker_.scene();
  const int robots = tpg_.graph.robot_count();
  makespan_ = tpg_makespan(tpg_.graph);
  stats_.makespan_before = makespan_;
  cache_.resize(robots);
  skeleton_.dt = tpg_.graph.dt;
  skeleton_.edges = tpg_.graph.edges;
  for (int r = 0; r < robots; ++r) skeleton_.nodes.emplace_back(tpg_.graph.nodes[r].size());
  for (int r = 0; r < robots; ++r) refresh(r);
  intervals_ = object_intervals(tpg_);
  standing_.assign(intervals_.size(), 0);
  attached_.assign(robots, -1);
  attached_grasp_.assign(robots, Pose::Identity());
  Scene& scene = checker_.scene();
  while (!scene.attachments().empty()) scene.detach(scene.attachments().back().name);
  try {
    std::mt19937_64 rng(options_.seed);
    while (!(stop && *stop) && elapsed() < options_.time_budget &&
           (options_.max_attempts == 0 || stats_.attempts < options_.max_attempts) &&
           step_length_ > 0) {
      ++stats_.attempts;
      attempt(rng);
    }
  } catch (...) {
    checker_.scene() = original;
    throw;
  }
  checker_.scene() = original;
  stats_.makespan_after = makespan_;
  stats_.seconds = elapsed();
  return stats_;
}

}  // namespace

TpgShortcutStats shortcut_modal_tpg(CollisionChecker& checker, ModalTpg& tpg,
                                    const TpgShortcutOptions& options,
                                    const std::atomic<bool>* stop) {
  ModalShortcutter shortcutter(checker, tpg, options);
  return shortcutter.run(stop);
}

}  // namespace armada
