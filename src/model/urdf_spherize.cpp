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

std::string resolve_mesh(const Context& at, const std::string& filename) {
  return resolve_mesh_path(at.path, filename, "link '" + at.link + "' <mesh> filename");
}

// Triangles appended to `into`, moved by `pose`.
void append(TriangleMesh& into, const std::vector<Vector3d>& vertices,
            const std::vector<std::array<int, 3>>& triangles, const Pose& pose) {
  const int base = static_cast<int>(into.vertices.size());
  for (const Vector3d& v : vertices) into.vertices.push_back(pose * v);
  for (const auto& t : triangles) into.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

void append_box(TriangleMesh& into, const Vector3d& size, const Pose& pose) {
  std::vector<Vector3d> v;
  for (int c = 0; c < 8; ++c)
    v.emplace_back((c & 1 ? 0.5 : -0.5) * size.x(), (c & 2 ? 0.5 : -0.5) * size.y(),
                   (c & 4 ? 0.5 : -0.5) * size.z());
  append(into, v,
         {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4}, {2, 6, 3}, {3, 6, 7},
          {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}},
         pose);
}

// Round shapes with 32 sides, their corners pushed out so the polygon contains the circle.
constexpr int kSides = 32;
void append_cylinder(TriangleMesh& into, double radius, double length, const Pose& pose) {
  const double r = radius / std::cos(M_PI / kSides);
  std::vector<Vector3d> v{{0, 0, -length / 2}, {0, 0, length / 2}};
  for (int k = 0; k < kSides; ++k) {
    const double a = 2 * M_PI * k / kSides;
    v.emplace_back(r * std::cos(a), r * std::sin(a), -length / 2);
    v.emplace_back(r * std::cos(a), r * std::sin(a), length / 2);
  }
  std::vector<std::array<int, 3>> t;
  for (int k = 0; k < kSides; ++k) {
    const int a0 = 2 + 2 * k, a1 = a0 + 1, b0 = 2 + 2 * ((k + 1) % kSides), b1 = b0 + 1;
    t.push_back({0, b0, a0});
    t.push_back({1, a1, b1});
    t.push_back({a0, b0, a1});
    t.push_back({a1, b0, b1});
  }
  append(into, v, t, pose);
}

void append_sphere(TriangleMesh& into, double radius, const Vector3d& centre) {
  const int rings = kSides / 2;
  const double r = radius / (std::cos(M_PI / kSides) * std::cos(M_PI / (2 * rings)));
  std::vector<Vector3d> v{{0, 0, -r}, {0, 0, r}};
  for (int i = 1; i < rings; ++i)
    for (int k = 0; k < kSides; ++k) {
      const double polar = M_PI * i / rings, a = 2 * M_PI * k / kSides;
      v.emplace_back(r * std::sin(polar) * std::cos(a), r * std::sin(polar) * std::sin(a),
                     -r * std::cos(polar));
    }
  std::vector<std::array<int, 3>> t;
  auto at = [&](int ring, int k) { return 2 + (ring - 1) * kSides + (k % kSides); };
  for (int k = 0; k < kSides; ++k) {
    t.push_back({0, at(1, k + 1), at(1, k)});
    t.push_back({1, at(rings - 1, k), at(rings - 1, k + 1)});
    for (int i = 1; i + 1 < rings; ++i) {
      t.push_back({at(i, k), at(i, k + 1), at(i + 1, k)});
      t.push_back({at(i + 1, k), at(i, k + 1), at(i + 1, k + 1)});
    }
  }
  Pose pose = Pose::Identity();
  pose.translation() = centre;
  append(into, v, t, pose);
}

// One collision element as a solid in the link frame; spheres also returned as they are.
std::unique_ptr<Solid> solid_of(const Context& at, const tinyxml2::XMLElement* collision,
                                std::string& kind, size_t& open_edges,
                                std::vector<Sphere>& as_spheres, TriangleMesh& surface) {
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
    append(surface, mesh.vertices, mesh.triangles, Pose::Identity());
    kind = "mesh";
    return make_mesh_solid(std::move(mesh));
  }
  if (name == "box") {
    const Vector3d size = numbers(at, shape, "size", Vector3d::Zero(), element);
    if ((size.array() <= 0).any()) at.fail(element + " size", "must be three positive numbers");
    kind = "box";
    append_box(surface, size, origin);
    return make_box_solid(size, origin);
  }
  if (name == "cylinder") {
    kind = "cylinder";
    const double radius = positive(at, shape, "radius", element);
    const double length = positive(at, shape, "length", element);
    append_cylinder(surface, radius, length, origin);
    return make_cylinder_solid(radius, length, origin);
  }
  if (name == "sphere") {
    const double r = positive(at, shape, "radius", element);
    as_spheres.push_back({origin.translation(), r});
    append_sphere(surface, r, origin.translation());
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
                            const SpherizeOptions& options, size_t check_points,
                            const RobotModel* existing) {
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
      parts.push_back(solid_of(at, c, kind, report.open_edges, given_spheres, report.surface));
      report.geometry = report.geometry.empty() || report.geometry == kind ? kind : "mixed";
    }
    has_geometry[name] = !parts.empty();
    if (parts.empty()) continue;
    const auto solid = make_union_solid(std::move(parts));
    if (existing) {
      // Another sphere model's spheres for this link, moved from its FK frame to the link's.
      const int index = existing->link_index(name);
      if (index < 0) at.fail("", "is not in the sphere model " + existing->source);
      const LinkInfo& info = existing->links[index];
      for (const Sphere& sp : info.spheres)
        report.spheres.push_back({info.frame_to_link.inverse() * sp.center, sp.radius});
    } else if (given_spheres.size() == elements) {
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
  if (auto* first = doc.FirstChild(); first && first->ToDeclaration())
    doc.InsertAfterChild(first, doc.NewComment(note));
  else
    doc.InsertFirstChild(doc.NewComment(note));
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  out.xml = printer.CStr();
  return out;
}

}  // namespace armada
