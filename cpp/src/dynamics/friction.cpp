#include "mobman/dynamics/friction.hpp"

#include <cassert>
#include <cmath>

namespace mobman {
namespace {

double sign_function(double qd, const JointFriction& p, FrictionModel kind) noexcept {
  if (kind == FrictionModel::kSmooth) return std::tanh(qd / p.smoothing_velocity);
  return static_cast<double>((qd > 0.0) - (qd < 0.0));
}

// exp(-|qd| / eps): the Stribeck weight; eps = 0 means no Stribeck term.
double stribeck(double qd, const JointFriction& p) noexcept {
  return p.stribeck_velocity > 0.0 ? std::exp(-std::abs(qd) / p.stribeck_velocity) : 0.0;
}

}  // namespace

Eigen::Vector3d friction_basis(const JointFriction& p, double qd, FrictionModel kind) noexcept {
  const double s = sign_function(qd, p, kind), e = stribeck(qd, p);
  // b_d + (b_s - b_d) e = b_d (1 - e) + b_s e
  return Eigen::Vector3d(qd, s * (1.0 - e), s * e);
}

void friction(const ArmModel& model, const VectorRef& qd, VectorJ& F, FrictionModel kind) noexcept {
  assert(qd.size() == model.dof());
  F.resize(model.dof());
  for (int k = 0; k < model.dof(); ++k) {
    const JointFriction& p = model.joint(k).friction;
    F(k) = Eigen::Vector3d(p.viscous, p.coulomb, p.static_friction).dot(friction_basis(p, qd(k), kind));
  }
}

void friction_derivative(const ArmModel& model, const VectorRef& qd, VectorJ& dF, FrictionModel kind) noexcept {
  assert(qd.size() == model.dof());
  dF.resize(model.dof());
  for (int k = 0; k < model.dof(); ++k) {
    const JointFriction& p = model.joint(k).friction;
    const double v = qd(k), s = sign_function(v, p, kind), e = stribeck(v, p);
    // d/dv [s (b_d + (b_s - b_d) e)] = s' (...) + s (b_s - b_d) e' with
    // e' = -sgn(v) e / eps and s = tanh(v/delta), s' = (1 - s^2)/delta.
    const double ds = kind == FrictionModel::kSmooth ? (1.0 - s * s) / p.smoothing_velocity : 0.0;
    const double sg = static_cast<double>((v > 0.0) - (v < 0.0));
    const double de = p.stribeck_velocity > 0.0 ? -sg * e / p.stribeck_velocity : 0.0;
    dF(k) = p.viscous + ds * (p.coulomb + (p.static_friction - p.coulomb) * e) +
            s * (p.static_friction - p.coulomb) * de;
  }
}

}  // namespace mobman
