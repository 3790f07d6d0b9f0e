#pragma once
// The library's shared types, declared here only: capacities, vector and
// matrix aliases, and the argument type of the dynamics kernels. Every
// per-joint vector is stack-allocated with a fixed capacity so that kernels
// never touch the heap.
#include <Eigen/Core>

namespace mobman {

// Largest number of joints a chain may have.
inline constexpr int kMaxDof = 12;
// Largest parameter vector: the arm regressor's columns of the longest chain
// (13 per joint: 10 inertial and 3 friction parameters, dynamics/regressor.hpp
// checks it), which the adaptive estimators work on too.
inline constexpr int kMaxParameters = 13 * kMaxDof;

using VectorJ = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDof, 1>;               // one value per joint
using MatrixJ = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxDof, kMaxDof>;
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxDof>;  // rows (linear, angular)
using ParameterVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxParameters, 1>;
// The mobile manipulator (model/mobile_manipulator.hpp): configuration
// q = [x, y, beta, q_a] (3 + dof), base-and-joint rates eta = [v, omega, qd_a]
// (2 + dof), and the nonholonomic Jacobian J_n (6 x (2 + dof)) of (3.138).
inline constexpr int kMaxWholeBodyConfiguration = kMaxDof + 3;
inline constexpr int kMaxWholeBodyInputs = kMaxDof + 2;
using WholeBodyConfiguration = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxWholeBodyConfiguration, 1>;
using WholeBodyInputs = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxWholeBodyInputs, 1>;
using WholeBodyJacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxWholeBodyInputs>;
// The holonomic Jacobian J (6 x (3 + dof)): columns [x, y, beta, q_a].
using HolonomicJacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxWholeBodyConfiguration>;
// A square matrix over eta (projectors, weights) and a basis of J_n's null
// space (columns; 2 + dof - rank of them).
using WholeBodyMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxWholeBodyInputs, kMaxWholeBodyInputs>;
// The coupled dynamics (dynamics/whole_body_rnea.hpp): the velocity
// nu = [v_x, v_y, omega, qd_a] (3 + dof, the base's body-frame velocity
// first), its generalized forces, and the mass matrix over it.
using WholeBodyVelocity = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxWholeBodyConfiguration, 1>;
using WholeBodyMassMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxWholeBodyConfiguration, kMaxWholeBodyConfiguration>;
// Read-only argument of the kernels: any double vector (numpy rows, Eigen vectors).
using VectorRef = Eigen::Ref<const Eigen::VectorXd>;

// Fixed sizes of the 7-joint arm (the LWA3) and of 6-D spatial vectors,
// whose layout is always (linear, angular) (spatial/motion.hpp).
using Vector7d = Eigen::Matrix<double, 7, 1>;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

}  // namespace mobman
