#include "mobman/kinematics/jacobian.hpp"

#include <cassert>

#include "chain.hpp"

namespace mobman {
namespace {

using chain::set_column;

// Base-frame columns re-expressed in the tip frame (R: tip orientation).
inline void rotate_to_tip(Jacobian& J, const Eigen::Matrix3d& R) noexcept {
  const Eigen::Matrix3d Rt = R.transpose();
  for (int i = 0; i < J.cols(); ++i) {
    J.col(i).head<3>() = Rt * J.col(i).head<3>().eval();
    J.col(i).tail<3>() = Rt * J.col(i).tail<3>().eval();
  }
}

template <class K>
void jacobian_n(const ArmModel& model, const double* q, Jacobian& J, JacobianFrame frame) noexcept {
  const int n = chain::dof<K::N>(model);
  // Joint axes and origins as the chain goes; the tip is known only at the end.
  Eigen::Vector4d z[chain::kCapacity<K::N>], o[chain::kCapacity<K::N>];
  const chain::Frame4 tip = chain::run<K>(model, q, [&](int i, const chain::Frame4& F) {
    if (i < n) {
      z[i] = F.c[2];
      o[i] = F.c[3];
    }
  });
  J.resize(6, n);
  for (int i = 0; i < n; ++i) set_column(J, i, z[i], tip.c[3] - o[i]);
  if (frame == JacobianFrame::kTip) rotate_to_tip(J, tip.pose().R);
}

}  // namespace

void jacobian_from_frames(int dof, const FrameArray& frames, Jacobian& J, JacobianFrame frame) noexcept {
  J.resize(6, dof);
  const Pose& tip = frames[static_cast<size_t>(dof)];
  for (int i = 0; i < dof; ++i) {
    const Pose& F = frames[static_cast<size_t>(i)];
    Eigen::Vector4d z, d;
    z << F.R.col(2), 0.0;
    d << tip.p - F.p, 0.0;
    set_column(J, i, z, d);
  }
  if (frame == JacobianFrame::kTip) rotate_to_tip(J, tip.R);
}

void jacobian(const ArmModel& model, const Eigen::Ref<const Eigen::VectorXd>& q, Jacobian& J,
              JacobianFrame frame) noexcept {
  assert(q.size() == model.dof());
  chain::dispatch(model, [&](auto K) { jacobian_n<decltype(K)>(model, q.data(), J, frame); });
}

}  // namespace mobman
