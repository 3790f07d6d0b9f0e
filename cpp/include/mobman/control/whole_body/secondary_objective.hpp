#pragma once
// The secondary objective H(q) of whole-body redundancy resolution (seed
// §3.4: "joint limit avoidance, singularity removing, maximum manipulability
// and obstacle avoidance"), a weighted sum that the resolvers raise in the
// null space of the task (control/whole_body/whole_body_resolver.hpp):
//   H = w_m m(q_a)                                    the arm's manipulability (Yoshikawa)
//     - w_l / (2 n) sum_i ((q_i - qbar_i) / (q_max_i - q_min_i))^2
//                                                     joint-limit distance (Liegeois 1977; joints with
//                                                     finite limits, qbar the mid-range)
//     - w_h phi^2 / 2                                 the base heading pointing at the end-effector
//     - w_o / 2 sum_k max(0, d_0 - d_k)^2             clearance d_k of the base from circular obstacles
// phi is the angle, about z, from B's x axis to the end-effector's horizontal
// position relative to B's origin; d_k = |p_B - c_k| - r_k - base_radius,
// counted below the influence distance d_0. The gradient is returned in
// input space, T^T grad_q H with T = blkdiag(S(beta), I) (the map of
// De Luca et al., ICRA 2006), so that H' = gradient . eta.
// Hot path: no allocation, noexcept.
#include "mobman/model/mobile_manipulator.hpp"
#include "mobman/options.hpp"

namespace mobman {

inline constexpr int kMaxObstacles = 16;

// A row over eta (1 x (2 + dof)).
using WholeBodyRow = Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, kMaxWholeBodyInputs>;

struct SecondaryObjectiveOptions {
  double manipulability = kUnset;      // w_m
  double joint_limits = kUnset;        // w_l
  double heading = kUnset;             // w_h [1/rad^2]
  double obstacles = kUnset;           // w_o [1/m^2]
  ParameterVector obstacle_circles;    // [x, y, radius] per obstacle, world frame [m]
  double base_radius = kUnset;         // [m] a circle around the base's footprint
  double obstacle_influence = kUnset;  // d_0 [m]
  static auto fields() {
    using S = SecondaryObjectiveOptions;
    using namespace options;
    return std::make_tuple(
        option("manipulability", &S::manipulability, non_negative(), "weight of the arm's manipulability"),
        option("joint_limits", &S::joint_limits, non_negative(), "weight of the joint-limit distance"),
        option("heading", &S::heading, non_negative(), "weight of the base heading towards the end-effector [1/rad^2]"),
        option("obstacles", &S::obstacles, non_negative(), "weight of the obstacle clearance [1/m^2]"),
        with_default(option("obstacle_circles", &S::obstacle_circles, length(0, 3 * kMaxObstacles), finite(),
                            "[x, y, radius] per circular obstacle in the world [m], flat"),
                     ParameterVector()),
        option("base_radius", &S::base_radius, positive(), "radius of a circle around the base's footprint [m]"),
        option("obstacle_influence", &S::obstacle_influence, positive(),
               "clearance below which an obstacle counts [m]"));
  }
  // obstacle_circles holds whole triples with positive radii.
  void check(const std::string& where) const;
  int obstacle_count() const noexcept { return static_cast<int>(obstacle_circles.size()) / 3; }
  Eigen::Vector3d obstacle(int k) const noexcept { return obstacle_circles.segment<3>(3 * k); }
};

// phi [rad] and its row dphi/dt = row . eta; 0 and a zero row when the
// end-effector is within 1 um of the vertical through B's origin (phi is
// undefined there). end_effector: its position in the world at q [m], Jn:
// J_n(q) (both from one pass of kinematics/whole_body_jacobian.hpp).
double heading_angle(const MobileManipulator& model, const VectorRef& q, const Eigen::Vector3d& end_effector,
                     const WholeBodyJacobian& Jn, WholeBodyRow& row) noexcept;

// The clearance d_k [m] of obstacle (x, y, radius) and its row dd/dt = row . eta.
double obstacle_clearance(const MobileManipulator& model, const Eigen::Vector3d& obstacle, double base_radius,
                          const VectorRef& q, WholeBodyRow& row) noexcept;

// H(q), and T^T grad_q H into `gradient` (2 + dof). end_effector and Jn as
// for heading_angle.
double secondary_objective(const MobileManipulator& model, const SecondaryObjectiveOptions& options,
                           const VectorRef& q, const Eigen::Vector3d& end_effector, const WholeBodyJacobian& Jn,
                           WholeBodyInputs& gradient) noexcept;

}  // namespace mobman
