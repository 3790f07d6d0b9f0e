#pragma once
// A sample of a base reference (references/base_trajectory.hpp): the desired
// pose of the base's centre of mass with its analytic derivatives, and the
// body velocity eta_d = [v_d, omega_d] that realises it (3.126).
#include <Eigen/Core>

#include "mobman/sim/log.hpp"

namespace mobman {

struct BaseReferenceSample {
  Eigen::Vector3d q = Eigen::Vector3d::Zero();       // [X_d, Y_d, theta_d] of the CoM
  Eigen::Vector3d q_dot = Eigen::Vector3d::Zero();   // S(q_d) eta_d (3.126)
  Eigen::Vector3d q_ddot = Eigen::Vector3d::Zero();  // S_dot eta_d + S eta_d_dot (3.120)
  Eigen::Vector2d eta = Eigen::Vector2d::Zero();     // [v_d, omega_d]
  Eigen::Vector2d eta_dot = Eigen::Vector2d::Zero(); // [v_d_dot, omega_d_dot]
};

// The channels of every base reference: reference_pose [X_d, Y_d, theta_d]
// (world) and reference_eta [v_d, omega_d].
inline void base_reference_channels(sim::Log& log) {
  log.add({{"reference_pose", 3}, {"reference_eta", 2}});
}
inline void record_base_reference(sim::LogRow& row, const BaseReferenceSample& r) noexcept {
  row.put(r.q, r.eta);
}

}  // namespace mobman
