#include "mobman/dynamics/whole_body_rnea.hpp"

#include <cassert>

#include "mobman/spatial/inertia.hpp"

namespace mobman {

using namespace spatial;

void whole_body_rnea(const MobileManipulator& model, const VectorRef& q, const VectorRef& nu, const VectorRef& nud,
                     WholeBodyVelocity& tau, WholeBodyWrenches& wrenches) noexcept {
  const int n = model.arm_dof();
  assert(q.size() == n + 3 && nu.size() == n + 3 && nud.size() == n + 3);
  const Pose& X = model.mount();  // A in B
  const Motion v{Vector3d(nu(0), nu(1), 0.0), Vector3d(0.0, 0.0, nu(2))};
  const Motion a{Vector3d(nud(0), nud(1), 0.0), Vector3d(0.0, 0.0, nud(2))};
  // The arm rides on A: its RNEA with A's motion and gravity in A's axes.
  Environment env;
  env.gravity.noalias() = X.R.transpose() * model.gravity();
  const Motion vA = to_child(X, v), aA = to_child(X, a);
  env.base = BaseMotion{vA.v, vA.w, aA.v, aA.w};
  VectorJ tau_a;
  Force on_arm;  // exerted by the base on the arm, about A's origin, in A
  rnea(model.arm(), q.tail(n), nu.tail(n), nud.tail(n), tau_a, env, on_arm);
  // The base body (Featherstone 5.3, gravity as an upward acceleration), plus the arm's load.
  const BodyInertia& I = model.base_inertia();
  const Motion ag{a.v - model.gravity(), a.w};
  Force f = I * ag;
  f += cross(v, I * Motion{v.v, v.w});
  f += to_parent(X, on_arm);
  tau.resize(n + 3);
  tau << f.f.x(), f.f.y(), f.n.z(), tau_a;
  wrenches.mount = Force{-on_arm.f, -on_arm.n};
  wrenches.support = f;
}

void whole_body_rnea(const MobileManipulator& model, const VectorRef& q, const VectorRef& nu, const VectorRef& nud,
                     WholeBodyVelocity& tau) noexcept {
  WholeBodyWrenches unused;
  whole_body_rnea(model, q, nu, nud, tau, unused);
}

void whole_body_nonlinear_effects(const MobileManipulator& model, const VectorRef& q, const VectorRef& nu,
                                  WholeBodyVelocity& h) noexcept {
  WholeBodyVelocity zero = WholeBodyVelocity::Zero(nu.size());
  whole_body_rnea(model, q, nu, zero, h);
}

}  // namespace mobman
