#pragma once
// What the two forms of the seed's adaptive controller for the decoupled
// planar model (4.11)-(4.13) share -- the indirect PlanarMrac and the direct
// PlanarDirectMrac, one law per axis x, y, theta: the reference input of
// each axis (the trajectory, or W_m^-1 of it with the pre-filter) and the
// channels they log. Continuous controllers (control/interface.hpp) of the
// DecoupledPlanarPlant tracking a base reference.
#include <Eigen/Core>

#include "mobman/control/adaptive/reference_model.hpp"
#include "mobman/plants/decoupled_planar_plant.hpp"
#include "mobman/references/base_reference_sample.hpp"
#include "mobman/sim/log.hpp"

namespace mobman {

class PlanarAdaptiveAxes {
 public:
  using Input = DecoupledPlanarPlant::Input;
  using Measurement = DecoupledPlanarPlant::Measurement;

  // The reference input r of each axis at a trajectory sample: q_d, or with
  // the pre-filter r = W_m^-1 q_d (exact tracking: the model's output, not
  // only the plant's, equals q_d).
  Eigen::Vector3d reference_input(const BaseReferenceSample& r) const noexcept {
    return prefilter_ ? model_.inverse(r.q, r.q_dot, r.q_ddot) : r.q;
  }
  const ReferenceModel& model() const noexcept { return model_; }

 protected:
  PlanarAdaptiveAxes(const ReferenceModel& model, bool prefilter) : model_(model), prefilter_(prefilter) {}

  // reference_input (3), estimates (3: the m of the x law, of the y law, the
  // I of the theta law), mass_estimates (2: those of the x and y axes).
  static void axis_channels(sim::Log& log) {
    log.add({{"reference_input", 3}, {"estimates", 3}, {"mass_estimates", 2}});
  }
  void record_axes(sim::LogRow& row, const BaseReferenceSample& r, const Eigen::Vector3d& estimates,
                   const Eigen::Vector2d& mass_estimates) const noexcept {
    row.put(reference_input(r), estimates, mass_estimates);
  }

 private:
  ReferenceModel model_;
  bool prefilter_;
};

}  // namespace mobman
