#pragma once
// Indirect model reference adaptive control of the skid-steer base on its
// reduced dynamics (3.121) in eta = [v, omega] (docs/seed-errata.md, (4.9)-(4.13): the
// physically consistent form of the seed's chapter 4; docs/mrac.md).
//
// Plant, per channel first order (3.121)-(3.125), x_ICR constant:
//   m v_dot + m x_ICR omega^2       = F_v - m rho_v(eta)
//   J omega_dot - m x_ICR v omega   = M_w - m rho_w(eta),   J = I + m x_ICR^2
// with [F_v, M_w] = Bbar tau the generalised force of the side torques and
// Rbar = m [rho_v, rho_w] the ground resistance (3.124): Coulomb forces with
// the normal loads (3.94), which are proportional to m, so rho = Rbar / m is
// known from the friction coefficients and the geometry alone.
// Unknown theta* = [m, J]; linear parametric model (filtered by 1/(s+lambda)):
//   z   = 1/(s+lambda) [F_v, M_w]                      (F from the measured currents, 3.70)
//   Phi = [ s/(s+lambda) v + 1/(s+lambda)(rho_v + x_ICR omega^2) ,  1/(s+lambda)(rho_w - x_ICR v omega) ]  row m
//         [ 0                                                     ,  s/(s+lambda) omega                  ]  row J
//   z   = Phi^T theta*  (one column per channel v, omega)
// estimated by a GradientEstimator (normalised gradient, projection onto the
// priors, optional sigma-modification / dead zone).
//
// Reference model per channel: eta_m_dot = a (r - eta_m), a from the channel's
// 2 % settling time (a = -ln(0.02) / t_s). Control law (certainty
// equivalence, matching for the sampled plant): with the torque held over the
// period dt the channel obeys eta[k+1] = eta[k] + dt (F - f(eta))/M, so
//   F = M_hat g (r - eta) + m_hat kappa(eta + g (r - eta) dt/2),  g = (1 - exp(-a dt))/dt,
//   kappa = rho + coriolis/m (the resistance at the middle of the period)
// gives eta[k+1] = r + exp(-a dt)(eta[k] - r) + O(dt^3): the zero-order-hold
// discretisation of a/(s+a) when the parameters are true (exactly when the
// resistance is constant over the period). r = eta_c (+ eta_ff / a with the pre-filter:
// exact following of eta_d). F -> side torques Bbar^-1 F -> current
// references (3.70), limited by the drive's I^2 t limiter, then the drive's
// current loop: the drive stage (control/base/drive_stage.hpp).
//
// Lateral skid (measured_lateral_velocity, docs/mrac.md "Lateral skid"): the
// free-body vehicle does not obey (3.87); its lateral velocity v_y departs
// from -x_ICR omega by delta = v_y + x_ICR omega (the skid that carries the
// centripetal force), and the friction moment at the true v_y differs from
// the constrained model's by more than J omega_dot on any path that turns.
// With the measured v_y (the body velocity's second component, measured like
// v_x) the second row of (3.121) is the yaw equation minus x_ICR times the
// lateral one, both exact in the free-body plant:
//   m v_dot + m (rho_v + x_ICR omega^2 - delta omega)                             = F_v
//   J omega_dot + m (rho_w(v, v_y, omega) - x_ICR v omega - x_ICR delta_dot)      = M_w
// rho_w = (M_r - x_ICR sum F_l)/m at the measured v_y (3.124 without (3.87));
// for delta = 0 this is the constrained model above. The regressor's m row of
// the omega channel gets -x_ICR s/(s+lambda) delta; the control law omits
// delta_dot (a lateral acceleration the two inputs do not command; zero for
// the nominal x_ICR = 0 of rmp400.toml).
//
// Saturation: the parametric model uses the torque actually applied (from the
// measured currents), so it stays valid while the drive limits the current;
// in addition the estimator is frozen while a current reference is clamped
// (option), because the current then changes fast and the sampled z lags.
// Real-time safe after construction (fixed-size types, noexcept).
#include <Eigen/Core>

#include "mobman/plants/base_measurement.hpp"
#include "mobman/base/reduced_dynamics.hpp"
#include "mobman/control/base/drive_stage.hpp"
#include "mobman/control/adaptive/gradient_estimator.hpp"
#include "mobman/math/lti_filter.hpp"
#include "mobman/options.hpp"
#include "mobman/sim/log.hpp"

