#pragma once
// Closed-form inverse kinematics of SRS 7-DOF arms parameterised by the arm
// (elbow) angle psi (seed 3.2.2.2, eqs. 3.3-3.14, corrected: docs/seed-errata.md).
//
// SRS chain: joints 1-3 have intersecting axes (the shoulder point S, fixed in
// the base), joints 5-7 have intersecting axes (the wrist point W, fixed in the
// flange frame), consecutive axes inside each triple are perpendicular, and
// joint 4 is an elbow: S and W project onto the same point E of its axis, at
// distances d_se and d_ew > 0 (the axis is perpendicular to the upper arm E-S
// and to the lower arm E-W). The LWA3 (seed Table 3.1) and the KUKA iiwa are
// such chains; the check uses the model's placements, not a DH table, so URDF
// models work too.
//
// Solution (derived in docs/seed-errata.md, section "Inverse kinematics"):
//  1. W = T * w (w: wrist centre in the flange frame, seed 3.3); the distance
//     L = |W - S| fixes theta_4 = q_4 - q_4s by the cosine theorem (3.4-3.5),
//     q_4s being the stretched value of q_4 (0 for the LWA3); elbow branch
//     sign(theta_4).
//  2. The arm angle psi (3.6-3.8 with z_E = (W-S)/|W-S|) fixes the direction
//     n = cos(psi) x_E + sin(psi) y_E from the S-W line to the elbow, with
//     x_E = (z_1 x z_E)/|z_1 x z_E| (z_1: joint 1's axis = base z for the LWA3),
//     y_E = z_E x x_E. So psi = pi/2 puts the elbow above the S-W line in the
//     vertical plane through it, psi = 0 on the horizontal to its right.
//     Fallback when W lies on joint 1's axis (z_1 x z_E = 0): x_E = z_1 x x_1
//     (x_1: joint 1's frame x axis at q_1 = 0; base y for the LWA3), the limit
//     of (3.6) when W approaches the axis from the +x_1 side.
//  3. The joint-4 frame orientation maps the arm triangle's (S->W, elbow)
//     directions onto (z_E, n): closed form, no reference solution (3.9-3.11).
//  4. Shoulder and wrist angles: a generalised ZYZ decomposition of the
//     shoulder and wrist rotations (3.12, 3.14) whose axes are taken from the
//     placements, so every alpha sign pattern is handled (the seed's plain ZYZ
//     is right only for alpha = (-90, +90) at the shoulder and wrist). Two
//     branches each: sign(sin(q_2 + lambda_s)) and sign(sin(q_6 + lambda_w)),
//     lambda = angle from axis 1 to axis 3 about axis 2 (0 for the LWA3).
// Eight solutions per (T, psi): branch b = 4*elbow + 2*shoulder + wrist,
// each bit 0 for the positive sign (elbow: theta_4 in [0, pi]).
//
// Degenerate cases (never NaN; flags in SrsIkResult::degeneracy):
//  - stretched (theta_4 = 0) or folded (|theta_4| = pi): the elbow lies on the
//    S-W line; psi still rotates the whole arm about that line. The elbow
//    direction in the arm triangle is then taken from the positive elbow
//    branch, so both elbow branches return the same q_4 and their shoulder and
//    wrist solutions differ by psi + pi.
//  - W on joint 1's axis: the reference fallback above.
//  - W = S (only when d_se = d_ew and the arm is folded): z_E := z_1.
//  - shoulder / wrist singular (sin(q_2 + lambda_s) = 0 or sin(q_6 + lambda_w)
//    = 0): q_1 and q_3 (q_5, q_7) form a one-parameter family (only their sum
//    or difference is fixed); ik returns q_1 = 0 (q_5 = 0) for the positive
//    branch, ik_nearest splits the family closest to q_ref.
//
// Joint values: ik returns each joint wrapped into (-pi, pi], or shifted by
// 2 pi into its limits when that is possible; within_limits says whether the
// whole solution is inside the limits (a joint less than 1e-12 rad outside
// counts as inside and is clamped onto the limit).
//
// Known limit: a pose whose only solutions within the limits sit at an
// isolated arm angle where the shoulder or wrist is singular (feasible only
// through the one-parameter family) has no interval of positive length, so
// arm_angle_intervals reports none and ik_nearest fails there.
//
// Hot path: ik, arm_angle, arm_angle_intervals and ik_nearest are noexcept and
// allocation-free (fixed-size outputs). Construction validates the chain and
// throws ModelError.
#include <array>
#include <cstdint>

