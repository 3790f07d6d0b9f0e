#pragma once
// PD control with gravity (and optionally friction) compensation, the
// comparison for computed torque (control/arm/computed_torque.hpp):
//   tau = K_P' e + K_D' e' + g(q) + F_hat(qd),   e = q_d - q,
// on the controller's model. No feedforward of M qdd_d or C qd: the tracking
// error of a moving reference does not vanish. For a like-for-like
// comparison the joint-space gains are the computed-torque gains scaled by
// the diagonal of the mass matrix at a configuration q0 (the start of the
// reference): K_P' = diag(M(q0)) w^2, K_D' = diag(M(q0)) 2 zeta w, so each
// joint, alone and at q0, has the same natural frequency and damping.
// Evaluated at the sample time t_k (no zero-order-hold compensation: the
// textbook law; its error is dominated by the missing feed-forward anyway).
// Follows the ArmController interface (control/arm/joint_gains.hpp).
#include "mobman/control/arm/joint_gains.hpp"

namespace mobman {

class PdGravity {
 public:
  // Keeps a copy of `model`; q0 fixes the gain scaling (see above). Throws
  // ModelError if the model has not 7 joints or q0 is not finite.
  PdGravity(ArmModel model, const JointGains& gains, const Vector7d& q0, bool friction_compensation = true);

  Vector7d step(const ArmMeasurement& y, const ArmReferenceSample& r, double t) noexcept;

  const Vector7d& kp() const noexcept { return kp_; }  // [N m / rad]
  const Vector7d& kd() const noexcept { return kd_; }  // [N m s / rad]

 private:
  ArmModel model_;
  Vector7d kp_, kd_;
  bool friction_ = true;
  VectorJ g_, f_;
};

}  // namespace mobman
