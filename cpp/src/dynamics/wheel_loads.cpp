#include "mobman/dynamics/wheel_loads.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "mobman/base/skid_steer_kinematics.hpp"

namespace mobman {

LoadMap load_map(const BaseParams& p, int lifted) noexcept {
  const Eigen::Matrix<double, 2, 4> r = wheel_contact_points(p);
  LoadMap L = LoadMap::Zero();
  if (lifted == 0) {
    // N_i = alpha + beta x_i + gamma y_i; the balances' normal equations (sum y = sum x y = 0 on the rectangle).
    const double sx = r.row(0).sum(), sxx = r.row(0).squaredNorm(), syy = r.row(1).squaredNorm();
    const double det = 4.0 * sxx - sx * sx;
    for (int i = 0; i < 4; ++i) L.row(i) << (sxx - sx * r(0, i)) / det, r(1, i) / syy, (sx - 4.0 * r(0, i)) / det;
    return L;
  }
  // One wheel in the air: the three balances of the other three (three corners of a rectangle: regular).
  Eigen::Matrix3d A;
  int index[3], k = 0;
  for (int i = 0; i < 4 && k < 3; ++i) {
    if (lifted & (1 << i)) continue;
    A.col(k) << 1.0, r(1, i), -r(0, i);
    index[k++] = i;
  }
  const Eigen::Matrix3d inverse = A.inverse();
  for (int j = 0; j < 3; ++j) L.row(index[j]) = inverse.row(j);
  return L;
}

double support_margin(const BaseParams& p, const Eigen::Vector2d& z) noexcept {
  const double a = p.rear_axle, b = p.front_axle, c = p.half_track;
  const double dx = std::max({-a - z.x(), 0.0, z.x() - b}), dy = std::max({-c - z.y(), 0.0, z.y() - c});
  if (dx > 0.0 || dy > 0.0) return -std::hypot(dx, dy);
  return std::min({b - z.x(), z.x() + a, c - z.y(), z.y() + c});
}

WheelLoads wheel_loads(const BaseParams& p, const spatial::Force& support) noexcept {
  WheelLoads out;
  const double fz = support.f.z();
  if (!(fz > 0.0)) {  // nothing presses the wheels on the ground
    out.lifted = 0xF;
    out.margin = -std::numeric_limits<double>::infinity();
    return out;
  }
  out.zmp << -support.n.y() / fz, support.n.x() / fz;
  out.margin = support_margin(p, out.zmp);
  // A tipping base pivots about the edge nearest the ZMP: the loads of the ZMP moved onto it.
  const Eigen::Vector2d on_base(std::clamp(out.zmp.x(), -p.rear_axle, p.front_axle),
                                std::clamp(out.zmp.y(), -p.half_track, p.half_track));
  const Eigen::Vector3d s(fz, on_base.y() * fz, -on_base.x() * fz);
  out.normal = load_map(p, 0) * s;
  Eigen::Index off;
  if (out.normal.minCoeff(&off) < 0.0) out.normal = load_map(p, 1 << off) * s;
  // A load at rounding level of the total (the ZMP on an edge, or in a triangle's corner) is a wheel that just lifts.
  for (int i = 0; i < 4; ++i)
    if (!(out.normal(i) > 1e-12 * fz)) {
      out.normal(i) = 0.0;
      out.lifted |= 1 << i;
    }
  return out;
}

}  // namespace mobman
