#include "armada/planning/cbs.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <deque>
#include <memory>
#include <queue>
#include <tuple>
#include <unordered_set>
#include <utility>
#include <vector>

#include "cbs_roadmap_ends.hpp"

namespace armada {
namespace {

using Clock = std::chrono::steady_clock;

// A constraint on one robot. Vertex constraints hold at `time`; edge constraints on the action
// (move or wait) from `time` to `time + 1`.
struct Constraint {
  int time = 0;
  bool edge = false;
  bool avoid = false;      // true: stay clear of robot `other` at its from/to; false: forbidden
  int from = -1, to = -1;  // forbidden: own vertices; avoid: `other`'s vertices
  int other = -1;
  int samples = 1;  // avoid edge: interpolation samples of the composite timestep it came from
};

struct Conflict {
  int time = 0;  // vertex: at time; edge: from time to time + 1
  bool edge = false;
  int a = -1, b = -1;  // robots, a < b; a == b for a solo conflict
  int samples = 1;
  // Solo: robot b's edge hits itself or the scene at this timestep's samples, which need not be
  // the states its roadmap edge was checked at (the timestep is stretched to its slowest robot).
  bool solo = false;
};

struct CtNode {
  std::vector<std::vector<int>> paths;               // vertex per timestep, per robot
  std::vector<std::vector<Constraint>> constraints;  // per robot
  int makespan = 0;
  int conflicts = 0;
  Conflict first;
};

enum class Low { kFound, kNoPath, kTimedOut };

class Search {
 public:
  Search(CollisionChecker& checker, const PlanRequest& request, std::vector<Roadmap>& roadmaps,
         std::vector<int> starts, std::vector<int> goals, PlanStats& stats,
         Clock::time_point deadline, double low_level_time, const std::atomic<bool>* stop)
      : checker_(checker),
        request_(request),
        roadmaps_(roadmaps),
        starts_(std::move(starts)),
        goals_(std::move(goals)),
        stats_(stats),
        deadline_(deadline),
        low_level_time_(low_level_time),
        stop_(stop),
        robots_(checker.scene().robot_count()) {
    for (const auto& r : checker.scene().robots()) {
      offset_.push_back(r.offset);
      dof_.push_back(r.model->dof());
    }
    for (int a = 0; a < robots_; ++a)
      for (int b = a + 1; b < robots_; ++b) all_pairs_.push_back({a, b});
  }

  // Hop distance to each robot's goal (-1 where the goal cannot be reached).
  void compute_heuristics() {
    heuristic_.assign(robots_, {});
    for (int r = 0; r < robots_; ++r) heuristic_[r] = bfs(roadmaps_[r], goals_[r]);
  }

  bool out_of_time() const { return Clock::now() > deadline_ || (stop_ && stop_->load()); }

  // Space-time A* for robot r under its constraints.
  Low low_level(int r, const std::vector<Constraint>& cons, std::vector<int>& path) {
    const Roadmap& map = roadmaps_[r];
    const auto& h = heuristic_[r];
    const auto limit =
        std::min(deadline_, Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                               std::chrono::duration<double>(low_level_time_)));
    int max_t = -1;
    for (const auto& c : cons) max_t = std::max(max_t, c.time);
    std::vector<std::vector<const Constraint*>> at(static_cast<std::size_t>(max_t + 2));
    for (const auto& c : cons) at[c.time].push_back(&c);
    const std::uint64_t nv = static_cast<std::uint64_t>(map.size());
    const int horizon = max_t + 2 + map.size();

