#pragma once
// Internal: what the dynamics kernels share with the kinematics chain
// (kinematics/chain.hpp): all sines and cosines first (sincos.hpp), the joint
// count as a template parameter (7 and 6 dispatched at run time) so that the
// recursions unroll, and for the base-frame kernels (mass_matrix,
// coriolis_matrix, rnea_derivatives) the link frames from the chain's
// 4-vector frames and its cheaper step for placements about x.
#include "../kinematics/chain.hpp"

namespace mobman::chain {

// Calls on_link(i, L_i) for i = 0..n-1 with link i's frame in the base frame,
// L_i = F_{i-1} Rz(q_i) (F_{-1} = P_0; chain.hpp's F_i is joint i+1's frame).
template <class K, class OnLink>
MOBMAN_CHAIN_INLINE void for_each_link_frame(const ArmModel& model, const Trig<K::N>& t, OnLink&& on_link) noexcept {
  const int n = dof<K::N>(model);
  Frame4 F = Frame4::from(model.joint(0).placement);
  for (int i = 0; i < n; ++i) {
    const double c = t.c[i], s = t.s[i];
    Pose L;  // rotate_z(F, c, s)
    L.R.col(0) = (c * F.c[0] + s * F.c[1]).head<3>();
    L.R.col(1) = (c * F.c[1] - s * F.c[0]).head<3>();
    L.R.col(2) = F.c[2].head<3>();
    L.p = F.c[3].head<3>();
    on_link(i, L);
    if (i + 1 < n) F = step<K>(F, c, s, model.joint(i + 1).placement);
  }
}

// f(K{}) with a kernel for this model's joint count only (7, 6, any): for the
// link-frame recursions (rnea, forward_dynamics_aba, kinetic_energy,
// regressor), whose link-to-link transforms X_i = P_{i-1} Rz(q_i) are dense
// 3x3 products either way (structured products for placements about x were
// measured slower: they do not vectorise).
template <class F>
inline decltype(auto) dispatch_dof(const ArmModel& model, F&& f) noexcept {
  return dispatch_joint_count<false>(model, f);
}

}  // namespace mobman::chain
