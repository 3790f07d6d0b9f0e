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
struct BodyInertia {
  double m = 0.0;
  Vector3d h = Vector3d::Zero();
  Matrix3d I = Matrix3d::Zero();
  BodyInertia& operator+=(const BodyInertia& o) noexcept {
    m += o.m;
    h += o.h;
    I += o.I;
    return *this;
  }
};

inline Matrix3d skew(const Vector3d& a) noexcept {
  Matrix3d S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}

// a x e_z: the cross product with a joint axis (local z).
inline Vector3d cross_z(const Vector3d& a) noexcept { return Vector3d(a.y(), -a.x(), 0.0); }

// Link inertial (about the CoM) as a BodyInertia about the link-frame origin.
inline BodyInertia body_inertia(const Inertial& in) noexcept {
  BodyInertia B;
  B.m = in.mass;
  B.h = in.mass * in.com;
  B.I = in.inertia + in.mass * (in.com.squaredNorm() * Matrix3d::Identity() - in.com * in.com.transpose());
  return B;
}

// Motion of the parent expressed in the child frame X (X: child in parent).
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

// 6x6 matrix of a BodyInertia: (f, n) = Y (v, w).
inline Matrix6d inertia_matrix(const BodyInertia& B) noexcept {
  Matrix6d Y;
  const Matrix3d H = skew(B.h);
  Y << B.m * Matrix3d::Identity(), -H, H, B.I;
  return Y;
}

// d/dt of a world-frame inertia Y = [[m, -[h]x], [[h]x, I]] moving with
// velocity v = (v, w): v x* Y - Y v x (Pinocchio's Inertia::variation), in
// closed form [[0, -[a]x], [[a]x, [w]x I - I [w]x - [v]x[h]x - [h]x[v]x]]
// with a = m v + w x h.
inline Matrix6d inertia_variation(const Matrix6d& Y, const Vector6d& v) noexcept {
  const double m = Y(0, 0);
  const Vector3d h(Y(5, 1), Y(3, 2), Y(4, 0));  // Y.block<3,3>(3,0) = [h]x
  const Vector3d lin = v.head<3>(), w = v.tail<3>();
  const Matrix3d A = skew(m * lin + w.cross(h));
  const Matrix3d WI = skew(w) * Y.block<3, 3>(3, 3);
  Matrix6d D;
  D.block<3, 3>(0, 0).setZero();
  D.block<3, 3>(0, 3) = -A;
  D.block<3, 3>(3, 0) = A;
  Matrix3d BR = WI + WI.transpose();  // [w]x I - I [w]x, I symmetric
  BR.noalias() -= h * lin.transpose() + lin * h.transpose();  // [v]x[h]x + [h]x[v]x = h v^T + v h^T - 2 v.h
  BR.diagonal().array() += 2.0 * lin.dot(h);
  D.block<3, 3>(3, 3) = BR;
  return D;
}

// Adds the matrix of m -> m x* f (Pinocchio's addForceCrossMatrix).
inline void add_force_cross_matrix(const Vector6d& f, Matrix6d& M) noexcept {
  const Matrix3d L = skew(f.head<3>());
  M.block<3, 3>(0, 3) -= L;
  M.block<3, 3>(3, 0) -= L;
  M.block<3, 3>(3, 3) -= skew(f.tail<3>());
}

// The world-frame axis of a revolute joint whose (link) frame is F, as a
// motion: (p x z, z).
inline Vector6d joint_motion(const Pose& F) noexcept {
  Vector6d S;
  S.tail<3>() = F.R.col(2);
  S.head<3>() = F.p.cross(F.R.col(2));
  return S;
}

}  // namespace mobman::spatial
