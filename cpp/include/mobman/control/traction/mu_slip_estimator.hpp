#pragma once
// Online estimate of one wheel's mu-slip curve and its peak (docs/traction.md,
// "Peak-seeking slip limit"). Per period, from the measured wheel speed
// omega, the torque tau the wheel received, its load F_z and its slip kappa:
//
// 1. The traction force from the wheel dynamics J_w omega' = tau - R F_x - b omega
//    with omega' a filtered derivative: all three signals pass the same
//    first-order low-pass 1/(T s + 1) (tau held over the period: exact;
//    omega and kappa by the mean of the period's ends), and
//    omega'_f = (omega - omega_f) / T is the derivative of omega_f, so
//      R F_x,f = tau_f - b omega_f - J_w (omega - omega_f) / T,  mu_hat = F_x,f / F_z
//    pairs with the equally filtered slip kappa_f (no relative lag).
// 2. Burckhardt's curve mu(s) = c1 (1 - exp(-c2 s)) - c3 s is linear in
//    (c1, c3) for a fixed c2 (Burckhardt 1993; Kiencke & Nielsen, Automotive
//    Control Systems, 2005, 7.1): one recursive least squares with forgetting
//    factor lambda (the estimator of Gustafsson 1997, "Slip-based tire-road
//    friction estimation", Automatica 33, and of Rajamani et al. 2012,
//    "Algorithms for real-time estimation of individual wheel tire-road
//    friction coefficients", IEEE/ASME Trans. Mechatronics 17, who fit the
//    force from the wheel dynamics per wheel) per c2 of a fixed set, which
//    keeps each fit linear, over the pairs (|kappa_f|, sgn(kappa_f) mu_hat),
//      y = theta^T phi,  phi = [1 - exp(-c2 s), -s],  theta = [c1, c3],
//      K = P phi / (lambda + phi^T P phi),  theta += K (y - theta^T phi),
//      P = (P - K phi^T P) / lambda,
//    the model of the least exponentially weighted a-priori error chosen
//    (J_j = lambda J_j + e_j^2; ties: the first shape, the prior's).
//    Robustness: no update while |kappa_f| < slip_dead_zone or F_z <= 0 (no
//    excitation: the forgetting would blow P up), trace(P) <= covariance_bound
//    (P scaled down), c3 >= 0 (projected).
// 3. Its peak s* = ln(c1 c2 / c3) / c2 (c1 c2 > c3 > 0; peak_upper when c3 = 0,
//    peak_lower when the curve falls from 0), bounded to [peak_lower,
//    peak_upper], mu* = mu(s*), and the slip limit kappa_lim = limit_fraction s*.
// Allocation-free and noexcept after construction (fixed-size bank).
#include <Eigen/Core>
#include <array>
#include <string>

#include "mobman/options.hpp"

namespace mobman {

inline constexpr int kMaxCurveShapes = 8;

struct MuSlipEstimatorOptions {
  double filter_time = kUnset;        // T of the filtered derivative [s]
  double forgetting = kUnset;         // lambda in (0, 1]
  double covariance_initial = kUnset; // P(0) = p0 I
  double covariance_bound = kUnset;   // trace(P) <= bound, >= 2 p0
  ParameterVector shapes;             // the c2 of the bank [-]
  ParameterVector prior;              // (c1, c3) of every model at the start [-]
  double slip_dead_zone = kUnset;     // no update while |kappa_f| < this [-]
  double peak_lower = kUnset;         // s* in [peak_lower, peak_upper] [-]
  double peak_upper = kUnset;
  double limit_fraction = kUnset;     // kappa_lim = limit_fraction s*
  static auto fields() {
    using S = MuSlipEstimatorOptions;
    using namespace options;
    return std::make_tuple(
        option("filter_time", &S::filter_time, positive(), "T of the low-pass and filtered derivative [s]"),
        option("forgetting", &S::forgetting, Domain{0.0, 1.0, true, false}, "forgetting factor lambda in (0, 1]"),
        option("covariance_initial", &S::covariance_initial, positive(), "P(0) = p0 I"),
        option("covariance_bound", &S::covariance_bound, positive(), "trace(P) <= bound (>= 2 p0)"),
        option("shapes", &S::shapes, length(1, kMaxCurveShapes), positive(), "the fixed c2 of the models of the bank"),
        option("prior", &S::prior, length(2), non_negative(), "(c1, c3) of every model at the start"),
        option("slip_dead_zone", &S::slip_dead_zone, between(0.0, 1.0), "no update while |kappa| < this"),
        option("peak_lower", &S::peak_lower, open_between(0.0, 1.0), "lower bound of the estimated peak slip s*"),
        option("peak_upper", &S::peak_upper, open_between(0.0, 1.0), "upper bound of s*"),
        option("limit_fraction", &S::limit_fraction, Domain{0.0, 1.0, true, false},
               "kappa_lim = limit_fraction s*, in (0, 1]"));
  }
  // covariance_bound >= 2 covariance_initial, peak_lower < peak_upper.
  void check(const std::string& where) const;
};

// What a wheel's estimator knows of the wheel (the plant's J_w and b, the vehicle's R).
struct WheelDynamics {
  double inertia = kUnset;  // J_w [kg m^2]
  double damping = kUnset;  // b [N m s/rad]
  double radius = kUnset;   // R [m]
};

struct MuSlipEstimate {
  double mu = 0.0;         // mu_hat = F_x,f / F_z of the last period [-]
  double slip = 0.0;       // kappa_f [-]
  double peak_slip = 0.0;  // s* [-]
  double peak_mu = 0.0;    // mu* [-]
  double slip_limit = 0.0; // kappa_lim [-]
  int shape = 0;           // the chosen model's index in `shapes`
};

class MuSlipEstimator {
 public:
  // Validates (ModelError naming where.<key>); dt > 0 is the period.
  MuSlipEstimator(const MuSlipEstimatorOptions& options, const WheelDynamics& wheel, double dt,
                  const std::string& where = "estimator");

  // Back to the prior, the filters at rest at speed omega0 (tau = b omega0, kappa = 0).
  void reset(double omega0) noexcept;
  // One period: omega [rad/s], the torque received over the last period tau [N m], F_z [N], kappa [-].
  const MuSlipEstimate& update(double omega, double tau, double fz, double kappa) noexcept;
  const MuSlipEstimate& estimate() const noexcept { return est_; }
  // (c1, c3) of model j, its covariance's trace.
  Eigen::Vector2d parameters(int j) const noexcept { return bank_[j].theta; }
  double covariance_trace(int j) const noexcept { return bank_[j].p.trace(); }
  int shapes() const noexcept { return static_cast<int>(opt_.shapes.size()); }

 private:
  struct Model {
    Eigen::Vector2d theta;
    Eigen::Matrix2d p;
    double cost = 0.0;
  };
  void learn(Model& m, double c2, double s, double y) noexcept;
  void set_peak() noexcept;

  MuSlipEstimatorOptions opt_;
  WheelDynamics wheel_;
  double decay_;  // exp(-dt / T)
  std::array<Model, kMaxCurveShapes> bank_{};
  double omega_f_ = 0.0, tau_f_ = 0.0, kappa_f_ = 0.0, omega_prev_ = 0.0, kappa_prev_ = 0.0;
  MuSlipEstimate est_;
};

}  // namespace mobman
