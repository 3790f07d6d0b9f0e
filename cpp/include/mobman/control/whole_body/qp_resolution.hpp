#pragma once
// Whole-body resolution as a quadratic program at every control period, in
// the spirit of Haviland et al., "A holistic approach to reactive mobile
// manipulation" (RA-L 2022), on the nonholonomic J_n: over x = [eta; delta],
//   min  1/2 eta^T diag(w_b, w_b, w_a ... w_a) eta + w_s/2 |delta|^2
//        - k_h phi omega - k_m grad m . qd_a
//   s.t. J_n eta + delta = nu                          the task, with slack delta
//        |v| <= v_max, |omega| <= omega_max            base-speed limits
//        |(v -/+ c omega) / r| <= wheel_speed          wheel-speed limits of the drive (both sides)
//        qd_min_i <= qd_i <= qd_max_i                  joint rates, tightened near a limit by
//                                                      the velocity damper qd_i <= xi (rho - rho_s) / (rho_i - rho_s),
//                                                      rho = q_max - q < rho_i (and mirrored below)
//        d_k' >= -xi_d (d_k - d_s) / (d_0 - d_s)       every circular obstacle inside d_0
//        |delta_i| <= slack_limit
// (phi: the heading of control/whole_body/secondary_objective.hpp, m the
// arm's manipulability). Solved by ProxSuite's dense ProxQP (Bambade et al.,
// RSS 2022), warm-started from the previous period's primal and dual
// solution; the solver is allocated at construction. ProxSuite stays out of
// this header, so that mobman's headers do not need it.
#include <memory>

#include "mobman/control/whole_body/secondary_objective.hpp"

namespace mobman {

struct QpOptions;

class QpResolution {
 public:
  QpResolution(const MobileManipulator& model, const QpOptions& options, const SecondaryObjectiveOptions& objective);
  ~QpResolution();
  QpResolution(const QpResolution&) = delete;
  QpResolution& operator=(const QpResolution&) = delete;

  // eta from the task command nu at q (Jn = J_n(q), end_effector the
  // end-effector's position in the world at q); false when ProxQP did not
  // converge within its iterations (eta is then unchanged).
  bool solve(const VectorRef& q, const Eigen::Vector3d& end_effector, const WholeBodyJacobian& Jn, const Vector6d& nu,
             WholeBodyInputs& eta, int& iterations) noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mobman
