// Roadmap cache: the key (everything a robot's self + environment checks depend on) and the
// file format:
//   "ARMADARM" | u32 version | u32 byte-order mark | u64 key size | key |
//   u64 payload size | u64 payload FNV-1a checksum | payload
//   payload: i32 robot, i32 dof, i32 samples, f64 radius, i32 max_neighbors, u64 seed,
//            f64 build time, u64 vertex count, vertex count * dof f64,
//            per vertex: u32 degree, degree * i32 neighbours (ascending)
// Host byte order; the mark rejects a file written with the other one.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "armada/common/error.hpp"
#include "armada/planning/roadmap.hpp"

namespace armada {
namespace {

constexpr char kMagic[8] = {'A', 'R', 'M', 'A', 'D', 'A', 'R', 'M'};
constexpr std::uint32_t kVersion = 1;
constexpr std::uint32_t kByteOrder = 0x01020304;
constexpr std::uint64_t kMaxFile = 1ull << 31;

std::uint64_t fnv1a(const char* data, std::size_t size) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i < size; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

class Writer {
 public:
  template <class T>
  void raw(const T& v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    out.append(b, sizeof(T));
  }
  void u32(std::uint32_t v) { raw(v); }
  void u64(std::uint64_t v) { raw(v); }
  void i32(int v) { raw(static_cast<std::int32_t>(v)); }
  void f64(double v) { raw(v); }
  void str(const std::string& s) {
    u64(s.size());
    out += s;
  }
  void pose(const Pose& p) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) f64(p.matrix()(r, c));
  }
  void vec3(const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) f64(v[i]);
  }
  void shape(const Shape& s) {
    i32(static_cast<int>(s.type));
    vec3(s.size);
    f64(s.radius);
    f64(s.length);
  }
  std::string out;
};

class Reader {
 public:
  Reader(const char* data, std::size_t size) : p_(data), end_(data + size) {}
  template <class T>
  bool raw(T& v) {
    if (static_cast<std::size_t>(end_ - p_) < sizeof(T)) return false;
    std::memcpy(&v, p_, sizeof(T));
    p_ += sizeof(T);
    return true;
  }
  bool bytes(std::size_t n, std::string& s) {
    if (static_cast<std::size_t>(end_ - p_) < n) return false;
    s.assign(p_, n);
    p_ += n;
    return true;
  }
  std::size_t left() const { return static_cast<std::size_t>(end_ - p_); }
  const char* here() const { return p_; }

 private:
  const char* p_;
  const char* end_;
};

std::string sanitized(const std::string& s) {
  std::string out;
  for (char c : s)
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  return out.empty() ? "unnamed" : out;
}

std::string payload_of(const Roadmap& rm) {
  Writer w;
  w.i32(rm.robot);
  w.i32(rm.dof);
  w.i32(rm.options.samples);
  w.f64(rm.options.radius);
  w.i32(rm.options.max_neighbors);
  w.u64(rm.options.seed);
  w.f64(rm.build_time);
  w.u64(rm.adjacency.size());
  for (double v : rm.vertices) w.f64(v);
  for (const auto& adj : rm.adjacency) {
    w.u32(static_cast<std::uint32_t>(adj.size()));
    for (int j : adj) w.i32(j);
  }
  return w.out;
}

bool parse_payload(Reader& r, Roadmap& rm, std::string& error) {
  std::int32_t robot, dof, samples, max_neighbors;
  std::uint64_t count;
  if (!(r.raw(robot) && r.raw(dof) && r.raw(samples) && r.raw(rm.options.radius) &&
        r.raw(max_neighbors) && r.raw(rm.options.seed) && r.raw(rm.build_time) && r.raw(count))) {
    error = "truncated payload header";
    return false;
  }
  if (dof <= 0 || dof > 1024 || count > r.left() / (sizeof(double) * dof)) {
    error = "implausible sizes (dof " + std::to_string(dof) + ", vertices " +
            std::to_string(count) + ")";
    return false;
  }
  rm.robot = robot;
  rm.dof = dof;
  rm.options.samples = samples;
  rm.options.max_neighbors = max_neighbors;
  rm.vertices.resize(count * dof);
  for (double& v : rm.vertices) r.raw(v);
  rm.adjacency.assign(count, {});
  for (std::uint64_t i = 0; i < count; ++i) {
    std::uint32_t degree;
    if (!r.raw(degree) || degree > r.left() / sizeof(std::int32_t) || degree >= count) {
      error = "bad degree of vertex " + std::to_string(i);
      return false;
    }
    auto& adj = rm.adjacency[i];
    adj.resize(degree);
    for (auto& j : adj) {
      std::int32_t v = -1;
      r.raw(v);
      j = v;
    }
    for (std::size_t k = 0; k < adj.size(); ++k)
      if (adj[k] < 0 || static_cast<std::uint64_t>(adj[k]) >= count ||
          static_cast<std::uint64_t>(adj[k]) == i || (k > 0 && adj[k] <= adj[k - 1])) {
        error = "bad neighbour list of vertex " + std::to_string(i);
        return false;
      }
  }
  if (r.left() != 0) {
    error = "trailing bytes after the payload";
    return false;
  }
  for (std::size_t i = 0; i < rm.adjacency.size(); ++i)
    for (int j : rm.adjacency[i])
      if (!std::binary_search(rm.adjacency[j].begin(), rm.adjacency[j].end(),
                              static_cast<int>(i))) {
        error = "edge " + std::to_string(i) + "-" + std::to_string(j) + " stored one way only";
        return false;
      }
  return true;
}

}  // namespace