#include "mobman/model/arm_model.hpp"

namespace mobman {

inline constexpr int kSrsBranches = 8;
// Capacity of the per-branch interval list (at most 32 breakpoints per branch:
// 6 joints x 2 limits x 2 roots, plus 2 x 2 singular tangencies x 2).
inline constexpr int kMaxPsiIntervals = 40;

enum class IkStatus : std::uint8_t {
  kOk = 0,
  kTooFar,              // L > max reach of the wrist centre; out_of_reach = L - max [m]
  kTooClose,            // L < min reach of the wrist centre; out_of_reach = min - L [m]
  kNoSolutionInLimits,  // reachable, but no branch and no psi keeps every joint inside its limits
};

const char* to_string(IkStatus s) noexcept;

// Bit flags of SrsIkResult::degeneracy.
enum IkDegeneracy : unsigned {
  kIkRegular = 0,
  kIkStretched = 1u << 0,         // theta_4 = 0: elbow on the S-W line
  kIkFolded = 1u << 1,            // |theta_4| = pi
  kIkWristOnAxis1 = 1u << 2,      // W on joint 1's axis: psi reference fallback
  kIkWristAtShoulder = 1u << 3,   // W = S
  kIkShoulderSingular = 1u << 4,  // q_1, q_3 one-parameter family
  kIkWristSingular = 1u << 5,     // q_5, q_7 one-parameter family
};

struct SrsIkResult {
  IkStatus status = IkStatus::kOk;
  double out_of_reach = 0.0;  // [m], > 0 only for kTooFar / kTooClose
  int count = 0;              // kSrsBranches when reachable, else 0
  std::array<Vector7d, kSrsBranches> q;
  std::array<bool, kSrsBranches> within_limits{};
  std::array<unsigned, kSrsBranches> degeneracy{};
};

// Feasible arm angles of one branch: intervals [lo, hi] with -pi <= lo <= hi <= pi,
// sorted; an interval through +-pi is reported as [.., pi] and [-pi, ..].
struct PsiIntervals {
  int count = 0;
  std::array<std::array<double, 2>, kMaxPsiIntervals> interval;
};

struct SrsIntervalsResult {
  IkStatus status = IkStatus::kOk;  // kOk, kTooFar or kTooClose
  double out_of_reach = 0.0;
  std::array<PsiIntervals, kSrsBranches> branch;
};

class SrsIk {
 public:
  // Verifies that `model` is an SRS chain (see above); throws ModelError with
  // the reason otherwise. Keeps its own copy of what it needs (no reference
  // to `model` is stored).
  explicit SrsIk(const ArmModel& model);

  // All 8 solutions for tip pose T (base frame) and arm angle psi [rad].
  void ik(const Pose& T, double psi, SrsIkResult& out) const noexcept;

  // Arm angle of configuration q (the inverse map: ik(fk(q), arm_angle(q))
  // contains q up to 2 pi wrapping). Returns a value in (-pi, pi].
  double arm_angle(const Vector7d& q) const noexcept;
  // Branch index of q (4*elbow + 2*shoulder + wrist, as in ik).
  int branch(const Vector7d& q) const noexcept;

  // Per branch, the arm angles whose solution is inside every joint limit:
  // exact breakpoints (closed-form roots of the limit-crossing equations
  // a sin(psi) + b cos(psi) + c = 0 of every joint, and the shoulder/wrist
  // singular arm angles), feasibility decided between breakpoints.
  void arm_angle_intervals(const Pose& T, SrsIntervalsResult& out) const noexcept;

