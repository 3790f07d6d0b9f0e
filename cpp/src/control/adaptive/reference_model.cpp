#include "mobman/control/adaptive/reference_model.hpp"

#include <cmath>
#include <string>

#include "mobman/model/model_error.hpp"

namespace mobman {

ReferenceModel::ReferenceModel(double wn, double zeta) : wn_(wn), zeta_(zeta) {
  if (!(wn > 0.0) || !std::isfinite(wn)) throw ModelError("wn: must be finite and > 0 rad/s, got " + std::to_string(wn));
  if (!(zeta > 0.0) || !std::isfinite(zeta)) throw ModelError("zeta: must be finite and > 0, got " + std::to_string(zeta));
}

double ReferenceModel::step_response(double t) const noexcept {
  if (t <= 0.0) return 0.0;
  const double w = wn_, z = zeta_;
  if (std::abs(z - 1.0) < 1e-9) return 1.0 - std::exp(-w * t) * (1.0 + w * t);
  if (z < 1.0) {
    const double wd = w * std::sqrt(1.0 - z * z);
    return 1.0 - std::exp(-z * w * t) * (std::cos(wd * t) + z * w / wd * std::sin(wd * t));
  }
  // Overdamped: two real poles p1, p2 < 0.
  const double s = w * std::sqrt(z * z - 1.0);
  const double p1 = -z * w + s, p2 = -z * w - s;
  return 1.0 + (p2 * std::exp(p1 * t) - p1 * std::exp(p2 * t)) / (p1 - p2);
}

double ReferenceModel::overshoot_pct() const noexcept {
  if (zeta_ >= 1.0) return 0.0;
  return 100.0 * std::exp(-zeta_ * M_PI / std::sqrt(1.0 - zeta_ * zeta_));
}

double ReferenceModel::settling_time(double band) const {
  if (!(band > 0.0 && band < 1.0)) throw ModelError("band: must be in (0, 1), got " + std::to_string(band));
  auto err = [&](double t) { return std::abs(step_response(t) - 1.0) - band; };
  auto bisect = [&](double lo, double up) {  // err(lo) >= 0 > err(up)
    for (int i = 0; i < 200 && up - lo > 1e-15 * up; ++i) {
      const double mid = 0.5 * (lo + up);
      (err(mid) >= 0.0 ? lo : up) = mid;
    }
    return 0.5 * (lo + up);
  };
  if (zeta_ >= 1.0) {  // monotone response: one crossing
    double up = 1.0 / wn_;
    while (err(up) >= 0.0) up *= 2.0;
    return bisect(0.0, up);
  }
  // Underdamped: |y - 1| <= exp(-zeta wn t) / sqrt(1 - zeta^2), so the last
  // crossing is before t_env; scan back from there in steps much shorter
  // than half an oscillation, then bisect.
  const double wd = wn_ * std::sqrt(1.0 - zeta_ * zeta_);
  const double t_env = std::log(1.0 / (band * std::sqrt(1.0 - zeta_ * zeta_))) / (zeta_ * wn_);
  const double step = M_PI / wd / 200.0;
  double hi = t_env;
  while (hi > 0.0 && err(hi) < 0.0) hi -= step;
  if (hi <= 0.0) return 0.0;
  return bisect(hi, hi + step);
}

ReferenceModel ReferenceModel::from_specs(double settling_time, double overshoot_pct, double band) {
  if (!(settling_time > 0.0) || !std::isfinite(settling_time))
    throw ModelError("settling_time: must be finite and > 0 s, got " + std::to_string(settling_time));
  if (!(overshoot_pct >= 0.0 && overshoot_pct < 100.0))
    throw ModelError("overshoot_pct: must be in [0, 100), got " + std::to_string(overshoot_pct));
  double zeta = 1.0;
  if (overshoot_pct > 0.0) {
    // PO = exp(-zeta pi / sqrt(1 - zeta^2)) <=> zeta = 1 / sqrt(1 + (pi / ln PO)^2),
    // written so that a vanishing overshoot gives zeta -> 1 without NaN.
    const double l = std::log(overshoot_pct / 100.0);
    zeta = 1.0 / std::sqrt(1.0 + (M_PI / l) * (M_PI / l));
  }
  // Settling time scales as 1/wn for a fixed zeta.
  const double t_unit = ReferenceModel(1.0, zeta).settling_time(band);
  return ReferenceModel(t_unit / settling_time, zeta);
}

Eigen::Matrix2d ReferenceModel::A() const noexcept {
  Eigen::Matrix2d A;
  A << 0.0, 1.0, -wn_ * wn_, -2.0 * zeta_ * wn_;
  return A;
}

Eigen::Vector2d ReferenceModel::b() const noexcept { return {0.0, wn_ * wn_}; }

void ReferenceModelOptions::check(const std::string& where) const {
  const bool pair = wn && zeta && !settling_time && !overshoot_pct;
  const bool specs = settling_time && overshoot_pct && !wn && !zeta;
  if (!pair && !specs)
    throw ModelError((where.empty() ? std::string("reference model") : where) +
                     ": give either wn and zeta or settling_time and overshoot_pct");
}

ReferenceModel ReferenceModelOptions::model() const {
  return wn ? ReferenceModel(*wn, *zeta) : ReferenceModel::from_specs(*settling_time, *overshoot_pct);
}

}  // namespace mobman
