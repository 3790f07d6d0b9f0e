#pragma once
// Reference trajectories of the skid-steer base, admissible in the sense of
// (3.126): q_d_dot = S(q_d) eta_d with v_d > 0. Each trajectory is the
// planar path P(t) of the base's guide point -- the point of the body x axis
// at the ICR abscissa, (x_ICR, 0) in the body frame, which moves like a
// unicycle under (3.87) -- given analytically with its first three time
// derivatives. The heading is the path's tangent, theta_d = atan2(P_y', P_x'),
// eta_d = [|P'|, (P' x P'')/|P'|^2], and the CoM reference is
// P - x_ICR (cos theta_d, sin theta_d) (equal to P for x_ICR = 0).
// All positions are world-frame [m], angles [rad], time [s].
#include <Eigen/Core>
#include <string>
#include <vector>

#include "mobman/model/model_error.hpp"
#include "mobman/references/base_reference_sample.hpp"

namespace mobman {

class BaseTrajectory {
 public:
  enum class Kind { kLine, kCircle, kFigureEight, kSine, kWaypoints };

  // Straight line from `start` with heading `heading` at constant `speed` > 0.
  static BaseTrajectory line(const Eigen::Vector2d& start, double heading, double speed);
  // Circle of `radius` > 0 about `centre` at `speed` > 0, starting at polar
  // angle `phase`; counter-clockwise if ccw.
  static BaseTrajectory circle(const Eigen::Vector2d& centre, double radius, double speed, double phase, bool ccw);
  // Lemniscate of Gerono about `centre`: P = c + (A sin(W t), (A/2) sin(2 W t)),
  // W = 2 pi / period; its speed A W sqrt(cos^2 W t + cos^2 2 W t) never vanishes.
  static BaseTrajectory figure_eight(const Eigen::Vector2d& centre, double amplitude, double period);
  // Sine along x (seed Fig 3.24): P = start + (V t, A sin(k V t)), speed V
  // along x, amplitude A, wavenumber k [rad/m].
  static BaseTrajectory sine(const Eigen::Vector2d& start, double speed_x, double amplitude, double wavenumber);
  // C2 cubic spline through (t_i, x_i, y_i) with end velocities v0, v1
  // (clamped spline); t strictly increasing; refused if the speed along the
  // spline falls below min_speed > 0 anywhere (v_d > 0 of 3.126).
  static BaseTrajectory waypoints(const std::vector<double>& t, const std::vector<Eigen::Vector2d>& p,
                                  const Eigen::Vector2d& v0, const Eigen::Vector2d& v1, double min_speed);

  // The guide point's ICR abscissa used to turn P into the CoM reference.
  BaseTrajectory& with_x_icr(double x_icr);

  Kind kind() const noexcept { return kind_; }
  // End of the trajectory's definition [s] (infinity for the periodic and unbounded kinds).
  double end_time() const noexcept;
  // P and its first three derivatives (columns 0..3) at t. Waypoints outside
  // [t_0, t_N] extrapolate the end polynomials.
  Eigen::Matrix<double, 2, 4> path(double t) const noexcept;
  // The reference at t (a Reference, control/interface.hpp).
  using Sample = BaseReferenceSample;
  BaseReferenceSample sample(double t) const noexcept;
  void channels(sim::Log& log) const { base_reference_channels(log); }
  void record(sim::LogRow& row, const Sample& r) const noexcept { record_base_reference(row, r); }

 private:
  BaseTrajectory() = default;
  Kind kind_ = Kind::kLine;
  double c_[8] = {};  // parameters of the analytic kinds
  double x_icr_ = 0;
  // spline: knots and per-segment coefficients p(s) = a + b s + c s^2 + d s^3, s = t - t_i
  std::vector<double> knots_;
  std::vector<Eigen::Matrix<double, 2, 4>> coef_;
};

}  // namespace mobman
