#pragma once
// Computed-torque (inverse-dynamics) control of the arm, seed (3.60)-(3.61)
// corrected (docs/seed-errata.md, §3.2.7): with e = q_d - q,
//   u   = qdd_d + K_D e' + K_P e                                    (3.60, plus the feedforward qdd_d)
//   tau = M(q) u + C(q, qd) qd + g(q) + F_hat(qd)                   (3.61 with C qd, not C u)
// on the CONTROLLER's model (which may differ from the plant's: perturbed
// masses, inertias, friction). T_d of (3.61) is an unknown disturbance: it
// acts on the plant, the controller cannot cancel it. With an exact model the
// closed loop is e'' + K_D e' + K_P e = 0 per joint (K_P = w^2, K_D = 2 zeta w).
// M u + C qd + g is evaluated in one RNEA pass, rnea(q, qd, u) (identical, O(n)).
//
// Sampled-data form (hold_interval h > 0, default 0 = the continuous law):
// the loop holds tau over [t_k, t_k + h] (zero-order hold), so a law
// evaluated at t_k lags the continuous one by h/2 on average: the held
// feed-forward M u + C qd + g + F misses its own change over the interval
// (gravity alone: dg/dq qd h/2), a tracking error O(h) (measured on the
// default 25 s path at 1 kHz, rigid arm: 1.9e-5 m; 7e-8 m with the
// prediction below). With h > 0
// the law is evaluated at the state and reference predicted for the middle
// of the interval, t_k + h/2, from the measured q, qd, the commanded
// acceleration u_0 (= qdd for an exact model) and the reference's qd_d,
// qdd_d:
//   q_m = q + qd h/2 + u_0 h^2/8,  qd_m = qd + u_0 h/2,
//   q_dm = q_d + qd_d h/2 + qdd_d h^2/8,  qd_dm = qd_d + qdd_d h/2,
// which leaves an O(h^2) error (docs/seed-errata.md, §3.2.7-3.2.8).
// Follows the ArmController interface (control/arm/joint_gains.hpp).
#include "mobman/control/arm/joint_gains.hpp"
#include "mobman/dynamics/friction.hpp"

namespace mobman {

class ComputedTorque {
 public:
  // Keeps a copy of `model`. friction_compensation adds F_hat(qd) (the smooth
  // model of dynamics/friction.hpp). Throws ModelError if the model has not 7 joints.
  // hold_interval: the control period of a zero-order-hold loop [s] (>= 0, 0: no prediction).
  ComputedTorque(ArmModel model, const JointGains& gains, bool friction_compensation = true,
                 double hold_interval = 0.0);

  Vector7d step(const ArmMeasurement& y, const ArmReferenceSample& r, double t) noexcept;

  const ArmModel& model() const noexcept { return model_; }
  const JointGains& gains() const noexcept { return gains_; }

 private:
  ArmModel model_;
  JointGains gains_;
  bool friction_ = true;
  double half_ = 0.0;  // h / 2
  VectorJ tau_, f_;
};

}  // namespace mobman
