#include "mobman/kinematics/whole_body_jacobian.hpp"

#include <cassert>
#include <cmath>

#include "mobman/base/skid_steer_kinematics.hpp"
#include "mobman/kinematics/jacobian.hpp"
#include "mobman/kinematics/jacobian_derivative.hpp"
#include "mobman/kinematics/whole_body_forward_kinematics.hpp"

namespace mobman {
namespace {

// The arm's part, in world coordinates: its Jacobian rotated by R_WA, and the
// end-effector's position relative to the base frame's origin, r = p_E - p_B.
struct ArmInWorld {
  Jacobian J;
  Eigen::Vector3d r;
};

void arm_in_world(const MobileManipulator& model, const VectorRef& q, ArmInWorld& out) noexcept {
  const int n = model.arm_dof();
  FrameArray frames;
  joint_frames(model.arm(), q.tail(n), frames);
  jacobian_from_frames(n, frames, out.J, JacobianFrame::kBase);
  const Pose A = arm_base_pose(model, q);
  out.J.topRows<3>() = A.R * out.J.topRows<3>();
  out.J.bottomRows<3>() = A.R * out.J.bottomRows<3>();
  out.r = A * frames[static_cast<size_t>(n)].p;
  out.r.x() -= q(0);
  out.r.y() -= q(1);
}

}  // namespace

void holonomic_jacobian(const MobileManipulator& model, const VectorRef& q, HolonomicJacobian& J) noexcept {
  assert(q.size() == model.configuration_size());
  ArmInWorld arm;
  arm_in_world(model, q, arm);
  J.resize(6, model.configuration_size());
  J.leftCols<3>().setZero();
  J(0, 0) = 1.0;
  J(1, 1) = 1.0;
  J(0, 2) = -arm.r.y();  // e_z x r
  J(1, 2) = arm.r.x();
  J(5, 2) = 1.0;
  J.rightCols(model.arm_dof()) = arm.J;
}

void whole_body_jacobian(const MobileManipulator& model, const VectorRef& q, WholeBodyJacobian& Jn) noexcept {
  assert(q.size() == model.configuration_size());
  ArmInWorld arm;
  arm_in_world(model, q, arm);
  const Matrix32 S = velocity_map(q(2), model.base().x_icr);
  // [x', y', beta'] = S [v, omega]: the base columns of J times S.
  Jn.resize(6, model.input_size());
  Jn.leftCols<2>().setZero();
  for (int k = 0; k < 2; ++k) {
    Jn(0, k) = S(0, k) - arm.r.y() * S(2, k);
    Jn(1, k) = S(1, k) + arm.r.x() * S(2, k);
    Jn(5, k) = S(2, k);
  }
  Jn.rightCols(model.arm_dof()) = arm.J;
}

Vector6d whole_body_jacobian_derivative_times_velocity(const MobileManipulator& model, const VectorRef& q,
                                                       const VectorRef& eta) noexcept {
  assert(q.size() == model.configuration_size() && eta.size() == model.input_size());
  const int n = model.arm_dof();
  const auto q_a = q.tail(n);
  const auto qd_a = eta.tail(n);
  const double omega = eta(1);
  ArmInWorld arm;
  arm_in_world(model, q, arm);
  const Matrix32 S = velocity_map(q(2), model.base().x_icr);
  const Eigen::Vector3d v_base(S(0, 0) * eta(0) + S(0, 1) * omega, S(1, 0) * eta(0) + S(1, 1) * omega, 0.0);
  const Eigen::Vector3d w_base(0.0, 0.0, omega);
  const Eigen::Vector3d v_arm = arm.J.topRows<3>() * qd_a, w_arm = arm.J.bottomRows<3>() * qd_a;
  const Eigen::Matrix3d R = arm_base_pose(model, q).R;
  const Vector6d arm_bias = jacobian_derivative_times_velocity(model.arm(), q_a, qd_a);
  // Differentiating v_E = v_B + w_B x r + R v_a and w_E = w_B + R w_a with eta
  // constant: the base's body velocity turns with it (v_B' = w_B x v_B),
  // r' = w_B x r + R v_a, R' = [w_B]x R.
  Vector6d a;
  a.head<3>() = w_base.cross(v_base) + w_base.cross(w_base.cross(arm.r)) + 2.0 * w_base.cross(v_arm) +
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
