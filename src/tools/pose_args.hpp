#pragma once
// Robots and link poses on the command line: "--robots panda0,panda1" and
// "ROBOT/LINK:x,y,z[,qx,qy,qz,qw]" targets (world frame, ';' between targets), with tolerances
// "MM,MRAD" (position in millimetres, orientation in milliradians; MRAD "any": position only).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "armada/common/error.hpp"
#include "armada/planning/pose_goal.hpp"
#include "cli.hpp"

namespace armada::cli {

inline std::vector<int> parse_robots(const std::string& text, const Scene& scene,
                                     const std::string& field) {
  std::vector<int> out;
  for (const auto& name : split(text, ',')) {
    const int r = scene.robot_index(name);
    if (r < 0) throw Error(field, "", "unknown robot '" + name + "'");
    out.push_back(r);
  }
  return out;
}

// A composite configuration in the VALUES form --start and --goal read back.
inline std::string values_text(const std::vector<double>& q, const Scene& scene) {
  std::string out;
  char v[32];
  for (int r = 0; r < scene.robot_count(); ++r) {
    const auto& sr = scene.robots()[r];
    if (r > 0) out += ';';
    for (int j = 0; j < sr.model->dof(); ++j) {
      std::snprintf(v, sizeof v, "%.9g", q[sr.offset + j]);
      out += (j > 0 ? "," : "") + std::string(v);
    }
  }
  return out;
}

inline double parse_number(const std::string& v, const std::string& field) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || !std::isfinite(x))
    throw Error(field, "", "'" + v + "' is not a number");
  return x;
}

// "MM,MRAD" into the target's tolerances.
inline void parse_tolerances(const std::string& text, PoseTarget& t, const std::string& field) {
  const auto parts = split(text, ',');
  if (parts.size() != 2) throw Error(field, "", "expected MM,MRAD (e.g. 0.1,1 or 5,any)");
  t.position_tolerance = parse_number(parts[0], field) * 1e-3;
  t.orientation_tolerance = parts[1] == "any" ? M_PI : parse_number(parts[1], field) * 1e-3;
}

inline std::vector<PoseTarget> parse_pose_targets(const std::string& text, const Scene& scene,
                                                  const std::string& field,
                                                  const std::string& tolerances) {
  std::vector<PoseTarget> out;
  for (const auto& one : split(text, ';')) {
    const auto colon = one.find(':');
    const auto slash = one.find('/');
    if (colon == std::string::npos || slash == std::string::npos || slash > colon)
      throw Error(field, "", "expected ROBOT/LINK:x,y,z[,qx,qy,qz,qw], got '" + one + "'");
    PoseTarget t;
    const std::string robot = one.substr(0, slash);
    t.robot = scene.robot_index(robot);
    if (t.robot < 0) throw Error(field, "", "unknown robot '" + robot + "'");
    t.link = one.substr(slash + 1, colon - slash - 1);
    std::vector<double> v;
    for (const auto& x : split(one.substr(colon + 1), ',')) v.push_back(parse_number(x, field));
    if (v.size() != 3 && v.size() != 7)
      throw Error(field, "",
                  "expected x,y,z or x,y,z,qx,qy,qz,qw after '" + robot + "/" + t.link + ":'");
    t.pose.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
    if (v.size() == 7) {
      Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
      if (!(q.norm() > 1e-9)) throw Error(field, "", "the quaternion has norm 0");
      t.pose.linear() = q.normalized().toRotationMatrix();
    } else {
      t.orientation_tolerance = M_PI;  // a position alone
    }
    if (!tolerances.empty()) {
      const double keep = t.orientation_tolerance;
      parse_tolerances(tolerances, t, "--tolerance");
      if (v.size() == 3) t.orientation_tolerance = keep;
    }
    out.push_back(t);
  }
  return out;
}

}  // namespace armada::cli