    struct Node {
      int v, t, parent;
    };
    std::vector<Node> nodes;
    using Entry = std::tuple<int, int, int>;  // f, -t, node id
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    std::unordered_set<std::uint64_t> closed;
    auto key = [&](int v, int t) {
      return static_cast<std::uint64_t>(t) * nv + static_cast<std::uint64_t>(v);
    };
    if (!allowed_vertex(r, starts_[r], 0, at)) return Low::kNoPath;
    nodes.push_back({starts_[r], 0, -1});
    open.emplace(h[starts_[r]], 0, 0);
    std::uint64_t count = 0;
    while (!open.empty()) {
      const int id = std::get<2>(open.top());
      open.pop();
      const Node n = nodes[id];
      if (!closed.insert(key(n.v, n.t)).second) continue;
      ++stats_.low_level_expansions;
      if ((++count & 255) == 0 && (Clock::now() > limit || (stop_ && stop_->load())))
        return Low::kTimedOut;
      if (n.v == goals_[r] && n.t > max_t) {
        path.clear();
        for (int i = id; i >= 0; i = nodes[i].parent) path.push_back(nodes[i].v);
        std::reverse(path.begin(), path.end());
        return Low::kFound;
      }
      if (n.t >= horizon) continue;
      auto consider = [&](int w) {
        if (h[w] < 0 || closed.count(key(w, n.t + 1))) return;
        if (!allowed_edge(r, n.v, w, n.t, at) || !allowed_vertex(r, w, n.t + 1, at)) return;
        nodes.push_back({w, n.t + 1, id});
        open.emplace(n.t + 1 + h[w], -(n.t + 1), static_cast<int>(nodes.size()) - 1);
      };
      consider(n.v);  // wait
      for (int w : map.adjacency[n.v]) consider(w);
    }
    return Low::kNoPath;
  }

  // Makespan, conflict count and first conflict of a node's paths.
  void evaluate(CtNode& node) {
    int length = 0;
    for (const auto& p : node.paths) length = std::max(length, static_cast<int>(p.size()));
    node.makespan = length - 1;
    node.conflicts = 0;
    bool found = false;
    std::vector<double> a, b, qs;
    for (int t = 0; t + 1 < length; ++t) {
      composite(node.paths, t, a);
      composite(node.paths, t + 1, b);
      const int n = steps(a, b);
      if (n == 0) continue;
      interpolate(a, b, n, qs);
      for (int r = 0; r < robots_; ++r) {
        if (l1(a.data() + offset_[r], b.data() + offset_[r], dof_[r]) == 0) continue;
        robot_qs_.resize(static_cast<std::size_t>(n) * dof_[r]);
        for (int k = 0; k < n; ++k)
          std::copy_n(qs.data() + static_cast<std::size_t>(k) * a.size() + offset_[r], dof_[r],
                      robot_qs_.data() + static_cast<std::size_t>(k) * dof_[r]);
        ++stats_.state_checks;
        if (checker_.robot_valid_batch(r, robot_qs_.data(), static_cast<std::size_t>(n))) continue;
        ++node.conflicts;
        if (!found) {
          found = true;
          node.first = Conflict{t, true, r, r, n, true};
        }
      }
      ++stats_.state_checks;
      const auto hits =
          checker_.colliding_pairs(qs.data(), static_cast<std::size_t>(n), all_pairs_);
      std::vector<char> pair_hit(all_pairs_.size(), 0);
      for (int k = 0; k < n; ++k)
        for (std::size_t p = 0; p < all_pairs_.size(); ++p) {
          if (!hits[static_cast<std::size_t>(k) * all_pairs_.size() + p]) continue;
          pair_hit[p] = 1;
          if (!found) {
            found = true;
            const bool edge = k + 1 < n;
            node.first =
                Conflict{edge ? t : t + 1, edge, all_pairs_[p].a, all_pairs_[p].b, n, false};
          }
        }
      for (char c : pair_hit) node.conflicts += c;
    }
  }

  // The children's new constraints for node's first conflict, {robot, constraint} each: an
  // avoidance constraint on a and a prohibition on b, or the prohibition alone when solo.
  std::vector<std::pair<int, Constraint>> split(const CtNode& node) const {
    const Conflict& c = node.first;
    const auto& pb = node.paths[c.b];
    Constraint avoid, forbid;
    avoid.time = forbid.time = c.time;
    avoid.edge = forbid.edge = c.edge;
    avoid.avoid = true;
    avoid.other = c.b;
    avoid.samples = c.samples;
    avoid.from = forbid.from = vertex_at(pb, c.time);
    avoid.to = forbid.to = vertex_at(pb, c.edge ? c.time + 1 : c.time);
    if (c.solo) return {{c.b, forbid}};
    return {{c.a, avoid}, {c.b, forbid}};
  }

