#pragma once
// Spatial (6D) algebra of the dynamics kernels (Featherstone, "Rigid Body
// Dynamics Algorithms", ch. 2), written with 3-vectors so that nothing is a
// dense 6x6 product unless it has to be. Link-frame quantities:
//   Motion {w, v}: angular velocity and velocity of the frame origin (or the
//                  spatial acceleration {dw/dt, dv/dt - ...} in the same layout);
//   Force  {n, f}: moment about the frame origin and force;
//   BodyInertia {m, h, I}: mass, first moment h = m c and the rotational
//                  inertia about the frame origin I = I_c + m [c]x^T [c]x.
// A Pose X is a child frame in its parent: p_parent = X.R p_child + X.p.
#include <Eigen/Core>

#include "mobman/model/arm_model.hpp"

namespace mobman::spatial {

using Eigen::Matrix3d;
using Eigen::Vector3d;

struct Motion {
  Vector3d w = Vector3d::Zero(), v = Vector3d::Zero();
};
struct Force {
  Vector3d n = Vector3d::Zero(), f = Vector3d::Zero();
  Force& operator+=(const Force& o) noexcept {
    n += o.n;
    f += o.f;
    return *this;
  }
};
using mobman::BodyInertia;  // arm_model.hpp: {m, h, I} about the frame origin

inline Matrix3d skew(const Vector3d& a) noexcept {
  Matrix3d S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}

// a x e_z: the cross product with a joint axis (local z).
inline Vector3d cross_z(const Vector3d& a) noexcept { return Vector3d(a.y(), -a.x(), 0.0); }

// Motion of the parent expressed in the child frame X (X: child in parent).
// (Dense 3x3 products on X.R: measured faster than products structured for
// placements about x, which the compiler does not vectorise.)
inline Motion to_child(const Pose& X, const Motion& m) noexcept {
  return Motion{X.R.transpose() * m.w, X.R.transpose() * (m.v + m.w.cross(X.p))};
}

// Force of the child expressed in the parent frame.
inline Force to_parent(const Pose& X, const Force& f) noexcept {
  Force out;
  out.f = X.R * f.f;
  out.n = X.R * f.n + X.p.cross(out.f);
  return out;
}

// Inertia of a body known in the child frame, expressed in the parent frame
// (parallel-axis theorem on the origin-referred inertia): with y = R h,
//   I' = R I R^T - [p]x[y]x - [y]x[p]x - m [p]x^2
//      = R I R^T + (2 p.y + m |p|^2) 1 - (y p^T + p y^T) - m p p^T.
inline BodyInertia to_parent(const Pose& X, const BodyInertia& B) noexcept {
  BodyInertia out;
  const Vector3d y = X.R * B.h;
  const Vector3d& p = X.p;
  out.m = B.m;
  out.h = y + B.m * p;
  const Vector3d w = y + 0.5 * B.m * p;  // y p^T + p y^T + m p p^T = w p^T + p w^T
  // Dense R I R^T: measured faster than computing only its 6 entries r <= c
  // (45 multiplications instead of 54, but scalar code).
  out.I.noalias() = X.R * B.I * X.R.transpose();
  out.I.noalias() -= w * p.transpose() + p * w.transpose();
  out.I.diagonal().array() += 2.0 * p.dot(y) + B.m * p.squaredNorm();
  return out;
}

// Momentum / force of a body: I * a.
inline Force operator*(const BodyInertia& B, const Motion& a) noexcept {
  return Force{B.I * a.w + B.h.cross(a.v), B.m * a.v - B.h.cross(a.w)};
}

// Spatial force cross product v x* f.
inline Force cross(const Motion& v, const Force& f) noexcept {
  return Force{v.w.cross(f.n) + v.v.cross(f.f), v.w.cross(f.f)};
}

// ---- Dense 6D vectors and matrices in (linear, angular) layout, the layout
// of Pinocchio and of the Jacobian rows; used by the world-frame algorithms
// (Coriolis matrix, RNEA derivatives), which follow Pinocchio's.
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// Motion cross product a x b (a, b motions).
inline Vector6d motion_cross(const Vector6d& a, const Vector6d& b) noexcept {
  Vector6d out;
  out.head<3>() = a.tail<3>().cross(b.head<3>()) + a.head<3>().cross(b.tail<3>());
  out.tail<3>() = a.tail<3>().cross(b.tail<3>());
  return out;
}

// Force cross product a x* f (a motion, f force).
inline Vector6d force_cross(const Vector6d& a, const Vector6d& f) noexcept {
  Vector6d out;
  out.head<3>() = a.tail<3>().cross(f.head<3>());
  out.tail<3>() = a.tail<3>().cross(f.tail<3>()) + a.head<3>().cross(f.head<3>());
  return out;
}

// Y x for the 6x6 matrix Y = [[m 1, -[h]x], [[h]x, I]] of a BodyInertia (in
// this layout), without forming it: (m v - h x w, h x v + I w) for x = (v, w)
// (24 multiplications instead of 36).
inline Vector6d operator*(const BodyInertia& B, const Vector6d& x) noexcept {
  const Vector3d v = x.head<3>(), w = x.tail<3>();
  Vector6d out;
  out.head<3>() = B.m * v - B.h.cross(w);
  out.tail<3>() = B.h.cross(v) + B.I * w;
  return out;
}

// d/dt of a world-frame inertia Y = [[m, -[h]x], [[h]x, I]] moving with
// velocity v = (v, w), v x* Y - Y v x (Pinocchio's Inertia::variation), plus
// the matrix of m -> m x* (Y v) (Pinocchio's addForceCrossMatrix): the 6x6
// matrix used by the Coriolis matrix and the RNEA derivatives. The variation
// is, in closed form, [[0, -[a]x], [[a]x, [w]x I - I [w]x - [v]x[h]x - [h]x[v]x]]
// with a = m v + w x h; with (f, n) = Y v the sum has the structure
//   [[0, -[top]x], [[bot]x, K]],  top = a + f, bot = a - f,
//   K = [w]x I - I [w]x - (h v^T + v h^T) + 2 (v.h) 1 - [n]x,
// which is kept (15 numbers): products cost 21 multiplications instead of 36
// and sums over subchains 15 additions instead of 36. Linear in (top, bot, K).
struct InertiaVariation {
  Vector3d top = Vector3d::Zero(), bot = Vector3d::Zero();
  Matrix3d K = Matrix3d::Zero();

