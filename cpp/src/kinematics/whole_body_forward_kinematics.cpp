#include "mobman/kinematics/whole_body_forward_kinematics.hpp"

#include <cassert>
#include <cmath>

#include "whole_body_chain.hpp"

namespace mobman {

Pose base_pose(double x, double y, double beta) noexcept {
  const double c = std::cos(beta), s = std::sin(beta);
  Pose B;
  B.R << c, -s, 0, s, c, 0, 0, 0, 1;
  B.p << x, y, 0.0;
  return B;
}

Pose arm_base_pose(const MobileManipulator& model, const VectorRef& q) noexcept {
  assert(q.size() == model.configuration_size());
  return base_pose(q(0), q(1), q(2)) * model.mount();
}

// A (the arm's chain from its base frame) run in the world (whole_body_chain.hpp).
Pose whole_body_forward_kinematics(const MobileManipulator& model, const VectorRef& q) noexcept {
  assert(q.size() == model.configuration_size());
  return chain::dispatch(model.arm(), [&](auto K) {
    chain::BaseHeading base;
    return chain::run_in_world<decltype(K)>(model, q.data(), base, [](int, const chain::Frame4&) {}).pose();
  });
}

Vector6d task_vector(const Pose& end_effector) noexcept {
  Vector6d xi;
  xi << end_effector.p, roll_pitch_yaw(end_effector.R);
  return xi;
}

}  // namespace mobman