  std::vector<std::vector<double>> waypoints(const std::vector<std::vector<int>>& paths) const {
    int length = 0;
    for (const auto& p : paths) length = std::max(length, static_cast<int>(p.size()));
    std::vector<std::vector<double>> out(static_cast<std::size_t>(length));
    for (int t = 0; t < length; ++t) composite(paths, t, out[t]);
    return out;
  }

 private:
  static int vertex_at(const std::vector<int>& path, int t) {
    return path[std::min<std::size_t>(static_cast<std::size_t>(t), path.size() - 1)];
  }

  static std::vector<int> bfs(const Roadmap& map, int goal) {
    std::vector<int> dist(static_cast<std::size_t>(map.size()), -1);
    std::deque<int> queue{goal};
    dist[goal] = 0;
    while (!queue.empty()) {
      const int v = queue.front();
      queue.pop_front();
      for (int w : map.adjacency[v])
        if (dist[w] < 0) {
          dist[w] = dist[v] + 1;
          queue.push_back(w);
        }
    }
    return dist;
  }

  void composite(const std::vector<std::vector<int>>& paths, int t, std::vector<double>& q) const {
    q.assign(request_.start.begin(), request_.start.end());
    for (int r = 0; r < robots_; ++r) {
      const double* v = roadmaps_[r].vertex(vertex_at(paths[r], t));
      std::copy(v, v + dof_[r], q.begin() + offset_[r]);
    }
  }

  // Samples of a composite timestep, as time_parametrize counts them.
  int steps(const std::vector<double>& a, const std::vector<double>& b) const {
    double worst = 0;
    for (int r = 0; r < robots_; ++r)
      worst = std::max(worst, l1(a.data() + offset_[r], b.data() + offset_[r], dof_[r]));
    return static_cast<int>(std::ceil(worst / request_.max_velocity / request_.dt - 1e-9));
  }
  static double l1(const double* a, const double* b, int n) {
    double d = 0;
    for (int j = 0; j < n; ++j) d += std::abs(b[j] - a[j]);
    return d;
  }

  // Samples k / n, k = 1..n, of a -> b (b exactly at k = n), as time_parametrize places them.
  static void interpolate(const std::vector<double>& a, const std::vector<double>& b, int n,
                          std::vector<double>& qs) {
    qs.resize(static_cast<std::size_t>(n) * a.size());
    for (int k = 1; k <= n; ++k) {
      const double f = static_cast<double>(k) / n;
      double* q = qs.data() + static_cast<std::size_t>(k - 1) * a.size();
      for (std::size_t j = 0; j < a.size(); ++j) q[j] = k == n ? b[j] : a[j] + f * (b[j] - a[j]);
    }
  }

  // Does robot r moving ra -> rb collide with robot o moving oa -> ob, sampled at k / n?
  bool collides(int r, const double* ra, const double* rb, int o, const double* oa,
                const double* ob, int n) {
    std::vector<double> a(request_.start), b(request_.start), qs;
    std::copy(ra, ra + dof_[r], a.begin() + offset_[r]);
    std::copy(rb, rb + dof_[r], b.begin() + offset_[r]);
    std::copy(oa, oa + dof_[o], a.begin() + offset_[o]);
    std::copy(ob, ob + dof_[o], b.begin() + offset_[o]);
    interpolate(a, b, n, qs);
    ++stats_.state_checks;
    const auto hits = checker_.colliding_pairs(qs.data(), static_cast<std::size_t>(n),
                                               {RobotPair{std::min(r, o), std::max(r, o)}});
    return std::any_of(hits.begin(), hits.end(), [](char c) { return c != 0; });
  }

