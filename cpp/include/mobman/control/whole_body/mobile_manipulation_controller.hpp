#pragma once
// The seed's adaptive whole-body loop (Fig 4.1, §4.1; docs/mobile-manipulator.md,
// "The adaptive loop") on the coupled plant (plants/whole_body_plant.hpp), one
// sampled step at the control period dt:
//   1. outer loop: a whole-body resolver (whole_body_resolver.hpp) run on the
//      reference configuration q_d (not on the measured q: the reference is
//      smooth and within the rate limits whatever the inner loops do) turns
//      the end-effector task into eta_d = [v_d, omega_d, qd_a,d]; q_d is then
//      advanced by one period through the skid-steer velocity map
//      (plants/whole_body_kinematic_plant.hpp, with its limits). eta_d's
//      derivative is the backward difference over one period.
//   2. base: Kanayama's law on the base's part of q_d (control/base/kinematic_tracking.hpp)
//      and the consistent-mode MRAC of the velocity loop
//      (control/base/velocity_mrac.hpp) on the reduced eta dynamics, estimating
//      theta = [m, J] of the whole robot as the base carries it, through the
//      drive; its resistance per unit mass with the wheels' shares of the
//      weight as the arm stands (the static wheel loads, dynamics/wheel_loads.hpp).
//      The arm's reaction on the base, known from the measured arm
//      state, is fed forward (optional): the base rows of
//        d = M_ba(q_a) u_a + h_b(q_a, nu) - h_b(q_a, [nu_b; 0])
//      (dynamics/whole_body_rnea.hpp), the generalized force the arm's motion
//      relative to the base demands from it, projected on eta by (3.87).
//   3. arm: computed torque (seed 3.60-3.61) with the base's measured
//      acceleration (the backward difference of the measured nu over one
//      period) as feed-forward: tau_a = the arm rows of the coupled RNEA at
//      the measured q, nu and nud = [a_base; u_a], u_a = qdd_d + K_D e' + K_P e,
//      plus the smooth joint friction; without base_motion_feedforward the
//      fixed-base law (the base at rest: nu_b = 0, a_base = 0).
// Where the base's parameters come from (BaseParameterSource): adapted
// (from the bare base's values), frozen at the bare base's values (nominal),
// or the true m(t), J(t) of the robot as it is (oracle: effective_base_parameters
// of the model with the payload while it is held). The arm's law and the
// arm's reaction use the model with the payload while it is held (the arm
// knows what it grasps); the base's loop is told nothing but in oracle mode.
// A Controller of WholeBodyPlant with the WholeBodyTask (control/interface.hpp):
// step() is noexcept and allocation-free, and times itself (step_ns).
#include <optional>

#include "mobman/control/arm/joint_gains.hpp"
#include "mobman/control/base/base_tracking_controller.hpp"
#include "mobman/control/whole_body/whole_body_resolver.hpp"
#include "mobman/plants/whole_body_kinematic_plant.hpp"
#include "mobman/plants/whole_body_plant.hpp"
#include "mobman/references/whole_body_task.hpp"

namespace mobman {

enum class BaseParameterSource { kAdaptive, kNominal, kOracle };

struct MobileManipulationControllerOptions {
  ResolverKind resolver_kind = ResolverKind::kPinv;
  BaseParameterSource parameters = BaseParameterSource::kAdaptive;
  bool arm_reaction_feedforward = true;  // d above into the base's loop
  bool base_motion_feedforward = true;   // the arm's law on the moving base
  bool friction_compensation = true;     // the arm's smooth joint friction in its law
  Vector7d natural_frequency = Vector7d::Constant(kUnset);  // the arm's w per joint [rad/s]: K_P = w^2
  Vector7d damping = Vector7d::Constant(kUnset);            // zeta per joint: K_D = 2 zeta w
  // Where the controller assumes the base's instantaneous centre of rotation
  // (3.87): the robot's own x_ICR is the bare base's (its CoM); a base that
  // carries an arm ahead pivots about its more loaded front axle.
  double x_icr = kUnset;                                    // [m] in B
  WholeBodyResolverOptions resolver;
  KinematicTrackingGains kinematic;
  VelocityMracOptions base;
  static auto fields() {
    using S = MobileManipulationControllerOptions;
    using namespace options;
    return std::make_tuple(
        option("resolver_kind", &S::resolver_kind, "the outer loop's resolver: pinv, wpinv, dls, priority, rg, pg or qp"),
        option("parameters", &S::parameters, "the base's m and J: adaptive, nominal (the bare base's) or oracle (true)"),
        option("arm_reaction_feedforward", &S::arm_reaction_feedforward,
               "the arm's reaction on the base, from its measured motion, fed forward into the base's loop"),
        option("base_motion_feedforward", &S::base_motion_feedforward,
               "the arm's computed torque with the base's measured motion (else as on a fixed base)"),
        option("friction_compensation", &S::friction_compensation, "the arm's smooth joint friction in its law"),
        option("natural_frequency", &S::natural_frequency, positive(), "the arm's w per joint, K_P = w^2 [rad/s]"),
        option("damping", &S::damping, positive(), "the arm's zeta per joint, K_D = 2 zeta w"),
        option("x_icr", &S::x_icr, finite(), "the ICR's abscissa in B the controller assumes (3.87) [m]"),
        option("resolver", &S::resolver, "the resolvers' gains and objective"),
        option("kinematic", &S::kinematic, "Kanayama's law (3.127) on the base's reference"),
        option("base", &S::base, "the base's adaptive velocity loop (consistent mode)"));
  }
};

class MobileManipulationController {
 public:
  // model: the controller's robot (the bare robot, its x_ICR replaced by
  // options.x_icr). payload: what the arm picks up and puts down. Validates
  // the options (ModelError naming controller.<key>), the payload
  // (payload.<key>) and the base loop's rate at dt.
  MobileManipulationController(const MobileManipulator& model, const MobileManipulationControllerOptions& options,
                               double dt, const std::optional<FlangePayload>& payload = std::nullopt);

