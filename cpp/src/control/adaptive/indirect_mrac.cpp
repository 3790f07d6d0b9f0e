#include "mobman/control/adaptive/indirect_mrac.hpp"

#include "mobman/control/adaptive/planar_mrac.hpp"
#include "mobman/model/parameter_check.hpp"
#include "mobman/plants/decoupled_planar_plant.hpp"

namespace mobman {
namespace {

// A filter pole checked under its own name before the filter is built.
double pole(double value, const char* name) {
  require_declared<PlanarMracOptions>(value, name, name);
  return value;
}

}  // namespace

MrcGains MrcGains::matching(const ReferenceModel& model, double lambda, double m) {
  require_declared<PlanarMracOptions>(lambda, "lambda", "lambda");
  require_declared<PlanarPlantOptions>(m, "m", "mass");
  return formula(model, lambda, m);
}

MrcGains MrcGains::formula(const ReferenceModel& model, double lambda, double m) noexcept {
  const double w = model.wn(), z = model.zeta();
  // Closed loop: m s^2 (s + lambda - theta1) y = (theta3 (s + lambda) + theta2) y
  // + c0 (s + lambda) r; equate with m (s + lambda)(s^2 + 2 z w s + w^2) y = c0 (s + lambda) r.
  return MrcGains{-2.0 * z * w, 2.0 * z * w * lambda * lambda * m, -(w * w + 2.0 * z * w * lambda) * m, w * w * m};
}

IndirectMrac::IndirectMrac(const ReferenceModel& model, double lambda, double filter_pole)
    : model_(model), lambda_(pole(lambda, "lambda")), z_filter_(second_order_lag(pole(filter_pole, "filter_pole"))),
      phi_filter_(second_derivative_filter(filter_pole)) {}

double IndirectMrac::control(const State& x, double m_hat, double y, double r) const noexcept {
  const MrcGains g = MrcGains::formula(model_, lambda_, m_hat);
  return g.theta1 * x(0) + g.theta2 * x(1) + g.theta3 * y + g.c0 * r;
}

IndirectMrac::State IndirectMrac::derivative(const State& x, double u, double y) const noexcept {
  State d;
  d(0) = -lambda_ * x(0) + u;
  d(1) = -lambda_ * x(1) + y;
  d.segment<2>(2) = z_filter_.derivative(x.segment<2>(2), u);
  d.segment<2>(4) = phi_filter_.derivative(x.segment<2>(4), y);
  return d;
}

double IndirectMrac::z(const State& x) const noexcept { return z_filter_.output(x.segment<2>(2), 0.0); }

double IndirectMrac::phi(const State& x, double y) const noexcept { return phi_filter_.output(x.segment<2>(4), y); }

}  // namespace mobman
