#include "mobman/references/base_trajectory.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "mobman/base/skid_steer_kinematics.hpp"

namespace mobman {
namespace {

[[noreturn]] void refuse(const std::string& where, const std::string& key, const std::string& what) {
  options::refuse(options::join(where, key), what);
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Clamped cubic spline of one coordinate: second derivatives at the knots by
// the Thomas algorithm on the (diagonally dominant) tridiagonal system.
std::vector<double> spline_second_derivatives(const std::vector<double>& t, const std::vector<double>& y,
                                              double v0, double v1) {
  const size_t n = t.size();
  std::vector<double> lo(n), di(n), up(n), rhs(n);
  for (size_t i = 0; i < n; ++i) {
    const double hl = i > 0 ? t[i] - t[i - 1] : 0.0, hr = i + 1 < n ? t[i + 1] - t[i] : 0.0;
    const double sl = i > 0 ? (y[i] - y[i - 1]) / hl : v0, sr = i + 1 < n ? (y[i + 1] - y[i]) / hr : v1;
    lo[i] = hl;
    up[i] = hr;
    di[i] = 2 * (hl + hr);
    rhs[i] = 6 * (sr - sl);
  }
  for (size_t i = 1; i < n; ++i) {
    const double w = lo[i] / di[i - 1];
    di[i] -= w * up[i - 1];
    rhs[i] -= w * rhs[i - 1];
  }
  std::vector<double> M(n);
  M[n - 1] = rhs[n - 1] / di[n - 1];
  for (size_t i = n - 1; i-- > 0;) M[i] = (rhs[i] - up[i] * M[i + 1]) / di[i];
  return M;
}

}  // namespace

BaseTrajectory BaseTrajectory::line(const BaseLineOptions& o, const std::string& where) {
  validate(o, where);
  BaseTrajectory r;
  r.kind_ = Kind::kLine;
  r.c_[0] = o.start.x(), r.c_[1] = o.start.y(), r.c_[2] = o.speed * std::cos(o.heading),
  r.c_[3] = o.speed * std::sin(o.heading);
  return r;
}

BaseTrajectory BaseTrajectory::circle(const BaseCircleOptions& o, const std::string& where) {
  validate(o, where);
  BaseTrajectory r;
  r.kind_ = Kind::kCircle;
  r.c_[0] = o.centre.x(), r.c_[1] = o.centre.y(), r.c_[2] = o.radius, r.c_[3] = (o.ccw ? 1 : -1) * o.speed / o.radius,
  r.c_[4] = o.phase;
  return r;
}

BaseTrajectory BaseTrajectory::figure_eight(const BaseFigureEightOptions& o, const std::string& where) {
  validate(o, where);
  BaseTrajectory r;
  r.kind_ = Kind::kFigureEight;
  r.c_[0] = o.centre.x(), r.c_[1] = o.centre.y(), r.c_[2] = o.amplitude, r.c_[3] = 2 * M_PI / o.period;
  return r;
}

BaseTrajectory BaseTrajectory::sine(const BaseSineOptions& o, const std::string& where) {
  validate(o, where);
  BaseTrajectory r;
  r.kind_ = Kind::kSine;
  r.c_[0] = o.start.x(), r.c_[1] = o.start.y(), r.c_[2] = o.speed, r.c_[3] = o.amplitude,
  r.c_[4] = o.wavenumber * o.speed;
  return r;
}

BaseTrajectory BaseTrajectory::line(const Eigen::Vector2d& start, double heading, double speed) {
  return line(BaseLineOptions{start, heading, speed});
}

BaseTrajectory BaseTrajectory::circle(const Eigen::Vector2d& centre, double radius, double speed, double phase,
                                      bool ccw) {
  return circle(BaseCircleOptions{centre, radius, speed, phase, ccw});
}

BaseTrajectory BaseTrajectory::figure_eight(const Eigen::Vector2d& centre, double amplitude, double period) {
  return figure_eight(BaseFigureEightOptions{centre, amplitude, period});
}

BaseTrajectory BaseTrajectory::sine(const Eigen::Vector2d& start, double speed_x, double amplitude,
                                    double wavenumber) {
  return sine(BaseSineOptions{start, speed_x, amplitude, wavenumber});
}

BaseTrajectory BaseTrajectory::waypoints(const std::vector<double>& t, const std::vector<Eigen::Vector2d>& p,
                                         const Eigen::Vector2d& v0, const Eigen::Vector2d& v1, double min_speed) {
  return waypoints(t, p, BaseWaypointOptions{v0, v1, min_speed});
}

BaseTrajectory BaseTrajectory::waypoints(const std::vector<double>& t, const std::vector<Eigen::Vector2d>& p,
                                         const BaseWaypointOptions& o, const std::string& where) {
  if (t.size() < 2) refuse(where, "t", "needs at least 2 waypoints, got " + std::to_string(t.size()));
  if (t.size() != p.size())
    refuse(where, "points", "needs one point per time (" + std::to_string(t.size()) + "), got " + std::to_string(p.size()));
  for (size_t i = 0; i < t.size(); ++i) {
    const std::string at = "[" + std::to_string(i) + "]";
    if (!std::isfinite(t[i])) refuse(where, "t" + at, "must be finite, got " + format_value(t[i]));
    if (i > 0 && !(t[i] > t[i - 1]))
      refuse(where, "t" + at, "must be > t[" + std::to_string(i - 1) + "] (strictly increasing), got " + format_value(t[i]));
    if (!p[i].allFinite()) refuse(where, "points" + at, "must be finite");
  }
  validate(o, where);
  const Eigen::Vector2d &v0 = o.start_velocity, &v1 = o.end_velocity;
  const double min_speed = o.min_speed;
  BaseTrajectory r;
  r.kind_ = Kind::kWaypoints;
  r.knots_ = t;
  const size_t n = t.size();
  std::vector<double> xs(n), ys(n);
  for (size_t i = 0; i < n; ++i) xs[i] = p[i].x(), ys[i] = p[i].y();
  const std::vector<double> Mx = spline_second_derivatives(t, xs, v0.x(), v1.x());
  const std::vector<double> My = spline_second_derivatives(t, ys, v0.y(), v1.y());
  r.coef_.resize(n - 1);
  for (size_t i = 0; i + 1 < n; ++i) {
    const double h = t[i + 1] - t[i];
    auto seg = [&](const std::vector<double>& y, const std::vector<double>& M, int row) {
      r.coef_[i](row, 0) = y[i];
      r.coef_[i](row, 1) = (y[i + 1] - y[i]) / h - h * (2 * M[i] + M[i + 1]) / 6;
      r.coef_[i](row, 2) = M[i] / 2;
      r.coef_[i](row, 3) = (M[i + 1] - M[i]) / (6 * h);
    };
    seg(xs, Mx, 0);
    seg(ys, My, 1);
  }
  // Admissibility: the speed stays above min_speed (dense check, 64 samples per segment).
  for (size_t i = 0; i + 1 < n; ++i)
    for (int k = 0; k <= 64; ++k) {
      const double tk = t[i] + (t[i + 1] - t[i]) * k / 64.0;
      const double v = r.path(tk).col(1).norm();
      if (!(v >= min_speed))
        refuse(where, "points", "the spline's speed falls to " + format_value(v) + " m/s at t = " + format_value(tk) +
                                    " s, below min_speed " + format_value(min_speed) + " (v_d > 0 of 3.126)");
    }
  return r;
}

BaseTrajectory& BaseTrajectory::with_x_icr(double x_icr, const std::string& name) {
  if (!std::isfinite(x_icr)) options::refuse(name, "must be finite, got " + format_value(x_icr));
  x_icr_ = x_icr;
  return *this;
}

double BaseTrajectory::end_time() const noexcept {
  return kind_ == Kind::kWaypoints ? knots_.back() : std::numeric_limits<double>::infinity();
}

Eigen::Matrix<double, 2, 4> BaseTrajectory::path(double t) const noexcept {
  Eigen::Matrix<double, 2, 4> d;
  switch (kind_) {
    case Kind::kLine:
      d << c_[0] + c_[2] * t, c_[2], 0, 0, c_[1] + c_[3] * t, c_[3], 0, 0;
      break;
    case Kind::kCircle: {
      const double R = c_[2], W = c_[3], ph = c_[4] + W * t, c = std::cos(ph), s = std::sin(ph);
      d << c_[0] + R * c, -R * W * s, -R * W * W * c, R * W * W * W * s,  //
          c_[1] + R * s, R * W * c, -R * W * W * s, -R * W * W * W * c;
      break;
    }
    case Kind::kFigureEight: {
      const double A = c_[2], W = c_[3], s1 = std::sin(W * t), c1 = std::cos(W * t), s2 = std::sin(2 * W * t),
                   c2 = std::cos(2 * W * t);
      d << c_[0] + A * s1, A * W * c1, -A * W * W * s1, -A * W * W * W * c1,  //
          c_[1] + A / 2 * s2, A * W * c2, -2 * A * W * W * s2, -4 * A * W * W * W * c2;
      break;
    }
    case Kind::kSine: {
      const double V = c_[2], A = c_[3], W = c_[4], s = std::sin(W * t), c = std::cos(W * t);
      d << c_[0] + V * t, V, 0, 0,  //
          c_[1] + A * s, A * W * c, -A * W * W * s, -A * W * W * W * c;
      break;
    }
    case Kind::kWaypoints: {
      size_t i = 0;
      while (i + 2 < knots_.size() && t >= knots_[i + 1]) ++i;  // linear scan: few waypoints
      const double s = t - knots_[i];
      const Eigen::Matrix<double, 2, 4>& k = coef_[i];
      d.col(0) = k.col(0) + s * (k.col(1) + s * (k.col(2) + s * k.col(3)));
      d.col(1) = k.col(1) + s * (2 * k.col(2) + 3 * s * k.col(3));
      d.col(2) = 2 * k.col(2) + 6 * s * k.col(3);
      d.col(3) = 6 * k.col(3);
      break;
    }
  }
  return d;
}

BaseReferenceSample BaseTrajectory::sample(double t) const noexcept {
  const Eigen::Matrix<double, 2, 4> d = path(t);
  const Eigen::Vector2d p1 = d.col(1), p2 = d.col(2), p3 = d.col(3);
  const double v2 = p1.squaredNorm(), v = std::sqrt(v2);
  const double th = std::atan2(p1.y(), p1.x()), k12 = cross(p1, p2), dot12 = p1.dot(p2);
  BaseReferenceSample r;
  r.eta << v, k12 / v2;
  r.eta_dot << dot12 / v, cross(p1, p3) / v2 - 2 * k12 * dot12 / (v2 * v2);
  const double c = std::cos(th), s = std::sin(th), x = x_icr_, w = r.eta(1);
  r.q << d(0, 0) - x * c, d(1, 0) - x * s, th;
  const Matrix32 S = velocity_map(th, x);
  Matrix32 dS;  // dS/dtheta
  dS << -s, x * c, c, x * s, 0, 0;
  r.q_dot = S * r.eta;
  r.q_ddot = w * dS * r.eta + S * r.eta_dot;
  return r;
}

}  // namespace mobman
