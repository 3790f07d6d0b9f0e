#include "mobman/kinematics/ik_srs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <tuple>

#include "mobman/kinematics/forward_kinematics.hpp"
#include "mobman/math/angles.hpp"
#include "mobman/math/brent.hpp"

namespace mobman {
namespace {

// |sin| of the middle angle of a spherical group below which its outer angles
// form a one-parameter family (the decomposition then fixes the first to 0).
constexpr double kSingularSin = 1e-12;
// A joint this close outside a limit counts as inside (and is clamped onto it).
constexpr double kLimitTol = 1e-12;
// |z_1 x z_E| below which W counts as on joint 1's axis (psi reference fallback).
constexpr double kOnAxis = 1e-12;
// sin(theta_4) below which the arm counts as stretched / folded (flag only).
// (theta_4 itself is only known to ~1e-8 there: L carries a rounding error
// of ~1e-16 m and d theta_4 / d L is infinite at the stretched pose.)
constexpr double kStretchedSin = 1e-7;

struct Line {
  Eigen::Vector3d p, d;  // point, unit direction (base frame, q = 0)
};

double distance_to_line(const Eigen::Vector3d& x, const Line& l) {
  const Eigen::Vector3d r = x - l.p;
  return (r - r.dot(l.d) * l.d).norm();
}

// Common point of the axes of joints i, i+1, i+2 (0-based i): the closest
// point of the first two, checked to lie on all three.
Eigen::Vector3d common_point(const std::array<Line, 7>& ax, int i, double tol, const char* group) {
  const Line &a = ax[i], &b = ax[i + 1];
  const double c = a.d.dot(b.d), den = 1.0 - c * c;
  if (den < 1e-12)
    throw ModelError(std::string("SRS inverse kinematics: ") + group + " axes of joints " + std::to_string(i + 1) +
                     " and " + std::to_string(i + 2) + " are parallel; an SRS " + group +
                     " needs three intersecting axes");
  const Eigen::Vector3d w = a.p - b.p;
  const double s = (c * b.d.dot(w) - a.d.dot(w)) / den, t = (b.d.dot(w) - c * a.d.dot(w)) / den;
  const Eigen::Vector3d pa = a.p + s * a.d, pb = b.p + t * b.d;
  const Eigen::Vector3d x = 0.5 * (pa + pb);
  for (int k = 0; k < 3; ++k) {
    const double e = distance_to_line(x, ax[i + k]);
    if (e > tol)
      throw ModelError(std::string("SRS inverse kinematics: the ") + group + " axes of joints " +
                       std::to_string(i + 1) + "-" + std::to_string(i + 3) + " do not intersect in one point (joint " +
                       std::to_string(i + k + 1) + "'s axis misses it by " + format_value(e) + " m, allowed " + format_value(tol) +
                       " m)");
  }
  return x;
}

// Spherical group Rz(a) F1 Rz(b) F2 Rz(c) (F1, F2 the fixed rotations between
// its joints). With w1 = e_z, w2 = F1 e_z, w3 = F1 F2 e_z,
//   Rz(a) F1 Rz(b) F2 Rz(c) = exp(a w1) exp(b w2) exp(c w3) F1 F2,
// and with R_l = exp(lambda w2) (R_l w1 = w3) and B = [w2 x w1, w2, w1]:
//   B^T [Rz(a) F1 Rz(b) F2 Rz(c)] (F1 F2)^T R_l B = Rz(a) Ry(b + lambda) Rz(c).
// This is (3.12)/(3.14) for any alpha sign pattern (the seed's plain ZYZ
// holds only when w2 = +y and w3 = +z, i.e. lambda = 0).
SrsIk::Spherical spherical(const Eigen::Matrix3d& F1, const Eigen::Matrix3d& F2, const Eigen::Matrix3d& outer_pre,
                           const Eigen::Matrix3d& outer_post, int first_joint) {
  const Eigen::Vector3d w1 = Eigen::Vector3d::UnitZ(), w2 = F1.col(2), w3 = (F1 * F2).col(2);
  for (auto [dot, a, b] : {std::tuple<double, int, int>{w1.dot(w2), 0, 1}, {w2.dot(w3), 1, 2}})
    if (std::abs(dot) > 1e-9)
      throw ModelError("SRS inverse kinematics: the axes of joints " + std::to_string(first_joint + a) + " and " +
                       std::to_string(first_joint + b) + " must be perpendicular, cos(angle) = " + format_value(dot));
  SrsIk::Spherical s;
  s.lambda = std::atan2(w2.dot(w1.cross(w3)), w1.dot(w3));
  Eigen::Matrix3d B;
  B << w2.cross(w1), w2, w1;
  const Eigen::Matrix3d Rl = Eigen::AngleAxisd(s.lambda, w2).toRotationMatrix();
  s.pre = B.transpose() * outer_pre;
  s.post = outer_post * (F1 * F2).transpose() * Rl * B;
  return s;
}

// Rz(a) Ry(b) Rz(c) = G, positive branch (sin b >= 0); c from the residual
// rotation so that the three angles reproduce G to rounding even next to the
// singularity. Returns true when singular (a := 0).
bool zyz(const Eigen::Matrix3d& G, double& a, double& b, double& c) noexcept {
  const double sb = std::hypot(G(0, 2), G(1, 2));
  b = std::atan2(sb, G(2, 2));
  const bool singular = sb < kSingularSin;
  a = singular ? 0.0 : std::atan2(G(1, 2), G(0, 2));
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sib = std::sin(b);
  // K = Ry(b)^T Rz(a)^T G = Rz(c): K(0,0) = cos c, K(1,0) = sin c.
  const double h00 = ca * G(0, 0) + sa * G(1, 0), h10 = -sa * G(0, 0) + ca * G(1, 0);
  c = std::atan2(h10, cb * h00 - sib * G(2, 0));
  return singular;
}

// Roots psi in [-pi, pi) of al sin(psi) + be cos(psi) + ga = 0, appended to r.
// Near-tangent equations (|ga| slightly above the amplitude) still give their
// double root: an extra breakpoint is harmless, a missed one is not.
void roots(double al, double be, double ga, double* r, int& n) noexcept {
  const double amp = std::hypot(al, be);
  if (amp < 1e-14) return;
  const double rho = -ga / amp;
  if (std::abs(rho) > 1.0 + 1e-9) return;
  const double phi = std::atan2(al, be), d = std::acos(std::clamp(rho, -1.0, 1.0));
  r[n++] = wrap_angle(phi + d);
  if (d > 0.0) r[n++] = wrap_angle(phi - d);
}


}  // namespace

const char* to_string(IkStatus s) noexcept {
  switch (s) {
    case IkStatus::kOk: return "ok";
    case IkStatus::kTooFar: return "wrist centre out of reach (too far from the shoulder)";
    case IkStatus::kTooClose: return "wrist centre out of reach (too close to the shoulder)";
    case IkStatus::kNoSolutionInLimits: return "no solution within the joint limits";
  }
  return "unknown";
}

// ----------------------------------------------------------------- construction

SrsIk::SrsIk(const ArmModel& m) {
  if (m.dof() != 7)
    throw ModelError("SRS inverse kinematics: needs a 7-joint chain, '" + m.name() + "' has " +
                     std::to_string(m.dof()) + " joints");
  for (int i = 0; i < 7; ++i) {
    P_[i] = m.joint(i).placement;
    lo_[static_cast<size_t>(i)] = m.joint(i).limits.lower;
    hi_[static_cast<size_t>(i)] = m.joint(i).limits.upper;
  }
  P_[7] = m.tip_placement();
  FrameArray F;
  joint_frames(m, Eigen::VectorXd::Zero(7), F);
  std::array<Line, 7> ax;
  for (int i = 0; i < 7; ++i) ax[i] = Line{F[i].p, F[i].R.col(2)};
  const double scale = std::max(1.0, m.stretched_reach()), tol = 1e-9 * scale;
  S_ = common_point(ax, 0, tol, "shoulder");
  const Eigen::Vector3d W = common_point(ax, 4, tol, "wrist");
  shoulder_ = spherical(P_[1].R, P_[2].R, P_[0].R.transpose(), P_[3].R.transpose(), 1);
  wrist_ = spherical(P_[5].R, P_[6].R, P_[4].R.transpose(), P_[7].R.transpose(), 5);
  // Elbow: S and W in joint 4's frame (link 4's frame at q_4 = 0) project onto
  // the same point of its axis, at distances d_se, d_ew > 0.
  s_j4_ = F[3].inverse() * S_;
  w_l4_ = F[3].inverse() * W;
  h_ = w_l4_.z() - s_j4_.z();
  d_se_ = std::hypot(s_j4_.x(), s_j4_.y());
  d_ew_ = std::hypot(w_l4_.x(), w_l4_.y());
  if (std::abs(h_) > tol)
    throw ModelError("SRS inverse kinematics: joint 4's axis is not perpendicular to both the upper and the lower "
                     "arm (shoulder and wrist centres project onto points " + format_value(std::abs(h_)) +
                     " m apart on it, allowed " + format_value(tol) + " m)");
  if (d_se_ <= tol || d_ew_ <= tol)
    throw ModelError("SRS inverse kinematics: the " + std::string(d_se_ <= tol ? "shoulder" : "wrist") +
                     " centre lies on joint 4's axis (d_se = " + format_value(d_se_) + " m, d_ew = " + format_value(d_ew_) +
                     " m): joint 4 is not an elbow");
  q4s_ = wrap_angle(std::atan2(s_j4_.y(), s_j4_.x()) + kPi - std::atan2(w_l4_.y(), w_l4_.x()));
  w_tip_ = F[7].inverse() * W;
  z1_ = F[0].R.col(2);
  x1_ = F[0].R.col(0);
  d_bs_ = S_.norm();
  d_wf_ = w_tip_.norm();
  min_reach_ = std::hypot(d_se_ - d_ew_, h_);
  max_reach_ = std::hypot(d_se_ + d_ew_, h_);
  reach_tol_ = 1e-12 * scale;
}

// ------------------------------------------------------------------ geometry

// Wrist centre, shoulder-wrist direction z_E (3.3, 3.4, 3.6), theta_4 (3.5)
// and the arm-angle reference (x_E, y_E) of (3.6).
IkStatus SrsIk::geometry(const Pose& T, Geometry& g, double& out_of_reach) const noexcept {
  const Eigen::Vector3d d = T.R * w_tip_ + T.p - S_;
  const double L = d.norm();
  g.flags = kIkRegular;
  out_of_reach = 0.0;
  if (!(L <= max_reach_ + reach_tol_)) {
    out_of_reach = std::isfinite(L) ? L - max_reach_ : std::numeric_limits<double>::infinity();
    return IkStatus::kTooFar;
  }
  if (L < min_reach_ - reach_tol_) {
    out_of_reach = min_reach_ - L;
    return IkStatus::kTooClose;
  }
  if (L > 1e-12) {
    g.u = d / L;
  } else {
    g.u = z1_;
    g.flags |= kIkWristAtShoulder;
  }
  // |v(q4)|^2 = d_se^2 + d_ew^2 + h^2 + 2 d_se d_ew cos(q4 - q4s) (cosine theorem, 3.5), in the
  // half-angle form tan(theta/2) = sqrt((max^2 - L^2) / (L^2 - min^2)), which keeps full
  // precision when folded (acos loses half the digits next to +-1).
  const double far = std::max(0.0, (max_reach_ - L) * (max_reach_ + L));
  const double near = std::max(0.0, (L - min_reach_) * (L + min_reach_));
  g.theta4 = 2.0 * std::atan2(std::sqrt(far), std::sqrt(near));
  if (std::sin(g.theta4) < kStretchedSin) g.flags |= (g.theta4 < 1.0 ? kIkStretched : kIkFolded);
  reference(g.u, g.x, g.y, g.flags);
  return IkStatus::kOk;
}

void SrsIk::reference(const Eigen::Vector3d& u, Eigen::Vector3d& x, Eigen::Vector3d& y, unsigned& flags) const noexcept {
  Eigen::Vector3d r = z1_.cross(u);
  if (r.norm() < kOnAxis) {
    r = z1_.cross(x1_);
    r -= r.dot(u) * u;
    flags |= kIkWristOnAxis1;
  }
  x = r.normalized();
  y = u.cross(x);
}

// The arm triangle in joint 4's frame for q_4 and elbow sign sigma: rows
// (v^, n3, v^ x n3) with v^ the unit S->W direction and n3 the unit direction
// from the S-W line to the elbow, n3 = -sigma (e_z x v^)/|e_z x v^|.
Eigen::Matrix3d SrsIk::triangle(double q4, int sigma) const noexcept {
  const double c = std::cos(q4), s = std::sin(q4);
  Eigen::Vector3d v(c * w_l4_.x() - s * w_l4_.y() - s_j4_.x(), s * w_l4_.x() + c * w_l4_.y() - s_j4_.y(), h_);
  double vxy = std::hypot(v.x(), v.y());
  if (vxy < 1e-12) {  // W = S: any direction in the elbow plane
    v << -s_j4_.y(), s_j4_.x(), 0.0;
    vxy = d_se_;
  }
  const Eigen::Vector3d vh = v.normalized();
  const Eigen::Vector3d n = (-sigma / vxy) * Eigen::Vector3d(-v.y(), v.x(), 0.0);
  Eigen::Matrix3d C;
  C.row(0) = vh.transpose();
  C.row(1) = n.transpose();
  C.row(2) = vh.cross(n).transpose();
  return C;
}

double SrsIk::q4_of(const Geometry& g, int elbow) const noexcept {
  return wrap_angle(q4s_ + (elbow == 0 ? g.theta4 : -g.theta4));
}

// ------------------------------------------------------------------- limits

bool SrsIk::representative(int i, double v, double ref, double& out) const noexcept {
  const double lo = lo_[static_cast<size_t>(i)], hi = hi_[static_cast<size_t>(i)];
  double c = ref + wrap_angle(v - ref);
  if (c < lo - kLimitTol)
    c += kTwoPi * std::ceil((lo - kLimitTol - c) / kTwoPi);
  else if (c > hi + kLimitTol)
    c -= kTwoPi * std::ceil((c - hi - kLimitTol) / kTwoPi);
  if (c < lo - kLimitTol || c > hi + kLimitTol) {
    out = wrap_angle(v);
    return false;
  }
  out = std::clamp(c, lo, hi);
  return true;
}

bool SrsIk::within(const Vector7d& q, const Vector7d& ref, Vector7d& out) const noexcept {
  bool ok = true;
  for (int i = 0; i < 7; ++i) ok = representative(i, q(i), ref(i), out(i)) && ok;
  return ok;
}

// ---------------------------------------------------------------- solutions

// Shoulder and wrist angles of the four (shoulder, wrist) branches for a
// joint-4 frame orientation RJ4 and q_4 (3.11-3.14).
void SrsIk::branches(const Pose& T, const Eigen::Matrix3d& RJ4, double q4, unsigned flags, Vector7d* q,
                     unsigned* deg) const noexcept {
  double a, b, c, d, e, f;
  const bool s_sing = zyz(shoulder_.pre * RJ4 * shoulder_.post, a, b, c);
  const Eigen::Matrix3d R4 = RJ4 * Eigen::AngleAxisd(q4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const bool w_sing = zyz(wrist_.pre * R4.transpose() * T.R * wrist_.post, d, e, f);
  const unsigned fl = flags | (s_sing ? kIkShoulderSingular : 0u) | (w_sing ? kIkWristSingular : 0u);
  for (int k = 0; k < 4; ++k) {
    const bool sn = k & 2, wn = k & 1;  // negative shoulder / wrist branch
    q[k] << (sn ? a + kPi : a), (sn ? -b : b) - shoulder_.lambda, (sn ? c + kPi : c), q4, (wn ? d + kPi : d),
        (wn ? -e : e) - wrist_.lambda, (wn ? f + kPi : f);
    deg[k] = fl;
  }
}

Eigen::Matrix3d SrsIk::joint4_orientation(const Geometry& g, double psi, const Eigen::Matrix3d& C) const noexcept {
  const double cp = std::cos(psi), sp = std::sin(psi);
  const Eigen::Vector3d n = cp * g.x + sp * g.y;  // elbow direction (3.8)
  Eigen::Matrix3d U;
  U << g.u, n, g.u.cross(n);
  return U * C;
}

void SrsIk::ik(const Pose& T, double psi, SrsIkResult& out) const noexcept {
  Geometry g;
  out.status = geometry(T, g, out.out_of_reach);
  if (out.status != IkStatus::kOk) {
    out.count = 0;
    return;
  }
  static const Vector7d zero = Vector7d::Zero();
  for (int e = 0; e < 2; ++e) {
    const double q4 = q4_of(g, e);
    const Eigen::Matrix3d C = triangle(q4, e == 0 ? 1 : -1);
    branches(T, joint4_orientation(g, psi, C), q4, g.flags, &out.q[4 * e], &out.degeneracy[4 * e]);
  }
  for (int k = 0; k < kSrsBranches; ++k) out.within_limits[k] = within(out.q[k], zero, out.q[k]);
  out.count = kSrsBranches;
}

int SrsIk::branch(const Vector7d& q) const noexcept {
  const int e = wrap_angle(q(3) - q4s_) >= 0.0 ? 0 : 1;
  const int s = std::sin(q(1) + shoulder_.lambda) >= 0.0 ? 0 : 1;
  const int w = std::sin(q(5) + wrist_.lambda) >= 0.0 ? 0 : 1;
  return 4 * e + 2 * s + w;
}

double SrsIk::arm_angle(const Vector7d& q) const noexcept {
  // The same path as ik: W from the tip pose, then the elbow direction of the
  // arm triangle carried into the base frame by joint 4's frame.
  Pose Tt = P_[0], J4;
  for (int i = 0; i < 7; ++i) {
    if (i > 0) Tt = Tt * P_[i];
    if (i == 3) J4 = Tt;
    Tt = rotate_z(Tt, std::cos(q(i)), std::sin(q(i)));
  }
  Tt = Tt * P_[7];
  Eigen::Vector3d d = Tt.R * w_tip_ + Tt.p - S_;
  unsigned flags = 0;
  const double L = d.norm();
  const Eigen::Vector3d u = L > 1e-12 ? Eigen::Vector3d(d / L) : z1_;
  Eigen::Vector3d x, y;
  reference(u, x, y, flags);
  const int sigma = wrap_angle(q(3) - q4s_) >= 0.0 ? 1 : -1;
  const Eigen::Vector3d n = J4.R * triangle(q(3), sigma).row(1).transpose();
  return wrap_angle(std::atan2(n.dot(y), n.dot(x)));
}

// ------------------------------------------------ arm angle as the variable

// For one elbow branch, every rotation the joint angles are read from is
// affine in (cos psi, sin psi): R_J4(psi) = (U0 + cos psi Uc + sin psi Us) C.
void SrsIk::coefficients(const Pose& T, const Geometry& g, int elbow, Coeffs& k) const noexcept {
  k.q4 = q4_of(g, elbow);
  const Eigen::Matrix3d C = triangle(k.q4, elbow == 0 ? 1 : -1);
  Eigen::Matrix3d U0 = Eigen::Matrix3d::Zero(), Uc = Eigen::Matrix3d::Zero(), Us = Eigen::Matrix3d::Zero();
  U0.col(0) = g.u;
  Uc.col(1) = g.x;
  Uc.col(2) = g.y;
  Us.col(1) = g.y;
  Us.col(2) = -g.x;
  const Eigen::Matrix3d Ls = shoulder_.pre, Rs = C * shoulder_.post;
  k.G[0] = Ls * U0 * Rs;
  k.G[1] = Ls * Uc * Rs;
  k.G[2] = Ls * Us * Rs;
  const Eigen::Matrix3d Lw =
      wrist_.pre * Eigen::AngleAxisd(-k.q4, Eigen::Vector3d::UnitZ()).toRotationMatrix() * C.transpose();
  const Eigen::Matrix3d Rw = T.R * wrist_.post;
  k.N[0] = Lw * U0.transpose() * Rw;
  k.N[1] = Lw * Uc.transpose() * Rw;
  k.N[2] = Lw * Us.transpose() * Rw;
  k.q4_ok = representative(3, k.q4, 0.0, k.q4);
}

// The four (shoulder, wrist) branches of an elbow branch at psi, from the
// coefficient form (joint values not wrapped).
void SrsIk::evaluate(const Coeffs& k, double psi, std::array<Vector7d, 4>& q, unsigned* singular) const noexcept {
  const double c = std::cos(psi), s = std::sin(psi);
  auto entry = [&](const std::array<Eigen::Matrix3d, 3>& M, int i, int j) {
    return M[0](i, j) + c * M[1](i, j) + s * M[2](i, j);
  };
  const double g02 = entry(k.G, 0, 2), g12 = entry(k.G, 1, 2), g22 = entry(k.G, 2, 2), g20 = entry(k.G, 2, 0),
               g21 = entry(k.G, 2, 1);
  const double n02 = entry(k.N, 0, 2), n12 = entry(k.N, 1, 2), n22 = entry(k.N, 2, 2), n20 = entry(k.N, 2, 0),
               n21 = entry(k.N, 2, 1);
  double a = std::atan2(g12, g02), b = std::atan2(std::hypot(g02, g12), g22), cc = std::atan2(g21, -g20);
  double d = std::atan2(n12, n02), e = std::atan2(std::hypot(n02, n12), n22), f = std::atan2(n21, -n20);
  unsigned fl = 0;
  auto full = [&](const std::array<Eigen::Matrix3d, 3>& M) { return Eigen::Matrix3d(M[0] + c * M[1] + s * M[2]); };
  if (std::hypot(g02, g12) < kSingularSin) {  // the same convention as ik (q_1 = 0)
    zyz(full(k.G), a, b, cc);
    fl |= kIkShoulderSingular;
  }
  if (std::hypot(n02, n12) < kSingularSin) {
    zyz(full(k.N), d, e, f);
    fl |= kIkWristSingular;
  }
  if (singular) *singular = fl;
  for (int br = 0; br < 4; ++br) {
    const bool sn = br & 2, wn = br & 1;
    q[br] << (sn ? a + kPi : a), (sn ? -b : b) - shoulder_.lambda, (sn ? cc + kPi : cc), k.q4, (wn ? d + kPi : d),
        (wn ? -e : e) - wrist_.lambda, (wn ? f + kPi : f);
  }
}

// Breakpoints of one elbow branch: psi where a joint meets a limit (modulo
// 2 pi) or a spherical group is singular (its outer angles jump by pi there).
int SrsIk::breakpoints(const Coeffs& k, double* r) const noexcept {
  int n = 0;
  auto group = [&](const std::array<Eigen::Matrix3d, 3>& M, int j0, double lambda) {
    // al sin + be cos + ga of entry (i, j): (M[2], M[1], M[0]).
    auto eq = [&](double wa, int ia, int ja, double wb, int ib, int jb, double cst) {
      roots(wa * M[2](ia, ja) + wb * M[2](ib, jb), wa * M[1](ia, ja) + wb * M[1](ib, jb),
            wa * M[0](ia, ja) + wb * M[0](ib, jb) + cst, r, n);
    };
    for (int which = 0; which < 3; ++which) {
      const int i = j0 + which;
      const double lo = lo_[static_cast<size_t>(i)], hi = hi_[static_cast<size_t>(i)];
      if (which != 1 && !(hi - lo < kTwoPi)) continue;  // a roll joint spanning a full turn never binds
      for (double l : {lo, hi}) {
        if (!std::isfinite(l)) continue;
        const double cl = std::cos(l), sl = std::sin(l);
        if (which == 0)  // atan2(G12, G02) = l  <=>  G12 cos l - G02 sin l = 0
          eq(cl, 1, 2, -sl, 0, 2, 0.0);
        else if (which == 2)  // atan2(G21, -G20) = l  <=>  G21 cos l + G20 sin l = 0
          eq(cl, 2, 1, sl, 2, 0, 0.0);
        else  // +-b - lambda = l  <=>  G22 = cos(l + lambda)
          eq(1.0, 2, 2, 0.0, 2, 2, -std::cos(l + lambda));
      }
    }
    eq(1.0, 2, 2, 0.0, 2, 2, -1.0);  // singular: G22 = +1
    eq(1.0, 2, 2, 0.0, 2, 2, 1.0);   // singular: G22 = -1
  };
  group(k.G, 0, shoulder_.lambda);
  group(k.N, 4, wrist_.lambda);
  std::sort(r, r + n);
  int m = 0;
  for (int i = 0; i < n; ++i)
    if (m == 0 || r[i] - r[m - 1] > 1e-12) r[m++] = r[i];
  if (m > 1 && r[m - 1] - r[0] > kTwoPi - 1e-12) --m;
  return m;
}

void SrsIk::intervals(const Coeffs& k, std::array<PsiIntervals, 4>& out) const noexcept {
  for (auto& b : out) b.count = 0;
  if (!k.q4_ok) return;
  double r[48];
  const int n = breakpoints(k, r);
  static const Vector7d zero = Vector7d::Zero();
  std::array<Vector7d, 4> q;
  Vector7d tmp;
  auto feasible = [&](double psi, std::array<bool, 4>& ok) {
    evaluate(k, psi, q);
    for (int b = 0; b < 4; ++b) ok[b] = within(q[b], zero, tmp);
  };
  auto push = [](PsiIntervals& P, double lo, double hi) {
    if (P.count > 0 && lo <= P.interval[P.count - 1][1] + 1e-12) {
      P.interval[P.count - 1][1] = hi;
    } else if (P.count < kMaxPsiIntervals) {
      P.interval[P.count++] = {lo, hi};
    }
  };
  std::array<bool, 4> ok;
  if (n == 0) {
    feasible(0.0, ok);
    for (int b = 0; b < 4; ++b)
      if (ok[b]) push(out[b], -kPi, kPi);
    return;
  }
  // The sub-interval through +-pi first (as its part [-pi, r0]), then the
  // inner ones, then its part [r_{n-1}, pi].
  std::array<bool, 4> wrap_ok;
  feasible(0.5 * (r[n - 1] + r[0] + kTwoPi), wrap_ok);
  for (int b = 0; b < 4; ++b)
    if (wrap_ok[b] && r[0] > -kPi) push(out[b], -kPi, r[0]);
  for (int i = 0; i + 1 < n; ++i) {
    feasible(0.5 * (r[i] + r[i + 1]), ok);
    for (int b = 0; b < 4; ++b)
      if (ok[b]) push(out[b], r[i], r[i + 1]);
  }
  for (int b = 0; b < 4; ++b)
    if (wrap_ok[b]) push(out[b], r[n - 1], kPi);
}

void SrsIk::arm_angle_intervals(const Pose& T, SrsIntervalsResult& out) const noexcept {
  Geometry g;
  out.status = geometry(T, g, out.out_of_reach);
  for (auto& b : out.branch) b.count = 0;
  if (out.status != IkStatus::kOk) return;
  for (int e = 0; e < 2; ++e) {
    Coeffs k;
    coefficients(T, g, e, k);
    std::array<PsiIntervals, 4> part;
    intervals(k, part);
    for (int b = 0; b < 4; ++b) out.branch[4 * e + b] = part[b];
  }
}

// --------------------------------------------------------------- ik_nearest

// A singular spherical group (outer joints i, i+2): only q_i + sgn q_{i+2} is
// fixed (sgn = +1 when the middle angle is 0, -1 when it is pi). Re-split it
// to minimise w_i t_i^2 + w_{i+2} t_{i+2}^2 (t = q - ref) when the split is
// inside the limits.
void SrsIk::split_family(int i, double lambda, const Vector7d& ref, const Vector7d& w, Vector7d& x) const noexcept {
  const int j = i + 2;
  const double sgn = std::cos(x(i + 1) + lambda) > 0.0 ? 1.0 : -1.0;
  const double ws = w(i) + w(j);
  const double delta = wrap_angle(x(i) + sgn * x(j) - (ref(i) + sgn * ref(j)));
  const double ti = ws > 0.0 ? delta * w(j) / ws : 0.5 * delta;
  const double tj = sgn * (ws > 0.0 ? delta * w(i) / ws : 0.5 * delta);
  double ni, nj;
  if (!representative(i, ref(i) + ti, ref(i), ni) || !representative(j, ref(j) + tj, ref(j), nj)) return;
  auto c = [&](double a, double b) { return w(i) * (a - ref(i)) * (a - ref(i)) + w(j) * (b - ref(j)) * (b - ref(j)); };
  if (c(ni, nj) < c(x(i), x(j))) {
    x(i) = ni;
    x(j) = nj;
  }
}

IkStatus SrsIk::ik_nearest(const Pose& T, const Vector7d& q_ref, const Vector7d& weights, Vector7d& q_out,
                           double* out_of_reach) const noexcept {
  Geometry g;
  double oor = 0.0;
  const IkStatus st = geometry(T, g, oor);
  if (out_of_reach) *out_of_reach = oor;
  if (st != IkStatus::kOk) return st;
  const double psi_ref = arm_angle(q_ref);

  std::array<Vector7d, 4> q;
  Vector7d rep;
  auto cost = [&](const Vector7d& x, unsigned singular) {
    within(x, q_ref, rep);
    if (singular & kIkShoulderSingular) split_family(0, shoulder_.lambda, q_ref, weights, rep);
    if (singular & kIkWristSingular) split_family(4, wrist_.lambda, q_ref, weights, rep);
    return (weights.array() * (rep - q_ref).array().square()).sum();
  };
  // Candidates: sampled local minima with their brackets; the best kRefine
  // are refined by Brent's method.
  struct Candidate {
    double cost, psi, a, c;
    int branch;
  };
  constexpr int kGrid = 36, kRefine = 3;
  std::array<Candidate, kRefine> cand;
  int nc = 0;
  auto offer = [&](const Candidate& c) {
    int pos = nc < kRefine ? nc++ : kRefine;
    if (pos == kRefine && c.cost >= cand[kRefine - 1].cost) return;
    if (pos == kRefine) pos = kRefine - 1;
    while (pos > 0 && cand[pos - 1].cost > c.cost) {
      cand[pos] = cand[pos - 1];
      --pos;
    }
    cand[pos] = c;
  };
  std::array<Coeffs, 2> coeffs;
  for (int e = 0; e < 2; ++e) {
    Coeffs& k = coeffs[e];
    coefficients(T, g, e, k);
    std::array<PsiIntervals, 4> iv;
    intervals(k, iv);
    // The grid once for the four branches of this elbow branch.
    std::array<std::array<double, kGrid>, 4> grid;
    for (int t = 0; t < kGrid; ++t) {
      unsigned sing = 0;
      evaluate(k, -kPi + kTwoPi * t / kGrid, q, &sing);
      for (int b = 0; b < 4; ++b) grid[b][t] = iv[b].count ? cost(q[b], sing) : 0.0;
    }
    for (int b = 0; b < 4; ++b) {
      auto f = [&](double psi) {
        unsigned sing = 0;
        evaluate(k, psi, q, &sing);
        return cost(q[b], sing);
      };
      for (int j = 0; j < iv[b].count; ++j) {
        const double lo = iv[b].interval[j][0], hi = iv[b].interval[j][1];
        // Samples: the endpoints, the grid points inside, q_ref's arm angle.
        double xs[kGrid + 3], fs[kGrid + 3];
        int ns = 0;
        xs[ns] = lo;
        fs[ns++] = f(lo);
        for (int t = std::max(0, static_cast<int>(std::ceil((lo + kPi) / kTwoPi * kGrid))); t < kGrid; ++t) {
          const double x = -kPi + kTwoPi * t / kGrid;
          if (x >= hi) break;
          if (x <= lo) continue;
          if (psi_ref > xs[ns - 1] && psi_ref < x) {
            xs[ns] = psi_ref;
            fs[ns++] = f(psi_ref);
          }
          xs[ns] = x;
          fs[ns++] = grid[b][t];
        }
        if (psi_ref > xs[ns - 1] && psi_ref < hi) {
          xs[ns] = psi_ref;
          fs[ns++] = f(psi_ref);
        }
        if (hi > xs[ns - 1]) {
          xs[ns] = hi;
          fs[ns++] = f(hi);
        }
        for (int t = 0; t < ns; ++t)
          if ((t == 0 || fs[t] <= fs[t - 1]) && (t == ns - 1 || fs[t] <= fs[t + 1]))
            offer(Candidate{fs[t], xs[t], xs[t > 0 ? t - 1 : t], xs[t + 1 < ns ? t + 1 : t], 4 * e + b});
      }
    }
  }
  if (nc == 0) return IkStatus::kNoSolutionInLimits;
  Candidate best = cand[0];
  for (int i = 0; i < nc; ++i) {
    Candidate c = cand[i];
    if (c.c - c.a > 1e-12) {
      const Coeffs& k = coeffs[c.branch / 4];
      const int b = c.branch % 4;
      double x;
      const double fx = brent_minimise(
          [&](double psi) {
            unsigned sing = 0;
            evaluate(k, psi, q, &sing);
            return cost(q[b], sing);
          },
          c.a, c.c, x);
      if (fx < c.cost) {
        c.cost = fx;
        c.psi = x;
      }
    }
    if (c.cost < best.cost) best = c;
  }

  // Exact solution at the chosen arm angle and branch.
  const int e = best.branch / 4;
  const double q4 = q4_of(g, e);
  Vector7d sol[4];
  unsigned deg[4];
  branches(T, joint4_orientation(g, best.psi, triangle(q4, e == 0 ? 1 : -1)), q4, g.flags, sol, deg);
  const int b = best.branch % 4;
  Vector7d x;
  if (!within(sol[b], q_ref, x)) return IkStatus::kNoSolutionInLimits;  // rounding at an interval end
  if (deg[b] & kIkShoulderSingular) split_family(0, shoulder_.lambda, q_ref, weights, x);
  if (deg[b] & kIkWristSingular) split_family(4, wrist_.lambda, q_ref, weights, x);
  q_out = x;
  return IkStatus::kOk;
}

}  // namespace mobman
