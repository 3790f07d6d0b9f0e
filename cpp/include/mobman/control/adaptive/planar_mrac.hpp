#pragma once
// The seed's adaptive tracking controller (4.2)-(4.7), (4.27)-(4.32) for the
// decoupled planar model (4.11)-(4.13): one indirect MRAC per state x, y,
// theta, the masses estimated from x and from y (m1, m2) and the yaw inertia
// from theta, each by a normalised gradient estimator with projection
// (corrected: docs/seed-errata.md, chapter 4). A ContinuousController
// (sim/closed_loop.hpp) for DecoupledPlanarPlant, tracking a
// BaseTrajectory.
//
// Controller state: [filters of x (6), of y (6), of theta (6), m1_hat, m2_hat, I_hat].
#include <Eigen/Core>

#include "mobman/references/base_trajectory.hpp"
#include "mobman/plants/decoupled_planar_plant.hpp"
#include "mobman/control/adaptive/gradient_estimator.hpp"
#include "mobman/control/adaptive/indirect_mrac.hpp"
#include "mobman/control/adaptive/planar_adaptive.hpp"
#include "mobman/options.hpp"

namespace mobman {

// How the mass is estimated from the x and y axes.
enum class MassEstimation {
  kAverage,   // seed (text after 4.29): m1_hat from x, m2_hat from y, both laws use their mean
  kSeparate,  // each axis uses its own estimate
  kJoint,     // one estimate from both axes' parametric models at once (z = [z1, z2] = m [phi1, phi2]):
              // an axis without excitation then cannot hold the estimate back
};

struct PlanarMracOptions {
  ReferenceModelOptions model;        // W_m (4.1)
  double lambda = kUnset;             // Lambda(s) = s + lambda of the control law (4.2) [1/s]
  double filter_pole = kUnset;        // (s + lf)^2 of the parametric model (4.20) [1/s]
  MassEstimation mass_estimation = MassEstimation::kAverage;
  // Exact tracking: r = W_m^{-1} q_d from the trajectory's derivatives, so
  // that the model output (not only the plant) equals q_d; the seed uses r = q_d.
  bool prefilter = false;
  GradientEstimatorOptions mass;      // for m1 and m2 (one parameter)
  GradientEstimatorOptions inertia;   // for I (one parameter)
  static auto fields() {
    using S = PlanarMracOptions;
    using namespace options;
    return std::make_tuple(
        inline_options("model", &S::model, "reference model W_m (4.1)"),
        option("lambda", &S::lambda, positive(), "Lambda(s) = s + lambda of the control law (4.2) [1/s]"),
        option("filter_pole", &S::filter_pole, positive(), "(s + lf)^2 of the parametric model (4.20) [1/s]"),
        option("mass_estimation", &S::mass_estimation, "how the x and y axes estimate the mass"),
        option("prefilter", &S::prefilter, "r = W_m^-1 q_d (exact tracking) instead of r = q_d"),
        option("mass", &S::mass, "estimator of m (one parameter, 4.27-4.28)"),
        option("inertia", &S::inertia, "estimator of I (one parameter, 4.29)"));
  }
};

class PlanarMrac : public PlanarAdaptiveAxes {
 public:
  static constexpr int kFilterStates = IndirectMrac::kStates;
  using State = Eigen::Matrix<double, 3 * kFilterStates + 3, 1>;

  // Validates the options (ModelError naming the field).
  explicit PlanarMrac(const PlanarMracOptions& options);

  // Filters at rest, estimates at their initial values.
  State initial_state() const noexcept;
  // Estimates [m_hat used by the x law, m_hat used by the y law, I_hat].
  Eigen::Vector3d estimates(const State& xc) const noexcept;
  // The raw mass estimates [m1_hat, m2_hat] of the x and y axes.
  Eigen::Vector2d mass_estimates(const State& xc) const noexcept { return xc.segment<2>(3 * kFilterStates); }

  Input output(const State& xc, const Measurement& y, const BaseReferenceSample& r, double t) const noexcept;
  State derivative(const State& xc, const Measurement& y, const Input& u, const BaseReferenceSample& r,
                   double t) const noexcept;
  State constrain(const State& xc) const noexcept;

  // Freezes (or releases) all three estimators.
  void set_frozen(bool frozen) noexcept;
  const IndirectMrac& axis() const noexcept { return mrac_; }

  // reference_input, estimates, mass_estimates (control/adaptive/planar_adaptive.hpp).
  void channels(sim::Log& log) const { axis_channels(log); }
  void record(sim::LogRow& row, const State& xc, const BaseReferenceSample& r) const noexcept {
    record_axes(row, r, estimates(xc), mass_estimates(xc));
  }

 private:
  PlanarMracOptions opt_;
  IndirectMrac mrac_;
  GradientEstimator mass_, inertia_;
};

}  // namespace mobman

namespace mobman::options {
template <>
struct EnumNames<MassEstimation> {
  static constexpr std::pair<MassEstimation, const char*> values[] = {
      {MassEstimation::kAverage, "average"}, {MassEstimation::kSeparate, "separate"}, {MassEstimation::kJoint, "joint"}};
};
}  // namespace mobman::options