  WholeBodyPlant::Input step(const WholeBodyMeasurement& y, const WholeBodyTaskSample& r, double t) noexcept;

  // The controller's m_hat, J_hat [kg, kg m^2].
  Eigen::Vector2d estimates() const noexcept { return base_.velocity().estimates(); }
  const Eigen::Matrix<double, 10, 1>& reference_configuration() const noexcept { return q_d_; }
  const MracBaseTracking& base() const noexcept { return base_; }
  const WholeBodyResolver& resolver() const noexcept { return resolver_; }

  // reference_configuration (10), eta_d (9), eta_d_dot (9), pose_error (6,
  // the resolver's at q_d), arm_reaction (2, the known force [N, N m]),
  // base_acceleration (3, measured), the base loop's channels
  // (velocity_command, tracking_error, the MRAC's), step_ns.
  void channels(sim::Log& log) const;
  void record(sim::LogRow& row) const noexcept;

 private:
  void advance_outer_loop(const WholeBodyTaskSample& r) noexcept;
  Eigen::Vector2d arm_reaction(const MobileManipulator& robot, const WholeBodyMeasurement& y,
                               const Vector7d& u_a) const noexcept;
  Vector7d arm_torques(const MobileManipulator& robot, const WholeBodyMeasurement& y, const Vector7d& u_a) const noexcept;
  void set_base_parameters(const MobileManipulator& robot, const WholeBodyMeasurement& y) noexcept;
  // Each wheel's share of the robot's weight as the arm stands (the static loads).
  Eigen::Vector4d load_share(const MobileManipulator& robot, const WholeBodyMeasurement& y) const noexcept;
  const MobileManipulator& model_at(double t) const noexcept;

  MobileManipulator model_;
  std::optional<MobileManipulator> loaded_;  // the model while the payload is held
  double pick_ = 0.0, release_ = 0.0;
  MobileManipulationControllerOptions options_;
  double dt_;
  JointGains gains_;
  WholeBodyResolver resolver_;
  WholeBodyKinematicPlant reference_plant_;
  MracBaseTracking base_;
  bool first_ = true;
  Eigen::Matrix<double, 10, 1> q_d_ = Eigen::Matrix<double, 10, 1>::Zero(), nu_prev_ = Eigen::Matrix<double, 10, 1>::Zero();
  Eigen::Matrix<double, 9, 1> eta_d_ = Eigen::Matrix<double, 9, 1>::Zero(), eta_d_dot_ = Eigen::Matrix<double, 9, 1>::Zero();
  Eigen::Vector3d base_acceleration_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d known_ = Eigen::Vector2d::Zero();
  WholeBodyInputs eta_;  // the resolver's output buffer
  double step_ns_ = 0.0;
};

}  // namespace mobman

namespace mobman::options {
template <>
struct EnumNames<BaseParameterSource> {
  static constexpr std::pair<BaseParameterSource, const char*> values[] = {{BaseParameterSource::kAdaptive, "adaptive"},
                                                                           {BaseParameterSource::kNominal, "nominal"},
                                                                           {BaseParameterSource::kOracle, "oracle"}};
};
}  // namespace mobman::options
