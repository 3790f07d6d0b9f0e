#pragma once
// Kinematic tracking law of the skid-steer base (seed 3.126-3.127, Fig 3.23):
// eta_c = f(e, eta_d, K), after Kanayama, Kimura, Miyazaki and Noguchi,
// "A stable tracking control method for an autonomous mobile robot",
// ICRA 1990, applied to the base's guide point G = (x_ICR, 0) in the body
// frame, which moves exactly like a unicycle under the constraint (3.87)
// (G_dot = v_x (cos th, sin th)); cf. Kozlowski & Pazderski 2004, who
// track the same point. With the error of G in the body frame
//   e_x, e_y = R(th)^T (G_d - G),  e_th = wrap(th_d - th),
// the law is
//   v_c = v_d cos e_th + k_x e_x,   w_c = w_d + v_d (k_y e_y + k_th sin e_th).
// V = (e_x^2 + e_y^2)/2 + (1 - cos e_th)/k_y gives, for eta = eta_c,
//   V_dot = -k_x e_x^2 - (v_d k_th / k_y) sin^2 e_th <= 0,
// and for v_d > 0 bounded away from 0, bounded w_d and k_x, k_y, k_th > 0
// the origin is uniformly asymptotically stable (docs/base.md).
#include <Eigen/Core>
#include <cmath>
#include <string>

#include "mobman/math/angles.hpp"
#include "mobman/options.hpp"
#include "mobman/model/parameter_check.hpp"
#include "mobman/references/base_reference_sample.hpp"

namespace mobman {

struct KinematicTrackingGains {
  double k_x = kUnset;      // [1/s]
  double k_y = kUnset;      // [1/m^2]
  double k_theta = kUnset;  // [1/m]
  static auto fields() {
    using S = KinematicTrackingGains;
    using namespace options;
    return std::make_tuple(option("k_x", &S::k_x, positive(), "along-track gain [1/s]"),
                           option("k_y", &S::k_y, positive(), "cross-track gain [1/m^2]"),
                           option("k_theta", &S::k_theta, positive(), "heading gain [1/m]"));
  }
};

class KinematicTracking {
 public:
  KinematicTracking() = default;
  KinematicTracking(const KinematicTrackingGains& g, double x_icr) : g_(g), x_icr_(x_icr) {
    validate(g_, "controller");
    require_in(x_icr, "x_icr", options::finite());
  }

  // [e_x, e_y, e_th]: the guide point's error in the body frame and the heading error.
  Eigen::Vector3d error(const Eigen::Vector3d& q, const Eigen::Vector3d& q_d) const noexcept {
    const double c = std::cos(q(2)), s = std::sin(q(2));
    const Eigen::Vector2d G = q.head<2>() + x_icr_ * Eigen::Vector2d(c, s);
    const Eigen::Vector2d Gd = q_d.head<2>() + x_icr_ * Eigen::Vector2d(std::cos(q_d(2)), std::sin(q_d(2)));
    const Eigen::Vector2d d = Gd - G;
    return {c * d.x() + s * d.y(), -s * d.x() + c * d.y(), wrap_angle(q_d(2) - q(2))};
  }

  // eta_c = [v_c, w_c] (3.127).
  Eigen::Vector2d command(const Eigen::Vector3d& q, const BaseReferenceSample& r) const noexcept {
    const Eigen::Vector3d e = error(q, r.q);
    const double vd = r.eta(0);
    return {vd * std::cos(e(2)) + g_.k_x * e(0), r.eta(1) + vd * (g_.k_y * e(1) + g_.k_theta * std::sin(e(2)))};
  }

  const KinematicTrackingGains& gains() const noexcept { return g_; }

 private:
  KinematicTrackingGains g_;
  double x_icr_ = 0;
};

}  // namespace mobman
