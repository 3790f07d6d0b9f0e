#include "mobman/experiments/base_mrac.hpp"

#include <cmath>
#include <string>


namespace mobman::sim {
namespace {

// The vehicle's inertial parameters at t (the free-body plant carries the payload).
const BaseParams& params_at(const FreeBodyPlant& p, double t) noexcept { return p.params_at(t); }
const BaseParams& params_at(const ConstrainedPlant& p, double) noexcept { return p.params(); }

template <class Plant>
class Recorder {
 public:
  Recorder(Log& log, const BaseMracController& ctl, const Plant& plant, double x_icr)
      : log_(log), ctl_(ctl), plant_(plant), x_icr_(x_icr) {
    t_ = log.add("t", 1);
    pose_ = log.add("pose", 3);
    vel_ = log.add("body_velocity", 3);
    rpose_ = log.add("reference_pose", 3);
    reta_ = log.add("reference_eta", 2);
    etac_ = log.add("velocity_command", 2);
    rin_ = log.add("reference_input", 2);
    model_ = log.add("model_velocity", 2);
    est_ = log.add("estimates", 2);
    truth_ = log.add("truth", 3);
    err_ = log.add("guide_error", 3);
    cur_ = log.add("current", 2);
    iref_ = log.add("current_reference", 2);
    lim_ = log.add("current_limit", 2);
    tau_ = log.add("side_torque", 2);
    volt_ = log.add("voltage", 2);
    sat_ = log.add("saturated", 1);
    adapt_ = log.add("adapting", 1);
    phi_ = log.add("regressor", 4);
  }
  template <class State>
  void operator()(int k, double t, const State&, const BaseMeasurement& y, const BaseReferenceSample& r,
                  const Eigen::Vector2d& u) noexcept {
    const VelocityMrac& m = ctl_.mrac();
    log_.put(t_, k, t);
    log_.put(pose_, k, y.pose);
    log_.put(vel_, k, y.body_velocity);
    log_.put(rpose_, k, r.q);
    log_.put(reta_, k, r.eta);
    log_.put(etac_, k, ctl_.velocity_command());
    log_.put(rin_, k, m.reference_input());
    log_.put(model_, k, m.model_velocity());
    log_.put(est_, k, m.estimates());
    const BaseParams& p = params_at(plant_, t);
    log_.put(truth_, k, Eigen::Vector3d(p.mass, p.yaw_inertia, p.yaw_inertia + p.mass * x_icr_ * x_icr_));
    log_.put(err_, k, ctl_.guide_error());
    log_.put(cur_, k, y.current);
    log_.put(iref_, k, m.current_reference());
    log_.put(lim_, k, m.current_limit());
    log_.put(tau_, k, side_torques(p, y.current));
    log_.put(volt_, k, u);
    log_.put(sat_, k, m.saturated() ? 1.0 : 0.0);
    log_.put(adapt_, k, m.adapting() ? 1.0 : 0.0);
    const Eigen::Matrix2d& phi = m.regressor();
    log_.put(phi_, k, Eigen::Vector4d(phi(0, 0), phi(1, 0), phi(0, 1), phi(1, 1)));
  }

 private:
  Log& log_;
  const BaseMracController& ctl_;
  const Plant& plant_;
  double x_icr_;
  int t_, pose_, vel_, rpose_, reta_, etac_, rin_, model_, est_, truth_, err_, cur_, iref_, lim_, tau_, volt_, sat_,
      adapt_, phi_;
};

// v command held at `step`, omega_c = 0 (the kinematic loop open).
struct VelocityStep {
  double step;
  BaseReferenceSample sample(double) const noexcept { return {}; }
};

class StepController {
 public:
  StepController(VelocityMrac& mrac, double step) : mrac_(mrac), eta_c_(step, 0.0) {}
  Eigen::Vector2d step(const BaseMeasurement& y, const BaseReferenceSample&, double) noexcept {
    return mrac_.step(y, eta_c_, Eigen::Vector2d::Zero());
  }

