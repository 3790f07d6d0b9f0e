#include "mobman/control/arm/computed_torque.hpp"

#include <cmath>
#include <string>

#include "mobman/dynamics/rnea.hpp"

namespace mobman {

ComputedTorque::ComputedTorque(ArmModel model, const JointGains& gains, bool friction_compensation,
                               double hold_interval)
    : model_(std::move(model)), gains_(gains), friction_(friction_compensation), half_(hold_interval / 2), tau_(7),
      f_(7) {
  require_seven_joints(model_, "ComputedTorque");
  gains.check("gains");
  if (!(std::isfinite(hold_interval) && hold_interval >= 0))
    throw ModelError("ComputedTorque: hold_interval must be finite and >= 0 s, got " + std::to_string(hold_interval));
}

Vector7d ComputedTorque::step(const ArmMeasurement& y, const ArmReferenceSample& r, double /*t*/) noexcept {
  Vector7d u = r.qdd + gains_.kd.cwiseProduct(r.qd - y.qd) + gains_.kp.cwiseProduct(r.q - y.q);
  Vector7d q = y.q, qd = y.qd;
  if (half_ > 0) {  // the law at the middle of the hold interval (see the header)
    const double h = half_, h2 = half_ * half_ / 2;
    q += h * y.qd + h2 * u;
    qd += h * u;
    const Vector7d q_d = r.q + h * r.qd + h2 * r.qdd, qd_d = r.qd + h * r.qdd;
    u = r.qdd + gains_.kd.cwiseProduct(qd_d - qd) + gains_.kp.cwiseProduct(q_d - q);
  }
  rnea(model_, q, qd, u, tau_);  // M(q) u + C(q, qd) qd + g(q)
  Vector7d tau = tau_;
  if (friction_) {
    friction(model_, qd, f_, FrictionModel::kSmooth);
    tau += f_;
  }
  return tau;
}

}  // namespace mobman
