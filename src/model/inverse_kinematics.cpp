#include "armada/model/inverse_kinematics.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace armada {
namespace {

// FK steps whose motion moves frame `frame`: the chain from it to the base.
std::vector<int> chain_of(const RobotModel& model, int frame) {
  std::vector<int> steps;
  for (int f = frame; f > 0; f = model.steps[f - 1].parent_frame) steps.push_back(f - 1);
  std::reverse(steps.begin(), steps.end());
  return steps;
}

// The joints that drive those steps (a mimic step is driven by its master), each once.
std::vector<int> joints_driving(const RobotModel& model, const std::vector<int>& steps) {
  std::vector<int> joints;
  for (int s : steps) joints.push_back(model.steps[s].joint);
  std::sort(joints.begin(), joints.end());
  joints.erase(std::unique(joints.begin(), joints.end()), joints.end());
  return joints;
}

struct Residual {
  Eigen::Matrix<double, 6, 1> error;  // position (m), then rotation vector (rad), base frame
  double position = 0, orientation = 0;
};

Residual residual(const Pose& at, const Pose& target, bool with_orientation) {
  Residual r;
  r.error.head<3>() = target.translation() - at.translation();
  const Eigen::AngleAxisd turn(target.linear() * at.linear().transpose());
  r.error.tail<3>() =
      with_orientation ? Eigen::Vector3d(turn.angle() * turn.axis()) : Eigen::Vector3d::Zero();
  r.position = r.error.head<3>().norm();
  r.orientation = std::abs(turn.angle());
  return r;
}

}  // namespace

double reach_bound(const RobotModel& model, int link) {
  const LinkInfo& l = model.links.at(static_cast<std::size_t>(link));
  double reach = l.frame_to_link.translation().norm();
  for (int s : chain_of(model, l.frame)) {
    reach += model.steps[s].fixed.translation().norm();
    if (model.steps[s].type == JointType::kPrismatic) {
      const auto [lo, hi] = model.step_range(s);
      reach += std::max(std::abs(lo), std::abs(hi));
    }
  }
  return reach;
}

