// Spherize on load, with a cache keyed on everything the spheres depend on (model_cache.hpp).
#include "armada/model/model_cache.hpp"

#include <tinyxml2.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <system_error>

#include "armada/common/error.hpp"
#include "armada/model/solid.hpp"
#include "armada/model/urdf_spherize.hpp"
#include "urdf_collisions.hpp"

namespace armada {
namespace {

namespace fs = std::filesystem;

// Bumped whenever the spherizer's output for the same input changes.
constexpr const char* kCacheFormat = "armada-spheres-1";
constexpr size_t kCoverageCheckPoints = 2000;  // per link; armada spherize --check does more

std::string read_bytes(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, what, "cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// FNV-1a, 64 bits: stable across platforms and runs (std::hash is neither promised).
struct Hash {
  std::uint64_t h = 1469598103934665603ull;
  // The length first, so that two fields cannot run into each other.
  void add(const std::string& bytes) {
    mix(std::to_string(bytes.size()) + ":");
    mix(bytes);
  }
  void mix(const std::string& bytes) {
    for (const char c : bytes) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  }
  std::string hex() const {
    char out[17];
    std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
    return out;
  }
};

// The collision meshes the URDF names, resolved as the spherizer resolves them.
std::vector<std::string> collision_mesh_files(const std::string& urdf_path,
                                              const tinyxml2::XMLElement& robot) {
  std::vector<std::string> out;
  for (const auto* link = robot.FirstChildElement("link"); link;
       link = link->NextSiblingElement("link"))
    for (const auto* c = link->FirstChildElement("collision"); c;
         c = c->NextSiblingElement("collision")) {
      const auto* g = c->FirstChildElement("geometry");
      const auto* mesh = g ? g->FirstChildElement("mesh") : nullptr;
      const char* name = mesh ? mesh->Attribute("filename") : nullptr;
      const char* link_name = link->Attribute("name");
      if (name)
        out.push_back(resolve_mesh_path(
            urdf_path, name,
            "link '" + std::string(link_name ? link_name : "") + "' <collision> mesh"));
    }
  return out;
}

bool parse(const std::string& text, tinyxml2::XMLDocument& doc) {
  return doc.Parse(text.c_str(), text.size()) == tinyxml2::XML_SUCCESS &&
         doc.FirstChildElement("robot");
}

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!(out << text)) throw Error(path.string(), "sphere cache", "cannot write");
}

// Makes the entry's files in `folder`: the spherized URDF and, unless one is given, the SRDF.
void spherize_into(const std::string& urdf_path, const fs::path& folder, bool make_srdf,
                   const SpherizeOnLoad& options) {
  SpherizeOptions cover;
  cover.tolerance = options.tolerance;
  // Visual mesh names stay as the vendor's URDF wrote them; the model resolves them from there
  // (RobotModel::mesh_source).
  const SpherizedUrdf result =
      spherize_urdf(urdf_path, urdf_path, cover, kCoverageCheckPoints, nullptr);
  for (const auto& l : result.links)
    if (l.quality.uncovered_points > 0)
      throw Error(urdf_path, "link '" + l.link + "' <collision>",
                  std::to_string(l.quality.uncovered_points) + " of " +
                      std::to_string(l.quality.checked_points) +
                      " surface points outside every sphere; make its spheres with armada "
                      "spherize and other options");
  const fs::path out_urdf = folder / "robot.urdf";
  write_file(out_urdf, result.xml);
  if (!make_srdf) return;
  const auto model = load_robot_model(out_urdf.string(), "");
  const auto pairs = disabled_collision_pairs(*model, result.links, result.adjacent,
                                              options.srdf_samples, 1);
  write_file(folder / "robot.srdf", srdf_text(model->name, pairs, options.srdf_samples));
}

}  // namespace

std::string sphere_cache_dir() {
  if (const char* dir = std::getenv("ARMADA_SPHERE_CACHE_DIR"); dir && *dir) return dir;
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::string(home) + "/.cache/armada/spheres";
  return "";
}

