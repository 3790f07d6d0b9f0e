#include "mobman/sim/planar_mrac_tracking.hpp"

#include "mobman/sim/continuous_control.hpp"

namespace mobman::sim {
namespace {

struct StepReference {
  double step;
  BaseReferenceSample sample(double) const noexcept {
    BaseReferenceSample s;
    s.q.x() = step;
    return s;
  }
};

template <class Reference>
class Recorder {
 public:
  using Loop = ClosedLoop<DecoupledPlanarPlant, PlanarMrac, Reference>;
  Recorder(Log& log, const Loop& loop, const PlanarMrac& mrac, const DecoupledPlanarPlant& plant, bool full)
      : log_(log), loop_(loop), mrac_(mrac), plant_(plant), full_(full) {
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
    log_.put(rin_, k, mrac_.reference_input(r));
    log_.put(est_, k, mrac_.estimates(xc));
    log_.put(mass_, k, xc.template segment<2>(3 * PlanarMrac::kFilterStates));
    const PlanarInertia& p = plant_.inertia_at(t);
    log_.put(truth_, k, Eigen::Vector2d(p.mass, p.yaw_inertia));
  }

 private:
  Log& log_;
  const Loop& loop_;
  const PlanarMrac& mrac_;
  const DecoupledPlanarPlant& plant_;
  bool full_;
  int t_, pose_, u_, vel_ = 0, ref_ = 0, rin_ = 0, est_ = 0, mass_ = 0, truth_ = 0;
};

template <class Reference>
Log run(const DecoupledPlanarPlant& plant, const PlanarMrac& mrac, const Reference& reference,
        DecoupledPlanarPlant::State x0, const LoopSettings& s, bool full) {
  validate(s);
  using Loop = ClosedLoop<DecoupledPlanarPlant, PlanarMrac, Reference>;
  const Loop loop(plant, mrac, reference);
  Log log(s.steps);
  Recorder<Reference> rec(log, loop, mrac, plant, full);
  typename Loop::State x = Loop::state(x0, mrac.initial_state());
  ZeroInput<DecoupledPlanarPlant::Input> none;
  const LoopResult res = run_loop(loop, none, reference, x, s, rec);
  if (res.status != LoopStatus::Ok)
    throw ModelError("simulation: the state became non-finite at step " + std::to_string(res.steps_done) +
                     " (unstable settings: reduce the estimator gains or the time step)");
  return log;
}

}  // namespace

Log run_planar_mrac(const DecoupledPlanarPlant& plant, const PlanarMracOptions& options,
                    const BaseTrajectory& reference, const PlanarMracSettings& settings) {
  if (!settings.initial_pose.allFinite() || !settings.initial_velocity.allFinite())
    throw ModelError("simulation.initial_pose/initial_velocity: must be finite");
  DecoupledPlanarPlant::State x0;
  x0 << settings.initial_pose, settings.initial_velocity;
  const PlanarMrac mrac(options);
  return run(plant, mrac, reference, x0, settings.loop, true);
}

Log planar_step_response(const DecoupledPlanarPlant& plant, const PlanarMracOptions& options, double step,
                         const LoopSettings& loop) {
  if (!std::isfinite(step) || step == 0.0) throw ModelError("step: must be finite and non-zero");
  PlanarMrac mrac(options);
  mrac.set_frozen(true);
  return run(plant, mrac, StepReference{step}, DecoupledPlanarPlant::State::Zero(), loop, false);
}

}  // namespace mobman::sim
