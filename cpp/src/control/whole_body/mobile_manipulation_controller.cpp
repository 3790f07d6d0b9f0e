#include "mobman/control/whole_body/mobile_manipulation_controller.hpp"

#include <chrono>

#include "mobman/dynamics/effective_base_parameters.hpp"
#include "mobman/dynamics/friction.hpp"
#include "mobman/dynamics/wheel_loads.hpp"
#include "mobman/dynamics/whole_body_rnea.hpp"
#include "mobman/sim/log.hpp"

namespace mobman {
namespace {

using Vector10d = Eigen::Matrix<double, 10, 1>;

BaseMeasurement base_measurement(const WholeBodyMeasurement& y) noexcept {
  BaseMeasurement b;
  b.pose = y.q.head<3>();
  b.body_velocity = y.nu.head<3>();
  b.current = y.current;
  b.wheel_speed = y.wheel_speed;
  return b;
}

MobileManipulator with_icr(const MobileManipulator& m, const MobileManipulationControllerOptions& o) {
  validate(o, "controller");
  BaseParams base = m.base();
  base.x_icr = o.x_icr;
  return MobileManipulator(m.arm(), base, m.body(), m.mount(), m.limits(), m.name(), m.base_link());
}

// theta = [m, J] of the reduced model (3.121): J = I + m x_ICR^2.
Eigen::Vector2d base_theta(double mass, double yaw_inertia, double x_icr) noexcept {
  return {mass, yaw_inertia + mass * x_icr * x_icr};
}

}  // namespace

MobileManipulationController::MobileManipulationController(const MobileManipulator& model,
                                                           const MobileManipulationControllerOptions& options,
                                                           double dt, const std::optional<FlangePayload>& payload)
    : model_(with_icr(model, options)),
      options_(options),
      dt_(dt),
      gains_(JointGains::from_frequency(options.natural_frequency, options.damping, "controller")),
      resolver_(model_, options.resolver_kind, options.resolver),
      reference_plant_(model_),
      base_(model_.base(), options.kinematic, options.base, dt) {
  if (payload) {
    payload->check("payload");
    loaded_ = with_flange_payload(model_, payload->inertial(), "payload");
    pick_ = payload->pick_time;
    release_ = payload->release_time;
  }
  if (options.parameters != BaseParameterSource::kAdaptive) base_.velocity().set_frozen(true);
  if (options.parameters == BaseParameterSource::kNominal)
    base_.velocity().set_estimates(base_theta(model_.base().mass, model_.base().yaw_inertia, options.x_icr));
  eta_.resize(model_.input_size());
}

const MobileManipulator& MobileManipulationController::model_at(double t) const noexcept {
  return loaded_ && t >= pick_ && t < release_ ? *loaded_ : model_;
}

void MobileManipulationController::advance_outer_loop(const WholeBodyTaskSample& r) noexcept {
  resolver_.step(q_d_, r.pose, r.twist, eta_);
  const Eigen::Matrix<double, 9, 1> eta = reference_plant_.applied(q_d_, eta_);
  eta_d_dot_ = first_ ? Eigen::Matrix<double, 9, 1>::Zero() : Eigen::Matrix<double, 9, 1>((eta - eta_d_) / dt_);
  eta_d_ = eta;
}

Eigen::Vector2d MobileManipulationController::arm_reaction(const MobileManipulator& robot,
                                                           const WholeBodyMeasurement& y,
                                                           const Vector7d& u_a) const noexcept {
  Vector10d nud = Vector10d::Zero(), nu_b = Vector10d::Zero();
  nud.tail<7>() = u_a;
  nu_b.head<3>() = y.nu.head<3>();
  WholeBodyVelocity moving, rigid;
  whole_body_rnea(robot, y.q, y.nu, nud, moving);
  const Vector10d at_rest = Vector10d::Zero();  // a named vector: VectorRef binds it without a copy
  whole_body_rnea(robot, y.q, nu_b, at_rest, rigid);
  const Eigen::Vector3d d = moving.head<3>() - rigid.head<3>();
  // On eta = [v, omega] through nu_b = [v, -x_ICR omega, omega] (3.87); it
  // acts on the base as minus what the arm demands.
  return -Eigen::Vector2d(d(0), d(2) - model_.base().x_icr * d(1));
}

Vector7d MobileManipulationController::arm_torques(const MobileManipulator& robot, const WholeBodyMeasurement& y,
                                                   const Vector7d& u_a) const noexcept {
  Vector10d nu = y.nu, nud = Vector10d::Zero();
  nud.tail<7>() = u_a;
  if (options_.base_motion_feedforward)
    nud.head<3>() = base_acceleration_;
  else
    nu.head<3>().setZero();
  WholeBodyVelocity tau;
  whole_body_rnea(robot, y.q, nu, nud, tau);
  Vector7d out = tau.tail<7>();
  if (options_.friction_compensation) {
    VectorJ F;
    friction(model_.arm(), y.nu.tail<7>(), F, FrictionModel::kSmooth);
    out += F.head<7>();
  }
  return out;
}

Eigen::Vector4d MobileManipulationController::load_share(const MobileManipulator& robot,
                                                         const WholeBodyMeasurement& y) const noexcept {
  WholeBodyVelocity tau;
  WholeBodyWrenches w;
  const Vector10d at_rest = Vector10d::Zero();  // a named vector: VectorRef binds it without a copy
  whole_body_rnea(robot, y.q, at_rest, at_rest, tau, w);
  const WheelLoads loads = wheel_loads(robot.base(), w.support);
  const double total = loads.normal.sum();
  return total > 0.0 ? Eigen::Vector4d(loads.normal / total) : Eigen::Vector4d::Constant(0.25);
}

void MobileManipulationController::set_base_parameters(const MobileManipulator& robot,
                                                       const WholeBodyMeasurement& y) noexcept {
  if (options_.parameters != BaseParameterSource::kOracle) return;
  const EffectiveBaseParameters p = effective_base_parameters(robot, y.q.tail<7>(), y.nu.tail<7>());
  base_.velocity().set_estimates(base_theta(p.mass, p.yaw_inertia, options_.x_icr));
}

WholeBodyPlant::Input MobileManipulationController::step(const WholeBodyMeasurement& y, const WholeBodyTaskSample& r,
                                                         double t) noexcept {
  const auto start = std::chrono::steady_clock::now();
  if (first_) {
    q_d_ = y.q;
    nu_prev_ = y.nu;
    base_.velocity().reset_model(Eigen::Vector2d(y.nu(0), y.nu(2)));
  } else {  // the reference configuration moved with the last period's eta_d
    q_d_ = reference_plant_.constrain(q_d_ + dt_ * reference_plant_.derivative(q_d_, eta_d_, t));
  }
  advance_outer_loop(r);
  base_acceleration_ = (y.nu.head<3>() - nu_prev_.head<3>()) / dt_;
  nu_prev_ = y.nu;

  const Vector7d e = q_d_.tail<7>() - y.q.tail<7>(), e_dot = eta_d_.tail<7>() - y.nu.tail<7>();
  const Vector7d u_a = eta_d_dot_.tail<7>() + gains_.kd.cwiseProduct(e_dot) + gains_.kp.cwiseProduct(e);
  const MobileManipulator& robot = model_at(t);
  known_ = options_.arm_reaction_feedforward ? arm_reaction(robot, y, u_a) : Eigen::Vector2d::Zero();
  base_.velocity().set_known_force(known_);
  base_.velocity().set_load_share(load_share(robot, y));
  set_base_parameters(robot, y);

  BaseReferenceSample rb;
  rb.q = q_d_.head<3>();
  rb.eta = eta_d_.head<2>();
  rb.eta_dot = eta_d_dot_.head<2>();
  WholeBodyPlant::Input u;
  u.head<2>() = base_.step(base_measurement(y), rb, t);
  u.tail<7>() = arm_torques(robot, y, u_a);

  first_ = false;
  step_ns_ = static_cast<double>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start).count());
  return u;
}

void MobileManipulationController::channels(sim::Log& log) const {
  log.add({{"reference_configuration", 10},
           {"eta_d", 9},
           {"eta_d_dot", 9},
           {"pose_error", 6},
           {"arm_reaction", 2},
           {"base_acceleration", 3}});
  base_.channels(log);
  log.add("step_ns", 1);
}

void MobileManipulationController::record(sim::LogRow& row) const noexcept {
  row.put(q_d_, eta_d_, eta_d_dot_, resolver_.report().pose_error, known_, base_acceleration_);
  base_.record(row);
  row.put(step_ns_);
}

}  // namespace mobman
