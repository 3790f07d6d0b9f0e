#include "mobman/control/whole_body/pose_error.hpp"

#include <Eigen/Geometry>

namespace mobman {

Vector6d pose_error(const Pose& desired, const Pose& actual) noexcept {
  Vector6d e;
  e.head<3>() = desired.p - actual.p;
  const Eigen::AngleAxisd aa(Eigen::Matrix3d(desired.R * actual.R.transpose()));
  e.tail<3>() = aa.angle() * aa.axis();
  return e;
}

}  // namespace mobman