  // The solution inside the limits closest to q_ref in the weighted distance
  // sum_i w_i (q_i - q_ref_i)^2 (joint angles shifted by 2 pi towards q_ref
  // where the limits allow), over every branch and arm angle: a sampled search
  // of each feasible interval (plus its endpoints and q_ref's own arm angle),
  // refined by Brent's minimisation. weights >= 0 (not checked here).
  // Returns kOk and writes q, or a failure status (q untouched);
  // out_of_reach as in SrsIkResult.
  IkStatus ik_nearest(const Pose& T, const Vector7d& q_ref, const Vector7d& weights, Vector7d& q,
                      double* out_of_reach = nullptr) const noexcept;

  // Link lengths [m]: base origin to shoulder, shoulder to elbow, elbow to
  // wrist, wrist to flange origin.
  double d_bs() const noexcept { return d_bs_; }
  double d_se() const noexcept { return d_se_; }
  double d_ew() const noexcept { return d_ew_; }
  double d_wf() const noexcept { return d_wf_; }
  double q4_stretched() const noexcept { return q4s_; }
  // Reach of the wrist centre from the shoulder [m].
  double min_reach() const noexcept { return min_reach_; }
  double max_reach() const noexcept { return max_reach_; }

  // One spherical group (shoulder or wrist), R = Rz(a) F1 Rz(b) F2 Rz(c) with
  // fixed rotations F1, F2 between its joints: pre * R_outer * post =
  // Rz(a) Ry(b + lambda) Rz(c) (a plain ZYZ), see ik_srs.cpp.
  struct Spherical {
    Eigen::Matrix3d pre, post;
    double lambda = 0.0;  // angle from the group's first axis to its third about its second
  };

 private:
  struct Geometry {  // of one pose: S->W direction, theta_4 = |q_4 - q_4s|, psi reference
    Eigen::Vector3d u, x, y;
    double theta4 = 0.0;
    unsigned flags = 0;
  };
  struct Coeffs {  // one elbow branch: G(psi), N(psi) = M[0] + cos(psi) M[1] + sin(psi) M[2]
    std::array<Eigen::Matrix3d, 3> G, N;
    double q4 = 0.0;
    bool q4_ok = true;
  };

  IkStatus geometry(const Pose& T, Geometry& g, double& out_of_reach) const noexcept;
  void reference(const Eigen::Vector3d& u, Eigen::Vector3d& x, Eigen::Vector3d& y, unsigned& flags) const noexcept;
  Eigen::Matrix3d triangle(double q4, int sigma) const noexcept;
  double q4_of(const Geometry& g, int elbow) const noexcept;
  Eigen::Matrix3d joint4_orientation(const Geometry& g, double psi, const Eigen::Matrix3d& C) const noexcept;
  void branches(const Pose& T, const Eigen::Matrix3d& RJ4, double q4, unsigned flags, Vector7d* q,
                unsigned* deg) const noexcept;
  bool representative(int i, double v, double ref, double& out) const noexcept;
  bool within(const Vector7d& q, const Vector7d& ref, Vector7d& out) const noexcept;
  void coefficients(const Pose& T, const Geometry& g, int elbow, Coeffs& k) const noexcept;
  void evaluate(const Coeffs& k, double psi, std::array<Vector7d, 4>& q, unsigned* singular = nullptr) const noexcept;
  void split_family(int i, double lambda, const Vector7d& ref, const Vector7d& w, Vector7d& x) const noexcept;
  int breakpoints(const Coeffs& k, double* r) const noexcept;
  void intervals(const Coeffs& k, std::array<PsiIntervals, 4>& out) const noexcept;

  Pose P_[8];                 // placements P_0..P_6 and the tip P_7
  Spherical shoulder_, wrist_;
  Eigen::Vector3d S_;         // shoulder point, base frame
  Eigen::Vector3d w_tip_;     // wrist point in the flange frame
  Eigen::Vector3d s_j4_;      // shoulder point in joint 4's frame
  Eigen::Vector3d w_l4_;      // wrist point in link 4's frame
  Eigen::Vector3d z1_, x1_;   // joint 1 axis and x axis at q_1 = 0, base frame
  double d_bs_ = 0, d_se_ = 0, d_ew_ = 0, d_wf_ = 0, h_ = 0, q4s_ = 0;
  double min_reach_ = 0, max_reach_ = 0, reach_tol_ = 0;
  std::array<double, 7> lo_{}, hi_{};
};

}  // namespace mobman
