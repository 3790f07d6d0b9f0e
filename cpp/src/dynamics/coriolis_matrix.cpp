#include "mobman/dynamics/coriolis_matrix.hpp"

#include <array>
#include <cassert>
#include <cmath>

#include "mobman/dynamics/spatial.hpp"

namespace mobman {

using namespace spatial;

void coriolis_matrix(const ArmModel& model, const VectorRef& q, const VectorRef& qd, MatrixJ& C) noexcept {
  assert(q.size() == model.dof() && qd.size() == model.dof());
  const int n = model.dof();
  // World (base) frame quantities, Pinocchio's computeCoriolisMatrix: with
  // Y_i the composite inertia, S_i the joint motion and v_i the link velocity,
  // C = S^T (Y dS + B S) where dS_i = v_i x S_i and B_i = 1/2 (variation of
  // Y_i along v_i + (. x* Y_i v_i)); summing over subchains keeps it O(n^2).
  std::array<Matrix6d, kMaxDof> Y, B;
  std::array<Vector6d, kMaxDof> S, dS, dFdv;
  Vector6d v = Vector6d::Zero();
  Pose F = model.joint(0).placement;
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<size_t>(i);
    if (i > 0) F = F * model.joint(i).placement;
    F = rotate_z(F, std::cos(q(i)), std::sin(q(i)));
    Y[k] = inertia_matrix(to_parent(F, body_inertia(model.joint(i).link)));
    S[k] = joint_motion(F);
    v += S[k] * qd(i);
    dS[k] = motion_cross(v, S[k]);
    const Vector6d half_v = 0.5 * v;
    B[k] = inertia_variation(Y[k], half_v);
    add_force_cross_matrix(Y[k] * half_v, B[k]);
  }
  C.resize(n, n);
  for (int i = n - 1; i >= 0; --i) {
    const auto k = static_cast<size_t>(i);
    dFdv[k] = Y[k] * dS[k] + B[k] * S[k];
    for (int j = i; j < n; ++j) C(i, j) = S[k].dot(dFdv[static_cast<size_t>(j)]);
    const Vector6d Ag = Y[k] * S[k];
    const Eigen::Matrix<double, 1, 6> SB = S[k].transpose() * B[k];
    for (int j = 0; j < i; ++j) C(i, j) = Ag.dot(dS[static_cast<size_t>(j)]) + SB.dot(S[static_cast<size_t>(j)]);
    if (i > 0) {
      Y[k - 1] += Y[k];
      B[k - 1] += B[k];
    }
  }
}

}  // namespace mobman
