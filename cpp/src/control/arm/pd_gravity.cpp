#include "mobman/control/arm/pd_gravity.hpp"

#include "mobman/dynamics/friction.hpp"
#include "mobman/dynamics/gravity.hpp"
#include "mobman/dynamics/mass_matrix.hpp"

namespace mobman {

PdGravity::PdGravity(ArmModel model, const JointGains& gains, const Vector7d& q0, bool friction_compensation)
    : model_(std::move(model)), friction_(friction_compensation), g_(7), f_(7) {
  require_seven_joints(model_, "PdGravity");
  gains.check("gains");
  if (!q0.allFinite()) throw ModelError("PdGravity: q0 must be finite");
  MatrixJ M;
  mass_matrix(model_, q0, M);
  const Vector7d m = M.diagonal();
  kp_ = m.cwiseProduct(gains.kp);
  kd_ = m.cwiseProduct(gains.kd);
}

Vector7d PdGravity::step(const ArmMeasurement& y, const ArmReferenceSample& r, double /*t*/) noexcept {
  gravity(model_, y.q, g_);
  Vector7d tau = kp_.cwiseProduct(r.q - y.q) + kd_.cwiseProduct(r.qd - y.qd) + Vector7d(g_);
  if (friction_) {
    friction(model_, y.qd, f_, FrictionModel::kSmooth);
    tau += f_;
  }
  return tau;
}

}  // namespace mobman
