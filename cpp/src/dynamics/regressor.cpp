#include "mobman/dynamics/regressor.hpp"

#include <array>
#include <cassert>

#include "link_frames.hpp"
#include "mobman/dynamics/spatial.hpp"

namespace mobman {

using namespace spatial;

namespace {

// L(w) with I w = L(w) [I_xx, I_xy, I_yy, I_xz, I_yz, I_zz]^T.
Eigen::Matrix<double, 3, 6> inertia_action(const Vector3d& w) noexcept {
  Eigen::Matrix<double, 3, 6> L;
  L << w.x(), w.y(), 0, w.z(), 0, 0,  //
      0, w.x(), w.y(), 0, w.z(), 0,   //
      0, 0, 0, w.x(), w.y(), w.z();
  return L;
}

using BodyRegressor = Eigen::Matrix<double, 6, kInertialParameters>;  // rows: moment n, force f

// Force of body i, f = I a + v x* I v, as a linear map of (m, h, I):
//   n = (L(dw) + [w]x L(w)) I - [a']x h,   f = a' m + ([dw]x + [w]x^2) h,
// with a' = a + w x v the classical acceleration of the frame origin.
BodyRegressor body_regressor(const Motion& v, const Motion& a) noexcept {
  BodyRegressor R = BodyRegressor::Zero();
  const Vector3d ac = a.v + v.w.cross(v.v);
  const Matrix3d W = skew(v.w);
  R.block<3, 3>(0, 1) = -skew(ac);
  R.block<3, 6>(0, 4) = inertia_action(a.w) + W * inertia_action(v.w);
  R.block<3, 1>(3, 0) = ac;
  R.block<3, 3>(3, 1) = skew(a.w) + W * W;
  return R;
}

// The regressor for the kernel K (link_frames.hpp: unrolled for a known joint
// count), all sines and cosines first.
template <class K>
void regressor_kernel(const ArmModel& model, const double* q, const VectorRef& qd, const VectorRef& qdd,
                      RegressorMatrix& Y, const Environment& env, FrictionModel friction) noexcept {
  constexpr int kCap = chain::kCapacity<K::N>;
  const int n = chain::dof<K::N>(model);
  const chain::Trig<K::N> t(model, q);
  std::array<Pose, kCap> X;
  Y.setZero(n, kParametersPerJoint * n);
  Motion v{env.base.angular_velocity, env.base.linear_velocity};
  Motion a{env.base.angular_acceleration, env.base.linear_acceleration - env.gravity};
  for (int j = 0; j < n; ++j) {
    const auto k = static_cast<size_t>(j);
    X[k] = rotate_z(model.joint(j).placement, t.c[j], t.s[j]);
    v = to_child(X[k], v);
    a = to_child(X[k], a);
    v.w.z() += qd(j);
    a.w += cross_z(v.w) * qd(j);
    a.w.z() += qdd(j);
    a.v += cross_z(v.v) * qd(j);
    // Link j's force moves back to every joint i <= j; joint i sees its z
    // moment. Columns 4..9 (inertia) have no force part and keep none.
    BodyRegressor R = body_regressor(v, a);
    for (int i = j;; --i) {
      Y.block<1, kInertialParameters>(i, kInertialParameters * j) = R.row(2);
      if (i == 0) break;
      const auto& Xi = X[static_cast<size_t>(i)];
      for (int c = 0; c < 4; ++c) {
        const Force f = to_parent(Xi, Force{R.block<3, 1>(0, c), R.block<3, 1>(3, c)});
        R.block<3, 1>(0, c) = f.n;
        R.block<3, 1>(3, c) = f.f;
      }
      for (int c = 4; c < kInertialParameters; ++c) R.block<3, 1>(0, c) = Xi.R * R.block<3, 1>(0, c);
    }
  }
  for (int k = 0; k < n; ++k)
    Y.block<1, kFrictionParameters>(k, kInertialParameters * n + kFrictionParameters * k) =
        friction_basis(model.joint(k).friction, qd(k), friction).transpose();
}

}  // namespace

void regressor(const ArmModel& model, const VectorRef& q, const VectorRef& qd, const VectorRef& qdd, RegressorMatrix& Y,
               const Environment& env, FrictionModel friction) noexcept {
  assert(q.size() == model.dof() && qd.size() == model.dof() && qdd.size() == model.dof());
  chain::dispatch_dof(model, [&](auto K) { regressor_kernel<decltype(K)>(model, q.data(), qd, qdd, Y, env, friction); });
}

ParameterVector dynamic_parameters(const ArmModel& model) noexcept {
  const int n = model.dof();
  ParameterVector pi(kParametersPerJoint * n);
  for (int i = 0; i < n; ++i) {
    const BodyInertia B = body_inertia(model.joint(i).link);
    pi.segment<kInertialParameters>(kInertialParameters * i) << B.m, B.h, B.I(0, 0), B.I(0, 1), B.I(1, 1), B.I(0, 2),
        B.I(1, 2), B.I(2, 2);
    const JointFriction& F = model.joint(i).friction;
    pi.segment<kFrictionParameters>(kInertialParameters * n + kFrictionParameters * i) << F.viscous, F.coulomb,
        F.static_friction;
  }
  return pi;
}

}  // namespace mobman
