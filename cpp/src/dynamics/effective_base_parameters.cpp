#include "mobman/dynamics/effective_base_parameters.hpp"

#include <cassert>

#include "whole_body_links.hpp"

namespace mobman {

EffectiveBaseParameters effective_base_parameters(const MobileManipulator& model, const VectorRef& q_a,
                                                  const VectorRef& qd_a) noexcept {
  const int n = model.arm_dof();
  assert(q_a.size() == n && qd_a.size() == n);
  const whole_body::LinksInBase links(model, q_a);
  BodyInertia total = model.base_inertia();
  Vector6d velocity = Vector6d::Zero();  // of link i relative to B, in B
  double rate = 0.0;
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<size_t>(i);
    total += links.inertia[k];
    velocity += links.axis[k] * qd_a(i);
    rate += spatial::InertiaVariation(links.inertia[k], velocity).K(2, 2);
  }
  EffectiveBaseParameters out;
  out.mass = total.m;
  out.com = total.h / total.m;
  out.yaw_inertia = total.I(2, 2);
  out.yaw_inertia_about_com = total.I(2, 2) - total.m * out.com.head<2>().squaredNorm();
  out.yaw_inertia_rate = rate;
  return out;
}

}  // namespace mobman
