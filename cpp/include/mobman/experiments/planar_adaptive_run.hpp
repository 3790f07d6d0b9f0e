#pragma once
// The loop configuration shared by the seed's adaptive experiments on the
// decoupled planar model (chapter 5): DecoupledPlanarPlant with a
// continuous-time adaptive controller integrated alongside
// (sim/closed_loop.hpp) -- PlanarMrac (indirect form) or
// PlanarDirectMrac (direct form) -- and its recorder. Used by
// planar_mrac_tracking.cpp and planar_direct_mrac_tracking.cpp.
//
// Controller requirements, besides ContinuousController: initial_state(),
// estimates(xc) (3), mass_estimates(xc) (2), reference_input(r) (3);
// optionally parameters(xc) (logged as "parameters") and model_output(xc)
// (logged as "model_output").
#include <string>
#include <type_traits>
#include <utility>

#include "mobman/references/base_trajectory.hpp"
#include "mobman/plants/decoupled_planar_plant.hpp"
#include "mobman/model/model_error.hpp"
#include "mobman/sim/closed_loop.hpp"
#include "mobman/sim/log.hpp"
#include "mobman/sim/loop.hpp"

namespace mobman::sim::planar_adaptive {

template <class C, class = void>
struct has_parameters : std::false_type {};
template <class C>
struct has_parameters<C, std::void_t<decltype(std::declval<const C&>().parameters(std::declval<const typename C::State&>()))>>
    : std::true_type {};

struct StepReference {
  double step;
  BaseReferenceSample sample(double) const noexcept {
    BaseReferenceSample s;
    s.q.x() = step;
    return s;
  }
};

template <class Controller, class Reference>
class Recorder {
 public:
  using Loop = ClosedLoop<DecoupledPlanarPlant, Controller, Reference>;
  Recorder(Log& log, const Loop& loop, const Controller& ctrl, const DecoupledPlanarPlant& plant, bool full)
      : log_(log), loop_(loop), ctrl_(ctrl), plant_(plant), full_(full) {
    t_ = log.add("t", 1);
    pose_ = log.add("pose", 3);
    u_ = log.add("input", 3);
    if (!full) return;
    vel_ = log.add("velocity", 3);
    ref_ = log.add("reference_pose", 3);
    rin_ = log.add("reference_input", 3);
    est_ = log.add("estimates", 3);
    mass_ = log.add("mass_estimates", 2);
    truth_ = log.add("truth", 2);
    if constexpr (has_parameters<Controller>::value) {
      par_ = log.add("parameters", 12);
      ym_ = log.add("model_output", 3);
    }
  }
  template <class State, class Measurement, class Sample, class Input>
  void operator()(int k, double t, const State& x, const Measurement& y, const Sample& r, const Input&) noexcept {
    const auto xc = Loop::controller_state(x);
    log_.put(t_, k, t);
    log_.put(pose_, k, y.template head<3>());
    log_.put(u_, k, loop_.control(x, t));
    if (!full_) return;
    log_.put(vel_, k, y.template tail<3>());
    log_.put(ref_, k, r.q);
    log_.put(rin_, k, ctrl_.reference_input(r));
    log_.put(est_, k, ctrl_.estimates(xc));
    log_.put(mass_, k, ctrl_.mass_estimates(xc));
    const PlanarInertia& p = plant_.inertia_at(t);
    log_.put(truth_, k, Eigen::Vector2d(p.mass, p.yaw_inertia));
    if constexpr (has_parameters<Controller>::value) {
      log_.put(par_, k, ctrl_.parameters(xc));
      log_.put(ym_, k, ctrl_.model_output(xc));
    }
  }

 private:
  Log& log_;
  const Loop& loop_;
  const Controller& ctrl_;
  const DecoupledPlanarPlant& plant_;
  bool full_;
  int t_, pose_, u_, vel_ = 0, ref_ = 0, rin_ = 0, est_ = 0, mass_ = 0, truth_ = 0, par_ = 0, ym_ = 0;
};

template <class Controller, class Reference>
Log run(const DecoupledPlanarPlant& plant, const Controller& ctrl, const Reference& reference,
        DecoupledPlanarPlant::State x0, const LoopSettings& s, bool full) {
  validate(s);
  using Loop = ClosedLoop<DecoupledPlanarPlant, Controller, Reference>;
  const Loop loop(plant, ctrl, reference);
  Log log(s.steps);
  Recorder<Controller, Reference> rec(log, loop, ctrl, plant, full);
  typename Loop::State x = Loop::state(x0, ctrl.initial_state());
  ZeroInput<DecoupledPlanarPlant::Input> none;
  const LoopResult res = run_loop(loop, none, reference, x, s, rec);
  if (res.status != LoopStatus::kOk)
    throw ModelError("simulation: the state became non-finite at step " + std::to_string(res.steps_done) +
                     " (unstable settings: reduce the estimator gains or the time step)");
  return log;
}

// [pose; velocity] from the settings (ModelError unless finite).
inline DecoupledPlanarPlant::State initial_plant_state(const Eigen::Vector3d& pose, const Eigen::Vector3d& velocity) {
  if (!pose.allFinite() || !velocity.allFinite())
    throw ModelError("simulation.initial_pose/initial_velocity: must be finite");
  DecoupledPlanarPlant::State x0;
  x0 << pose, velocity;
  return x0;
}

inline void require_step(double step) {
  if (!std::isfinite(step) || step == 0.0) throw ModelError("step: must be finite and non-zero");
}

}  // namespace mobman::sim::planar_adaptive
