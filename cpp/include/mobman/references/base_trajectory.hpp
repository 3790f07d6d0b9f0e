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
#include "mobman/options.hpp"
#include "mobman/references/base_reference_sample.hpp"

namespace mobman {

// The parameters of each kind, declared once (mobman/options.hpp): the
// factories below check them against these declarations under `where` (the
// table the trajectory came from), and Python reads a [references.*] table
// through them.
struct BaseLineOptions {
  Eigen::Vector2d start = Eigen::Vector2d::Constant(kUnset);
  double heading = kUnset, speed = kUnset;
  static auto fields() {
    using S = BaseLineOptions;
    using namespace options;
    return std::make_tuple(option("start", &S::start, finite(), "start point [m]"),
                           option("heading", &S::heading, finite(), "heading [rad]"),
                           option("speed", &S::speed, positive(), "speed (v_d > 0 of 3.126) [m/s]"));
  }
};

struct BaseCircleOptions {
  Eigen::Vector2d centre = Eigen::Vector2d::Constant(kUnset);
  double radius = kUnset, speed = kUnset, phase = kUnset;
  bool ccw = true;
  static auto fields() {
    using S = BaseCircleOptions;
    using namespace options;
    return std::make_tuple(option("centre", &S::centre, finite(), "centre [m]"),
                           option("radius", &S::radius, positive(), "radius [m]"),
                           option("speed", &S::speed, positive(), "speed (v_d > 0 of 3.126) [m/s]"),
                           option("phase", &S::phase, finite(), "polar angle at t = 0 [rad]"),
                           option("ccw", &S::ccw, "counter-clockwise"));
  }
};

struct BaseFigureEightOptions {
  Eigen::Vector2d centre = Eigen::Vector2d::Constant(kUnset);
  double amplitude = kUnset, period = kUnset;
  static auto fields() {
    using S = BaseFigureEightOptions;
    using namespace options;
    return std::make_tuple(option("centre", &S::centre, finite(), "centre [m]"),
                           option("amplitude", &S::amplitude, positive(), "half width A [m]"),
                           option("period", &S::period, positive(), "period [s]"));
  }
};

struct BaseSineOptions {
  Eigen::Vector2d start = Eigen::Vector2d::Constant(kUnset);
  double speed = kUnset, amplitude = kUnset, wavenumber = kUnset;
  static auto fields() {
    using S = BaseSineOptions;
    using namespace options;
    return std::make_tuple(option("start", &S::start, finite(), "start point [m]"),
                           option("speed", &S::speed, positive(), "speed along x (v_d > 0 of 3.126) [m/s]"),
                           option("amplitude", &S::amplitude, finite(), "amplitude A [m]"),
                           option("wavenumber", &S::wavenumber, finite(), "wavenumber k [rad/m]"));
  }
};

// The scalars of a waypoint spline (its times and points are lists).
struct BaseWaypointOptions {
  Eigen::Vector2d start_velocity = Eigen::Vector2d::Constant(kUnset);
  Eigen::Vector2d end_velocity = Eigen::Vector2d::Constant(kUnset);
  double min_speed = kUnset;
  static auto fields() {
    using S = BaseWaypointOptions;
    using namespace options;
    return std::make_tuple(option("start_velocity", &S::start_velocity, finite(), "velocity at the first point [m/s]"),
                           option("end_velocity", &S::end_velocity, finite(), "velocity at the last point [m/s]"),
                           option("min_speed", &S::min_speed, positive(),
                                  "the spline's speed may not fall below it (v_d > 0 of 3.126) [m/s]"));
  }
};

class BaseTrajectory {
 public:
  enum class Kind { kLine, kCircle, kFigureEight, kSine, kWaypoints };

  // Each kind from its options, checked against their declaration; errors
  // name where.<key> (ModelError).
  static BaseTrajectory line(const BaseLineOptions& o, const std::string& where = "reference");
  static BaseTrajectory circle(const BaseCircleOptions& o, const std::string& where = "reference");
  static BaseTrajectory figure_eight(const BaseFigureEightOptions& o, const std::string& where = "reference");
  static BaseTrajectory sine(const BaseSineOptions& o, const std::string& where = "reference");
  static BaseTrajectory waypoints(const std::vector<double>& t, const std::vector<Eigen::Vector2d>& p,
                                  const BaseWaypointOptions& o, const std::string& where = "reference");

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

  // The guide point's ICR abscissa used to turn P into the CoM reference
  // (`name` in the error if not finite).
  BaseTrajectory& with_x_icr(double x_icr, const std::string& name = "x_icr");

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
