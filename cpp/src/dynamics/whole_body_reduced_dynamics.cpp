#include "mobman/dynamics/whole_body_reduced_dynamics.hpp"

#include <cassert>

#include "mobman/base/wheel_friction.hpp"
#include "mobman/dynamics/whole_body_mass_matrix.hpp"
#include "mobman/dynamics/whole_body_rnea.hpp"

namespace mobman {

void constrained_velocity(const MobileManipulator& model, const VectorRef& eta, WholeBodyVelocity& nu) noexcept {
  const int n = model.arm_dof();
  assert(eta.size() == n + 2);
  nu.resize(n + 3);
  nu << eta(0), -model.base().x_icr * eta(1), eta(1), eta.tail(n);
}

namespace {

// S^T f for a vector over nu: the base rows (f_x, f_y, m_z) -> (f_x, -x_icr f_y + m_z).
template <class In, class Out>
void project(double x_icr, const In& f, Out& out) {
  const auto n = f.size() - 3;
  out.resize(n + 2);
  out << f(0), -x_icr * f(1) + f(2), f.tail(n);
}

}  // namespace

void whole_body_reduced_dynamics(const MobileManipulator& model, const VectorRef& q, const VectorRef& eta,
                                 const VectorRef& eta_dot, WholeBodyReducedDynamics& out,
                                 FrictionModel joint_friction) noexcept {
  const int n = model.arm_dof();
  const BaseParams& p = model.base();
  const double x = p.x_icr;
  WholeBodyVelocity nu, nud, tau, g;
  constrained_velocity(model, eta, nu);
  constrained_velocity(model, eta_dot, nud);
  // Mbar = S^T M S: S is the identity but for v_y = -x omega.
  WholeBodyMassMatrix M;
  MomentumMatrix A;
  whole_body_mass_matrix(model, q, M, A);
  const WholeBodyMassMatrix::ColXpr vy_col = M.col(1);
  WholeBodyMassMatrix MS(n + 3, n + 2);  // M S
  MS << M.col(0), M.col(2) - x * vy_col, M.rightCols(n);
  out.M.resize(n + 2, n + 2);
  out.M.row(0) = MS.row(0);
  out.M.row(1) = MS.row(2) - x * MS.row(1);
  out.M.bottomRows(n) = MS.bottomRows(n);
  // Cbar eta from h without gravity; the loads from the support at (eta, eta_d),
  // which grows from its value at nud = 0 by A nud (the momentum's rate).
  const WholeBodyVelocity zero = WholeBodyVelocity::Zero(n + 3);
  WholeBodyWrenches w;
  whole_body_rnea(model, q, zero, zero, g);
  whole_body_rnea(model, q, nu, zero, tau, w);
  project(x, WholeBodyVelocity(tau - g), out.C_eta);
  w.support.f += A.topRows<3>() * nud;
  w.support.n += A.bottomRows<3>() * nud;
  out.loads = wheel_loads(p, w.support);
  const GroundResistance r = ground_resistance(p, nu(0), nu(1), nu(2), out.loads.normal);
  VectorJ F;
  friction(model.arm(), eta.tail(n), F, joint_friction);
  WholeBodyVelocity resist(n + 3);
  resist << r.longitudinal, r.lateral, r.moment, g.tail(n) + F;
  project(x, resist, out.R);
  out.B.setZero(n + 2, n + 2);
  out.B.topLeftCorner<2, 2>() << 1.0, 1.0, -p.half_track, p.half_track;
  out.B.topLeftCorner<2, 2>() /= p.wheel_radius;
  out.B.bottomRightCorner(n, n).setIdentity();
}

}  // namespace mobman
