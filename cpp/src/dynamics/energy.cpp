#include "mobman/dynamics/energy.hpp"

#include <cassert>
#include <cmath>

#include "mobman/dynamics/spatial.hpp"

namespace mobman {

using namespace spatial;

double kinetic_energy(const ArmModel& model, const VectorRef& q, const VectorRef& qd, const BaseMotion& base) noexcept {
  assert(q.size() == model.dof() && qd.size() == model.dof());
  // (3.23) per link: 1/2 v^T I v with the link's spatial velocity and inertia.
  Motion v{base.angular_velocity, base.linear_velocity};
  double T = 0.0;
  for (int i = 0; i < model.dof(); ++i) {
    const Pose X = rotate_z(model.joint(i).placement, std::cos(q(i)), std::sin(q(i)));
    v = to_child(X, v);
    v.w.z() += qd(i);
    const Force p = body_inertia(model.joint(i).link) * v;
    T += 0.5 * (v.w.dot(p.n) + v.v.dot(p.f));
  }
  return T;
}

double potential_energy(const ArmModel& model, const VectorRef& q, const Eigen::Vector3d& gravity) noexcept {
  assert(q.size() == model.dof());
  // (3.38) with the sign that makes P grow with height: P = -sum m_i g^T c_i.
  Pose F = model.joint(0).placement;
  double P = 0.0;
  for (int i = 0; i < model.dof(); ++i) {
    if (i > 0) F = F * model.joint(i).placement;
    F = rotate_z(F, std::cos(q(i)), std::sin(q(i)));
    const Inertial& link = model.joint(i).link;
    P -= link.mass * gravity.dot(F * link.com);
  }
  return P;
}

}  // namespace mobman
