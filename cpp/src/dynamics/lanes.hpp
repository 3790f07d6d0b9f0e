#pragma once
// Internal: 3-vectors and symmetric 3x3 matrices whose every component is an
// array over the joints of a chain ("structure of arrays"): lane k holds
// joint k's value. For recursions whose per-joint terms do not depend on one
// another (rnea_derivatives: the links' base-frame inertias, momenta, forces
// and velocity products, the subchain products), so that one packed
// instruction computes a component for two joints (SSE2; four with AVX) and
// cross products need no shuffles, where the per-joint 3-vector code of
// spatial.hpp is scalar. Padding lanes (beyond the chain's joints) hold zeros
// and are computed but never read.
#include <Eigen/Core>

namespace mobman::lanes {

// L = the number of lanes: the capacity rounded up to whole SSE2 packets.
template <int Cap>
inline constexpr int kLanes = (Cap + 1) / 2 * 2;

template <int L>
using Lanes = Eigen::Array<double, L, 1>;

template <int L>
struct V3 {
  Lanes<L> x = Lanes<L>::Zero(), y = Lanes<L>::Zero(), z = Lanes<L>::Zero();

  void set(int k, const Eigen::Vector3d& v) noexcept {
    x(k) = v.x();
    y(k) = v.y();
    z(k) = v.z();
  }
  Eigen::Vector3d get(int k) const noexcept { return Eigen::Vector3d(x(k), y(k), z(k)); }
  double dot(int k, const V3& o, int j) const noexcept { return x(k) * o.x(j) + y(k) * o.y(j) + z(k) * o.z(j); }
};

template <int L>
inline V3<L> operator+(const V3<L>& a, const V3<L>& b) noexcept {
  return V3<L>{a.x + b.x, a.y + b.y, a.z + b.z};
}
template <int L>
inline V3<L> operator-(const V3<L>& a, const V3<L>& b) noexcept {
  return V3<L>{a.x - b.x, a.y - b.y, a.z - b.z};
}
// Lane-wise scaling.
template <int L>
inline V3<L> operator*(const V3<L>& a, const Lanes<L>& s) noexcept {
  return V3<L>{a.x * s, a.y * s, a.z * s};
}
template <int L>
inline V3<L> operator*(double s, const V3<L>& a) noexcept {
  return V3<L>{s * a.x, s * a.y, s * a.z};
}
template <int L>
inline V3<L> cross(const V3<L>& a, const V3<L>& b) noexcept {
  return V3<L>{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <int L>
inline Lanes<L> dot(const V3<L>& a, const V3<L>& b) noexcept {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

// Symmetric 3x3 matrix by its 6 entries.
template <int L>
struct Sym3 {
  Lanes<L> xx = Lanes<L>::Zero(), yy = Lanes<L>::Zero(), zz = Lanes<L>::Zero(), xy = Lanes<L>::Zero(),
           xz = Lanes<L>::Zero(), yz = Lanes<L>::Zero();

  // Lane k from a symmetric matrix (its upper triangle).
  void set(int k, const Eigen::Matrix3d& A) noexcept {
    xx(k) = A(0, 0);
    yy(k) = A(1, 1);
    zz(k) = A(2, 2);
    xy(k) = A(0, 1);
    xz(k) = A(0, 2);
    yz(k) = A(1, 2);
  }
  V3<L> operator*(const V3<L>& v) const noexcept {
    return V3<L>{xx * v.x + xy * v.y + xz * v.z, xy * v.x + yy * v.y + yz * v.z, xz * v.x + yz * v.y + zz * v.z};
  }
};

// x(k) += x(k + 1) for k = n-2 .. 0: the sums over the subchains k..n-1.
template <int L>
inline void suffix_sum(Lanes<L>& x, int n) noexcept {
  for (int k = n - 2; k >= 0; --k) x(k) += x(k + 1);
}
template <int L>
inline void suffix_sum(V3<L>& v, int n) noexcept {
  suffix_sum(v.x, n);
  suffix_sum(v.y, n);
  suffix_sum(v.z, n);
}
template <int L>
inline void suffix_sum(Sym3<L>& A, int n) noexcept {
  suffix_sum(A.xx, n);
  suffix_sum(A.yy, n);
  suffix_sum(A.zz, n);
  suffix_sum(A.xy, n);
  suffix_sum(A.xz, n);
  suffix_sum(A.yz, n);
}

}  // namespace mobman::lanes
