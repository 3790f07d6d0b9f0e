#include "mobman/dynamics/coriolis_matrix.hpp"

#include <array>
#include <cassert>

#include "link_frames.hpp"
#include "mobman/spatial/inertia.hpp"

namespace mobman {

using namespace spatial;

namespace {

template <class K>
void coriolis_kernel(const ArmModel& model, const double* q, const VectorRef& qd, MatrixJ& C) noexcept {
  constexpr int kCap = chain::kCapacity<K::N>;
  const int n = chain::dof<K::N>(model);
  const chain::Trig<K::N> t(model, q);
  // World (base) frame quantities, Pinocchio's computeCoriolisMatrix: with
  // Y_i the composite inertia, S_i the joint motion and v_i the link velocity,
  // C = S^T (Y dS + B S) where dS_i = v_i x S_i and B_i = 1/2 (variation of
  // Y_i along v_i + (. x* Y_i v_i)); summing over subchains keeps it O(n^2).
  // Y and B are kept in their structured forms (spatial.hpp).
  std::array<BodyInertia, kCap> Y;
  std::array<InertiaVariation, kCap> B;
  std::array<Vector6d, kCap> S, dS, dFdv;
  Vector6d v = Vector6d::Zero();
  chain::for_each_link_frame<K>(model, t, [&](int i, const Pose& F) {
    const auto k = static_cast<size_t>(i);
    Y[k] = to_parent(F, model.link_inertia(i));
    S[k] = joint_motion(F);
    v += S[k] * qd(i);
    dS[k] = motion_cross(v, S[k]);
    B[k] = InertiaVariation(Y[k], 0.5 * v);
  });
  C.resize(n, n);
  for (int i = n - 1; i >= 0; --i) {
    const auto k = static_cast<size_t>(i);
    dFdv[k] = Y[k] * dS[k] + B[k] * S[k];
    for (int j = i; j < n; ++j) C(i, j) = S[k].dot(dFdv[static_cast<size_t>(j)]);
    const Vector6d Ag = Y[k] * S[k];
    const Vector6d SB = B[k].transpose_times(S[k]);  // (S^T B)^T
    for (int j = 0; j < i; ++j) C(i, j) = Ag.dot(dS[static_cast<size_t>(j)]) + SB.dot(S[static_cast<size_t>(j)]);
    if (i > 0) {
      Y[k - 1] += Y[k];
      B[k - 1] += B[k];
    }
  }
}

}  // namespace

void coriolis_matrix(const ArmModel& model, const VectorRef& q, const VectorRef& qd, MatrixJ& C) noexcept {
  assert(q.size() == model.dof() && qd.size() == model.dof());
  chain::dispatch(model, [&](auto K) { coriolis_kernel<decltype(K)>(model, q.data(), qd, C); });
}

}  // namespace mobman
