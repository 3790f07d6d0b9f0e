// Closed-form SRS inverse kinematics: FK round trips on the LWA3 and random
// SRS chains, degenerate cases, joint-limit intervals, ik_nearest, agreement
// with KDL's numeric ChainIkSolverPos_LMA, refusal of non-SRS chains.
#include <gtest/gtest.h>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>

#include "mobman/io/kdl_chain.hpp"
#include "mobman/kinematics/forward_kinematics.hpp"
#include "mobman/kinematics/ik_srs.hpp"
#include "alloc_counter.hpp"
#include "test_support.hpp"

namespace mobman {
namespace {

constexpr double kPi = 3.14159265358979323846;

double wrap(double a) { return std::remainder(a, 2.0 * kPi); }

double position_error(const Pose& a, const Pose& b) { return (a.p - b.p).norm(); }
double orientation_error(const Pose& a, const Pose& b) {  // rotation angle of a^T b, accurate near 0
  const Eigen::Matrix3d E = a.R.transpose() * b.R;
  const Eigen::Vector3d v(E(2, 1) - E(1, 2), E(0, 2) - E(2, 0), E(1, 0) - E(0, 1));
  return std::atan2(0.5 * v.norm(), 0.5 * (E.trace() - 1.0));
}
double joint_distance(const Vector7d& a, const Vector7d& b) {  // max over joints, up to 2 pi
  double d = 0.0;
  for (int i = 0; i < 7; ++i) d = std::max(d, std::abs(wrap(a(i) - b(i))));
  return d;
}

// The LWA3 DH table (seed Table 3.1), to derive variants of it.
std::vector<DHRow> lwa3_dh() {
  const double d[7] = {0.300, 0.0, 0.328, 0.0, 0.2765, 0.0, 0.3857}, al[7] = {-1, 1, -1, 1, -1, 1, 0};
  std::vector<DHRow> dh(7);
  for (int i = 0; i < 7; ++i) dh[i] = DHRow{d[i], 0.0, al[i] * kPi / 2, 0.0};
  return dh;
}

Vector7d random_q7(const ArmModel& m, std::mt19937& rng) { return test::random_q(m, rng); }

Joint plain_joint(int i, double lo, double hi) {
  Joint j;
  j.name = "j" + std::to_string(i + 1);
  j.link_name = "l" + std::to_string(i + 1);
  j.limits.lower = lo;
  j.limits.upper = hi;
  j.link.mass = 1.0;
  j.link.inertia = Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal();
  return j;
}

// SRS chain from DH: d2 = d4 = d6 = 0, a = 0, alpha = sign_i * 90 deg.
ArmModel srs_dh(const std::array<double, 4>& d, const std::array<int, 6>& sign, double lim = 2.9,
                const std::array<double, 7>& offset = {}) {
  std::vector<DHRow> dh(7);
  const double ds[7] = {d[0], 0.0, d[1], 0.0, d[2], 0.0, d[3]};
  for (int i = 0; i < 7; ++i) dh[i] = DHRow{ds[i], 0.0, i < 6 ? sign[i] * kPi / 2 : 0.0, offset[i]};
  std::vector<Joint> joints;
  for (int i = 0; i < 7; ++i) joints.push_back(plain_joint(i, -lim, lim));
  return ArmModel::from_dh("srs", dh, joints);
}

// Every solution reproduces T; returns the index of the one equal to q (or -1).
int check_solutions(const ArmModel& m, const SrsIkResult& r, const Pose& T, const Vector7d& q, double q_tol,
                    double* max_pos = nullptr, double* max_rot = nullptr) {
  EXPECT_EQ(r.status, IkStatus::kOk);
  EXPECT_EQ(r.count, kSrsBranches);
  int found = -1;
  for (int k = 0; k < r.count; ++k) {
    EXPECT_TRUE(r.q[k].allFinite());
    const Pose F = forward_kinematics(m, r.q[k]);
    const double ep = position_error(F, T), er = orientation_error(F, T);
    if (max_pos) *max_pos = std::max(*max_pos, ep);
    if (max_rot) *max_rot = std::max(*max_rot, er);
    EXPECT_LT(ep, 1e-10) << "branch " << k;
    EXPECT_LT(er, 1e-10) << "branch " << k;
    if (found < 0 && joint_distance(r.q[k], q) < q_tol) found = k;
  }
  return found;
}

void round_trips(const ArmModel& m, int samples, unsigned seed, double* max_pos, double* max_rot) {
  const SrsIk ik(m);
  std::mt19937 rng(seed);
  SrsIkResult r;
  int missing = 0;
  for (int s = 0; s < samples; ++s) {
    const Vector7d q = random_q7(m, rng);
    const Pose T = forward_kinematics(m, q);
    ik.ik(T, ik.arm_angle(q), r);
    const int k = check_solutions(m, r, T, q, 1e-7, max_pos, max_rot);
    if (k < 0) {
      ++missing;
      ADD_FAILURE() << "q not among the solutions at its own arm angle: " << q.transpose();
    } else {
      EXPECT_EQ(k, ik.branch(q));
      EXPECT_TRUE(r.within_limits[k]);
    }
    if (::testing::Test::HasFailure() && missing > 3) return;
  }
}

TEST(SrsIk, Lwa3Geometry) {
  const SrsIk ik(test::lwa3());
  EXPECT_NEAR(ik.d_bs(), 0.300, 1e-12);
  EXPECT_NEAR(ik.d_se(), 0.328, 1e-12);
  EXPECT_NEAR(ik.d_ew(), 0.2765, 1e-12);
  EXPECT_NEAR(ik.d_wf(), 0.3857, 1e-12);
  EXPECT_NEAR(ik.q4_stretched(), 0.0, 1e-12);
  EXPECT_NEAR(ik.max_reach(), 0.328 + 0.2765, 1e-12);
  EXPECT_NEAR(ik.min_reach(), 0.328 - 0.2765, 1e-12);
}

TEST(SrsIk, Lwa3RoundTrip100k) {
  double ep = 0.0, er = 0.0;
  round_trips(test::lwa3(), 100000, 1, &ep, &er);
  RecordProperty("max_position_error", std::to_string(ep));
  RecordProperty("max_orientation_error", std::to_string(er));
  std::printf("LWA3, 100000 poses x 8 solutions: max position error %.3g m, orientation error %.3g rad\n", ep, er);
}

TEST(SrsIk, RandomSrsChainsRoundTrip) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> len(0.05, 0.6), off(-kPi, kPi);
  std::bernoulli_distribution coin(0.5);
  double ep = 0.0, er = 0.0;
  for (int c = 0; c < 40; ++c) {
    std::array<int, 6> sign = {-1, 1, -1, 1, -1, 1};  // the LWA3 / seed pattern
    if (c % 2 == 1)
      for (int& s : sign) s = coin(rng) ? 1 : -1;  // other sign patterns (the ZYZ sign issue)
    std::array<double, 7> offset{};
    if (c % 4 == 3)
      for (double& o : offset) o = off(rng);  // theta offsets: q_4s != 0, rotated Euler frames
    const ArmModel m = srs_dh({len(rng), len(rng), len(rng), len(rng)}, sign, 2.9, offset);
    round_trips(m, 2000, 100 + c, &ep, &er);
  }
  std::printf("40 random SRS chains x 2000 poses: max position error %.3g m, orientation error %.3g rad\n", ep, er);
}

TEST(SrsIk, AllAlphaSignPatterns) {
  double ep = 0.0, er = 0.0;
  for (int pattern = 0; pattern < 64; ++pattern) {
    std::array<int, 6> sign;
    for (int i = 0; i < 6; ++i) sign[i] = (pattern >> i) & 1 ? 1 : -1;
    round_trips(srs_dh({0.3, 0.328, 0.2765, 0.3857}, sign), 300, 500 + pattern, &ep, &er);
  }
}

// A URDF-loaded chain and a chain with an arbitrary base and tip placement
// (not a DH table) work the same.
TEST(SrsIk, NonDhPlacements) {
  const ArmModel& lwa = test::lwa3();
  const ArmModel again = load_urdf_string(to_urdf(lwa), "base_link", "flange");
  double ep = 0.0, er = 0.0;
  round_trips(again, 2000, 3, &ep, &er);
  std::mt19937 rng(5);
  std::vector<Joint> joints = lwa.joints();
  joints[0].placement = test::random_pose(rng) * joints[0].placement;
  const ArmModel moved("moved", "b", "t", joints, lwa.tip_placement() * test::random_pose(rng));
  round_trips(moved, 5000, 4, &ep, &er);
}

TEST(SrsIk, EveryArmAngleGivesTheSamePose) {
  const ArmModel& m = test::lwa3();
  const SrsIk ik(m);
  std::mt19937 rng(8);
  SrsIkResult r;
  for (int s = 0; s < 200; ++s) {
    const Vector7d q = random_q7(m, rng);
    const Pose T = forward_kinematics(m, q);
    for (double psi = -kPi; psi < kPi; psi += 0.37) {
      ik.ik(T, psi, r);
      check_solutions(m, r, T, q, 0.0);
      for (int k = 0; k < 8; ++k)
        if (!(r.degeneracy[k] & (kIkStretched | kIkFolded)) || k < 4)
          EXPECT_NEAR(wrap(ik.arm_angle(r.q[k]) - psi), 0.0, 1e-9);
    }
  }
}

// The seed's elbow circle (3.6-3.8, z_E corrected): the elbow point E of a
// solution is o_E + R (cos psi x_E + sin psi y_E).
TEST(SrsIk, ArmAngleIsTheSeedElbowAngle) {
  const ArmModel& m = test::lwa3();
  const SrsIk ik(m);
  std::mt19937 rng(9);
  SrsIkResult r;
  for (int s = 0; s < 500; ++s) {
    const Vector7d q = random_q7(m, rng);
    const Pose T = forward_kinematics(m, q);
    const double psi = std::uniform_real_distribution<double>(-kPi, kPi)(rng);
    ik.ik(T, psi, r);
    FrameArray F;
    joint_frames(m, r.q[0], F);
    const Eigen::Vector3d S(0, 0, 0.3), W = F[5].p, E = F[3].p, z0(0, 0, 1);
    const Eigen::Vector3d zE = (W - S).normalized();  // erratum: (P6 - P2)/|P6 - P2|
    const Eigen::Vector3d xE = z0.cross(zE).normalized(), yE = zE.cross(xE);
    const double L = (W - S).norm(), d3 = 0.328, d5 = 0.2765;
    const double beta = std::acos((d3 * d3 - d5 * d5 + L * L) / (2 * d3 * L));
    const Eigen::Vector3d oE = S + std::cos(beta) * d3 * zE;  // (3.6) measured from S
    const Eigen::Vector3d expected = oE + std::sin(beta) * d3 * (std::cos(psi) * xE + std::sin(psi) * yE);
    EXPECT_LT((E - expected).norm(), 1e-9);
  }
}

// ---------------------------------------------------------------- degenerate

TEST(SrsIk, StretchedAndNearlyStretched) {
  const ArmModel& m = test::lwa3();
  const SrsIk ik(m);
  std::mt19937 rng(12);
  SrsIkResult r;
  for (double t4 : {0.0, 1e-15, -1e-12, 1e-9, -1e-7, 1e-5}) {
    for (int s = 0; s < 200; ++s) {
      Vector7d q = random_q7(m, rng);
      q(3) = t4;
      const Pose T = forward_kinematics(m, q);
      ik.ik(T, ik.arm_angle(q), r);
      // acos near 1 loses half the digits of theta_4, the pose does not.
      // The pose fixes theta_4 only to ~5e-8 here (dtheta_4/dL is infinite at
      // the stretched pose: theta_4 = 1e-15 and 5e-8 give the same L in
      // doubles), so q is recovered to ~1e-8 / sin(q_2) in the shoulder.
      const int k = check_solutions(m, r, T, q, 1e-4);
      EXPECT_GE(k, 0) << "theta4 = " << t4;
      if (t4 == 0.0) EXPECT_TRUE(r.degeneracy[0] & kIkStretched);
      if (t4 == 0.0) EXPECT_NEAR(r.q[0](3), r.q[4](3), 3e-7);
    }
  }
}

TEST(SrsIk, FoldedReachableOnlyOutsideLimits) {
  const ArmModel& m = test::lwa3();
  const SrsIk ik(m);
  std::mt19937 rng(13);
  SrsIkResult r;
  for (int s = 0; s < 100; ++s) {
    Vector7d q = random_q7(m, rng);
    q(3) = kPi;  // folded: outside the LWA3's +-1.97 rad, still a valid pose
    const Pose T = forward_kinematics(m, q);
    ik.ik(T, 0.4, r);
    check_solutions(m, r, T, q, 0.0);
    for (int k = 0; k < 8; ++k) {
      EXPECT_TRUE(r.degeneracy[k] & kIkFolded);
      EXPECT_FALSE(r.within_limits[k]);
    }
  }
}

// d_se = d_ew: folded puts W on S (z_E undefined).
TEST(SrsIk, WristAtShoulder) {
  const ArmModel m = srs_dh({0.3, 0.3, 0.3, 0.1}, {-1, 1, -1, 1, -1, 1}, 3.2);
  const SrsIk ik(m);
  std::mt19937 rng(14);
  SrsIkResult r;
  for (int s = 0; s < 50; ++s) {
    Vector7d q = random_q7(m, rng);
    q(3) = kPi;
    const Pose T = forward_kinematics(m, q);
    ik.ik(T, 1.0, r);
    check_solutions(m, r, T, q, 0.0);
    EXPECT_TRUE(r.degeneracy[0] & kIkWristAtShoulder);
    EXPECT_TRUE(std::isfinite(ik.arm_angle(q)));
  }
}

TEST(SrsIk, WristOnJointOneAxis) {
  const ArmModel& m = test::lwa3();
  const SrsIk ik(m);
  std::mt19937 rng(15);
  SrsIkResult r;
  for (int s = 0; s < 100; ++s) {
    Vector7d q = random_q7(m, rng);
    // 0.328 sin(q2) + 0.2765 sin(q2 + q4) = 0 with q3 = 0: W on the z axis.
    q(2) = 0.0;
    q(3) = std::uniform_real_distribution<double>(0.2, 1.9)(rng);
    q(1) = std::atan2(-0.2765 * std::sin(q(3)), 0.328 + 0.2765 * std::cos(q(3)));
    const Pose T = forward_kinematics(m, q);
    const double psi = ik.arm_angle(q);
    ik.ik(T, psi, r);
    EXPECT_GE(check_solutions(m, r, T, q, 1e-7), 0);
    EXPECT_TRUE(r.degeneracy[0] & kIkWristOnAxis1);
    ik.ik(T, psi + 1.0, r);
    check_solutions(m, r, T, q, 0.0);
  }
}

TEST(SrsIk, ShoulderAndWristSingular) {
  const ArmModel& m = test::lwa3();
  const SrsIk ik(m);
  std::mt19937 rng(16);
  SrsIkResult r;
  const Vector7d w = Vector7d::Ones();
  for (int which : {1, 5}) {
    const unsigned flag = which == 1 ? kIkShoulderSingular : kIkWristSingular;
    for (int s = 0; s < 200; ++s) {
      Vector7d q = random_q7(m, rng);
      q(which) = 0.0;
      const Pose T = forward_kinematics(m, q);
      ik.ik(T, ik.arm_angle(q), r);
      check_solutions(m, r, T, q, 0.0);
      const int b = ik.branch(q);
      EXPECT_TRUE(r.degeneracy[b] & flag);
      // One-parameter family: only q_{i-1} + q_{i+1} is fixed; ik returns q_{i-1} = 0.
      const Vector7d& x = r.q[b];
      EXPECT_NEAR(x(which - 1), 0.0, 1e-15);
      EXPECT_NEAR(wrap(x(which - 1) + x(which + 1) - q(which - 1) - q(which + 1)), 0.0, 1e-9);
      for (int i = 0; i < 7; ++i)
        if (i != which - 1 && i != which + 1) EXPECT_NEAR(wrap(x(i) - q(i)), 0.0, 1e-9);
      // ik_nearest splits the family closest to q_ref = q: q itself.
      Vector7d n;
      ASSERT_EQ(ik.ik_nearest(T, q, w, n), IkStatus::kOk);
      EXPECT_LT((n - q).cwiseAbs().maxCoeff(), 1e-8);
      const Pose F = forward_kinematics(m, n);
      EXPECT_LT(position_error(F, T), 1e-10);
      EXPECT_LT(orientation_error(F, T), 1e-10);
    }
  }
}

// ------------------------------------------------------------------ reach

TEST(SrsIk, UnreachablePosesSayByHowMuch) {
  const ArmModel& m = test::lwa3();
  const SrsIk ik(m);
  SrsIkResult r;
  Pose T;  // flange pointing up: W = p - 0.3857 z
  T.p << 0.0, 0.0, 0.3 + 0.6045 + 0.3857 + 0.25;
  ik.ik(T, 0.0, r);
  EXPECT_EQ(r.status, IkStatus::kTooFar);
  EXPECT_NEAR(r.out_of_reach, 0.25, 1e-12);
  EXPECT_EQ(r.count, 0);
  T.p << 0.0, 0.0, 0.3 + 0.3857 + 0.02;  // W 0.02 m from S, min reach 0.0515 m
  ik.ik(T, 0.0, r);
  EXPECT_EQ(r.status, IkStatus::kTooClose);
  EXPECT_NEAR(r.out_of_reach, 0.0515 - 0.02, 1e-12);
  Vector7d q;
  double oor = 0.0;
  EXPECT_EQ(ik.ik_nearest(T, Vector7d::Zero(), Vector7d::Ones(), q, &oor), IkStatus::kTooClose);
  EXPECT_NEAR(oor, 0.0315, 1e-12);
  SrsIntervalsResult iv;
  ik.arm_angle_intervals(T, iv);
  EXPECT_EQ(iv.status, IkStatus::kTooClose);
  T.p(0) = std::numeric_limits<double>::quiet_NaN();
  ik.ik(T, 0.0, r);
  EXPECT_NE(r.status, IkStatus::kOk);
}

// ------------------------------------------------------------ refused chains

void expect_refused(const ArmModel& m, const std::string& reason) {
  try {
    SrsIk ik(m);
    ADD_FAILURE() << "accepted a non-SRS chain, expected: " << reason;
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
  }
}

TEST(SrsIk, NonSrsChainsAreRefused) {
  std::mt19937 rng(2);
  expect_refused(test::random_chain(rng, 6), "needs a 7-joint chain");
  expect_refused(test::random_chain(rng, 7), "SRS inverse kinematics");
  auto variant = [](int row, double dd, double da, double dalpha) {
    std::vector<DHRow> dh = lwa3_dh();
    dh[static_cast<size_t>(row)].d += dd;
    dh[static_cast<size_t>(row)].a += da;
    dh[static_cast<size_t>(row)].alpha += dalpha;
    return ArmModel::from_dh("v", dh, test::lwa3().joints());
  };
  expect_refused(variant(1, 0.05, 0, 0), "shoulder axes of joints 1-3 do not intersect");
  expect_refused(variant(0, 0, 0.05, 0), "do not intersect");
  expect_refused(variant(0, 0, 0, 0.3), "must be perpendicular");
  expect_refused(variant(5, 0, 0.02, 0), "wrist axes of joints 5-7 do not intersect");
  expect_refused(variant(3, 0.04, 0, 0), "joint 4's axis is not perpendicular");
  expect_refused(variant(1, 0, 0, kPi / 2), "joints 2 and 3 must be perpendicular");
  expect_refused(variant(0, 0, 0, kPi / 2), "are parallel");
}

// ----------------------------------------------------- limits and ik_nearest

TEST(SrsIk, ArmAngleIntervalsMatchSampledLimits) {
  // LWA3 (only the pitch joints bind) and a chain whose roll joints bind too.
  std::vector<DHRow> dh = lwa3_dh();
  std::vector<Joint> joints = test::lwa3().joints();
  for (int i : {0, 2, 4, 6}) {
    joints[i].limits.lower = -2.5;
    joints[i].limits.upper = 2.0;
  }
  const ArmModel tight = ArmModel::from_dh("tight", dh, joints);
  for (const ArmModel* m : {&test::lwa3(), &tight}) {
    const SrsIk ik(*m);
    std::mt19937 rng(17);
    SrsIntervalsResult iv;
    SrsIkResult r;
    int mismatches = 0, inside = 0, samples = 0;
    for (int s = 0; s < 100; ++s) {
      const Vector7d q = random_q7(*m, rng);
      const Pose T = forward_kinematics(*m, q);
      ik.arm_angle_intervals(T, iv);
      ASSERT_EQ(iv.status, IkStatus::kOk);
      // q's own branch contains q's arm angle.
      const double psi_q = ik.arm_angle(q);
      bool found = false;
      for (int j = 0; j < iv.branch[ik.branch(q)].count; ++j)
        found |= iv.branch[ik.branch(q)].interval[j][0] <= psi_q + 1e-9 && psi_q - 1e-9 <= iv.branch[ik.branch(q)].interval[j][1];
      EXPECT_TRUE(found || !(((q - m->lower_limits().head<7>()).minCoeff() > 1e-9) &&
                             ((m->upper_limits().head<7>() - q).minCoeff() > 1e-9)));
      for (int t = 0; t < 720; ++t) {
        const double psi = -kPi + (t + 0.5) * 2 * kPi / 720;
        ik.ik(T, psi, r);
        for (int b = 0; b < 8; ++b) {
          bool in = false, near_end = false;
          for (int j = 0; j < iv.branch[b].count; ++j) {
            const auto& I = iv.branch[b].interval[j];
            in |= I[0] <= psi && psi <= I[1];
            near_end |= std::abs(psi - I[0]) < 1e-6 || std::abs(psi - I[1]) < 1e-6;
          }
          if (near_end) continue;
          ++samples;
          inside += in;
          mismatches += in != r.within_limits[b];
        }
      }
    }
    EXPECT_EQ(mismatches, 0) << m->name();
    EXPECT_GT(inside, samples / 20);
    EXPECT_LT(inside, samples);
  }
}

double weighted_cost(const Vector7d& a, const Vector7d& b, const Vector7d& w) {
  double c = 0.0;
  for (int i = 0; i < 7; ++i) c += w(i) * (a(i) - b(i)) * (a(i) - b(i));
  return c;
}

TEST(SrsIk, NearestReturnsTheReferenceWhenItIsASolution) {
  const ArmModel& m = test::lwa3();
  const SrsIk ik(m);
  std::mt19937 rng(18);
  Vector7d q;
  for (int s = 0; s < 2000; ++s) {
    const Vector7d q_ref = random_q7(m, rng);
    ASSERT_EQ(ik.ik_nearest(forward_kinematics(m, q_ref), q_ref, Vector7d::Ones(), q), IkStatus::kOk);
    EXPECT_LT((q - q_ref).cwiseAbs().maxCoeff(), 1e-9);
  }
}

// Against brute force: a dense psi grid over all 8 branches, every joint
// shifted by 2 pi towards q_ref where the limits allow.
TEST(SrsIk, NearestBeatsDenseSampling) {
  std::vector<Joint> joints = test::lwa3().joints();
  for (int i : {0, 2, 4, 6}) {
    joints[i].limits.lower = -2.8;
    joints[i].limits.upper = 2.8;
  }
  const ArmModel m = ArmModel::from_dh("tight", lwa3_dh(), joints);
  const SrsIk ik(m);
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> wd(0.2, 2.0);
  SrsIkResult r;
  for (int s = 0; s < 100; ++s) {
    const Vector7d q0 = random_q7(m, rng), q_ref = random_q7(m, rng);
    Vector7d w;
    for (int i = 0; i < 7; ++i) w(i) = wd(rng);
    const Pose T = forward_kinematics(m, q0);
    Vector7d q;
    ASSERT_EQ(ik.ik_nearest(T, q_ref, w, q), IkStatus::kOk);
    const Pose F = forward_kinematics(m, q);
    EXPECT_LT(position_error(F, T), 1e-10);
    EXPECT_LT(orientation_error(F, T), 1e-10);
    for (int i = 0; i < 7; ++i) {
      EXPECT_GE(q(i), m.joint(i).limits.lower);
      EXPECT_LE(q(i), m.joint(i).limits.upper);
    }
    double brute = std::numeric_limits<double>::infinity();
    for (int t = 0; t < 3600; ++t) {
      ik.ik(T, -kPi + t * 2 * kPi / 3600, r);
      for (int b = 0; b < 8; ++b) {
        if (!r.within_limits[b]) continue;
        Vector7d x = r.q[b];
        for (int i = 0; i < 7; ++i) {  // shift towards q_ref inside the limits
          const double c = q_ref(i) + wrap(x(i) - q_ref(i));
          if (c >= m.joint(i).limits.lower && c <= m.joint(i).limits.upper) x(i) = c;
        }
        brute = std::min(brute, weighted_cost(x, q_ref, w));
      }
    }
    EXPECT_LE(weighted_cost(q, q_ref, w), brute + 1e-9);
  }
}

TEST(SrsIk, NearestWithoutFeasibleSolution) {
  std::vector<Joint> joints = test::lwa3().joints();
  joints[3].limits.lower = 0.5;  // elbow only in [0.5, 0.6]
  joints[3].limits.upper = 0.6;
  const ArmModel m = ArmModel::from_dh("narrow", lwa3_dh(), joints);
  const SrsIk ik(m);
  Vector7d q0 = Vector7d::Zero();
  q0(3) = 1.5;
  Vector7d q;
  EXPECT_EQ(ik.ik_nearest(forward_kinematics(m, q0), q0, Vector7d::Ones(), q), IkStatus::kNoSolutionInLimits);
  SrsIntervalsResult iv;
  ik.arm_angle_intervals(forward_kinematics(m, q0), iv);
  for (const auto& b : iv.branch) EXPECT_EQ(b.count, 0);
}

// ------------------------------------------------------------------- KDL

TEST(SrsIk, AgreesWithKdlLma) {
  const ArmModel& m = test::lwa3();
  const SrsIk ik(m);
  const KDL::Chain chain = to_kdl_chain(m);
  // Unit weights on orientation (the default 0.01 leaves ~1e-7 rad errors).
  KDL::ChainIkSolverPos_LMA lma(chain, Eigen::Matrix<double, 6, 1>::Ones(), 1e-15, 1000, 1e-18);
  KDL::ChainFkSolverPos_recursive fk(chain);
  std::mt19937 rng(20);
  SrsIkResult r;
  int converged = 0;
  for (int s = 0; s < 300; ++s) {
    const Vector7d q = random_q7(m, rng);
    const Pose T = forward_kinematics(m, q);
    KDL::Frame target;
    for (int i = 0; i < 3; ++i) {
      target.p(i) = T.p(i);
      for (int j = 0; j < 3; ++j) target.M(i, j) = T.R(i, j);
    }
    KDL::JntArray init(7), out(7);
    init.data = q + 0.3 * Eigen::Matrix<double, 7, 1>::Random();
    if (lma.CartToJnt(init, target, out) < 0) continue;
    const Vector7d qn = out.data;
    const Pose Fn = forward_kinematics(m, qn);
    // KDL's rotation difference (Rotation::GetRot) stalls LMA at ~1e-7 rad.
    if (position_error(Fn, T) > 1e-9 || orientation_error(Fn, T) > 1e-6) continue;
    ++converged;
    // The numeric solution's arm angle reproduces it through the closed form
    // (from the pose it reaches: within 1e-9 m, 1e-6 rad of T).
    ik.ik(Fn, ik.arm_angle(qn), r);
    EXPECT_GE(check_solutions(m, r, Fn, qn, 1e-7), 0);
  }
  EXPECT_GT(converged, 200);
}

}  // namespace
}  // namespace mobman

namespace mobman {
namespace {

TEST(SrsIk, HotPathDoesNotAllocate) {
  const SrsIk ik(test::lwa3());
  std::mt19937 rng(21);
  std::vector<Vector7d> qs;
  std::vector<Pose> poses;
  for (int k = 0; k < 100; ++k) {
    qs.push_back(test::random_q(test::lwa3(), rng));
    poses.push_back(forward_kinematics(test::lwa3(), qs.back()));
  }
  SrsIkResult r;
  SrsIntervalsResult iv;
  Vector7d q;
  double sink = 0.0;
  const std::size_t before = test::allocation_count();
  for (int k = 0; k < 1000; ++k) {
    const size_t i = static_cast<size_t>(k % 100);
    ik.ik(poses[i], ik.arm_angle(qs[i]), r);
    ik.arm_angle_intervals(poses[i], iv);
    if (k % 10 == 0) ik.ik_nearest(poses[i], qs[i], Vector7d::Ones(), q);
    sink += q(0) + r.q[0](0);
  }
  EXPECT_EQ(test::allocation_count() - before, 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace mobman
