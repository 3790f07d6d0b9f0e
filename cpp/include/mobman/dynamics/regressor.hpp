#pragma once
// The dynamics are linear in the parameters (seed 3.56): tau + F(qd) =
// Y(q, qd, qdd) pi. Parameter vector pi (dynamic_parameters), length 13 n:
//   pi[10 i .. 10 i + 9]: link i's standard inertial parameters, Pinocchio's
//     order (Inertia::toDynamicParameters): m, m c_x, m c_y, m c_z, I_xx, I_xy,
//     I_yy, I_xz, I_yz, I_zz, with c the CoM and I the inertia about the
//     link-frame origin (I_c + m [c]x^T [c]x), link-frame axes;
//   pi[10 n + 3 k .. 10 n + 3 k + 2]: joint k's friction b_v, b_d, b_s (3.57),
//     for which the Stribeck and smoothing velocities are known constants.
// Y is n x 13 n: its first 10 n columns are Pinocchio's joint torque
// regressor. Hot path: no allocation, noexcept.
#include "mobman/dynamics/friction.hpp"

namespace mobman {

inline constexpr int kInertialParameters = 10;  // per link
inline constexpr int kFrictionParameters = 3;   // per joint
inline constexpr int kParametersPerJoint = kInertialParameters + kFrictionParameters;

using RegressorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxDof, kParametersPerJoint * kMaxDof>;
static_assert(kParametersPerJoint * kMaxDof == kMaxParameters, "fwd.hpp: kMaxParameters");

void regressor(const ArmModel& model, const VectorRef& q, const VectorRef& qd, const VectorRef& qdd, RegressorMatrix& Y,
               const Environment& env = Environment{}, FrictionModel friction = FrictionModel::kExact) noexcept;

// pi of the model (length 13 n), in the order above.
ParameterVector dynamic_parameters(const ArmModel& model) noexcept;

}  // namespace mobman
