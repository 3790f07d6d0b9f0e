#include "mobman/control/whole_body/secondary_objective.hpp"

#include <cmath>

#include "mobman/base/skid_steer_kinematics.hpp"
#include "mobman/kinematics/manipulability.hpp"

namespace mobman {

void SecondaryObjectiveOptions::check(const std::string& where) const {
  const std::string key = options::key_of<SecondaryObjectiveOptions>(where, "obstacle_circles");
  if (obstacle_circles.size() % 3 != 0)
    options::refuse(key, "needs [x, y, radius] triples, got " + std::to_string(obstacle_circles.size()) + " numbers");
  for (int k = 0; k < obstacle_count(); ++k)
    if (!(obstacle(k)(2) > 0))
      options::refuse(key, "obstacle " + std::to_string(k) + ": radius must be > 0, got " +
                               format_value(obstacle(k)(2)));
}

double heading_angle(const MobileManipulator& model, const VectorRef& q, const Eigen::Vector3d& end_effector,
                     const WholeBodyJacobian& Jn, WholeBodyRow& row) noexcept {
  const int n = model.input_size();
  row.setZero(n);
  const double rx = end_effector.x() - q(0), ry = end_effector.y() - q(1), r2 = rx * rx + ry * ry;
  if (r2 < 1e-12) return 0.0;
  // phi = atan2(r_y, r_x) - beta, r = p_E - p_B: phi' = (r_x r_y' - r_y r_x') / |r|^2 - omega.
  const Matrix32 S = velocity_map(q(2), model.base().x_icr);
  row = (rx * Jn.row(1) - ry * Jn.row(0)) / r2;
  row.head<2>() -= (rx * S.row(1) - ry * S.row(0)) / r2;
  row(1) -= 1.0;
  const double c = std::cos(q(2)), s = std::sin(q(2));
  return std::atan2(c * ry - s * rx, c * rx + s * ry);
}

double obstacle_clearance(const MobileManipulator& model, const Eigen::Vector3d& obstacle, double base_radius,
                          const VectorRef& q, WholeBodyRow& row) noexcept {
  row.setZero(model.input_size());
  const Eigen::Vector2d d(q(0) - obstacle.x(), q(1) - obstacle.y());
  const double dist = d.norm();
  if (dist > 0) {
    const Matrix32 S = velocity_map(q(2), model.base().x_icr);
    row.head<2>() = (d / dist).transpose() * S.topRows<2>();
  }
  return dist - obstacle.z() - base_radius;
}

double secondary_objective(const MobileManipulator& model, const SecondaryObjectiveOptions& o, const VectorRef& q,
                           const Eigen::Vector3d& end_effector, const WholeBodyJacobian& Jn,
                           WholeBodyInputs& gradient) noexcept {
  const int dof = model.arm_dof();
  gradient.setZero(model.input_size());
  const auto q_a = q.tail(dof);
  double H = 0.0;
  if (o.manipulability > 0) {
    VectorJ dm;
    H += o.manipulability * manipulability_gradient(Jacobian(Jn.rightCols(dof)), dm);  // J_n's arm columns: J's
    gradient.tail(dof) += o.manipulability * dm;
  }
  if (o.joint_limits > 0) {
    for (int i = 0; i < dof; ++i) {
      const JointLimits& j = model.arm().joint(i).limits;
      if (!std::isfinite(j.lower) || !std::isfinite(j.upper)) continue;
      const double range = j.upper - j.lower, x = (q_a(i) - 0.5 * (j.lower + j.upper)) / range;
      H -= o.joint_limits * x * x / (2.0 * dof);
      gradient(2 + i) -= o.joint_limits * x / (dof * range);
    }
  }
  WholeBodyRow row;
  if (o.heading > 0) {
    const double phi = heading_angle(model, q, end_effector, Jn, row);
    H -= 0.5 * o.heading * phi * phi;
    gradient -= o.heading * phi * row.transpose();
  }
  if (o.obstacles > 0) {
    for (int k = 0; k < o.obstacle_count(); ++k) {
      const double shortfall = o.obstacle_influence - obstacle_clearance(model, o.obstacle(k), o.base_radius, q, row);
      if (shortfall <= 0) continue;
      H -= 0.5 * o.obstacles * shortfall * shortfall;
      gradient += o.obstacles * shortfall * row.transpose();
    }
  }
  return H;
}

}  // namespace mobman