  InertiaVariation() noexcept = default;
  InertiaVariation(const BodyInertia& Y, const Vector6d& vel) noexcept : InertiaVariation(Y, vel, Y * vel) {}
  // f = Y vel, when the caller has it.
  InertiaVariation(const BodyInertia& Y, const Vector6d& vel, const Vector6d& f) noexcept {
    const Vector3d v = vel.head<3>(), w = vel.tail<3>();
    const Vector3d a = Y.m * v + w.cross(Y.h);
    top = a + f.head<3>();
    bot = a - f.head<3>();
    Matrix3d WI;  // [w]x I
    for (int k = 0; k < 3; ++k) WI.col(k) = w.cross(Y.I.col(k));
    K = WI + WI.transpose();  // [w]x I - I [w]x, I symmetric
    K.noalias() -= Y.h * v.transpose() + v * Y.h.transpose();
    K.diagonal().array() += 2.0 * v.dot(Y.h);
    K -= skew(f.tail<3>());
  }
  InertiaVariation& operator+=(const InertiaVariation& o) noexcept {
    top += o.top;
    bot += o.bot;
    K += o.K;
    return *this;
  }
  // D x and D^T x for x = (v, w).
  Vector6d operator*(const Vector6d& x) const noexcept {
    Vector6d out;
    out.head<3>() = x.tail<3>().cross(top);
    out.tail<3>() = bot.cross(x.head<3>()) + K * x.tail<3>();
    return out;
  }
  Vector6d transpose_times(const Vector6d& x) const noexcept {
    Vector6d out;
    out.head<3>() = x.tail<3>().cross(bot);
    out.tail<3>() = top.cross(x.head<3>()) + K.transpose() * x.tail<3>();
    return out;
  }
};

// The world-frame axis of a revolute joint whose (link) frame is F, as a
// motion: (p x z, z).
inline Vector6d joint_motion(const Pose& F) noexcept {
  Vector6d S;
  S.tail<3>() = F.R.col(2);
  S.head<3>() = F.p.cross(F.R.col(2));
  return S;
}

}  // namespace mobman::spatial
