#pragma once
// Second-order reference model W_m(s) = wn^2 / (s^2 + 2 zeta wn s + wn^2)
// (seed 4.1: wn = 10 rad/s, zeta = 0.707, chosen for a 2 s settling time and
// < 5 % overshoot). Configuration-time construction validates; the response
// functions are cheap and noexcept.
#include <Eigen/Core>
#include <optional>
#include <string>

#include "mobman/options.hpp"

namespace mobman {

class ReferenceModel {
 public:
  // wn > 0 [rad/s], zeta > 0; throws ModelError otherwise.
  ReferenceModel(double wn, double zeta);

  // The model meeting a 2 % (or `band`) settling time [s] and a percent
  // overshoot exactly: zeta from the overshoot (0 < overshoot < 100; 0 gives
  // critical damping), then wn from the exact settling time of that zeta.
  static ReferenceModel from_specs(double settling_time, double overshoot_pct, double band = 0.02);

  double wn() const noexcept { return wn_; }
  double zeta() const noexcept { return zeta_; }

  // Unit step response y(t), exact for every zeta.
  double step_response(double t) const noexcept;
  // Last time |y(t) - 1| reaches `band` (exact, from the analytic response) [s].
  double settling_time(double band = 0.02) const;
  // Peak overshoot of the step response [%] (0 when zeta >= 1).
  double overshoot_pct() const noexcept;

  // State-space form with x = [y, dy/dt]: dx/dt = A x + b r.
  Eigen::Matrix2d A() const noexcept;
  Eigen::Vector2d b() const noexcept;

  // The input r = W_m^{-1} y_d that makes the model output y_d exactly:
  // r = (yd'' + 2 zeta wn yd' + wn^2 yd) / wn^2.
  // For one axis (double) or several at once (Eigen vectors, each axis through
  // this model).
  template <class T>
  T inverse(const T& yd, const T& yd_dot, const T& yd_ddot) const noexcept {
    return (yd_ddot + 2.0 * zeta_ * wn_ * yd_dot + wn_ * wn_ * yd) / (wn_ * wn_);
  }

 private:
  double wn_, zeta_;
};

// A ReferenceModel as a configuration gives it: either wn and zeta, or a 2 %
// settling time and a percent overshoot (ReferenceModel::from_specs).
struct ReferenceModelOptions {
  std::optional<double> wn, zeta, settling_time, overshoot_pct;
  static auto fields() {
    using S = ReferenceModelOptions;
    using namespace options;
    return std::make_tuple(option("wn", &S::wn, positive(), "natural frequency [rad/s] (with zeta)"),
                           option("zeta", &S::zeta, positive(), "damping ratio (with wn)"),
                           option("settling_time", &S::settling_time, positive(),
                                  "2 % settling time [s] (with overshoot_pct, instead of wn and zeta)"),
                           option("overshoot_pct", &S::overshoot_pct, Domain{0.0, 100.0, false, true},
                                  "percent overshoot (with settling_time)"));
  }
  // Exactly one of the two pairs.
  void check(const std::string& where) const;
  ReferenceModel model() const;
};

}  // namespace mobman
