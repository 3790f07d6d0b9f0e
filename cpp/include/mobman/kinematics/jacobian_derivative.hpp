#pragma once
// The velocity-product term of the tip acceleration: Jdot(q, qd) qd, so that
// the tip's spatial acceleration (base frame, tip origin) is
//   [a; alpha] = J(q) qdd + Jdot(q, qd) qd.
// Analytic (no differencing): with z_i, o_i joint i's axis and origin, p the
// tip origin, w_i = sum_{j<i} z_j qd_j the angular velocity of the link that
// carries axis i, column i of J is [z_i x (p - o_i); z_i], and
//   d/dt z_i = w_i x z_i,  d/dt o_i = sum_{j<i} z_j qd_j x (o_i - o_j),  d/dt p = J_v qd.
// Hot path: no allocation, noexcept.
#include "mobman/kinematics/forward_kinematics.hpp"

namespace mobman {

// q, qd: model.dof() entries. Returns [Jdot_v qd; Jdot_w qd] in base coordinates.
Eigen::Matrix<double, 6, 1> jacobian_derivative_times_velocity(const ArmModel& model,
                                                               const Eigen::Ref<const Eigen::VectorXd>& q,
                                                               const Eigen::Ref<const Eigen::VectorXd>& qd) noexcept;

}  // namespace mobman
