#pragma once
// A Cartesian end-effector (flange origin) reference with analytic
// derivatives: per base-frame axis i,
//   p_i(t) = centre_i + velocity_i t + amplitude_i sin(w t + phase_i),
// at a constant orientation R (base frame). The seed's (3.59),
// x = 1 + sin t, y = t, z = 2 + cos t [m], is centre (1, 0, 2), velocity
// (0, 1, 0), amplitude (1, 0, 1), phase (0, 0, pi/2), w = 1 rad/s
// (CartesianPath::seed_3_59). Its scaled versions (centre c, radius r, time
// scale w: p = c + r (sin wt, wt, cos wt)) have velocity (0, r w, 0) and
// amplitude (r, 0, r). The seed gives no orientation: R is a parameter.
#include <Eigen/Core>

#include "mobman/math/angles.hpp"
#include "mobman/model/arm_model.hpp"
#include "mobman/model/model_domain.hpp"
#include "mobman/options.hpp"

namespace mobman {

struct CartesianPath {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();     // [m]
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();   // [m/s] drift
  Eigen::Vector3d amplitude = Eigen::Vector3d::Zero();  // [m]
  Eigen::Vector3d phase = Eigen::Vector3d::Zero();      // [rad]
  double angular_frequency = 0.0;                       // w [rad/s]
  Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity();  // flange orientation, base frame

  // The literal (3.59) with the given orientation.
  static CartesianPath seed_3_59(const Eigen::Matrix3d& orientation = Eigen::Matrix3d::Identity());

  // Throws ModelError naming `where`.<field> on non-finite values, w < 0 or
  // an orientation that is not a rotation matrix (|R^T R - I| > 1e-9, det R = +1).
  void validate(const char* where = "trajectory") const;

  Eigen::Vector3d position(double t) const noexcept;
  Eigen::Vector3d velocity_at(double t) const noexcept;
  Eigen::Vector3d acceleration(double t) const noexcept;
};

// The domains of a pose as the data files give it: a position within the
// model's lengths; an angle (roll, pitch, yaw, a path's turn) within one turn
// either way.
inline options::Domain position_domain() { return options::between(-model_domain::kLength, model_domain::kLength); }
inline options::Domain one_turn_domain() { return options::between(-kTwoPi, kTwoPi); }

// A CartesianPath as the data files give it (orientation as roll, pitch, yaw).
struct CartesianPathOptions {
  Eigen::Vector3d centre = Eigen::Vector3d::Constant(kUnset);           // [m]
  Eigen::Vector3d velocity = Eigen::Vector3d::Constant(kUnset);         // [m/s]
  Eigen::Vector3d amplitude = Eigen::Vector3d::Constant(kUnset);        // [m]
  Eigen::Vector3d phase = Eigen::Vector3d::Constant(kUnset);            // [rad]
  double angular_frequency = kUnset;                                    // [rad/s]
  Eigen::Vector3d orientation_rpy = Eigen::Vector3d::Constant(kUnset);  // [rad]
  static auto fields() {
    using S = CartesianPathOptions;
    using namespace options;
    return std::make_tuple(option("centre", &S::centre, position_domain(), "c [m], base frame"),
                           option("velocity", &S::velocity, finite(), "drift v [m/s]"),
                           option("amplitude", &S::amplitude, finite(), "amplitude per axis [m]"),
                           option("phase", &S::phase, finite(), "phase per axis [rad]"),
                           option("angular_frequency", &S::angular_frequency, non_negative(), "w [rad/s]"),
                           option("orientation_rpy", &S::orientation_rpy, one_turn_domain(),
                                  "flange orientation Rz(yaw) Ry(pitch) Rx(roll) [rad]"));
  }
  CartesianPath path() const;
};

}  // namespace mobman
