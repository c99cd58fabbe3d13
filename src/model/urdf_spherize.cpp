// URDF collision geometry -> sphere covers, written back into the URDF as <sphere> collisions.
// tinyxml2 rather than urdfdom, because everything else in the file must survive unchanged.
#include <tinyxml2.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "armada/common/error.hpp"
#include "armada/model/urdf_spherize.hpp"

namespace armada {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

constexpr double kLargestSize = 100;  // m: refuses typos and overflow before any work

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path, "URDF", "cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Context {
  std::string path;
  std::string link;
  [[noreturn]] void fail(const std::string& element, const std::string& message) const {
    throw Error(path, "link '" + link + "' " + element, message);
  }
};

Vector3d numbers(const Context& at, const tinyxml2::XMLElement* e, const char* attribute,
                 const Vector3d& fallback, const std::string& element) {
  const char* text = e ? e->Attribute(attribute) : nullptr;
  if (!text) return fallback;
  std::istringstream in(text);
  Vector3d v;
  if (!(in >> v.x() >> v.y() >> v.z()) || !v.allFinite() || v.cwiseAbs().maxCoeff() > kLargestSize)
    at.fail(element + " " + attribute, "expected three finite numbers of at most 100");
  return v;
}

double positive(const Context& at, const tinyxml2::XMLElement* e, const char* attribute,
                const std::string& element) {
  double v = 0;
  if (!e->Attribute(attribute) || e->QueryDoubleAttribute(attribute, &v) != tinyxml2::XML_SUCCESS ||
      !std::isfinite(v) || v <= 0 || v > kLargestSize)
    at.fail(element + " " + attribute, "expected a positive number of at most 100");
  return v;
}

Pose origin_of(const Context& at, const tinyxml2::XMLElement* collision) {
  const auto* o = collision->FirstChildElement("origin");
  return pose_from_xyz_rpy(numbers(at, o, "xyz", Vector3d::Zero(), "<origin>"),
                           numbers(at, o, "rpy", Vector3d::Zero(), "<origin>"));
}

// package://PKG/rest: the nearest folder above the URDF that holds rest (no ROS package
// lookup in the core library; a catkin package's root is such a folder).
std::string resolve_mesh(const Context& at, const std::string& filename) {
  const fs::path dir = fs::absolute(at.path).parent_path();
  if (filename.rfind("file://", 0) == 0) return filename.substr(7);
  if (filename.rfind("package://", 0) != 0)
    return fs::path(filename).is_absolute() ? filename : (dir / filename).string();
  const std::string rest_of = filename.substr(10);
  const size_t slash = rest_of.find('/');
  if (slash == std::string::npos) at.fail("<mesh> filename", "package:// needs PKG/path");
  const fs::path rest = rest_of.substr(slash + 1);
  for (fs::path d = dir;; d = d.parent_path()) {
    if (fs::exists(d / rest)) return (d / rest).string();
    if (d == d.parent_path()) break;
  }
  at.fail("<mesh> filename",
          "cannot find '" + filename + "' (no folder above the URDF holds " + rest.string() + ")");
}

// One collision element as a solid in the link frame; spheres also returned as they are.
std::unique_ptr<Solid> solid_of(const Context& at, const tinyxml2::XMLElement* collision,
                                std::string& kind, size_t& open_edges,
                                std::vector<Sphere>& as_spheres) {
  const Pose origin = origin_of(at, collision);
  const auto* geometry = collision->FirstChildElement("geometry");
  const auto* shape = geometry ? geometry->FirstChildElement() : nullptr;
  if (!shape) at.fail("<collision>", "has no <geometry> shape");
  const std::string name = shape->Name();
  const std::string element = "<" + name + ">";
  if (name == "mesh") {
    const char* file = shape->Attribute("filename");
    if (!file) at.fail(element, "needs a filename");
    const Vector3d scale = numbers(at, shape, "scale", Vector3d::Ones(), element);
    if ((scale.array() <= 0).any()) at.fail(element + " scale", "must be positive");
    TriangleMesh mesh;
    try {
      mesh = read_mesh_file(resolve_mesh(at, file), scale, origin);
    } catch (const Error& e) {
      at.fail(element, e.what());
    }
    open_edges += mesh.open_edges;
    kind = "mesh";
    return make_mesh_solid(std::move(mesh));
  }
  if (name == "box") {
    const Vector3d size = numbers(at, shape, "size", Vector3d::Zero(), element);
    if ((size.array() <= 0).any()) at.fail(element + " size", "must be three positive numbers");
    kind = "box";
    return make_box_solid(size, origin);
  }
  if (name == "cylinder") {
    kind = "cylinder";
    return make_cylinder_solid(positive(at, shape, "radius", element),
                               positive(at, shape, "length", element), origin);
  }
  if (name == "sphere") {
    const double r = positive(at, shape, "radius", element);
    as_spheres.push_back({origin.translation(), r});
    kind = "sphere";
    return make_sphere_solid(r, origin.translation());
  }
  at.fail("<geometry>", "unsupported shape <" + name + "> (mesh, box, cylinder or sphere)");
}

std::string fixed(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6f", v);
  return text;
}

