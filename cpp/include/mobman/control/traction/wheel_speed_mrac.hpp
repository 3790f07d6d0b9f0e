#pragma once
// Direct model reference adaptive control of one wheel's angular speed on an
// unknown road (the seed's traction controller, §3.3 end; the seed gives no
// equations: docs/traction.md, "Direct MRAC", derives them and the
// stability argument). The wheel, with what it drives through the road,
// behaves as  J_e omega' = tau - b_e omega - d  with J_e in [J_w, J_w + m R^2]
// (spinning .. gripping), b_e and the road torque d unknown. Reference model
// omega_m' = a (r - omega_m) (first order, a = pole). With
//   tau = theta^T phi,  phi = [r, omega, tau_0]   (tau_0: bias_regressor),
// the matching theta* = [J_e a, b_e - J_e a, d / tau_0] gives
//   e = omega - omega_m = rho* W[tau - theta*^T phi],  W = 1/(s + a), rho* = 1/J_e > 0.
// Bilinear parametric model with the augmented error (Ioannou & Sun, Robust
// Adaptive Control, 6.5.1): zeta = W[phi], xi = theta^T zeta - W[tau],
//   eps = (e + rho_hat xi) / m^2,   m^2 = 1 + alpha (|zeta|^2 + xi^2),
//   theta' = Proj(-Gamma_theta eps zeta),  rho_hat' = Proj(-gamma_rho eps xi),
// one GradientEstimator over [theta; rho_hat] (control/adaptive/
// gradient_estimator.hpp: its box, leakage and gains). W[tau] filters the
// torque the wheel received, so a saturated or limited torque keeps the
// estimate consistent. Sampled at dt: the filters are discretised exactly
// for an input held over the period (zero-order hold).
#include <Eigen/Core>
#include <string>

#include "mobman/control/adaptive/gradient_estimator.hpp"
#include "mobman/options.hpp"

namespace mobman {

struct WheelSpeedMracOptions {
  double pole = kUnset;             // a of the reference model [1/s]
  double inertia_initial = kUnset;  // J_e of theta(0) [kg m^2]
  double inertia_lower = kUnset;    // the priors of J_e [kg m^2]
  double inertia_upper = kUnset;
  double damping = kUnset;          // nominal b_e [N m s/rad]
  double bias_regressor = kUnset;   // tau_0 [N m] (R F_z: theta_3 is the friction the road gives)
  double bias_bound = kUnset;       // |theta_3| <= bias_bound [-]
  ParameterVector gamma;            // gains of [theta_1, theta_2, theta_3, rho_hat]
  double alpha = kUnset;            // normalisation weight [-]
  double sigma = kUnset;            // leakage towards theta(0)
  static auto fields() {
    using S = WheelSpeedMracOptions;
    using namespace options;
    return std::make_tuple(
        option("pole", &S::pole, positive(), "a of the reference model a/(s + a) [1/s]"),
        option("inertia_initial", &S::inertia_initial, positive(), "J_e of theta(0) [kg m^2]"),
        option("inertia_lower", &S::inertia_lower, positive(), "prior: lower bound of J_e [kg m^2]"),
        option("inertia_upper", &S::inertia_upper, positive(), "prior: upper bound of J_e [kg m^2]"),
        option("damping", &S::damping, non_negative(), "nominal b_e [N m s/rad]"),
        option("bias_regressor", &S::bias_regressor, positive(), "tau_0 of phi_3 [N m]"),
        option("bias_bound", &S::bias_bound, positive(), "|theta_3| <= bias_bound [-]"),
        option("gamma", &S::gamma, length(4), positive(), "adaptation gains of [theta_1, theta_2, theta_3, rho_hat]"),
        option("alpha", &S::alpha, non_negative(), "normalisation weight of m^2"),
        option("sigma", &S::sigma, non_negative(), "leakage towards theta(0)"));
  }
  // inertia_lower < inertia_upper, the initial inside.
  void check(const std::string& where) const;
};

class WheelSpeedMrac {
 public:
  using Parameters = Eigen::Vector4d;  // [theta_1, theta_2, theta_3, rho_hat]
  // Validates (ModelError naming where.<key>); dt > 0 is the control period.
  WheelSpeedMrac(const WheelSpeedMracOptions& options, double dt, const std::string& where = "controller");

  const WheelSpeedMracOptions& options() const noexcept { return opt_; }
  // theta*: the matching parameters of a wheel of effective inertia J_e, damping b_e, road torque d.
  Parameters ideal(double inertia, double damping, double road_torque) const noexcept;
  Parameters parameters() const noexcept { return Parameters(estimator_.estimate()); }
  double model_speed() const noexcept { return omega_m_; }
  double tracking_error(double omega) const noexcept { return omega - omega_m_; }

  // Back at rest at speed omega0, theta = theta(0).
  void reset(double omega0) noexcept;
  // One period: adapts from the filters, returns tau = theta^T phi.
  double command(double omega, double r) noexcept;
  // Advances the filters over the period with the torque the wheel received.
  void advance(double tau_applied, double omega, double r) noexcept;
  void set_frozen(bool frozen) noexcept { estimator_.set_frozen(frozen); }

 private:
  Eigen::Vector3d regressor(double omega, double r) const noexcept {
    return Eigen::Vector3d(r, omega, opt_.bias_regressor);
  }

  WheelSpeedMracOptions opt_;
  GradientEstimator estimator_;
  double dt_, decay_, gain_;  // dt, exp(-a dt), (1 - exp(-a dt)) / a
  double omega_m_ = 0.0, w_tau_ = 0.0;
  Eigen::Vector3d zeta_ = Eigen::Vector3d::Zero();
};

// A fixed-gain PI speed loop with anti-windup (back-calculation): the
// baseline, tuned for the gripping wheel J_e = inertia, closed-loop poles at
// -bandwidth (double), tau = K_p e + K_i int e, K_p = 2 J w, K_i = J w^2.
struct WheelPiOptions {
  double inertia = kUnset;    // J_e of the tuning [kg m^2]
  double bandwidth = kUnset;  // w [rad/s]
  static auto fields() {
    using S = WheelPiOptions;
    using namespace options;
    return std::make_tuple(option("inertia", &S::inertia, positive(), "J_e the gains are tuned for [kg m^2]"),
                           option("bandwidth", &S::bandwidth, positive(), "double closed-loop pole [rad/s]"));
  }
};

class WheelPi {
 public:
  WheelPi(const WheelPiOptions& options, double dt, const std::string& where = "controller");
  void reset() noexcept { integral_ = 0.0; }
  // tau for the speed error e = r - omega, within |tau| <= limit.
  double command(double error, double limit) noexcept;

 private:
  double kp_, ki_, dt_, integral_ = 0.0;
};

}  // namespace mobman