namespace mobman {

struct VelocityMracOptions {
  double settling_time_v = kUnset;    // 2 % settling time of the v reference model [s]
  double settling_time_w = kUnset;    // ... of the omega reference model [s]
  double filter_pole = kUnset;        // lambda of the parametric model's filters [1/s]
  double current_bandwidth = kUnset;  // w_c of the drive's current loop [rad/s]
  bool prefilter = true;              // r = eta_c + eta_ff / a (else r = eta_c)
  bool freeze_when_saturated = true;
  // Resistance and Coriolis terms at the measured lateral velocity v_y (true)
  // or at the constraint's v_y = -x_ICR omega (false: the constrained model).
  bool measured_lateral_velocity = true;
  GradientEstimatorOptions estimator;  // two parameters [m, J]
  static auto fields() {
    using S = VelocityMracOptions;
    using namespace options;
    return std::make_tuple(
        option("settling_time_v", &S::settling_time_v, positive(), "2 % settling time of v's reference model [s]"),
        option("settling_time_w", &S::settling_time_w, positive(), "2 % settling time of omega's reference model [s]"),
        option("filter_pole", &S::filter_pole, positive(), "lambda of the parametric model's 1/(s + lambda) [1/s]"),
        option("current_bandwidth", &S::current_bandwidth, current_bandwidth_domain(),
               "bandwidth of the drive's current loop [rad/s]"),
        option("prefilter", &S::prefilter, "r = eta_c + eta_d_dot / a (the reference's acceleration fed forward)"),
        option("freeze_when_saturated", &S::freeze_when_saturated, "estimator frozen while the drive limits the current"),
        option("measured_lateral_velocity", &S::measured_lateral_velocity,
               "resistance at the measured v_y (else at v_y = -x_ICR omega of 3.87)"),
        option("estimator", &S::estimator, "normalised gradient estimator of theta = [m, J]"));
  }
  // Two estimated parameters [m, J].
  void check(const std::string& where) const;
  // The sampled loops at period dt must be faster than the reference models;
  // throws ModelError naming where.<key>, or dt_key (the table and key of dt).
  void check_rate(double dt, const std::string& where = "controller", const std::string& dt_key = "dt") const;
};

class VelocityMrac {
 public:
  // model: the controller's knowledge of the vehicle (geometry, x_ICR,
  // friction coefficients, drive); its mass and yaw inertia are not used.
  VelocityMrac(const BaseParams& model, const VelocityMracOptions& options, double dt);

  void reset() noexcept;  // filters at rest, estimates at their initial values, model at eta_m = 0
  // Starts the reference model at eta_m (e.g. the plant's initial velocity).
  void reset_model(const Eigen::Vector2d& eta_m) noexcept { eta_m_ = r_ = eta_m; }

  // Side voltages [V] for the velocity command eta_c and its feed-forward
  // acceleration eta_ff (the reference's eta_dot), given the measurement.
  Eigen::Vector2d step(const BaseMeasurement& y, const Eigen::Vector2d& eta_c, const Eigen::Vector2d& eta_ff) noexcept;
  // The adaptation and the control law alone: side torques [N m] (before the
  // drive's limits), for a plant driven by torque (an ideal drive).
  Eigen::Vector2d torque_command(const BaseMeasurement& y, const Eigen::Vector2d& eta_c,
                                 const Eigen::Vector2d& eta_ff) noexcept;

  // Estimates [m_hat, J_hat].
  Eigen::Vector2d estimates() const noexcept { return est_.estimate().head<2>(); }
  void set_estimates(const Eigen::Vector2d& theta) noexcept;
  void set_frozen(bool frozen) noexcept { hold_ = frozen; }
  // A generalised force on the channels [v, omega] besides the side torques
  // [N, N m], known for the steps that follow (e.g. the reaction of an arm
  // on board, from its measured motion: control/whole_body/mobile_manipulation_controller.hpp):
  // the parametric model's z adds it, the control law subtracts it.
  void set_known_force(const Eigen::Vector2d& force) noexcept { known_ = force; }
  // Each wheel's share of the weight (wheels 1..4, summing to 1) for the
  // resistance per unit mass rho, for the steps that follow: (3.94)'s by
  // default; a base carrying an arm shares its weight as the arm stands
  // (dynamics/wheel_loads.hpp). The rho = Rbar / m of the header holds with
  // any fixed shares.
  void set_load_share(const Eigen::Vector4d& share) noexcept { unit_loads_ = unit_.gravity * share; }
  const Eigen::Vector2d& known_force() const noexcept { return known_; }
  const GradientEstimator& estimator() const noexcept { return est_; }

