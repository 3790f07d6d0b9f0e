#include "mobman/references/cartesian_path.hpp"

#include <cmath>
#include <string>

namespace mobman {

CartesianPath CartesianPath::seed_3_59(const Eigen::Matrix3d& orientation) {
  CartesianPath p;
  p.centre = {1.0, 0.0, 2.0};
  p.velocity = {0.0, 1.0, 0.0};
  p.amplitude = {1.0, 0.0, 1.0};
  p.phase = {0.0, 0.0, M_PI / 2};  // sin(t + pi/2) = cos t
  p.angular_frequency = 1.0;
  p.orientation = orientation;
  return p;
}

void CartesianPath::validate(const char* where) const {
  const std::string w(where);
  if (!centre.allFinite()) throw ModelError(w + ".centre: must be finite");
  if (!velocity.allFinite()) throw ModelError(w + ".velocity: must be finite");
  if (!amplitude.allFinite()) throw ModelError(w + ".amplitude: must be finite");
  if (!phase.allFinite()) throw ModelError(w + ".phase: must be finite");
  if (!(std::isfinite(angular_frequency) && angular_frequency >= 0))
    throw ModelError(w + ".angular_frequency: must be finite and >= 0 rad/s, got " + std::to_string(angular_frequency));
  if (!orientation.allFinite() || (orientation.transpose() * orientation - Eigen::Matrix3d::Identity()).norm() > 1e-9 ||
      orientation.determinant() < 0)
    throw ModelError(w + ".orientation: must be a rotation matrix");
}

Eigen::Vector3d CartesianPath::position(double t) const noexcept {
  const Eigen::Array3d s = (angular_frequency * t + phase.array()).sin();
  return centre + velocity * t + (amplitude.array() * s).matrix();
}

Eigen::Vector3d CartesianPath::velocity_at(double t) const noexcept {
  const Eigen::Array3d c = (angular_frequency * t + phase.array()).cos();
  return velocity + (angular_frequency * amplitude.array() * c).matrix();
}

Eigen::Vector3d CartesianPath::acceleration(double t) const noexcept {
  const Eigen::Array3d s = (angular_frequency * t + phase.array()).sin();
  return (-angular_frequency * angular_frequency * amplitude.array() * s).matrix();
}

CartesianPath CartesianPathOptions::path() const {
  CartesianPath p;
  p.centre = centre;
  p.velocity = velocity;
  p.amplitude = amplitude;
  p.phase = phase;
  p.angular_frequency = angular_frequency;
  p.orientation = rotation_from_roll_pitch_yaw(orientation_rpy);
  return p;
}

}  // namespace mobman
