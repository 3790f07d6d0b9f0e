#include "mobman/dynamics/wheel_loads.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

namespace mobman {

namespace {

struct Contacts {
  double x[4], y[4];
  explicit Contacts(const BaseParams& p) noexcept
      : x{-p.rear_axle, p.front_axle, p.front_axle, -p.rear_axle}, y{p.half_track, p.half_track, -p.half_track, -p.half_track} {}
};

// The spring closure: N_i = alpha + beta x_i + gamma y_i with the three balances.
Eigen::Vector4d four_wheel_loads(const Contacts& w, double fz, double mx, double my) noexcept {
  double sx = 0, sxx = 0, syy = 0;
  for (int i = 0; i < 4; ++i) sx += w.x[i], sxx += w.x[i] * w.x[i], syy += w.y[i] * w.y[i];
  // Normal equations of the linear field (sum y = 0 and sum x y = 0 for the rectangle).
  const double det = 4.0 * sxx - sx * sx;
  const double alpha = (sxx * fz + sx * my) / det, beta = (-sx * fz - 4.0 * my) / det, gamma = mx / syy;
  Eigen::Vector4d N;
  for (int i = 0; i < 4; ++i) N(i) = alpha + beta * w.x[i] + gamma * w.y[i];
  return N;
}

// Wheel `off` in the air: the other three carry the wrench (statically determinate).
Eigen::Vector4d three_wheel_loads(const Contacts& w, int off, double fz, double mx, double my) noexcept {
  Eigen::Matrix3d A;
  int col = 0;
  int index[3];
  for (int i = 0; i < 4; ++i) {
    if (i == off) continue;
    A.col(col) << 1.0, w.y[i], -w.x[i];
    index[col++] = i;
  }
  const Eigen::Vector3d n = A.inverse() * Eigen::Vector3d(fz, mx, my);  // three corners of a rectangle: regular
  Eigen::Vector4d N = Eigen::Vector4d::Zero();
  for (int k = 0; k < 3; ++k) N(index[k]) = std::max(n(k), 0.0);  // >= 0 up to rounding (ZMP in the triangle)
  return N;
}

}  // namespace

double support_margin(const BaseParams& p, const Eigen::Vector2d& z) noexcept {
  const double a = p.rear_axle, b = p.front_axle, c = p.half_track;
  const double dx = std::max({-a - z.x(), 0.0, z.x() - b}), dy = std::max({-c - z.y(), 0.0, z.y() - c});
  if (dx > 0.0 || dy > 0.0) return -std::hypot(dx, dy);
  return std::min({b - z.x(), z.x() + a, c - z.y(), z.y() + c});
}

WheelLoads wheel_loads(const BaseParams& p, const spatial::Force& support) noexcept {
  WheelLoads out;
  const double fz = support.f.z(), mx = support.n.x(), my = support.n.y();
  if (!(fz > 0.0)) {  // nothing presses the wheels on the ground
    out.lifted = 0xF;
    out.margin = -std::numeric_limits<double>::infinity();
    return out;
  }
  out.zmp << -my / fz, mx / fz;
  out.margin = support_margin(p, out.zmp);
  // A tipping base pivots about the edge nearest the ZMP: the loads of the ZMP moved onto it.
  const Eigen::Vector2d on_base(std::clamp(out.zmp.x(), -p.rear_axle, p.front_axle),
                                std::clamp(out.zmp.y(), -p.half_track, p.half_track));
  const Contacts w(p);
  const double mx_b = on_base.y() * fz, my_b = -on_base.x() * fz;
  out.normal = four_wheel_loads(w, fz, mx_b, my_b);
  int off = 0;
  for (int i = 1; i < 4; ++i)
    if (out.normal(i) < out.normal(off)) off = i;
  if (out.normal(off) < 0.0) out.normal = three_wheel_loads(w, off, fz, mx_b, my_b);
  for (int i = 0; i < 4; ++i)
    if (!(out.normal(i) > 0.0)) out.lifted |= 1 << i;
  return out;
}

}  // namespace mobman