bool urdf_has_only_spheres(const std::string& urdf_path) {
  tinyxml2::XMLDocument doc;
  std::string text;
  try {
    text = read_bytes(urdf_path, "URDF");
  } catch (const Error&) {
    return true;  // load_robot_model reports it
  }
  if (!parse(text, doc)) return true;
  // A collision without a shape is for load_robot_model to refuse.
  const auto other = model_internal::first_non_sphere_collision(*doc.FirstChildElement("robot"));
  return !other.link || !other.shape;
}

LoadedModel load_robot_model_spherizing(const std::string& urdf_path, const std::string& srdf_path,
                                        const SpherizeOnLoad& options) {
  LoadedModel out;
  if (urdf_has_only_spheres(urdf_path)) {
    out.model = load_robot_model(urdf_path, srdf_path);
    return out;
  }
  out.spherized = true;
  if (!(options.tolerance >= 1e-3 && options.tolerance <= 0.5))
    throw Error(urdf_path, "spherize on load", "tolerance must be within 1 mm and 0.5 m");
  if (options.srdf_samples < 1 || options.srdf_samples > 10'000'000)
    throw Error(urdf_path, "spherize on load", "SRDF samples must be within 1 and 1e7");
  const std::string text = read_bytes(urdf_path, "URDF");
  tinyxml2::XMLDocument doc;
  if (!parse(text, doc)) throw Error(urdf_path, "XML", "malformed, or no <robot> element");
  const bool given_srdf = !srdf_path.empty() && fs::is_regular_file(srdf_path);
  const fs::path limits = fs::path(urdf_path).parent_path() / "joint_limits.yaml";
  const bool has_limits = fs::is_regular_file(limits);

  Hash key;
  key.add(kCacheFormat);
  key.add(std::to_string(options.tolerance) + " " + std::to_string(options.srdf_samples));
  key.add(text);
  for (const std::string& mesh : collision_mesh_files(urdf_path, *doc.FirstChildElement("robot")))
    key.add(read_bytes(mesh, "collision mesh"));
  key.add(given_srdf ? read_bytes(srdf_path, "SRDF") : "");
  key.add(has_limits ? read_bytes(limits.string(), "joint limits") : "");

  auto load_entry = [&](const fs::path& entry) {
    auto model = std::make_shared<RobotModel>(*load_robot_model(
        (entry / "robot.urdf").string(), given_srdf ? srdf_path : (entry / "robot.srdf").string()));
    model->mesh_source = urdf_path;
    return std::shared_ptr<const RobotModel>(std::move(model));
  };

  const std::string dir = options.cache_dir.empty() ? sphere_cache_dir() : options.cache_dir;
  const fs::path root = dir.empty() ? fs::temp_directory_path() / "armada-spheres" : fs::path(dir);
  const fs::path entry = root / key.hex();
  if (!dir.empty() && fs::is_regular_file(entry / "robot.urdf") &&
      (given_srdf || fs::is_regular_file(entry / "robot.srdf"))) {
    try {
      out.model = load_entry(entry);
      out.from_cache = true;
      out.cache_entry = entry.string();
      return out;
    } catch (const Error&) {
      // A damaged entry: made again below.
    }
  }
  // A sibling of the entry, so that renaming it into place is atomic.
  std::random_device random;
  const fs::path staging =
      root / (key.hex() + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(random()));
  std::error_code ec;
  fs::create_directories(staging, ec);
  if (ec) throw Error(staging.string(), "sphere cache", "cannot create: " + ec.message());
  try {
    spherize_into(urdf_path, staging, !given_srdf, options);
    if (has_limits) fs::copy_file(limits, staging / "joint_limits.yaml");
    if (dir.empty()) {  // nowhere to keep it: load and forget
      out.model = load_entry(staging);
      fs::remove_all(staging, ec);
      return out;
    }
    fs::remove_all(entry, ec);  // a damaged one
    fs::rename(staging, entry, ec);
    if (ec) fs::remove_all(staging, ec);  // another process put it there first: use theirs
    out.model = load_entry(entry);
    out.cache_entry = entry.string();
  } catch (...) {
    fs::remove_all(staging, ec);
    throw;
  }
  return out;
}

}  // namespace armada
