#pragma once
// The whole-body kinematic controller of the loop (sim/loop.hpp): at every
// control period a WholeBodyResolver maps the measured q and the task's
// sample to the rate command eta_d (seed 3.140 and the other modes of
// whole_body_resolver.hpp). It times its own step (the resolver's control
// period on this machine, for the run's report) with the monotonic clock.
#include "mobman/control/whole_body/whole_body_resolver.hpp"
#include "mobman/plants/whole_body_kinematic_plant.hpp"
#include "mobman/references/whole_body_task.hpp"

namespace mobman {

class WholeBodyController {
 public:
  WholeBodyController(const MobileManipulator& model, ResolverKind kind, const WholeBodyResolverOptions& options)
      : resolver_(model, kind, options) {}

  WholeBodyKinematicPlant::Input step(const WholeBodyKinematicPlant::Measurement& q, const WholeBodyTaskSample& r,
                                      double t) noexcept;

  // eta_d (9), pose_error (6: position [m], rotation vector [rad], world),
  // min_singular_value, damping, rate_scale, objective, singular, qp_solved,
  // qp_iterations, step_ns (the resolver's step [ns]).
  void channels(sim::Log& log) const;
  void record(sim::LogRow& row) const noexcept;

  const WholeBodyResolver& resolver() const noexcept { return resolver_; }

 private:
  WholeBodyResolver resolver_;
  WholeBodyInputs eta_;
  double step_ns_ = 0.0;
};

}  // namespace mobman
