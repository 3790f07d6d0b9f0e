#pragma once
// Normalised gradient estimator with projection (Ioannou & Sun, Robust
// Adaptive Control, 3.6 and 3.10; seed 4.27-4.29 corrected, docs/seed-errata.md)
// for the linear parametric model z = theta*^T phi:
//   eps = (z - theta^T phi) / m_s^2,  m_s^2 = 1 + alpha phi^T phi,
//   dtheta/dt = Proj( Gamma (eps phi - sigma (theta - theta_0)) ),
// optional sigma-modification (leakage towards the prior theta_0) and a dead
// zone on the normalised error eps m_s, for robustness to disturbances.
// The projection keeps theta in a box or a ball; update() also clamps after
// each step, so the estimate never leaves the set. Real-time safe after
// construction (bounded-size vectors, noexcept).
#include <Eigen/Core>
#include <limits>
#include <string>

#include "mobman/fwd.hpp"
#include "mobman/options.hpp"

namespace mobman {

inline constexpr int kMaxMeasurements = 4;
// Several measurements of the same parameters, z = Phi^T theta (one column of
// Phi per measurement), e.g. the mass seen by both the x and the y axis.
using MeasurementVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxMeasurements, 1>;
using RegressorColumns = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxParameters, kMaxMeasurements>;

struct GradientEstimatorOptions {
  ParameterVector gamma;    // diagonal adaptation gains, > 0
  ParameterVector initial;  // theta(0) (and the prior of the sigma-modification), inside the set
  // Box constraint lower <= theta <= upper (+-inf allowed); empty: unbounded.
  ParameterVector lower, upper;
  // Ball constraint |theta - ball_center| <= ball_radius, when ball_radius > 0.
  ParameterVector ball_center;
  double ball_radius = 0.0;
  double alpha = kUnset;      // normalisation weight in m_s^2 = 1 + alpha phi^T phi, >= 0
  double sigma = kUnset;      // leakage, >= 0
  double dead_zone = kUnset;  // no adaptation while |eps m_s| <= dead_zone, >= 0
  static auto fields() {
    using S = GradientEstimatorOptions;
    using namespace options;
    return std::make_tuple(
        option("gamma", &S::gamma, length(1, kMaxParameters), positive(), "diagonal adaptation gains"),
        option("initial", &S::initial, length(1, kMaxParameters), finite(), "theta(0), inside the set"),
        option("lower", &S::lower, length(0, kMaxParameters), extended(finite()), "box: lower bounds (empty: none)"),
        option("upper", &S::upper, length(0, kMaxParameters), extended(finite()), "box: upper bounds (empty: none)"),
        with_default(option("ball_center", &S::ball_center, length(0, kMaxParameters), finite(),
                            "ball constraint: centre (with ball_radius > 0)"),
                     ParameterVector()),
        with_default(option("ball_radius", &S::ball_radius, non_negative(), "ball constraint: radius (0: none)"), 0.0),
        option("alpha", &S::alpha, non_negative(), "normalisation weight: m_s^2 = 1 + alpha |phi|^2"),
        option("sigma", &S::sigma, non_negative(), "leakage towards theta(0) (sigma-modification)"),
        option("dead_zone", &S::dead_zone, non_negative(), "no adaptation while |eps m_s| <= dead_zone"));
  }
  // Sizes agree, lower < upper, theta(0) inside the set.
  void check(const std::string& where) const;
};

class GradientEstimator {
 public:
  // Validates the options (ModelError naming estimator.<key>).
  explicit GradientEstimator(GradientEstimatorOptions options);

  int size() const noexcept { return static_cast<int>(opt_.gamma.size()); }
  const ParameterVector& estimate() const noexcept { return theta_; }
  const GradientEstimatorOptions& options() const noexcept { return opt_; }

  // eps = (z - theta^T phi) / m_s^2.
  double normalized_error(const ParameterVector& theta, double z, const ParameterVector& phi) const noexcept;
  // dtheta/dt at theta (continuous time, with projection, dead zone, leakage).
  ParameterVector rate(const ParameterVector& theta, double z, const ParameterVector& phi) const noexcept;
  // The same for k measurements z = Phi^T theta: eps = (z - Phi^T theta)/m_s^2,
  // m_s^2 = 1 + alpha |Phi|_F^2, dtheta/dt = Proj(Gamma (Phi eps - sigma (theta - theta_0))).
  ParameterVector rate(const ParameterVector& theta, const MeasurementVector& z,
                       const RegressorColumns& Phi) const noexcept;
  // The same adaptive law for an error signal that is given rather than formed
  // from a parametric model: dtheta/dt = Proj(Gamma (error phi - sigma (theta - theta_0))),
  // dead zone on |error| (m_s = 1; alpha is not used). E.g. the Lyapunov law
  // dtheta/dt = -Gamma e1 phi sgn(rho*) of a direct MRAC whose error equation
  // e1 = rho* H(s)[(theta - theta*)^T phi] has H strictly positive real
  // (Ioannou & Sun 6.4.2; control/adaptive/direct_mrac.hpp): error = -e1 sgn(rho*).
  ParameterVector rate_for_error(const ParameterVector& theta, double error, const ParameterVector& phi) const noexcept;
  // theta <- project(theta + dt * rate(theta)): one step of the adaptive law.
  void update(double z, const ParameterVector& phi, double dt) noexcept;
  // Sets the estimate (projected onto the set), e.g. after integrating
  // rate() with the plant.
  void set_estimate(const ParameterVector& theta) noexcept { theta_ = project(theta); }
  // While frozen, rate() is zero (e.g. while the actuators saturate, so that
  // the estimator does not learn from an input the plant did not receive).
  void set_frozen(bool frozen) noexcept { frozen_ = frozen; }
  bool frozen() const noexcept { return frozen_; }

  // The methods' vectors (theta, phi) have size() entries: the callers'
  // boundary checks it with require_size.
  ParameterVector project(const ParameterVector& theta) const noexcept;
  // Whether theta lies in the set (false for a vector of another size).
  bool contains(const ParameterVector& theta, double tol = 0.0) const noexcept;
  // ModelError naming `name` unless v has size() entries.
  void require_size(const ParameterVector& v, const std::string& name) const;

 private:
  // Gamma (Phi eps - sigma (theta - theta_0)), projected on the set's active faces.
  ParameterVector projected_rate(const ParameterVector& theta, const RegressorColumns& Phi,
                                 const MeasurementVector& eps) const noexcept;

  GradientEstimatorOptions opt_;
  ParameterVector theta_;
  bool frozen_ = false;
};

}  // namespace mobman
