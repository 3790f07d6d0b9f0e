#include "mobman/experiments/planar_mrac.hpp"

#include <limits>

#include "mobman/model/parameter_check.hpp"
#include "mobman/references/base_steps.hpp"

namespace mobman {
namespace {

// The direct controller with the x law's parameters held at theta_x: frozen,
// and not projected (the step response of the given theta).
class FrozenDirectMrac : public PlanarDirectMrac {
 public:
  FrozenDirectMrac(const PlanarDirectMracOptions& o, const Eigen::Vector4d& theta_x) : PlanarDirectMrac(o) {
    if (!theta_x.allFinite()) throw ModelError("theta_x: must be finite");
    set_frozen(true);
    theta_x_ = theta_x;
  }
  State initial_state() const noexcept {
    State x = PlanarDirectMrac::initial_state();
    x.segment<4>(kAxisStates - 4) = theta_x_;
    return x;
  }
  State constrain(const State& xc) const noexcept { return xc; }

 private:
  Eigen::Vector4d theta_x_;
};

// An estimator frozen at `value` (no projection set).
GradientEstimatorOptions frozen_at(double value) {
  GradientEstimatorOptions o;
  o.gamma = ParameterVector::Constant(1, 1.0);
  o.initial = ParameterVector::Constant(1, value);
  o.lower = ParameterVector::Constant(1, -std::numeric_limits<double>::infinity());
  o.upper = ParameterVector::Constant(1, std::numeric_limits<double>::infinity());
  o.alpha = 1.0;
  o.sigma = 0.0;
  o.dead_zone = 0.0;
  return o;
}

// The step's duration (step.duration) at the period dt (an argument: "dt").
sim::LoopSettings step_loop(const StepOptions& step, double dt) {
  validate(step, "step");
  require_declared<sim::SimulationOptions>(dt, "dt", "dt");
  sim::SimulationOptions s;
  s.duration = step.duration;
  s.dt = dt;
  validate(s, "step");
  return s.loop("step");
}

// Either form of the planar MRAC (Controller, built from its options) on the
// decoupled plant, tracking `reference`.
template <class Controller, class ControllerOptions>
sim::RunResult run_planar(const PlanarPlantOptions& plant, const ControllerOptions& controller,
                          const BaseTrajectory& reference, const PlanarRunOptions& run) {
  validate(run, "simulation");
  if (plant.payload) plant.payload->require_within(run.simulation.duration, "plant.payload");
  const Controller mrac(controller);
  return sim::run_continuous(DecoupledPlanarPlant(plant), mrac, reference, run.initial_state(), mrac.initial_state(),
                             run.simulation.loop());
}

}  // namespace

DecoupledPlanarPlant::State PlanarRunOptions::initial_state() const {
  DecoupledPlanarPlant::State x0;
  x0 << initial_pose, initial_velocity;
  return x0;
}

sim::RunResult run_planar_mrac(const PlanarPlantOptions& plant, const PlanarMracOptions& controller,
                               const BaseTrajectory& reference, const PlanarRunOptions& run) {
  return run_planar<PlanarMrac>(plant, controller, reference, run);
}

sim::RunResult run_planar_direct_mrac(const PlanarPlantOptions& plant, const PlanarDirectMracOptions& controller,
                                      const BaseTrajectory& reference, const PlanarRunOptions& run) {
  return run_planar<PlanarDirectMrac>(plant, controller, reference, run);
}

sim::RunResult planar_step_response(const PlanarPlantOptions& plant, const PlanarMracOptions& controller,
                                    double m_hat, double I_hat, const StepOptions& step, double dt) {
  require_declared<PlanarPlantOptions>(m_hat, "m_hat", "mass");
  require_declared<PlanarPlantOptions>(I_hat, "I_hat", "yaw_inertia");
  PlanarMracOptions frozen = controller;
  frozen.mass = frozen_at(m_hat);
  frozen.inertia = frozen_at(I_hat);
  PlanarMrac mrac(frozen);
  mrac.set_frozen(true);
  return sim::run_continuous(DecoupledPlanarPlant(plant), mrac, PoseStep{step.size},
                             DecoupledPlanarPlant::State::Zero(), mrac.initial_state(), step_loop(step, dt));
}

sim::RunResult planar_direct_step_response(const PlanarPlantOptions& plant, const PlanarDirectMracOptions& controller,
                                           const Eigen::Vector4d& theta_x, const StepOptions& step, double dt) {
  const FrozenDirectMrac mrac(controller, theta_x);
  return sim::run_continuous(DecoupledPlanarPlant(plant), mrac, PoseStep{step.size},
                             DecoupledPlanarPlant::State::Zero(), mrac.initial_state(), step_loop(step, dt));
}

}  // namespace mobman
