#include "armada/collision/sweep.hpp"

#include <algorithm>
#include <cmath>

namespace armada {
namespace {

double prismatic_travel(const RobotModel& model, int step) {
  if (model.steps[step].type != JointType::kPrismatic) return 0;
  const auto [lo, hi] = model.step_range(step);
  return std::max(std::abs(lo), std::abs(hi));
}

// The rate of one FK step (per unit of its own value).
double step_sweep_rate(const RobotModel& model, int joint_step, int frame,
                       const Eigen::Vector3d& centre, double radius) {
  const int axis_frame = joint_step + 1;
  const bool prismatic = model.steps[joint_step].type == JointType::kPrismatic;
  // The frames from the body's up to the one just below the joint's (its child on the path).
  double outer = centre.norm() + radius;  // bound on |point| in the current frame
  int g = frame;
  if (g == axis_frame) return prismatic ? 1 : std::hypot(centre.x(), centre.y()) + radius;
  while (g > axis_frame) {
    const int step = g - 1;
    const int parent = model.steps[step].parent_frame;
    const Eigen::Vector3d& t = model.steps[step].fixed.translation();
    if (parent == axis_frame) {
      if (prismatic) return 1;
      // Rotating about the axis keeps a point's distance from it: of this offset only its part
      // across the axis (the axis frame's z) counts.
      return std::hypot(t.x(), t.y()) + prismatic_travel(model, step) + outer;
    }
    outer += t.norm() + prismatic_travel(model, step);
    g = parent;
  }
  return 0;  // the joint is not on the body's chain
}

}  // namespace

double shape_extent(const Shape& s) {
  switch (s.type) {
    case ShapeType::kSphere:
      return s.radius;
    case ShapeType::kBox:
      return 0.5 * s.size.norm();
    case ShapeType::kCylinder:
      return std::hypot(s.radius, 0.5 * s.length);
    case ShapeType::kCapsule:
      return s.radius + 0.5 * s.length;
  }
  return 0;
}

double sweep_rate(const RobotModel& model, int joint, int frame, const Eigen::Vector3d& centre,
                  double radius) {
  // Every step the joint drives (its own, and mimic joints following it at multiplier m, whose
  // values move m times as fast) adds its rate.
  double rate = 0;
  for (size_t s = 0; s < model.steps.size(); ++s)
    if (model.steps[s].joint == joint)
      rate += std::abs(model.steps[s].multiplier) *
              step_sweep_rate(model, static_cast<int>(s), frame, centre, radius);
  return rate;
}

std::vector<double> link_sweep_rates(const RobotModel& model, double padding) {
  const int dof = model.dof();
  std::vector<double> rates(model.links.size() * dof, 0.0);
  for (size_t l = 0; l < model.links.size(); ++l)
    for (const Sphere& s : model.links[l].spheres)
      for (int j = 0; j < dof; ++j) {
        double& r = rates[l * dof + j];
        r = std::max(r, sweep_rate(model, j, model.links[l].frame, s.center, s.radius + padding));
      }
  return rates;
}

SweepRates sweep_rates(const Scene& scene) {
  SweepRates out;
  // Padded bodies (Scene::padding) reach that much further from every axis.
  const double padding = scene.padding();
  for (const SceneRobot& r : scene.robots())
    out.link.push_back(link_sweep_rates(*r.model, padding));
  for (const Attachment& a : scene.attachments()) {
    const RobotModel& model = *scene.robots()[a.robot].model;
    const LinkInfo& link = model.links[model.link_index(a.link)];
    const Eigen::Vector3d centre = (link.frame_to_link * a.pose).translation();
    const double extent = shape_extent(a.shape) + padding;
    std::vector<double> rates(model.dof(), 0.0);
    for (int j = 0; j < model.dof(); ++j) rates[j] = sweep_rate(model, j, link.frame, centre, extent);
    out.attachment.push_back(std::move(rates));
  }
  return out;
}

void sweep_travel(const Scene& scene, const SweepRates& rates, const double* a, const double* b,
                  int robot, BodyMargins& out) {
  const auto& robots = scene.robots();
  out.link.resize(robots.size());
  for (size_t r = 0; r < robots.size(); ++r) {
    const int dof = robots[r].model->dof();
    const size_t links = robots[r].model->links.size();
    out.link[r].assign(links, 0.0);
    if (robot >= 0 && static_cast<int>(r) != robot) continue;
    const int offset = robot >= 0 ? 0 : robots[r].offset;
    const double* rate = rates.link[r].data();
    for (int j = 0; j < dof; ++j) {
      const double step = std::abs(b[offset + j] - a[offset + j]);
      if (step == 0) continue;
      for (size_t l = 0; l < links; ++l) out.link[r][l] += step * rate[l * dof + j];
    }
  }
  const auto& attachments = scene.attachments();
  out.attachment.assign(attachments.size(), 0.0);
  for (size_t i = 0; i < attachments.size(); ++i) {
    const int r = attachments[i].robot;
    if (robot >= 0 && r != robot) continue;
    const int offset = robot >= 0 ? 0 : robots[r].offset;
    for (int j = 0; j < robots[r].model->dof(); ++j)
      out.attachment[i] += std::abs(b[offset + j] - a[offset + j]) * rates.attachment[i][j];
  }
}

double largest(const BodyMargins& m) {
  double x = 0;
  for (const auto& robot : m.link)
    for (double v : robot) x = std::max(x, v);
  for (double v : m.attachment) x = std::max(x, v);
  return x;
}

void zero_margins(const BodyMargins& like, BodyMargins& out) {
  out.link.resize(like.link.size());
  for (size_t r = 0; r < like.link.size(); ++r) out.link[r].assign(like.link[r].size(), 0.0);
  out.attachment.assign(like.attachment.size(), 0.0);
}

void raise_margins(const BodyMargins& travel, double h, BodyMargins& out) {
  for (size_t r = 0; r < travel.link.size(); ++r)
    for (size_t l = 0; l < travel.link[r].size(); ++l)
      out.link[r][l] = std::max(out.link[r][l], travel.link[r][l] * h);
  for (size_t i = 0; i < travel.attachment.size(); ++i)
    out.attachment[i] = std::max(out.attachment[i], travel.attachment[i] * h);
}

}  // namespace armada
