#include "mobman/plants/whole_body_kinematic_plant.hpp"

#include <algorithm>

#include "mobman/base/skid_steer_kinematics.hpp"
#include "mobman/kinematics/whole_body_forward_kinematics.hpp"
#include "mobman/kinematics/whole_body_jacobian.hpp"
#include "mobman/model/parameter_check.hpp"
#include "mobman/sim/log.hpp"

namespace mobman {

WholeBodyKinematicPlant::WholeBodyKinematicPlant(MobileManipulator model) : model_(std::move(model)) {
  if (model_.arm_dof() != 7)
    throw ModelError("WholeBodyKinematicPlant: the arm must have 7 joints, got " + std::to_string(model_.arm_dof()));
  lower_ = model_.arm().lower_limits();
  upper_ = model_.arm().upper_limits();
  rate_ = model_.arm().velocity_limits();
}

WholeBodyKinematicPlant::Input WholeBodyKinematicPlant::applied(const State& q, const Input& u) const noexcept {
  Input a;
  const WholeBodyLimits& lim = model_.limits();
  const BaseParams& p = model_.base();
  Vector2 wheels = wheel_speeds(p, u(0), u(1));
  wheels = wheels.cwiseMax(-lim.wheel_speed).cwiseMin(lim.wheel_speed);
  const Vector2 body = body_velocity(p, wheels(0), wheels(1));
  a(0) = std::clamp(body(0), -lim.base_speed, lim.base_speed);
  a(1) = std::clamp(body(1), -lim.base_yaw_rate, lim.base_yaw_rate);
  for (int i = 0; i < 7; ++i) {
    double r = std::clamp(u(2 + i), -rate_(i), rate_(i));
    if ((q(3 + i) >= upper_(i) && r > 0) || (q(3 + i) <= lower_(i) && r < 0)) r = 0.0;
    a(2 + i) = r;
  }
  return a;
}

WholeBodyKinematicPlant::State WholeBodyKinematicPlant::derivative(const State& q, const Input& u,
                                                                   double /*t*/) const noexcept {
  WholeBodyConfiguration rate;
  configuration_rate(model_, q, applied(q, u), rate);
  return rate;
}

WholeBodyKinematicPlant::State WholeBodyKinematicPlant::constrain(const State& q) const noexcept {
  State c = q;
  c.tail<7>() = q.tail<7>().cwiseMax(lower_).cwiseMin(upper_);
  return c;
}

void WholeBodyKinematicPlant::channels(sim::Log& log) const {
  log.add({{"q", 10}, {"eta", 9}, {"wheel_speed", 2}, {"ee_position", 3}});
}

void WholeBodyKinematicPlant::record(sim::LogRow& row, const State& q, const Input& u, double /*t*/) const noexcept {
  const Input a = applied(q, u);
  row.put(q, a, wheel_speeds(model_.base(), a(0), a(1)), whole_body_forward_kinematics(model_, q).p);
}

}  // namespace mobman
