// The TPG executor: reached nodes from measured states, runs of free nodes to idle arms.
#include "armada/execution/executor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "armada/common/error.hpp"

namespace armada {
namespace {

double squared_distance(const double* a, const double* b, int dof) {
  double s = 0;
  for (int j = 0; j < dof; ++j) s += (a[j] - b[j]) * (a[j] - b[j]);
  return s;
}


}  // namespace

const char* execution_status_name(ExecutionStatus s) {
  switch (s) {
    case ExecutionStatus::kRunning: return "running";
    case ExecutionStatus::kSucceeded: return "success";
    case ExecutionStatus::kControlFailed: return "control_failed";
    case ExecutionStatus::kCancelled: return "cancelled";
    case ExecutionStatus::kDeadlocked: return "deadlocked";
    case ExecutionStatus::kCollision: return "collision";
    case ExecutionStatus::kTimedOut: return "timed_out";
  }
  return "unknown";
}

TpgExecutor::TpgExecutor(Tpg graph, std::vector<JointLimits> limits, ExecutorOptions options)
    : graph_(std::move(graph)), limits_(std::move(limits)), options_(std::move(options)) {
  std::vector<int> dofs;
  for (const JointLimits& l : limits_) dofs.push_back(l.dof());
  if (static_cast<int>(dofs.size()) != graph_.robot_count())
    throw Error("execute", "graph", "has " + std::to_string(graph_.robot_count()) +
                                        " robots, the scene " + std::to_string(dofs.size()));
  validate_tpg(graph_, dofs, "execute");
  const double thr = options_.reach_threshold;
  if (!(thr > 0) || !(thr <= kMaxReachThreshold))
    throw Error("execute", "reach_threshold", "must lie in (0, 0.001]");
  if (!(options_.sample_period > 0) || !(options_.sample_period <= 10))
    throw Error("execute", "sample_period", "must lie in (0, 10] s");
  const double settle = options_.settle_threshold;
  if (!(settle > 0) || !(settle <= thr))
    throw Error("execute", "settle_threshold", "must lie in (0, reach_threshold]");
  if (options_.stops.size() > static_cast<std::size_t>(graph_.robot_count()))
    throw Error("execute", "stops", "more lists than robots");
  stop_.resize(graph_.robot_count());
  for (int r = 0; r < graph_.robot_count(); ++r) {
    stop_[r].assign(graph_.node_count(r), 0);
    if (static_cast<std::size_t>(r) >= options_.stops.size()) continue;
    for (int node : options_.stops[r]) {
      if (node < 0 || node >= graph_.node_count(r))
        throw Error("execute", "stops", "node " + std::to_string(node) + " of robot " +
                                            std::to_string(r) + " does not exist");
      stop_[r][node] = 1;
    }
  }
  skill_at_.resize(graph_.robot_count());
  for (int r = 0; r < graph_.robot_count(); ++r) skill_at_[r].assign(graph_.node_count(r), -1);
  for (std::size_t s = 0; s < options_.skills.size(); ++s) {
    const ExecutorOptions::Skill& k = options_.skills[s];
    if (k.robot < 0 || k.robot >= graph_.robot_count() || k.first < 0 || k.last <= k.first ||
        k.last >= graph_.node_count(k.robot))
      throw Error("execute", "skills", "skill '" + k.name.substr(0, 60) + "' is not a stretch "
                                       "of its robot's nodes");
    for (const TpgEdge& e : graph_.edges)
      if ((e.to_robot == k.robot && e.to_node > k.first && e.to_node <= k.last) ||
          (e.from_robot == k.robot && e.from_node >= k.first && e.from_node < k.last))
        throw Error("execute", "skills", "an edge enters or leaves skill '" +
                                             k.name.substr(0, 60) + "' in the middle");
    stop_[k.robot][k.first] = 1;  // a skill starts from rest
    skill_at_[k.robot][k.first] = static_cast<int>(s);
  }
  sources_.resize(graph_.robot_count());
  for (int r = 0; r < graph_.robot_count(); ++r) sources_[r].resize(graph_.node_count(r));
  for (const TpgEdge& e : graph_.edges) sources_[e.to_robot][e.to_node].push_back(e);
  progress_.resize(graph_.robot_count());
  place_.resize(graph_.robot_count());
  for (int r = 0; r < graph_.robot_count(); ++r) {
    progress_[r].reached_at.assign(graph_.node_count(r), -1.0);
    progress_[r].reached_at[0] = 0;
  }
  planned_makespan_ = tpg_makespan(graph_);
  options_.robot_names.resize(graph_.robot_count());
  for (int r = 0; r < graph_.robot_count(); ++r)
    if (options_.robot_names[r].empty()) options_.robot_names[r] = "robot " + std::to_string(r);
}

double TpgExecutor::finish_time() const {
  double last = 0;
  for (const RobotProgress& p : progress_) {
    if (p.finish_time < 0) return -1;
    last = std::max(last, p.finish_time);
  }
  return last;
}

bool TpgExecutor::node_free(int robot, int node, TpgEdge* blocker) const {
  for (const TpgEdge& e : sources_[robot][node])
    if (progress_[e.from_robot].reached < e.from_node) {
      if (blocker) *blocker = e;
      return false;
    }
  return true;
}

void TpgExecutor::advance(int robot, const std::vector<double>& q, double now) {
  RobotProgress& p = progress_[robot];
  const int before = p.reached;
  const auto& nodes = graph_.nodes[robot];
  const int dof = limits_[robot].dof();
  const double thr2 = options_.reach_threshold * options_.reach_threshold;
  if (p.reached < p.target) {
    // The arm's place on its run: the earliest point at or after its last place that lies
    // within the threshold of the arm. The earliest, so that a path turning back on itself
    // (out to a node and back the same way), or passing near itself, is never read as further
    // along than the arm is: a node counts as passed only once no earlier stretch fits.
    Place& at = place_[robot];
    if (at.segment < p.reached) at = {p.reached, 0.0};
    Place best = at;
    double best_d = std::numeric_limits<double>::infinity();
    for (int s = at.segment; s < p.target && best_d > options_.reach_threshold; ++s) {
      const double* a = nodes[s].data();
      const double* b = nodes[s + 1].data();
      double along = 0, length = 0;
      for (int j = 0; j < dof; ++j) {
        along += (q[j] - a[j]) * (b[j] - a[j]);
        length += (b[j] - a[j]) * (b[j] - a[j]);
      }
      double f = length > 0 ? std::clamp(along / length, 0.0, 1.0) : 1.0;
      if (s == at.segment) f = std::max(f, at.fraction);
      double d = 0;
      for (int j = 0; j < dof; ++j) d += std::pow(q[j] - (a[j] + f * (b[j] - a[j])), 2);
      d = std::sqrt(d);
      if (d <= options_.reach_threshold) best = {s, f}, best_d = d;
    }
    if (best_d <= options_.reach_threshold) {
      at = best;
      p.reached = std::max(p.reached, at.segment);
      if (at.fraction >= 1) p.reached = std::max(p.reached, at.segment + 1);
    }
    // Nodes ahead at the arm's position: the end of the segment it is on, and a still stretch
    // of the plan (a node repeated).
    for (int k = p.reached + 1;
         k <= p.target && k <= at.segment + 1 && squared_distance(q.data(), nodes[k].data(), dof) <= thr2;
         ++k)
      p.reached = k;
    for (int k = p.reached + 1;
         k <= p.target && squared_distance(nodes[k].data(), nodes[p.reached].data(), dof) == 0 &&
         squared_distance(q.data(), nodes[k].data(), dof) <= thr2;
         ++k)
      p.reached = k;
    // A stop (runs end at one) counts only once the arm stands there.
    const double settle2 = options_.settle_threshold * options_.settle_threshold;
    if (p.reached > before && stop_[robot][p.reached] &&
        squared_distance(q.data(), nodes[p.reached].data(), dof) > settle2)
      p.reached -= 1;
    if (at.segment < p.reached) at = {p.reached, 0.0};
  }
  for (int k = p.reached; k > 0 && p.reached_at[k] < 0; --k) p.reached_at[k] = now;
  if (p.reached == graph_.node_count(robot) - 1 && p.finish_time < 0) p.finish_time = now;
}

void TpgExecutor::abort(const std::vector<ArmController*>& arms, ExecutionStatus why,
                        const std::string& message) {
  if (status_ != ExecutionStatus::kRunning) return;
  for (ArmController* arm : arms) arm->stop();
  status_ = why;
  message_ = message;
}

ExecutionStatus TpgExecutor::step(double now, double elapsed,
                                  const std::vector<ArmController*>& arms) {
  if (status_ != ExecutionStatus::kRunning) return status_;
  if (static_cast<int>(arms.size()) != graph_.robot_count())
    throw Error("execute", "controllers", "one per robot of the graph");
  for (int r = 0; r < graph_.robot_count(); ++r)
    if (arms[r]->state() == ControllerState::kFailed) {
      abort(arms, ExecutionStatus::kControlFailed,
            options_.robot_names[r] + "'s controller failed: " + arms[r]->error());
      return status_;
    }
  for (int r = 0; r < graph_.robot_count(); ++r) {
    const std::vector<double> q = arms[r]->measured();
    if (static_cast<int>(q.size()) != limits_[r].dof()) {
      abort(arms, ExecutionStatus::kControlFailed,
            options_.robot_names[r] + "'s controller reports " + std::to_string(q.size()) +
                " joints, the graph has " + std::to_string(limits_[r].dof()));
      return status_;
    }
    advance(r, q, now);
  }
  if (finish_time() >= 0) {
    status_ = ExecutionStatus::kSucceeded;
    return status_;
  }
  bool moving = false;
  std::string held;
  for (int r = 0; r < graph_.robot_count(); ++r) {
    RobotProgress& p = progress_[r];
    const int last = graph_.node_count(r) - 1;
    if (p.reached < p.target) {
      moving = true;
      continue;
    }
    if (p.reached == last) continue;
    int end = p.reached;
    TpgEdge blocker;
    const int at_skill = skill_at_[r][p.reached];
    const ExecutorOptions::Skill* skill = at_skill >= 0 ? &options_.skills[at_skill] : nullptr;
    while (end < last && node_free(r, end + 1, &blocker) && !(end > p.reached && stop_[r][end]) &&
           !(skill && end == skill->last))
      ++end;
    if (end == p.reached) {
      p.waiting = true;
      p.blocker = blocker;
      p.wait_time += elapsed;
      held += (held.empty() ? "" : "; ") + options_.robot_names[r] + " waits for " +
              options_.robot_names[blocker.from_robot] + "'s node " +
              std::to_string(blocker.from_node);
      continue;
    }
    p.waiting = false;
    std::vector<double> points;
    for (int c = p.reached; c <= end; ++c)
      points.insert(points.end(), graph_.nodes[r][c].begin(), graph_.nodes[r][c].end());
    TimedSegment segment = time_polyline(points.data(), end - p.reached + 1, limits_[r],
                                         graph_.dt, options_.sample_period);
    if (skill && end == skill->last) segment.skill = skill->name;
    std::string error;
    if (!arms[r]->send(segment, error)) {
      abort(arms, ExecutionStatus::kControlFailed,
            options_.robot_names[r] + "'s controller refused the motion to node " +
                std::to_string(end) + ": " + error);
      return status_;
    }
    p.target = end;
    moving = true;
  }
  if (!moving) {
    abort(arms, ExecutionStatus::kDeadlocked, "no robot can move: " + held);
  }
  return status_;
}

}  // namespace armada
