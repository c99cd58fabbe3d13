#pragma once
#include <Eigen/Geometry>

namespace armada {

using Pose = Eigen::Isometry3d;

// URDF convention: fixed-axis roll, pitch, yaw, i.e. R = Rz(yaw) * Ry(pitch) * Rx(roll).
inline Pose pose_from_xyz_rpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  Pose p = Pose::Identity();
  p.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  p.translation() = xyz;
  return p;
}

}  // namespace armada
