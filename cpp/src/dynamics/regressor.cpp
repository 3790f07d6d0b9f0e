#include "mobman/dynamics/regressor.hpp"

#include <array>
#include <cassert>

#include "link_frames.hpp"
#include "mobman/spatial/inertia.hpp"

namespace mobman {

using namespace spatial;

namespace {

// Link j's force f = I a + v x* I v is linear in its parameters pi_j =
// (m, h, I): f = R_j pi_j with the 6 x 10 body regressor (rows: moment n,
// force f)
//   R_j = [[0,  -[a']x,         L(dw) + [w]x L(w)],
//          [a', [dw]x + [w]x^2, 0               ]],
// a' = a + w x v the classical acceleration of the frame origin. Joint i <= j
// carries the z moment of that force moved back into link i, S_i^T X*_{i<-j}
// f = s^T f with s = X_{j<-i} S_i joint i's axis expressed in link j (a column
// of the link-j-frame Jacobian). So Y's block (i, j) is the row s^T R_j: with
// s = (s_w, s_v) and the zero blocks of R_j skipped, 39 multiplications, plus
// 24 to move s one link on, instead of moving all 10 columns of R_j back link
// by link (150 per pair).
struct BodyRegressor {
  Vector3d ac;                              // a'
  Eigen::Matrix<double, 3, 9> NL;           // moment rows of columns 1..9
  Matrix3d K;                               // force rows of columns 1..3
  BodyRegressor(const Motion& v, const Motion& a) noexcept {
    ac = a.v + v.w.cross(v.v);
    NL.leftCols<3>() = -skew(ac);
    // L(w) with I w = L(w) [I_xx, I_xy, I_yy, I_xz, I_yz, I_zz]^T; the
    // columns of L(dw) + [w]x L(w) written out (w x each column of L(w)),
    // and [w]x^2 = w w^T - |w|^2 1: 6 products of w's components.
    const Vector3d& w = v.w;
    const Vector3d& d = a.w;
    const double xx = w.x() * w.x(), yy = w.y() * w.y(), zz = w.z() * w.z();
    const double xy = w.x() * w.y(), xz = w.x() * w.z(), yz = w.y() * w.z();
    NL.rightCols<6>() << d.x(), d.y() - xz, -yz, d.z() + xy, yy - zz, yz,  //
        xz, d.x() + yz, d.y(), zz - xx, d.z() - xy, -xz,                  //
        -xy, xx - yy, xy, d.x() - yz, d.y() + xz, d.z();
    K << -yy - zz, xy - d.z(), xz + d.y(),  //
        xy + d.z(), -xx - zz, yz - d.x(),   //
        xz - d.y(), yz + d.x(), -xx - yy;
  }
  // s^T R_j, columns 0..9.
  Eigen::Matrix<double, 1, kInertialParameters> row(const Motion& s) const noexcept {
    Eigen::Matrix<double, 1, kInertialParameters> r;
    r(0) = s.v.dot(ac);
    r.tail<9>() = s.w.transpose() * NL;
    r.segment<3>(1) += s.v.transpose() * K;
    return r;
  }
};

// The regressor for the kernel K (link_frames.hpp: unrolled for a known joint
// count), all sines and cosines first.
template <class K>
void regressor_kernel(const ArmModel& model, const double* q, const VectorRef& qd, const VectorRef& qdd,
                      RegressorMatrix& Y, const Environment& env, FrictionModel friction) noexcept {
  constexpr int kCap = chain::kCapacity<K::N>;
  const int n = chain::dof<K::N>(model);
  const chain::Trig<K::N> t(model, q);
  std::array<Motion, kCap> S;  // joint axes 0..j in link j's frame
  Y.setZero(n, kParametersPerJoint * n);
  Motion v{env.base.linear_velocity, env.base.angular_velocity};
  Motion a{env.base.linear_acceleration - env.gravity, env.base.angular_acceleration};
  for (int j = 0; j < n; ++j) {
    const Pose X = rotate_z(model.joint(j).placement, t.c[j], t.s[j]);
    v = to_child(X, v);
    a = to_child(X, a);
    v.w.z() += qd(j);
    a.w += cross_z(v.w) * qd(j);
    a.w.z() += qdd(j);
    a.v += cross_z(v.v) * qd(j);
    const BodyRegressor R(v, a);
    const int col = kInertialParameters * j;
    for (int i = 0; i < j; ++i) {
      S[static_cast<size_t>(i)] = to_child(X, S[static_cast<size_t>(i)]);
      Y.block<1, kInertialParameters>(i, col) = R.row(S[static_cast<size_t>(i)]);
    }
    // Joint j itself: s = (e_z, 0), the z row of R_j (its column 0 is zero).
    S[static_cast<size_t>(j)] = Motion{Vector3d::Zero(), Vector3d::UnitZ()};
    Y.block<1, 9>(j, col + 1) = R.NL.row(2);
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
    const BodyInertia& B = model.link_inertia(i);
    pi.segment<kInertialParameters>(kInertialParameters * i) << B.m, B.h, B.I(0, 0), B.I(0, 1), B.I(1, 1), B.I(0, 2),
        B.I(1, 2), B.I(2, 2);
    const JointFriction& F = model.joint(i).friction;
    pi.segment<kFrictionParameters>(kInertialParameters * n + kFrictionParameters * i) << F.viscous, F.coulomb,
        F.static_friction;
  }
  return pi;
}

}  // namespace mobman