  bool allowed_vertex(int r, int w, int t, const std::vector<std::vector<const Constraint*>>& at) {
    if (t >= static_cast<int>(at.size())) return true;
    const double* qw = roadmaps_[r].vertex(w);
    for (const Constraint* c : at[t]) {
      if (c->edge) continue;
      if (!c->avoid) {
        if (c->to == w) return false;
        continue;
      }
      const double* qo = roadmaps_[c->other].vertex(c->to);
      if (collides(r, qw, qw, c->other, qo, qo, 1)) return false;
    }
    return true;
  }

  bool allowed_edge(int r, int v, int w, int t,
                    const std::vector<std::vector<const Constraint*>>& at) {
    if (t >= static_cast<int>(at.size())) return true;
    const double* qv = roadmaps_[r].vertex(v);
    const double* qw = roadmaps_[r].vertex(w);
    for (const Constraint* c : at[t]) {
      if (!c->edge) continue;
      if (!c->avoid) {
        if (c->from == v && c->to == w) return false;
        continue;
      }
      const Roadmap& om = roadmaps_[c->other];
      const double* oa = om.vertex(c->from);
      const double* ob = om.vertex(c->to);
      // The samples of the pair's own timestep, and those of the composite one it came from.
      const double worst = std::max(l1(qv, qw, dof_[r]), l1(oa, ob, dof_[c->other]));
      const int own = std::max(
          1, static_cast<int>(std::ceil(worst / request_.max_velocity / request_.dt - 1e-9)));
      if (collides(r, qv, qw, c->other, oa, ob, own)) return false;
      if (c->samples != own && collides(r, qv, qw, c->other, oa, ob, c->samples)) return false;
    }
    return true;
  }

  CollisionChecker& checker_;
  const PlanRequest& request_;
  std::vector<Roadmap>& roadmaps_;
  std::vector<int> starts_, goals_;
  PlanStats& stats_;
  Clock::time_point deadline_;
  double low_level_time_;
  const std::atomic<bool>* stop_;
  int robots_;
  std::vector<int> offset_, dof_;
  std::vector<RobotPair> all_pairs_;
  std::vector<std::vector<int>> heuristic_;
  std::vector<double> robot_qs_;
};

// Where a trajectory fails: the first invalid sample and its contact, for the error message.
std::string describe_failure(CollisionChecker& checker, const Trajectory& trajectory) {
  for (std::size_t k = 0; k < trajectory.points.size(); ++k) {
    const bool bad =
        !checker.valid(trajectory.points[k]) ||
        (k > 0 && !checker.motion_valid(trajectory.points[k - 1], trajectory.points[k]));
    if (!bad) continue;
    std::string out =
        " (at sample " + std::to_string(k) + " of " + std::to_string(trajectory.points.size());
    for (const auto& c : checker.contacts(trajectory.points[k].data(), false))
      out += std::string(": ") + contact_kind_name(c.kind) + " " + c.first + " / " + c.second;
    return out + ")";
  }
  return "";
}

}  // namespace

