#include "mobman/kinematics/whole_body_jacobian.hpp"

#include <cassert>
#include <cmath>

#include "mobman/base/skid_steer_kinematics.hpp"
#include "mobman/kinematics/jacobian_derivative.hpp"
#include "mobman/kinematics/whole_body_forward_kinematics.hpp"
#include "whole_body_chain.hpp"

namespace mobman {
namespace {

// The arm's columns of J and J_n in the world, written from column `first`
// of J; returns the end-effector's frame and beta's cosine and sine
// (whole_body_chain.hpp).
template <class Matrix>
chain::Frame4 arm_columns(const MobileManipulator& model, const VectorRef& q, Matrix& J, int first,
                          chain::BaseHeading& base) noexcept {
  return chain::dispatch(model.arm(), [&](auto K) {
    return chain::arm_columns_in_world<decltype(K)>(model, q.data(), J, first, base);
  });
}

// r = p_E - p_B: the lever of the base's rotation.
Eigen::Vector3d lever(const chain::Frame4& tip, const chain::BaseHeading& base) noexcept {
  return {tip.c[3](0) - base.x, tip.c[3](1) - base.y, tip.c[3](2)};
}

// J_n into Jn; returns the end-effector's frame.
chain::Frame4 input_jacobian(const MobileManipulator& model, const VectorRef& q, WholeBodyJacobian& Jn) noexcept {
  assert(q.size() == model.configuration_size());
  Jn.resize(6, model.input_size());
  chain::BaseHeading base;
  const chain::Frame4 tip = arm_columns(model, q, Jn, 2, base);
  const Eigen::Vector3d r = lever(tip, base);
  const Matrix32 S = velocity_map(base.c, base.s, model.base().x_icr);
  // [x', y', beta'] = S [v, omega]: the base columns of J times S.
  Jn.leftCols<2>().setZero();
  for (int k = 0; k < 2; ++k) {
    Jn(0, k) = S(0, k) - r.y() * S(2, k);
    Jn(1, k) = S(1, k) + r.x() * S(2, k);
    Jn(5, k) = S(2, k);
  }
  return tip;
}

}  // namespace

void holonomic_jacobian(const MobileManipulator& model, const VectorRef& q, HolonomicJacobian& J) noexcept {
  assert(q.size() == model.configuration_size());
  J.resize(6, model.configuration_size());
  chain::BaseHeading base;
  const Eigen::Vector3d r = lever(arm_columns(model, q, J, 3, base), base);
  J.leftCols<3>().setZero();
  J(0, 0) = 1.0;
  J(1, 1) = 1.0;
  J(0, 2) = -r.y();  // e_z x r
  J(1, 2) = r.x();
  J(5, 2) = 1.0;
}

void whole_body_jacobian(const MobileManipulator& model, const VectorRef& q, WholeBodyJacobian& Jn) noexcept {
  input_jacobian(model, q, Jn);
}

void whole_body_jacobian(const MobileManipulator& model, const VectorRef& q, WholeBodyJacobian& Jn,
                         Pose& end_effector) noexcept {
  end_effector = input_jacobian(model, q, Jn).pose();
}

Vector6d whole_body_jacobian_derivative_times_velocity(const MobileManipulator& model, const VectorRef& q,
                                                       const VectorRef& eta) noexcept {
  assert(q.size() == model.configuration_size() && eta.size() == model.input_size());
  const int n = model.arm_dof();
  const auto q_a = q.tail(n);
  const auto qd_a = eta.tail(n);
  const double omega = eta(1);
  Jacobian J_arm(6, n);  // in the world
  chain::BaseHeading base;
  const Eigen::Vector3d r = lever(arm_columns(model, q, J_arm, 0, base), base);
  const Matrix32 S = velocity_map(base.c, base.s, model.base().x_icr);
  const Eigen::Vector3d v_base(S(0, 0) * eta(0) + S(0, 1) * omega, S(1, 0) * eta(0) + S(1, 1) * omega, 0.0);
  const Eigen::Vector3d w_base(0.0, 0.0, omega);
  const Eigen::Vector3d v_arm = J_arm.topRows<3>() * qd_a, w_arm = J_arm.bottomRows<3>() * qd_a;
  const Eigen::Matrix3d R = arm_base_pose(model, q).R;
  const Vector6d arm_bias = jacobian_derivative_times_velocity(model.arm(), q_a, qd_a);
  // Differentiating v_E = v_B + w_B x r + R v_a and w_E = w_B + R w_a with eta
  // constant: the base's body velocity turns with it (v_B' = w_B x v_B),
  // r' = w_B x r + R v_a, R' = [w_B]x R.
  Vector6d a;
  a.head<3>() = w_base.cross(v_base) + w_base.cross(w_base.cross(r)) + 2.0 * w_base.cross(v_arm) +
                R * arm_bias.head<3>();
  a.tail<3>() = w_base.cross(w_arm) + R * arm_bias.tail<3>();
  return a;
}

void configuration_rate(const MobileManipulator& model, const VectorRef& q, const VectorRef& eta,
                        WholeBodyConfiguration& q_dot) noexcept {
  assert(q.size() == model.configuration_size() && eta.size() == model.input_size());
  q_dot.resize(model.configuration_size());
  q_dot.head<3>() = velocity_map(q(2), model.base().x_icr) * eta.head<2>();
  q_dot.tail(model.arm_dof()) = eta.tail(model.arm_dof());
}

}  // namespace mobman
