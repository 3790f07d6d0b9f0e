// FK, frames, Jacobian and centre of mass against KDL and finite differences.
#include <gtest/gtest.h>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "mobman/io/kdl_chain.hpp"
#include "mobman/kinematics/center_of_mass.hpp"
#include "mobman/kinematics/jacobian.hpp"
#include "kdl_support.hpp"
#include "test_support.hpp"

namespace mobman {
namespace {

using test::pose_error;
using test::to_kdl;

void expect_matches_kdl(const ArmModel& m, int samples, unsigned seed) {
  const KDL::Chain chain = to_kdl_chain(m);
  ASSERT_EQ(static_cast<int>(chain.getNrOfJoints()), m.dof());
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainJntToJacSolver jac(chain);
  std::mt19937 rng(seed);
  double fk_err = 0.0, jac_err = 0.0, frame_err = 0.0;
  for (int s = 0; s < samples; ++s) {
    const Eigen::VectorXd q = test::random_q(m, rng);
    KDL::Frame F;
    ASSERT_GE(fk.JntToCart(to_kdl(q), F), 0);
    fk_err = std::max(fk_err, pose_error(forward_kinematics(m, q), F));
    KDL::Jacobian Jk(static_cast<unsigned>(m.dof()));
    ASSERT_GE(jac.JntToJac(to_kdl(q), Jk), 0);
    Jacobian J;
    jacobian(m, q, J);
    jac_err = std::max(jac_err, (J - Jk.data).cwiseAbs().maxCoeff());
    // Frame i (< dof) is joint i+1's frame: KDL's segment i tip frame with
    // that joint's placement, i.e. the pose of segment i's end times P_i.
    FrameArray frames;
    joint_frames(m, q, frames);
    for (int i = 1; i <= m.dof(); ++i) {
      KDL::Frame Fi;
      fk.JntToCart(to_kdl(q), Fi, i);  // link frame of joint i
      const Pose& next = i < m.dof() ? m.joint(i).placement : m.tip_placement();
      Pose link;
      for (int r = 0; r < 3; ++r) {
        link.p(r) = Fi.p(r);
        for (int c = 0; c < 3; ++c) link.R(r, c) = Fi.M(r, c);
      }
      const Pose expected = link * next;
      frame_err = std::max(frame_err, (frames[static_cast<size_t>(i)].p - expected.p).cwiseAbs().maxCoeff());
      frame_err = std::max(frame_err, (frames[static_cast<size_t>(i)].R - expected.R).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT(fk_err, 1e-12);
  EXPECT_LT(jac_err, 1e-12);
  EXPECT_LT(frame_err, 1e-12);
}

TEST(Kinematics, Lwa3MatchesKdl) { expect_matches_kdl(test::lwa3(), 1000, 7); }

TEST(Kinematics, RandomChainsMatchKdl) {
  std::mt19937 rng(3);
  for (int dof = 1; dof <= kMaxDof; ++dof) expect_matches_kdl(test::random_chain(rng, dof), 100, 11 + dof);
}

// Body twist from FK differences: v = dp/dq_i, [w]x = dR/dq_i R^T.
Eigen::Matrix<double, 6, 1> fd_column(const ArmModel& m, Eigen::VectorXd q, int i) {
  const double h = 1e-6;
  q(i) += h;
  const Pose Tp = forward_kinematics(m, q);
  q(i) -= 2 * h;
  const Pose Tm = forward_kinematics(m, q);
  q(i) += h;
  const Pose T = forward_kinematics(m, q);
  const Eigen::Matrix3d W = (Tp.R - Tm.R) / (2 * h) * T.R.transpose();
  Eigen::Matrix<double, 6, 1> c;
  c << (Tp.p - Tm.p) / (2 * h), W(2, 1), W(0, 2), W(1, 0);
  return c;
}

TEST(Kinematics, JacobianIsTheDerivativeOfFk) {
  std::mt19937 rng(5);
  for (int s = 0; s < 200; ++s) {
    const ArmModel m = s % 2 ? test::lwa3() : test::random_chain(rng, 7);
    const Eigen::VectorXd q = test::random_q(m, rng);
    Jacobian J;
    jacobian(m, q, J);
    for (int i = 0; i < m.dof(); ++i) EXPECT_LT((J.col(i) - fd_column(m, q, i)).cwiseAbs().maxCoeff(), 1e-8);
  }
}

TEST(Kinematics, TipFrameJacobianIsTheRotatedBaseJacobian) {
  std::mt19937 rng(9);
  for (int s = 0; s < 100; ++s) {
    const Eigen::VectorXd q = test::random_q(test::lwa3(), rng);
    Jacobian Jb, Je;
    jacobian(test::lwa3(), q, Jb, JacobianFrame::kBase);
    jacobian(test::lwa3(), q, Je, JacobianFrame::kTip);
    const Eigen::Matrix3d R = forward_kinematics(test::lwa3(), q).R;
    EXPECT_LT((R * Je.topRows<3>() - Jb.topRows<3>()).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((R * Je.bottomRows<3>() - Jb.bottomRows<3>()).cwiseAbs().maxCoeff(), 1e-14);
  }
}

TEST(Kinematics, CentreOfMassMatchesKdlSegmentFrames) {
  const ArmModel& m = test::lwa3();
  const KDL::Chain chain = to_kdl_chain(m);
  KDL::ChainFkSolverPos_recursive fk(chain);
  std::mt19937 rng(13);
  for (int s = 0; s < 200; ++s) {
    const Eigen::VectorXd q = test::random_q(m, rng);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int i = 0; i < m.dof(); ++i) {
      KDL::Frame F;
      fk.JntToCart(to_kdl(q), F, i + 1);
      const KDL::Vector c = F * chain.getSegment(static_cast<unsigned>(i)).getInertia().getCOG();
      sum += chain.getSegment(static_cast<unsigned>(i)).getInertia().getMass() * Eigen::Vector3d(c.x(), c.y(), c.z());
    }
    EXPECT_LT((center_of_mass(m, q) - sum / m.total_mass()).norm(), 1e-14);
  }
}

}  // namespace
}  // namespace mobman
