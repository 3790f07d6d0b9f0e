#include "mobman/kinematics/forward_kinematics.hpp"

#include <cassert>

#include "chain.hpp"

namespace mobman {

Pose forward_kinematics(const ArmModel& model, const Eigen::Ref<const Eigen::VectorXd>& q) noexcept {
  assert(q.size() == model.dof());
  return chain::dispatch(model, [&](auto K) {
    return chain::run<decltype(K)>(model, q.data(), [](int, const chain::Frame4&) {}).pose();
  });
}

void joint_frames(const ArmModel& model, const Eigen::Ref<const Eigen::VectorXd>& q, FrameArray& frames) noexcept {
  assert(q.size() == model.dof());
  chain::dispatch(model, [&](auto K) {
    chain::run<decltype(K)>(model, q.data(), [&](int i, const chain::Frame4& F) {
      frames[static_cast<size_t>(i)] = F.pose();
    });
  });
}

}  // namespace mobman