std::string roadmap_cache_key(CollisionChecker& checker, int robot, const RoadmapOptions& options) {
  const Scene& scene = checker.scene();
  if (robot < 0 || robot >= scene.robot_count())
    throw Error("roadmap", "robot", "index " + std::to_string(robot) + " is out of range");
  const SceneRobot& sr = scene.robots()[robot];
  const RobotModel& m = *sr.model;
  Writer w;
  w.str("armada-roadmap-key/1");
  w.str(options.builder.empty() ? checker.backend_name() : options.builder);
  w.f64(checker.resolution());
  w.i32(checker.discrete() ? 1 : 0);
  w.f64(checker.sweep_step());
  w.f64(scene.padding());
  w.i32(options.samples);
  w.f64(options.radius);
  w.i32(options.max_neighbors);
  w.u64(options.seed);
  // The compiled model: what the checkers read of the URDF and SRDF.
  w.str(m.name);
  w.u64(m.joints.size());
  for (const auto& j : m.joints) {
    w.str(j.name);
    w.i32(static_cast<int>(j.type));
    w.f64(j.lower);
    w.f64(j.upper);
    w.i32(j.continuous ? 1 : 0);  // edges take the short way round on continuous joints
  }
  w.u64(m.steps.size());
  for (const auto& s : m.steps) {
    w.i32(s.parent_frame);
    w.pose(s.fixed);
    w.i32(static_cast<int>(s.type));
    w.i32(s.joint);
    w.f64(s.multiplier);
    w.f64(s.offset);
  }
  w.u64(m.links.size());
  for (const auto& l : m.links) {
    w.str(l.name);
    w.i32(l.frame);
    w.pose(l.frame_to_link);
    w.u64(l.spheres.size());
    for (const auto& s : l.spheres) {
      w.vec3(s.center);
      w.f64(s.radius);
    }
  }
  w.u64(m.self_pairs.size());
  for (const auto& [a, b] : m.self_pairs) {
    w.i32(a);
    w.i32(b);
  }
  w.pose(sr.base);
  // Self-collision link-pair filters as the scene now has them (SRDF plus overrides).
  const int links = static_cast<int>(m.links.size());
  std::string bits;
  for (int a = 0; a < links; ++a)
    for (int b = a + 1; b < links; ++b)
      bits += scene.link_pair_enabled(robot, a, robot, b) ? '1' : '0';
  w.str(bits);
  // Obstacles this robot (and its attachments) are checked against.
  for (int o = 0; o < static_cast<int>(scene.obstacles().size()); ++o) {
    if (!scene.robot_obstacle_enabled(robot, o)) continue;
    const Obstacle& ob = scene.obstacles()[o];
    w.str("obstacle");
    w.str(ob.name);
    w.shape(ob.shape);
    w.pose(ob.pose);
  }
  // Its attachments, with the links each may touch.
  for (int a = 0; a < static_cast<int>(scene.attachments().size()); ++a) {
    const Attachment& at = scene.attachments()[a];
    if (at.robot != robot) continue;
    w.str("attachment");
    w.str(at.name);
    w.str(at.link);
    w.shape(at.shape);
    w.pose(at.pose);
    w.u64(at.allowed_contacts.size());
    for (const auto& c : at.allowed_contacts) w.str(c);
    std::string touch;
    for (int l = 0; l < links; ++l) touch += scene.attachment_may_touch(a, l) ? '1' : '0';
    w.str(touch);
  }
  return w.out;
}

std::string roadmap_key_digest(const std::string& key) {
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx",
                static_cast<unsigned long long>(fnv1a(key.data(), key.size())));
  return buf;
}

std::string default_roadmap_cache_dir() {
  if (const char* dir = std::getenv("ARMADA_CACHE_DIR"); dir && *dir) return dir;
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::string(home) + "/.cache/armada/roadmaps";
  return "";
}

std::string roadmap_cache_path(const CollisionChecker& checker, int robot,
                               const std::string& cache_dir, const std::string& builder) {
  const Scene& scene = checker.scene();
  // One file per backend and motion mode too: their roadmaps differ, and sharing a file would
  // rebuild each whenever the other ran.
  return cache_dir + "/" + sanitized(scene.name()) + "_" + std::to_string(robot) + "_" +
         sanitized(scene.robots().at(robot).name) + "_" +
         (builder.empty() ? checker.backend_name() : builder) +
         (checker.discrete() ? "_discrete" : "") + ".roadmap";
}

