#include "mobman/control/adaptive/planar_direct_mrac.hpp"

#include "mobman/model/model_error.hpp"

namespace mobman {
namespace {

constexpr int kA = PlanarDirectMrac::kAxisStates;

const PlanarDirectMracOptions& validated(const PlanarDirectMracOptions& o) {
  validate(o, "controller");
  const ReferenceModel a = o.mass.model.model(), b = o.inertia.model.model();
  if (a.wn() != b.wn() || a.zeta() != b.zeta())
    throw ModelError("controller.inertia: the three axes follow the same reference model (4.1)");
  return o;
}

}  // namespace

PlanarDirectMrac::PlanarDirectMrac(const PlanarDirectMracOptions& options)
    : PlanarAdaptiveAxes(validated(options).mass.model.model(), options.prefilter),
      opt_(options),
      mass_(options.mass),
      inertia_(options.inertia) {}

PlanarDirectMrac::State PlanarDirectMrac::initial_state() const noexcept {
  State x;
  x << mass_.initial_state(), mass_.initial_state(), inertia_.initial_state();
  return x;
}

Eigen::Vector3d PlanarDirectMrac::estimates(const State& xc) const noexcept {
  Eigen::Vector3d e;
  for (int i = 0; i < 3; ++i)
    e(i) = axis(i).implied_mass(DirectMrac::parameters(xc.segment<kA>(kA * i)));
  return e;
}

PlanarDirectMrac::Parameters PlanarDirectMrac::parameters(const State& xc) const noexcept {
  Parameters p;
  for (int i = 0; i < 3; ++i) p.segment<4>(4 * i) = DirectMrac::parameters(xc.segment<kA>(kA * i));
  return p;
}

Eigen::Vector3d PlanarDirectMrac::model_output(const State& xc) const noexcept {
  return Eigen::Vector3d(xc(6), xc(kA + 6), xc(2 * kA + 6));
}

PlanarDirectMrac::Input PlanarDirectMrac::output(const State& xc, const Measurement& y, const BaseReferenceSample& r,
                                                 double) const noexcept {
  const Eigen::Vector3d ref = reference_input(r);
  Input u;
  for (int i = 0; i < 3; ++i) u(i) = axis(i).control(xc.segment<kA>(kA * i), y(i), ref(i));
  return u;
}

PlanarDirectMrac::State PlanarDirectMrac::derivative(const State& xc, const Measurement& y, const Input& u,
                                                     const BaseReferenceSample& r, double) const noexcept {
  const Eigen::Vector3d ref = reference_input(r);
  State d;
  for (int i = 0; i < 3; ++i) d.segment<kA>(kA * i) = axis(i).derivative(xc.segment<kA>(kA * i), u(i), y(i), ref(i));
  return d;
}

PlanarDirectMrac::State PlanarDirectMrac::constrain(const State& xc) const noexcept {
  State c;
  for (int i = 0; i < 3; ++i) c.segment<kA>(kA * i) = axis(i).constrain(xc.segment<kA>(kA * i));
  return c;
}

void PlanarDirectMrac::set_frozen(bool frozen) noexcept {
  mass_.set_frozen(frozen);
  inertia_.set_frozen(frozen);
}

}  // namespace mobman
