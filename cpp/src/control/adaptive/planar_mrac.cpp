#include "mobman/control/adaptive/planar_mrac.hpp"

namespace mobman {
namespace {

constexpr int kF = PlanarMrac::kFilterStates;
constexpr int kEstimates = 3 * kF;  // index of m1_hat in the controller state

GradientEstimatorOptions one_parameter(const GradientEstimatorOptions& o, const char* field) {
  if (o.gamma.size() != 1 || o.initial.size() != 1)
    throw ModelError(std::string(field) + ": the estimator has one parameter (gamma and initial of size 1)");
  return o;
}

}  // namespace

PlanarMrac::PlanarMrac(const PlanarMracOptions& options)
    : PlanarAdaptiveAxes((validate(options, "controller"), options.model.model()), options.prefilter),
      opt_(options),
      mrac_(model(), options.lambda, options.filter_pole),
      mass_(one_parameter(options.mass, "mass")),
      inertia_(one_parameter(options.inertia, "inertia")) {}

PlanarMrac::State PlanarMrac::initial_state() const noexcept {
  State x = State::Zero();
  x(kEstimates) = x(kEstimates + 1) = mass_.estimate()(0);
  x(kEstimates + 2) = inertia_.estimate()(0);
  return x;
}

Eigen::Vector3d PlanarMrac::estimates(const State& xc) const noexcept {
  const double m1 = xc(kEstimates), m2 = xc(kEstimates + 1);
  const double m = 0.5 * (m1 + m2);  // kJoint keeps m1 = m2
  return opt_.mass_estimation == MassEstimation::kSeparate ? Eigen::Vector3d(m1, m2, xc(kEstimates + 2))
                                                           : Eigen::Vector3d(m, m, xc(kEstimates + 2));
}

PlanarMrac::Input PlanarMrac::output(const State& xc, const Measurement& y, const BaseReferenceSample& r,
                                     double) const noexcept {
  const Eigen::Vector3d est = estimates(xc), ref = reference_input(r);
  Input u;
  for (int i = 0; i < 3; ++i)
    u(i) = mrac_.control(xc.segment<kF>(kF * i), est(i), y(i), ref(i));  // (4.5)-(4.7), (4.30)-(4.32)
  return u;
}

PlanarMrac::State PlanarMrac::derivative(const State& xc, const Measurement& y, const Input& u,
                                         const BaseReferenceSample&, double) const noexcept {
  State d;
  Eigen::Vector3d z, phi;
  for (int i = 0; i < 3; ++i) {
    const IndirectMrac::State f = xc.segment<kF>(kF * i);
    d.segment<kF>(kF * i) = mrac_.derivative(f, u(i), y(i));
    z(i) = mrac_.z(f);  // (4.20)-(4.22): z_i = theta_i* phi_i with theta* = m, m, I
    phi(i) = mrac_.phi(f, y(i));
  }
  auto scalar_rate = [](const GradientEstimator& est, double theta, double zi, double phii) {
    return est.rate(ParameterVector::Constant(1, theta), zi, ParameterVector::Constant(1, phii))(0);
  };
  if (opt_.mass_estimation == MassEstimation::kJoint) {
    RegressorColumns Phi(1, 2);
    Phi << phi(0), phi(1);
    const double rate = mass_.rate(ParameterVector::Constant(1, xc(kEstimates)), z.head<2>(), Phi)(0);
    d(kEstimates) = d(kEstimates + 1) = rate;
  } else {
    for (int i = 0; i < 2; ++i) d(kEstimates + i) = scalar_rate(mass_, xc(kEstimates + i), z(i), phi(i));  // (4.27)-(4.28)
  }
  d(kEstimates + 2) = scalar_rate(inertia_, xc(kEstimates + 2), z(2), phi(2));  // (4.29)
  return d;
}

PlanarMrac::State PlanarMrac::constrain(const State& xc) const noexcept {
  State c = xc;
  for (int i = 0; i < 3; ++i) {
    const GradientEstimator& est = i < 2 ? mass_ : inertia_;
    c(kEstimates + i) = est.project(ParameterVector::Constant(1, xc(kEstimates + i)))(0);
  }
  return c;
}

void PlanarMrac::set_frozen(bool frozen) noexcept {
  mass_.set_frozen(frozen);
  inertia_.set_frozen(frozen);
}

}  // namespace mobman
