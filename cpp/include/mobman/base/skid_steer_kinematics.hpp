#pragma once
// Skid-steer kinematics (seed 3.62-3.91, corrected: docs/seed-errata.md).
// Body frame as in model/base_params.hpp (origin at the CoM, x forward, y
// left). eta = [v_x, omega]: forward speed in the body frame [m/s] and yaw
// rate [rad/s]. Wheel speeds are angular [rad/s], positive rolling forward.
// Everything here is noexcept and allocation-free (hot path), except the
// turning model, whose track and radius are checked (it is not in a loop).
#include <Eigen/Core>
#include <cmath>
#include <limits>

#include "mobman/model/base_params.hpp"
#include "mobman/model/parameter_check.hpp"

namespace mobman {

using Vector2 = Eigen::Vector2d;
using Vector3 = Eigen::Vector3d;
using Matrix32 = Eigen::Matrix<double, 3, 2>;

// (3.86): eta = [v_x, omega] from the left and right wheel angular speeds,
// assuming no longitudinal slip (3.77).
inline Vector2 body_velocity(const BaseParams& p, double w_left, double w_right) noexcept {
  return {p.wheel_radius * (w_left + w_right) / 2, p.wheel_radius * (w_right - w_left) / (2 * p.half_track)};
}

// Inverse of (3.86): [w_left, w_right] that realise eta = [v_x, omega].
inline Vector2 wheel_speeds(const BaseParams& p, double v, double omega) noexcept {
  return {(v - p.half_track * omega) / p.wheel_radius, (v + p.half_track * omega) / p.wheel_radius};
}

// ICR in the body frame from the body velocity (v_x, v_y, omega): (3.79)-(3.81)
// corrected, v_x / y_ICR = -v_y / x_ICR = omega. Undefined (NaN) when
// omega == 0 (pure translation: the ICR is at infinity).
inline Vector2 icr(double v_x, double v_y, double omega) noexcept {
  if (omega == 0.0) return Vector2::Constant(std::numeric_limits<double>::quiet_NaN());
  return {-v_y / omega, v_x / omega};
}

// (3.87): v_y + x_ICR * omega, zero when the motion obeys the constraint.
inline double constraint_residual(double v_y, double omega, double x_icr) noexcept { return v_y + x_icr * omega; }

// (3.88): A(q) = [-sin th, cos th, x_ICR].
inline Eigen::RowVector3d constraint_matrix(double theta, double x_icr) noexcept {
  return {-std::sin(theta), std::cos(theta), x_icr};
}

// (3.91) from c = cos(theta), s = sin(theta) (a caller that has them).
inline Matrix32 velocity_map(double c, double s, double x_icr) noexcept {
  Matrix32 S;
  S << c, x_icr * s, s, -x_icr * c, 0, 1;
  return S;
}

// (3.91): q_dot = S(q) eta, with S^T A^T = 0 (3.90).
inline Matrix32 velocity_map(double theta, double x_icr) noexcept {
  return velocity_map(std::cos(theta), std::sin(theta), x_icr);
}

// Contact points (x_i, y_i) of wheels 1..4 in the body frame (columns;
// base_params.hpp's numbering): (-a, c), (b, c), (b, -c), (-a, -c).
inline Eigen::Matrix<double, 2, 4> wheel_contact_points(const BaseParams& p) noexcept {
  const double a = p.rear_axle, b = p.front_axle, c = p.half_track;
  Eigen::Matrix<double, 2, 4> r;
  r << -a, b, b, -a, c, c, -c, -c;
  return r;
}

// Body-frame velocity [v_x, v_y] of wheel i's contact point (i = 0..3 for
// wheels 1..4) for the rigid-body velocity (v_x, v_y, omega): v + omega x p_i.
inline Eigen::Matrix<double, 2, 4> wheel_contact_velocities(const BaseParams& p, double v_x, double v_y,
                                                            double omega) noexcept {
  const Eigen::Matrix<double, 2, 4> r = wheel_contact_points(p);
  Eigen::Matrix<double, 2, 4> v;
  for (int i = 0; i < 4; ++i) v.col(i) << v_x - omega * r(1, i), v_y + omega * r(0, i);
  return v;
}

// Turning model (3.62)-(3.63), corrected: the radius of the turn
// r_d = (V_o + V_i)/(V_o - V_i) * d/2 and the speed v_d = (V_o + V_i)/2 from
// the outer and inner side speeds [m/s]; d = 2c is the track. r_d = 0 is a
// turn on the spot, r_d = inf a straight line. ModelError unless the
// speeds are finite and the track > 0 [m].
inline double turning_radius(double v_outer, double v_inner, double track) {
  require_in(v_outer, "v_outer", options::finite());
  require_in(v_inner, "v_inner", options::finite());
  require_in(track, "track", options::positive());
  if (v_outer == v_inner) return std::numeric_limits<double>::infinity();
  return (v_outer + v_inner) / (v_outer - v_inner) * track / 2;
}
// Inverse: [V_o, V_i] for a turn of radius r_d >= 0 at speed v_d
// (V_o = v_d (1 + d/(2 r_d)), V_i = v_d (1 - d/(2 r_d)); for r_d = 0 the
// speed v_d is read as the outer side speed, V_i = -V_o). ModelError unless
// radius >= 0 (or +inf), the speed is finite and the track > 0 [m].
inline Vector2 side_speeds_for_turn(double radius, double speed, double track) {
  if (!(radius >= 0.0)) require_in(radius, "radius", options::non_negative());  // +inf passes: a straight line
  require_in(speed, "speed", options::finite());
  require_in(track, "track", options::positive());
  if (std::isinf(radius)) return {speed, speed};
  if (radius == 0.0) return {speed, -speed};
  return {speed * (1 + track / (2 * radius)), speed * (1 - track / (2 * radius))};
}

}  // namespace mobman