  // Reference model poles a = [a_v, a_w] [1/s] (derived from the settling times).
  const Eigen::Vector2d& poles() const noexcept { return a_; }
  const Eigen::Vector2d& model_velocity() const noexcept { return eta_m_; }    // eta_m at this step's sample
  const Eigen::Vector2d& reference_input() const noexcept { return r_; }       // r of this step
  // reference_input r, model_velocity eta_m, estimates [m_hat, J_hat], regressor
  // [Phi_m,v, Phi_J,v, Phi_m,w, Phi_J,w], adapting (1 while the estimator runs),
  // and the drive stage's channels (torque_demand [N m] first).
  void channels(sim::Log& log) const;
  void record(sim::LogRow& row) const noexcept;

  const Eigen::Vector2d& torque_demand() const noexcept { return tau_; }       // before limiting [N m]
  const Eigen::Vector2d& current_reference() const noexcept { return drive_.current_reference(); }  // [A]
  Eigen::Vector2d current_limit() const noexcept { return drive_.current_limit(); }
  bool saturated() const noexcept { return drive_.saturated(); }
  bool adapting() const noexcept { return !est_.frozen(); }
  // The parametric model's signals of this step: z and the regressor columns
  // (column 0: v channel, column 1: omega channel; rows [m, J]).
  const Eigen::Vector2d& z() const noexcept { return z_; }
  const Eigen::Matrix2d& regressor() const noexcept { return phi_; }

  // Resistance and Coriolis terms per unit mass at eta = [v, omega] and the
  // lateral velocity v_y, [rho_v + x_ICR w^2 - delta w, rho_w - x_ICR v w],
  // delta = v_y + x_ICR w (so that (3.121) reads diag(m, J) eta_dot + m * this
  // = Bbar tau up to the -m x_ICR delta_dot of the skid; header comment).
  // v_y = -x_ICR omega gives the constrained model's terms.
  Eigen::Vector2d mass_terms(const Eigen::Vector2d& eta, double v_y) const noexcept;
  // The lateral velocity the model uses for a measured v_y: v_y itself, or
  // -x_ICR omega without measured_lateral_velocity.
  double lateral_velocity(double v_y, double omega) const noexcept {
    return opt_.measured_lateral_velocity ? v_y : -unit_.x_icr * omega;
  }

 private:
  BaseParams unit_;  // the model with m = 1: its Rbar is rho
  Eigen::Vector4d unit_loads_;  // the wheels' normal loads per kilogram [N/kg]
  VelocityMracOptions opt_;
  double dt_;
  Eigen::Vector2d a_, gain_, decay_;
  FirstOrderHoldLag lf_;  // 1/(s+lambda) of the parametric model
  Eigen::Matrix2d B_, B_inv_;
  GradientEstimator est_;
  DriveStage drive_;
  bool hold_ = false, first_ = true;
  Eigen::Vector2d force_prev_ = Eigen::Vector2d::Zero(), eta_prev_ = Eigen::Vector2d::Zero(),
                  rho_prev_ = Eigen::Vector2d::Zero();
  double delta_prev_ = 0, df_ = 0;  // skid delta = v_y + x_ICR omega at the last sample, its filter state
  // filter states: of F (2), of eta (2), of the mass terms (2)
  Eigen::Vector2d zf_ = Eigen::Vector2d::Zero(), ef_ = Eigen::Vector2d::Zero(), mf_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d eta_m_ = Eigen::Vector2d::Zero(), r_ = Eigen::Vector2d::Zero(), tau_ = Eigen::Vector2d::Zero(),
                  z_ = Eigen::Vector2d::Zero(), known_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2d phi_ = Eigen::Matrix2d::Zero();
};

}  // namespace mobman