void write_spheres(tinyxml2::XMLDocument& doc, tinyxml2::XMLElement* link,
                   const std::vector<Sphere>& spheres) {
  for (auto* c = link->FirstChildElement("collision"); c;) {
    auto* next = c->NextSiblingElement("collision");
    link->DeleteChild(c);
    c = next;
  }
  for (size_t i = 0; i < spheres.size(); ++i) {
    const Sphere& s = spheres[i];
    auto* collision = doc.NewElement("collision");
    collision->SetAttribute("name", ("sphere_" + std::to_string(i)).c_str());
    auto* origin = collision->InsertNewChildElement("origin");
    origin->SetAttribute(
        "xyz",
        (fixed(s.center.x()) + " " + fixed(s.center.y()) + " " + fixed(s.center.z())).c_str());
    // Centres round by at most 0.87 um: a micrometre more radius keeps the cover a cover.
    const double radius = std::ceil((s.radius + 1e-6) * 1e6) / 1e6;
    collision->InsertNewChildElement("geometry")
        ->InsertNewChildElement("sphere")
        ->SetAttribute("radius", fixed(radius).c_str());
    link->InsertEndChild(collision);
  }
}

void rebase_visual_meshes(tinyxml2::XMLElement* link, const fs::path& from, const fs::path& to) {
  for (auto* v = link->FirstChildElement("visual"); v; v = v->NextSiblingElement("visual")) {
    const auto* g = v->FirstChildElement("geometry");
    auto* mesh = g ? const_cast<tinyxml2::XMLElement*>(g->FirstChildElement("mesh")) : nullptr;
    const char* file = mesh ? mesh->Attribute("filename") : nullptr;
    if (!file || std::string(file).find("://") != std::string::npos || fs::path(file).is_absolute())
      continue;
    const fs::path absolute = (from / file).lexically_normal();
    mesh->SetAttribute("filename", absolute.lexically_relative(to).string().c_str());
  }
}

}  // namespace

SpherizedUrdf spherize_urdf(const std::string& urdf_path, const std::string& out_path,
                            const SpherizeOptions& options, size_t check_points) {
  const std::string xml = read_text(urdf_path);
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw Error(urdf_path, "XML", std::string("malformed: ") + doc.ErrorStr());
  auto* robot = doc.FirstChildElement("robot");
  if (!robot) throw Error(urdf_path, "<robot>", "missing root element");
  const fs::path from = fs::absolute(urdf_path).parent_path();
  const fs::path to = fs::absolute(out_path).parent_path();

  SpherizedUrdf out;
  std::map<std::string, bool> has_geometry;
  for (auto* link = robot->FirstChildElement("link"); link;
       link = link->NextSiblingElement("link")) {
    const char* name = link->Attribute("name");
    const Context at{urdf_path, name ? name : "(unnamed)"};
    if (!name) at.fail("", "has no name");
    rebase_visual_meshes(link, from, to);
    std::vector<std::unique_ptr<Solid>> parts;
    std::vector<Sphere> given_spheres;
    LinkSphereReport report;
    report.link = name;
    size_t elements = 0;
    for (const auto* c = link->FirstChildElement("collision"); c;
         c = c->NextSiblingElement("collision"), ++elements) {
      std::string kind;
      parts.push_back(solid_of(at, c, kind, report.open_edges, given_spheres));
      report.geometry = report.geometry.empty() || report.geometry == kind ? kind : "mixed";
    }
    has_geometry[name] = !parts.empty();
    if (parts.empty()) continue;
    const auto solid = make_union_solid(std::move(parts));
    if (given_spheres.size() == elements) {
      report.geometry = "spheres";  // already what the loader reads: kept exactly
      report.spheres = given_spheres;
    } else {
      const SphereCover cover = cover_with_spheres(*solid, options);
      report.spheres = cover.spheres;
      report.tolerance = cover.tolerance;
    }
    report.quality = measure_cover(*solid, report.spheres, check_points, 1);
    write_spheres(doc, link, report.spheres);
    out.links.push_back(std::move(report));
  }

  std::map<std::string, std::string> parent_of;
  for (const auto* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const auto* p = j->FirstChildElement("parent");
    const auto* c = j->FirstChildElement("child");
    if (p && c && p->Attribute("link") && c->Attribute("link"))
      parent_of[c->Attribute("link")] = p->Attribute("link");
  }
  for (const auto& [link, geometry] : has_geometry) {
    if (!geometry) continue;
    std::string up = link;
    for (size_t hops = 0; hops <= parent_of.size(); ++hops) {
      const auto it = parent_of.find(up);
      if (it == parent_of.end()) break;
      up = it->second;
      if (const auto g = has_geometry.find(up); g != has_geometry.end() && g->second) {
        out.adjacent.emplace_back(up, link);
        break;
      }
    }
  }
  char note[160];
  std::snprintf(note, sizeof note,
                " Collision spheres by armada spherize (tolerance %.1f mm) from %s; change that "
                "file and run it again rather than editing these spheres. ",
                options.tolerance * 1e3, fs::path(urdf_path).filename().string().c_str());
  doc.InsertFirstChild(doc.NewComment(note));
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  out.xml = printer.CStr();
  return out;
}

}  // namespace armada
