#include "mobman/control/adaptive/gradient_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "mobman/model/model_error.hpp"

namespace mobman {
namespace {

void require(bool ok, const std::string& field, const std::string& what) {
  if (!ok) throw ModelError(field + ": " + what);
}

}  // namespace

void GradientEstimatorOptions::check(const std::string& where) const {
  const auto n = gamma.size();
  const auto key = [&](const char* k) { return options::join(where, k); };
  require(initial.size() == n, key("initial"), "must have as many entries as gamma (" + std::to_string(n) + ")");
  require(lower.size() == 0 || lower.size() == n, key("lower"), "must be empty or have as many entries as gamma");
  require(upper.size() == 0 || upper.size() == n, key("upper"), "must be empty or have as many entries as gamma");
  for (int i = 0; i < lower.size() && i < upper.size(); ++i)
    require(lower(i) < upper(i), key("lower"),
            "entry " + std::to_string(i) + " must be < upper, got " + format_value(lower(i)) +
                " >= " + format_value(upper(i)));
  if (ball_radius > 0.0) require(ball_center.size() == n, key("ball_center"), "must have as many entries as gamma");
  for (int i = 0; i < initial.size(); ++i)
    require((lower.size() == 0 || initial(i) >= lower(i)) && (upper.size() == 0 || initial(i) <= upper(i)),
            key("initial"), "entry " + std::to_string(i) + " must lie in [lower, upper], got " + format_value(initial(i)));
}

GradientEstimator::GradientEstimator(GradientEstimatorOptions o) : opt_(std::move(o)) {
  validate(opt_, "estimator");
  const auto n = opt_.gamma.size();
  if (opt_.lower.size() == 0) opt_.lower = ParameterVector::Constant(n, -std::numeric_limits<double>::infinity());
  if (opt_.upper.size() == 0) opt_.upper = ParameterVector::Constant(n, std::numeric_limits<double>::infinity());
  require(contains(opt_.initial, 1e-12), "estimator.initial", "must lie inside the projection set");
  theta_ = opt_.initial;
}

double GradientEstimator::normalized_error(const ParameterVector& theta, double z,
                                           const ParameterVector& phi) const noexcept {
  return (z - theta.dot(phi)) / (1.0 + opt_.alpha * phi.squaredNorm());
}

ParameterVector GradientEstimator::rate(const ParameterVector& theta, double z,
                                        const ParameterVector& phi) const noexcept {
  return rate(theta, MeasurementVector::Constant(1, z), RegressorColumns(phi));
}

ParameterVector GradientEstimator::rate(const ParameterVector& theta, const MeasurementVector& z,
                                        const RegressorColumns& Phi) const noexcept {
  const auto n = theta.size();
  if (frozen_) return ParameterVector::Zero(n);
  const double ms2 = 1.0 + opt_.alpha * Phi.squaredNorm();
  MeasurementVector eps = (z - Phi.transpose() * theta) / ms2;
  if (opt_.dead_zone > 0.0) {
    // Continuous dead zone on |eps| m_s (Ioannou & Sun 8.5.6).
    const double e = eps.norm(), g = opt_.dead_zone / std::sqrt(ms2);
    eps *= e > g ? (e - g) / e : 0.0;
  }
  return projected_rate(theta, Phi, eps);
}

ParameterVector GradientEstimator::rate_for_error(const ParameterVector& theta, double error,
                                                  const ParameterVector& phi) const noexcept {
  if (frozen_) return ParameterVector::Zero(theta.size());
  double e = error;
  if (opt_.dead_zone > 0.0) e = std::abs(e) > opt_.dead_zone ? e - std::copysign(opt_.dead_zone, e) : 0.0;
  return projected_rate(theta, RegressorColumns(phi), MeasurementVector::Constant(1, e));
}

ParameterVector GradientEstimator::projected_rate(const ParameterVector& theta, const RegressorColumns& Phi,
                                                  const MeasurementVector& eps) const noexcept {
  const auto n = theta.size();
  ParameterVector y = opt_.gamma.cwiseProduct(Phi * eps - opt_.sigma * (theta - opt_.initial));
  // Box: no motion outwards through an active face (seed 4.27, corrected).
  for (int i = 0; i < n; ++i)
    if ((theta(i) <= opt_.lower(i) && y(i) < 0.0) || (theta(i) >= opt_.upper(i) && y(i) > 0.0)) y(i) = 0.0;
  // Ball: on the boundary, remove the outward normal component (Gamma metric).
  if (opt_.ball_radius > 0.0) {
    const ParameterVector grad = theta - opt_.ball_center;
    if (grad.norm() >= opt_.ball_radius && grad.dot(y) > 0.0) {
      const ParameterVector Gg = opt_.gamma.cwiseProduct(grad);
      y -= Gg * (grad.dot(y) / grad.dot(Gg));
    }
  }
  return y;
}

void GradientEstimator::update(double z, const ParameterVector& phi, double dt) noexcept {
  theta_ = project(theta_ + dt * rate(theta_, z, phi));
}

ParameterVector GradientEstimator::project(const ParameterVector& theta) const noexcept {
  ParameterVector p = theta.cwiseMax(opt_.lower).cwiseMin(opt_.upper);
  if (opt_.ball_radius > 0.0) {
    // Alternate the two Euclidean projections; both sets are convex and the
    // initial estimate shows their intersection is not empty.
    for (int k = 0; k < 50; ++k) {
      const ParameterVector d = p - opt_.ball_center;
      if (d.norm() <= opt_.ball_radius) break;
      p = (opt_.ball_center + d * (opt_.ball_radius / d.norm())).cwiseMax(opt_.lower).cwiseMin(opt_.upper);
    }
    // If still (slightly) outside the ball, pull back along the segment to the
    // initial estimate, which lies in both sets: the result is in the set.
    const ParameterVector d = p - opt_.initial, e = opt_.initial - opt_.ball_center;
    const double R2 = opt_.ball_radius * opt_.ball_radius;
    if ((p - opt_.ball_center).squaredNorm() > R2 && d.squaredNorm() > 0.0) {
      // |e + t d|^2 = R^2, largest root t in [0, 1].
      const double a = d.squaredNorm(), b = 2.0 * e.dot(d), c = e.squaredNorm() - R2;
      const double t = (-b + std::sqrt(std::max(b * b - 4.0 * a * c, 0.0))) / (2.0 * a);
      p = opt_.initial + std::clamp(t, 0.0, 1.0) * (1.0 - 1e-15) * d;
    }
  }
  return p;
}

void GradientEstimator::require_size(const ParameterVector& v, const std::string& name) const {
  require(v.size() == size(), name,
          "needs " + std::to_string(size()) + " entries (the estimator's parameters), got " + std::to_string(v.size()));
}

bool GradientEstimator::contains(const ParameterVector& theta, double tol) const noexcept {
  if (theta.size() != size()) return false;
  for (int i = 0; i < theta.size(); ++i)
    if (theta(i) < opt_.lower(i) - tol || theta(i) > opt_.upper(i) + tol) return false;
  return opt_.ball_radius <= 0.0 || (theta - opt_.ball_center).norm() <= opt_.ball_radius * (1.0 + 1e-12) + tol;
}

}  // namespace mobman
