// Issue 7's "consistent" MRAC from Python: mobman._core.simulate_base_mrac and
// base_mrac_step_response, configured with dicts laid out as data/mrac.toml's
// [consistent.*] tables; the vehicles are mobman.SkidSteer objects.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "binders.hpp"
#include "mobman/experiments/base_mrac.hpp"
#include "scenario_args.hpp"

namespace mobman::py_bind {
namespace {

ParameterVector pair(const py::dict& d, const char* key, const std::string& w) {
  const Eigen::Vector2d v = vec2(require(d, key, w), w + "." + key);
  return ParameterVector(v);
}

VelocityMracOptions options_from(const py::dict& c, const py::dict& e) {
  std::string w = "controller";
  refuse_unknown(c, {"settling_time_v", "settling_time_w", "filter_pole", "current_bandwidth", "prefilter",
                     "freeze_when_saturated", "measured_lateral_velocity"}, w);
  VelocityMracOptions o;
  o.settling_time_v = number(c, "settling_time_v", w);
  o.settling_time_w = number(c, "settling_time_w", w);
  o.filter_pole = number(c, "filter_pole", w);
  o.current_bandwidth = number(c, "current_bandwidth", w);
  o.prefilter = boolean(c, "prefilter", w);
  o.freeze_when_saturated = boolean(c, "freeze_when_saturated", w);
  o.measured_lateral_velocity = boolean(c, "measured_lateral_velocity", w);
  w = "estimator";
  refuse_unknown(e, {"gamma", "initial", "lower", "upper", "alpha", "sigma", "dead_zone"}, w);
  o.estimator.gamma = pair(e, "gamma", w);
  o.estimator.initial = pair(e, "initial", w);
  o.estimator.lower = pair(e, "lower", w);
  o.estimator.upper = pair(e, "upper", w);
  o.estimator.alpha = number(e, "alpha", w);
  o.estimator.sigma = number(e, "sigma", w);
  o.estimator.dead_zone = number(e, "dead_zone", w);
  return o;
}

KinematicTrackingGains kinematic_from(const py::dict& k) {
  const std::string w = "kinematic";
  refuse_unknown(k, {"k_x", "k_y", "k_theta"}, w);
  return {number(k, "k_x", w), number(k, "k_y", w), number(k, "k_theta", w)};
}


}  // namespace

void bind_base_mrac(py::module_& m) {
  m.def(
      "simulate_base_mrac",
      [](const BaseParams& plant, const BaseParams& model, py::object payload, const py::dict& kinematic,
         const py::dict& controller, const py::dict& estimator, const py::dict& reference, double duration,
         double dt, py::handle initial_pose, py::handle initial_velocity, const std::string& plant_kind) {
        const KinematicTrackingGains kg = kinematic_from(kinematic);
        kg.validate();
        const VelocityMracOptions o = options_from(controller, estimator);
        const BaseTrajectory ref = reference_from_dict(reference, model.x_icr);
        sim::BaseMracSettings s;
        s.loop = loop_settings(duration, dt);
        s.initial_pose = vecN<3>(initial_pose, "initial_pose");
        s.initial_body_velocity = vecN<3>(initial_velocity, "initial_velocity");
        if (plant_kind == "constrained") s.plant = sim::BasePlantKind::kConstrained;
        else if (plant_kind != "free_body")
          throw py::value_error("plant: unknown '" + plant_kind + "'; allowed: free_body, constrained");
        if (!payload.is_none()) {
          const py::dict p = payload.cast<py::dict>();
          const std::string w = "payload";
          refuse_unknown(p, {"time", "mass", "yaw_inertia"}, w);
          s.payload = true;
          s.load = {number(p, "time", w), number(p, "mass", w), number(p, "yaw_inertia", w)};
        }
        const sim::Log log = [&] {
          py::gil_scoped_release release;
          return sim::run_base_mrac(plant, model, kg, o, ref, s);
        }();
        return log_to_dict(log, log.rows());
      },
      py::arg("plant"), py::arg("model"), py::arg("payload"), py::arg("kinematic"), py::arg("controller"),
      py::arg("estimator"), py::arg("reference"), py::arg("duration"), py::arg("dt") = 1e-3,
      py::arg("initial_pose") = Eigen::Vector3d::Zero(), py::arg("initial_velocity") = Eigen::Vector3d::Zero(),
      py::arg("plant_kind") = "free_body",
      "Adaptive velocity control on (3.121) inside the kinematic tracking loop, on the free-body friction plant "
      "(plant_kind 'free_body'; payload: None or dict time, mass, yaw_inertia) or on the constrained model "
      "(3.121) with the drive ('constrained', no payload). Dict of logged arrays (experiments/base_mrac.hpp).");
  m.def(
      "base_mrac_step_response",
      [](const BaseParams& plant, const BaseParams& model, const py::dict& controller, const py::dict& estimator,
         double m_hat, double J_hat, double step, double duration, double dt) {
        const VelocityMracOptions o = options_from(controller, estimator);
        const sim::Log log =
            sim::base_mrac_step_response(plant, model, o, {m_hat, J_hat}, step, loop_settings(duration, dt));
        return log_to_dict(log, log.rows());
      },
      py::arg("plant"), py::arg("model"), py::arg("controller"), py::arg("estimator"), py::arg("m_hat"),
      py::arg("J_hat"), py::arg("step") = 0.5, py::arg("duration") = 2.0, py::arg("dt") = 1e-3,
      "Step of `step` m/s in the v command from rest, estimates frozen at (m_hat, J_hat) (projected onto the "
      "estimator's set): dict t, body_velocity, model_velocity, current_reference, saturated.");
}

}  // namespace mobman::py_bind