IkSolution solve_ik(const RobotModel& model, int link, const Pose& target, const double* seed,
                    const IkOptions& options,
                    const std::function<bool(const double* joints)>& accept) {
  const LinkInfo& l = model.links.at(static_cast<std::size_t>(link));
  const std::vector<int> steps = chain_of(model, l.frame);
  const std::vector<int> chain = joints_driving(model, steps);  // the Jacobian's columns
  const int n = static_cast<int>(chain.size());
  const int dof = model.dof();
  const bool with_orientation = options.orientation_tolerance < M_PI;
  // Iterate past the tolerances so that a solution is not one rounding away from them.
  const double stop_position = options.position_tolerance * 0.1;
  const double stop_orientation = options.orientation_tolerance * 0.1;
  std::mt19937_64 rng(options.seed);

  IkSolution out;
  if (n == 0) {  // no joint moves the link: it is where it is, or nowhere
    ++out.attempts;
    const std::vector<double> q(static_cast<std::size_t>(dof), 0.0);
    const auto frames = model.frame_poses(q.data());
    const Residual r = residual(frames[l.frame] * l.frame_to_link, target, with_orientation);
    out.position_error = r.position;
    out.orientation_error = r.orientation;
    out.found = r.position <= options.position_tolerance &&
                (!with_orientation || r.orientation <= options.orientation_tolerance);
    if (out.found) {
      out.joints = q;
      for (int j = 0; j < dof; ++j)
        out.joints[j] = model.joints[j].continuous
                            ? (seed ? seed[j] : 0.0)
                            : std::clamp(seed ? seed[j] : 0.0, model.joints[j].lower,
                                         model.joints[j].upper);
    }
    return out;
  }
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> q(static_cast<std::size_t>(dof));
  Eigen::MatrixXd jacobian(6, n);
  for (int attempt = 0; attempt < options.attempts; ++attempt) {
    ++out.attempts;
    for (int j = 0; j < dof; ++j) {
      const auto& info = model.joints[j];
      q[j] = attempt == 0 && seed
                 ? (info.continuous ? std::remainder(seed[j], 2 * M_PI)
                                    : std::clamp(seed[j], info.lower, info.upper))
                 : std::uniform_real_distribution<double>(info.lower, info.upper)(rng);
    }
    Residual r;
    double damping = 1e-2;
    for (int it = 0;; ++it) {
      const std::vector<Pose> frames = model.frame_poses(q.data());
      const Pose at = frames[l.frame] * l.frame_to_link;
      r = residual(at, target, with_orientation);
      if ((r.position <= stop_position &&
           (!with_orientation || r.orientation <= stop_orientation)) ||
          it == options.iterations)
        break;
      // Column of joint j: the sum over the steps it drives, a mimic step's scaled by its
      // multiplier (d v_s / d q_j).
      jacobian.setZero();
      for (int s : steps) {
        const FkStep& st = model.steps[s];
        const int c = static_cast<int>(std::lower_bound(chain.begin(), chain.end(), st.joint) -
                                       chain.begin());
        const Eigen::Vector3d axis = frames[s + 1].linear().col(2);
        if (st.type == JointType::kRevolute) {
          jacobian.block<3, 1>(0, c) +=
              st.multiplier * axis.cross(at.translation() - frames[s + 1].translation());
          if (with_orientation) jacobian.block<3, 1>(3, c) += st.multiplier * axis;
        } else {
          jacobian.block<3, 1>(0, c) += st.multiplier * axis;
        }
      }
      // Damped least squares: dq = J^T (J J^T + d^2 I)^-1 e. A joint at a limit that the step
      // would push further is taken out (its column zeroed) and the step solved again, so the
      // other joints make up for it instead of the clamp stalling the search.
      Eigen::VectorXd step;
      for (int round = 0; round < 4; ++round) {
        const Eigen::Matrix<double, 6, 6> jjt =
            jacobian * jacobian.transpose() +
            damping * damping * Eigen::Matrix<double, 6, 6>::Identity();
        step = jacobian.transpose() * jjt.ldlt().solve(r.error);
        bool blocked = false;
        for (int c = 0; c < n; ++c) {
          const auto& info = model.joints[chain[c]];
          const double v = q[chain[c]];
          if (info.continuous) continue;  // no limit to stop at
          if ((v <= info.lower && step[c] < 0) || (v >= info.upper && step[c] > 0)) {
            jacobian.col(c).setZero();
            step[c] = 0;
            blocked = true;
          }
        }
        if (!blocked) break;
      }
      // Its largest joint step bounded, so that one step never jumps across the workspace.
      const double largest = step.cwiseAbs().maxCoeff();
      if (largest > 0.4) step *= 0.4 / largest;
      for (int c = 0; c < n; ++c) {
        const auto& info = model.joints[chain[c]];
        // A continuous joint turns on through +-pi, its value kept in [-pi, pi].
        q[chain[c]] = info.continuous ? std::remainder(q[chain[c]] + step[c], 2 * M_PI)
                                      : std::clamp(q[chain[c]] + step[c], info.lower, info.upper);
      }
      // Near a solution the damping only slows convergence.
      damping = r.position + r.orientation < 1e-2 ? 1e-4 : 1e-2;
    }
    const bool within = r.position <= options.position_tolerance &&
                        (!with_orientation || r.orientation <= options.orientation_tolerance);
    const double score = r.position + (with_orientation ? r.orientation : 0);
    if (within && (!accept || accept(q.data()))) {
      out.found = true;
      out.joints = q;
      out.position_error = r.position;
      out.orientation_error = r.orientation;
      return out;
    }
    if (within) ++out.rejected;
    if (score < best) {
      best = score;
      out.position_error = r.position;
      out.orientation_error = r.orientation;
    }
  }
  return out;
}

}  // namespace armada
