#include "mobman/dynamics/whole_body_forward_dynamics.hpp"

#include <Eigen/Cholesky>

#include "mobman/dynamics/whole_body_mass_matrix.hpp"
#include "mobman/dynamics/whole_body_rnea.hpp"

namespace mobman {

bool whole_body_forward_dynamics(const MobileManipulator& model, const VectorRef& q, const VectorRef& nu,
                                 const VectorRef& tau, WholeBodyVelocity& nud) noexcept {
  WholeBodyMassMatrix M;
  whole_body_mass_matrix(model, q, M);
  WholeBodyVelocity h;
  whole_body_nonlinear_effects(model, q, nu, h);
  const Eigen::LLT<Eigen::Ref<WholeBodyMassMatrix>> llt(M);  // in place
  if (llt.info() != Eigen::Success) return false;
  nud = tau - h;
  llt.solveInPlace(nud);
  return true;
}

}  // namespace mobman
