#pragma once
// Rigid-body inertia: the model's form (Inertial: mass, centre of mass,
// inertia about it) and the dynamics recursions' form (BodyInertia: about the
// frame origin), with the spatial operations on them (layout (linear,
// angular), spatial/motion.hpp).
#include <Eigen/Core>

#include "mobman/spatial/motion.hpp"

namespace mobman {

struct Inertial {
  double mass = 0.0;                                      // [kg]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();          // centre of mass in the link frame [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();      // about the CoM, link-frame axes [kg m^2]
};

// The same body about its link-frame origin, the form in which the dynamics
// recursions use it: mass, first moment h = m c and the rotational inertia
// I = I_c + m [c]x^T [c]x (parallel-axis theorem), link-frame axes. ArmModel
// keeps one per link (link_inertia) so that no kernel recomputes it per call.
struct BodyInertia {
  double m = 0.0;                                 // [kg]
  Eigen::Vector3d h = Eigen::Vector3d::Zero();    // [kg m]
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();    // [kg m^2]
  BodyInertia& operator+=(const BodyInertia& o) noexcept {
    m += o.m;
    h += o.h;
    I += o.I;
    return *this;
  }
};

inline BodyInertia body_inertia(const Inertial& in) noexcept {
  BodyInertia B;
  B.m = in.mass;
  B.h = in.mass * in.com;
  B.I = in.inertia + in.mass * (in.com.squaredNorm() * Eigen::Matrix3d::Identity() - in.com * in.com.transpose());
  return B;
}

}  // namespace mobman

namespace mobman::spatial {

using mobman::BodyInertia;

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
  return Force{B.m * a.v - B.h.cross(a.w), B.I * a.w + B.h.cross(a.v)};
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

}  // namespace mobman::spatial