PlanResult Cbs::plan(CollisionChecker& checker, const PlanRequest& request,
                     const std::atomic<bool>* stop) {
  const auto started = Clock::now();
  PlanResult result;
  auto seconds = [](Clock::duration d) { return std::chrono::duration<double>(d).count(); };
  auto finish = [&](PlanStatus status, std::string message) {
    result.status = status;
    result.message = std::move(message);
    result.planning_time = seconds(Clock::now() - started) - result.stats.roadmap_time;
    return result;
  };
  result.status = validate_request(checker, request, result.message);
  if (result.status != PlanStatus::kSuccess) return finish(result.status, result.message);

  const Scene& scene = checker.scene();
  const int robots = scene.robot_count();
  // Roadmaps (not planning time): the in-memory copy, else the disk cache, else a build.
  const auto roadmap_started = Clock::now();
  std::vector<Roadmap> maps;
  for (int r = 0; r < robots; ++r) {
    const std::string key = roadmap_cache_key(checker, r, options_.roadmap);
    auto it = roadmaps_.find(key);
    if (it == roadmaps_.end())
      it = roadmaps_.emplace(key, load_or_build(checker, r, options_.roadmap, options_.cache_dir))
               .first;
    maps.push_back(it->second);  // a copy: start and goal must not pollute the cached one
  }
  result.stats.roadmap_time = seconds(Clock::now() - roadmap_started);
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(request.time_budget));

  auto out_of_time = [&] { return Clock::now() > deadline || (stop && stop->load()); };

  std::vector<int> starts(robots), goals(robots);
  std::string joined_by_rrt;
  for (int r = 0; r < robots; ++r) {
    const int off = scene.robots()[r].offset;
    // A stream per arm, fixed by the request seed.
    const std::uint64_t seed =
        request.seed + 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(r + 1);
    cbs::RoadmapEnds ends;
    if (!cbs::join_roadmap_ends(maps[r], checker, request.start.data() + off,
                                request.goal.data() + off, options_.fallback, seed, out_of_time,
                                result.stats, ends))
      return finish(PlanStatus::kTimedOut,
                    "robot " + scene.robots()[r].name +
                        ": start and goal are not joined on its roadmap, and single-arm "
                        "RRT-Connect found no path between them within the budget");
    starts[r] = ends.start;
    goals[r] = ends.goal;
    if (ends.by_rrt) joined_by_rrt += (joined_by_rrt.empty() ? "" : ", ") + scene.robots()[r].name;
  }
  Search search(checker, request, maps, starts, goals, result.stats, deadline,
                options_.low_level_time, stop);
  search.compute_heuristics();

  // The constraint tree.
  std::vector<std::unique_ptr<CtNode>> nodes;
  using Entry = std::tuple<int, int, std::size_t>;  // makespan, conflicts, node id
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  auto timed_out = [&] {
    return finish(PlanStatus::kTimedOut,
                  "no conflict-free plan within " + std::to_string(request.time_budget) +
                      " s after " + std::to_string(result.stats.ct_expansions) + " CT expansions");
  };
  {
    auto root = std::make_unique<CtNode>();
    root->paths.resize(robots);
    root->constraints.resize(robots);
    for (int r = 0; r < robots; ++r) {
      const Low low = search.low_level(r, {}, root->paths[r]);
      if (low == Low::kTimedOut) return timed_out();
      if (low == Low::kNoPath)
        return finish(PlanStatus::kFailed, "robot " + scene.robots()[r].name + ": no roadmap path");
    }
    search.evaluate(*root);
    open.emplace(root->makespan, root->conflicts, 0);
    nodes.push_back(std::move(root));
  }
  while (!open.empty()) {
    if (search.out_of_time()) return timed_out();
    const std::size_t id = std::get<2>(open.top());
    open.pop();
    ++result.stats.ct_expansions;
    const CtNode& node = *nodes[id];
    if (node.conflicts == 0) {
      result.path = search.waypoints(node.paths);
      result.trajectory = time_parametrize(result.path, request.dt, request.max_velocity, scene);
      if (!trajectory_valid(checker, result.trajectory))
        return finish(PlanStatus::kFailed,
                      "internal error: the trajectory failed dense re-validation" +
                          describe_failure(checker, result.trajectory));
      result.stats.tree_nodes = nodes.size();
      return finish(PlanStatus::kSuccess,
                    "path of " + std::to_string(result.path.size()) + " timesteps after " +
                        std::to_string(result.stats.ct_expansions) + " CT expansions" +
                        (joined_by_rrt.empty()
                             ? ""
                             : " (RRT-Connect joined start and goal of " + joined_by_rrt + ")"));
    }
    const auto children = search.split(node);
    for (const auto& [robot, constraint] : children) {
      auto child = std::make_unique<CtNode>();
      child->paths = node.paths;
      child->constraints = node.constraints;
      child->constraints[robot].push_back(constraint);
      const Low low = search.low_level(robot, child->constraints[robot], child->paths[robot]);
      if (low == Low::kTimedOut) return timed_out();
      if (low == Low::kNoPath) continue;
      search.evaluate(*child);
      open.emplace(child->makespan, child->conflicts, nodes.size());
      nodes.push_back(std::move(child));
    }
    ++result.stats.iterations;
  }
  return finish(PlanStatus::kFailed,
                "the constraint tree ran out of nodes (no plan on these roadmaps)");
}

}  // namespace armada