 private:
  VelocityMrac& mrac_;
  Eigen::Vector2d eta_c_;
};

void require_ok(const LoopResult& res) {
  if (res.status != LoopStatus::kOk)
    throw ModelError("simulation: the state became non-finite at step " + std::to_string(res.steps_done) +
                     " (reduce dt or the adaptation gains)");
}

}  // namespace

Log run_base_mrac(const BaseParams& plant, const BaseParams& model, const KinematicTrackingGains& kinematic,
                  const VelocityMracOptions& options, const BaseTrajectory& reference, const BaseMracSettings& s) {
  validate(s.loop);
  if (!s.initial_pose.allFinite() || !s.initial_body_velocity.allFinite())
    throw ModelError("simulation.initial_pose/initial_velocity: must be finite");
  const double t_last = s.loop.t0 + (s.loop.steps - 1) * s.loop.dt;
  if (t_last > reference.end_time() + 1e-12)
    throw ModelError("simulation.duration: the reference ends at t = " + std::to_string(reference.end_time()) +
                     " s, the simulation runs to " + std::to_string(t_last) + " s");
  BaseMracController ctl(model, kinematic, options, s.loop.dt);
  ctl.mrac().reset_model(Eigen::Vector2d(s.initial_body_velocity(0), s.initial_body_velocity(2)));
  Log log(s.loop.steps);
  if (s.plant == BasePlantKind::kConstrained) {
    if (s.payload) throw ModelError("payload: only the free-body plant carries a payload");
    const ConstrainedPlant p(plant);
    Recorder<ConstrainedPlant> rec(log, ctl, p, model.x_icr);
    ConstrainedPlant::State x = ConstrainedPlant::state(
        s.initial_pose, Eigen::Vector2d(s.initial_body_velocity(0), s.initial_body_velocity(2)));
    require_ok(run_loop(p, ctl, reference, x, s.loop, rec));
    return log;
  }
  BaseParams loaded = plant;
  if (s.payload) {
    loaded.mass = s.load.mass;
    loaded.yaw_inertia = s.load.yaw_inertia;
  }
  const FreeBodyPlant p = s.payload ? FreeBodyPlant(plant, loaded, s.load.time) : FreeBodyPlant(plant);
  Recorder<FreeBodyPlant> rec(log, ctl, p, model.x_icr);
  FreeBodyPlant::State x = FreeBodyPlant::state(s.initial_pose, s.initial_body_velocity);
  require_ok(run_loop(p, ctl, reference, x, s.loop, rec));
  return log;
}

Log base_mrac_step_response(const BaseParams& plant, const BaseParams& model, const VelocityMracOptions& options,
                            const Eigen::Vector2d& theta, double step, const LoopSettings& loop) {
  validate(loop);
  if (!std::isfinite(step) || step == 0.0) throw ModelError("step.size: must be finite and non-zero");
  if (!theta.allFinite()) throw ModelError("step: estimates must be finite");
  const FreeBodyPlant p(plant);
  VelocityMrac mrac(model, options, loop.dt);
  mrac.set_estimates(theta);
  mrac.set_frozen(true);
  StepController ctl(mrac, step);
  Log log(loop.steps);
  const int t = log.add("t", 1), v = log.add("body_velocity", 3), m = log.add("model_velocity", 2),
            i = log.add("current_reference", 2), sat = log.add("saturated", 1);
  auto rec = [&](int k, double tk, const FreeBodyPlant::State&, const BaseMeasurement& y, const BaseReferenceSample&,
                 const Eigen::Vector2d&) noexcept {
    log.put(t, k, tk);
    log.put(v, k, y.body_velocity);
    log.put(m, k, mrac.model_velocity());
    log.put(i, k, mrac.current_reference());
    log.put(sat, k, mrac.saturated() ? 1.0 : 0.0);
  };
  FreeBodyPlant::State x = FreeBodyPlant::State::Zero();
  require_ok(run_loop(p, ctl, VelocityStep{step}, x, loop, rec));
  return log;
}

}  // namespace mobman::sim
