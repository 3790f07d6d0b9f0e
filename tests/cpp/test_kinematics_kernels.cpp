// The fast kinematics kernels (cpp/src/kinematics/chain.hpp: unrolled for 7
// and 6 joints, a step for Trans(p) Rx(alpha) placements, a general step)
// against the definition T = P_0 Rz(q_1) P_1 ... Rz(q_n) P_n evaluated with
// Pose products and libm, on every dispatch path.
#include <gtest/gtest.h>

#include <limits>

#include "mobman/kinematics/center_of_mass.hpp"
#include "mobman/kinematics/jacobian.hpp"
#include "test_support.hpp"

namespace mobman {
namespace {

Pose rz(double q) {
  Pose P;
  P.R = Eigen::AngleAxisd(q, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return P;
}

// Frames by the definition (arm_model.hpp), as the first implementation
// computed them: libm's cos and sin, rotate_z, then the placement product.
FrameArray reference_frames(const ArmModel& m, const Eigen::VectorXd& q) {
  FrameArray F;
  F[0] = m.joint(0).placement;
  for (int i = 0; i < m.dof(); ++i)
    F[static_cast<size_t>(i + 1)] = rotate_z(F[static_cast<size_t>(i)], std::cos(q(i)), std::sin(q(i))) *
                                    (i + 1 < m.dof() ? m.joint(i + 1).placement : m.tip_placement());
  return F;
}

double pose_diff(const Pose& a, const Pose& b) {
  return std::max((a.R - b.R).cwiseAbs().maxCoeff(), (a.p - b.p).cwiseAbs().maxCoeff());
}

ArmModel dh_chain(std::mt19937& rng, int dof) { return test::random_dh_chain(rng, dof); }

// Largest difference over fk, frames, Jacobians (both frames) and CoM.
double kernel_error(const ArmModel& m, std::mt19937& rng, int samples) {
  double err = 0.0, e_frames = 0, e_fk = 0, e_jac = 0, e_com = 0;
  for (int s = 0; s < samples; ++s) {
    const Eigen::VectorXd q = test::random_q(m, rng);
    const FrameArray ref = reference_frames(m, q);
    FrameArray F;
    joint_frames(m, q, F);
    for (int i = 0; i <= m.dof(); ++i) e_frames = std::max(e_frames, pose_diff(F[static_cast<size_t>(i)], ref[static_cast<size_t>(i)]));
    e_fk = std::max(e_fk, pose_diff(forward_kinematics(m, q), ref[static_cast<size_t>(m.dof())]));
    for (JacobianFrame f : {JacobianFrame::kBase, JacobianFrame::kTip}) {
      Jacobian J, Jr;
      jacobian(m, q, J, f);
      jacobian_from_frames(m.dof(), ref, Jr, f);
      EXPECT_EQ(J.cols(), m.dof());
      e_jac = std::max(e_jac, (J - Jr).cwiseAbs().maxCoeff());
    }
    Eigen::Vector3d com = Eigen::Vector3d::Zero();
    for (int i = 0; i < m.dof(); ++i)
      com += m.joint(i).link.mass * ((ref[static_cast<size_t>(i)] * rz(q(i))) * m.joint(i).link.com);
    e_com = std::max(e_com, (center_of_mass(m, q) - com / m.total_mass()).cwiseAbs().maxCoeff());
  }
  err = std::max({e_frames, e_fk, e_jac, e_com});
  return err;
}

// Rounding-level agreement: both sides round at every one of the n+1 steps,
// on numbers as large as the chain's reach.
void expect_kernels_match_definition(const ArmModel& m, std::mt19937& rng, int samples) {
  const double tol = std::numeric_limits<double>::epsilon() * (m.dof() + 1) * (1.0 + m.stretched_reach());
  EXPECT_LT(kernel_error(m, rng, samples), tol) << m.name() << " dof " << m.dof();
}

TEST(KinematicsKernels, Lwa3UsesTheRxStepAndMatchesTheDefinition) {
  ASSERT_TRUE(test::lwa3().placements_rotate_about_x());
  std::mt19937 rng(1);
  EXPECT_LT(kernel_error(test::lwa3(), rng, 2000), 1e-15);  // the LWA3: within 1e-15 of the first implementation
}

TEST(KinematicsKernels, DhChainsOfEveryLengthMatchTheDefinition) {
  std::mt19937 rng(2);
  for (int dof = 1; dof <= kMaxDof; ++dof) {
    const ArmModel m = dh_chain(rng, dof);
    ASSERT_TRUE(m.placements_rotate_about_x());
    expect_kernels_match_definition(m, rng, 200);
  }
}

TEST(KinematicsKernels, GeneralChainsOfEveryLengthMatchTheDefinition) {
  std::mt19937 rng(3);
  for (int dof = 1; dof <= kMaxDof; ++dof) {
    const ArmModel m = test::random_chain(rng, dof);
    ASSERT_FALSE(m.placements_rotate_about_x());
    expect_kernels_match_definition(m, rng, 200);
  }
}

TEST(KinematicsKernels, ThetaOffsetsLeaveTheRxStep) {
  std::mt19937 rng(4);
  const ArmModel base = test::random_chain(rng, 7);
  std::vector<DHRow> dh(7, DHRow{0.1, 0.05, M_PI_2, 0.0});
  dh[3].theta_offset = 0.3;
  const ArmModel m = ArmModel::from_dh("offset", dh, base.joints());
  EXPECT_FALSE(m.placements_rotate_about_x());
  expect_kernels_match_definition(m, rng, 200);
}

}  // namespace
}  // namespace mobman