bool save_roadmap(const Roadmap& rm, const std::string& path, std::string& error) {
  const std::string payload = payload_of(rm);
  Writer w;
  w.out.append(kMagic, sizeof(kMagic));
  w.u32(kVersion);
  w.u32(kByteOrder);
  w.str(rm.key);
  w.u64(payload.size());
  w.u64(fnv1a(payload.data(), payload.size()));
  // Unique per process and call: two threads of one node may save the same roadmap at once.
  static std::atomic<std::uint64_t> saves{0};
  const std::string tmp =
      path + ".tmp" + std::to_string(::getpid()) + "." + std::to_string(saves++);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (out) {
      out.write(w.out.data(), static_cast<std::streamsize>(w.out.size()));
      out.write(payload.data(), static_cast<std::streamsize>(payload.size()));
    }
    out.close();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      error = "cannot write " + tmp;
      return false;
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    error = "cannot rename " + tmp + " to " + path;
    return false;
  }
  return true;
}

bool load_roadmap(const std::string& path, const std::string& key, Roadmap& out,
                  std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "no cache file " + path;
    return false;
  }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0 || static_cast<std::uint64_t>(size) > kMaxFile) {
    error = path + ": unreadable or too large";
    return false;
  }
  std::string data(static_cast<std::size_t>(size), '\0');
  in.seekg(0);
  in.read(data.data(), size);
  if (!in) {
    error = path + ": read failed";
    return false;
  }
  Reader r(data.data(), data.size());
  std::string magic, file_key;
  std::uint32_t version = 0, order = 0;
  std::uint64_t key_size = 0, payload_size = 0, checksum = 0;
  if (!r.bytes(sizeof(kMagic), magic) || magic != std::string(kMagic, sizeof(kMagic)) ||
      !r.raw(version) || version != kVersion || !r.raw(order) || order != kByteOrder) {
    error = path + ": not a version " + std::to_string(kVersion) + " roadmap file";
    return false;
  }
  if (!r.raw(key_size) || !r.bytes(key_size, file_key)) {
    error = path + ": truncated key";
    return false;
  }
  if (file_key != key) {
    error = path + ": built for another scene or options (key " + roadmap_key_digest(file_key) +
            ", wanted " + roadmap_key_digest(key) + ")";
    return false;
  }
  if (!r.raw(payload_size) || !r.raw(checksum) || payload_size != r.left()) {
    error = path + ": truncated or oversized payload";
    return false;
  }
  if (fnv1a(r.here(), r.left()) != checksum) {
    error = path + ": payload checksum mismatch";
    return false;
  }
  Reader p(r.here(), r.left());
  Roadmap rm;
  if (!parse_payload(p, rm, error)) {
    error = path + ": " + error;
    return false;
  }
  rm.key = key;
  out = std::move(rm);
  return true;
}

Roadmap load_or_build(CollisionChecker& checker, int robot, const RoadmapOptions& options,
                      const std::string& cache_dir, bool* from_cache,
                      const std::atomic<bool>* stop) {
  if (from_cache) *from_cache = false;
  const std::string key = roadmap_cache_key(checker, robot, options);
  const std::string dir = cache_dir.empty() ? default_roadmap_cache_dir() : cache_dir;
  if (dir.empty()) {
    if (!options.builder.empty() && options.builder != checker.backend_name())
      throw Error("roadmap", "builder", "no cache directory to load another backend's roadmap");
    Roadmap rm = build_roadmap(checker, robot, options, stop);
    rm.cache_message = "no cache directory ($ARMADA_CACHE_DIR and $HOME unset): nothing cached";
    return rm;
  }
  const std::string path = roadmap_cache_path(checker, robot, dir, options.builder);
  Roadmap cached;
  std::string why;
  if (load_roadmap(path, key, cached, why) && cached.robot == robot &&
      cached.dof == checker.scene().robots()[robot].model->dof()) {
    cached.cache_file = path;
    if (from_cache) *from_cache = true;
    return cached;
  }
  if (!options.builder.empty() && options.builder != checker.backend_name())
    throw Error("roadmap", "builder",
                "no roadmap of backend '" + options.builder + "' for robot " +
                    std::to_string(robot) + " at " + path + " (" + why + "); plan once with " +
                    options.builder + " first");
  Roadmap rm = build_roadmap(checker, robot, options, stop);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  std::string error;
  if (ec) {
    rm.cache_message = "cannot create " + dir + " (" + ec.message() + "): nothing cached";
  } else if (!save_roadmap(rm, path, error)) {
    rm.cache_message = error + ": nothing cached";
  } else {
    rm.cache_file = path;
    rm.cache_message = "built and saved (" + why + ")";
  }
  return rm;
}

}  // namespace armada
