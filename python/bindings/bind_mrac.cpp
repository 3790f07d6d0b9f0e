// The seed's MRAC experiment (chapter 5) from Python: mobman._core.simulate_planar_mrac
// and planar_step_response, configured with dicts laid out as data/mrac.toml.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "binders.hpp"
#include "mobman/experiments/planar_mrac.hpp"
#include "planar_mrac_args.hpp"
#include "scenario_args.hpp"

namespace mobman::py_bind {

DecoupledPlanarPlant plant_from_dict(const py::dict& d) {
  const std::string w = "plant";
  refuse_unknown(d, {"mass", "yaw_inertia", "payload_time", "payload_mass", "payload_yaw_inertia"}, w);
  const PlanarInertia before{number(d, "mass", w), number(d, "yaw_inertia", w)};
  if (!d.contains("payload_time")) return DecoupledPlanarPlant(before, before);
  return DecoupledPlanarPlant(before, {number(d, "payload_mass", w), number(d, "payload_yaw_inertia", w)},
                              number(d, "payload_time", w));
}

sim::PlanarMracSettings planar_mrac_settings(double duration, double dt, int substeps, py::handle initial_pose,
                                             py::handle initial_velocity) {
  sim::PlanarMracSettings s;
  s.loop = loop_settings(duration, dt, substeps);
  s.initial_pose = vecN<3>(initial_pose, "initial_pose");
  s.initial_velocity = vecN<3>(initial_velocity, "initial_velocity");
  return s;
}

namespace {

GradientEstimatorOptions estimator_from_dict(const py::dict& d, const std::string& w) {
  refuse_unknown(d, {"gamma", "initial", "lower", "upper", "alpha", "sigma", "dead_zone"}, w);
  GradientEstimatorOptions o;
  o.gamma = ParameterVector::Constant(1, number(d, "gamma", w));
  o.initial = ParameterVector::Constant(1, number(d, "initial", w));
  o.lower = ParameterVector::Constant(1, number(d, "lower", w));
  o.upper = ParameterVector::Constant(1, number(d, "upper", w));
  o.alpha = number(d, "alpha", w);
  o.sigma = number(d, "sigma", w);
  o.dead_zone = number(d, "dead_zone", w);
  return o;
}

PlanarMracOptions options_from_dicts(const py::dict& c, const py::dict& mass, const py::dict& inertia) {
  const std::string w = "controller";
  refuse_unknown(c, {"wn", "zeta", "settling_time", "overshoot_pct", "lambda", "filter_pole", "mass_estimation",
                     "prefilter"}, w);
  PlanarMracOptions o;
  const bool specs = c.contains("settling_time") || c.contains("overshoot_pct");
  if (specs && (c.contains("wn") || c.contains("zeta")))
    throw py::value_error("controller: give either wn and zeta or settling_time and overshoot_pct, not both");
  o.model = specs ? ReferenceModel::from_specs(number(c, "settling_time", w), number(c, "overshoot_pct", w))
                  : ReferenceModel(number(c, "wn", w), number(c, "zeta", w));
  o.lambda = number(c, "lambda", w);
  o.filter_pole = number(c, "filter_pole", w);
  const py::handle me = require(c, "mass_estimation", w);
  const std::string mode = py::isinstance<py::str>(me) ? me.cast<std::string>() : std::string("?");
  if (mode == "average") o.mass_estimation = MassEstimation::kAverage;
  else if (mode == "separate") o.mass_estimation = MassEstimation::kSeparate;
  else if (mode == "joint") o.mass_estimation = MassEstimation::kJoint;
  else throw py::value_error("controller.mass_estimation: expected 'average', 'separate' or 'joint', got " +
                             py::repr(me).cast<std::string>());
  o.prefilter = boolean(c, "prefilter", w);
  o.mass = estimator_from_dict(mass, "mass_estimator");
  o.inertia = estimator_from_dict(inertia, "inertia_estimator");
  return o;
}


}  // namespace

void bind_mrac(py::module_& m) {
  m.def(
      "simulate_planar_mrac",
      [](const py::dict& plant, const py::dict& controller, const py::dict& mass, const py::dict& inertia,
         const py::dict& reference, double duration, double dt, int substeps, py::handle initial_pose,
         py::handle initial_velocity) {
        const DecoupledPlanarPlant p = plant_from_dict(plant);
        const PlanarMracOptions o = options_from_dicts(controller, mass, inertia);
        const BaseTrajectory ref = reference_from_dict(reference, 0.0);
        const sim::PlanarMracSettings s =
            planar_mrac_settings(duration, dt, substeps, initial_pose, initial_velocity);
        const sim::Log log = [&] {
          py::gil_scoped_release release;
          return sim::run_planar_mrac(p, o, ref, s);
        }();
        return log_to_dict(log, log.rows());
      },
      py::arg("plant"), py::arg("controller"), py::arg("mass_estimator"), py::arg("inertia_estimator"),
      py::arg("reference"), py::arg("duration"), py::arg("dt") = 1e-3, py::arg("substeps") = 1,
      py::arg("initial_pose") = Eigen::Vector3d::Zero(), py::arg("initial_velocity") = Eigen::Vector3d::Zero(),
      "The seed's MRAC (4.2)-(4.32) on its decoupled model (4.11)-(4.13): dict of logged arrays "
      "(t, pose, velocity, reference_pose, reference_input, input, estimates, mass_estimates, truth).");
  m.def(
      "planar_step_response",
      [](const py::dict& plant, const py::dict& controller, double m_hat, double I_hat, double step,
         double duration, double dt) {
        py::dict mass, inertia;
        for (auto [d, v] : {std::pair<py::dict*, double>{&mass, m_hat}, {&inertia, I_hat}}) {
          (*d)["gamma"] = 1.0;
          (*d)["initial"] = v;
          (*d)["lower"] = -std::numeric_limits<double>::infinity();
          (*d)["upper"] = std::numeric_limits<double>::infinity();
          (*d)["alpha"] = 1.0;
          (*d)["sigma"] = 0.0;
          (*d)["dead_zone"] = 0.0;
        }
        if (!(m_hat > 0.0) || !(I_hat > 0.0)) throw py::value_error("m_hat, I_hat: must be > 0");
        const DecoupledPlanarPlant p = plant_from_dict(plant);
        const PlanarMracOptions o = options_from_dicts(controller, mass, inertia);
        const sim::Log log = sim::planar_step_response(p, o, step, loop_settings(duration, dt));
        return log_to_dict(log, log.rows());
      },
      py::arg("plant"), py::arg("controller"), py::arg("m_hat"), py::arg("I_hat"), py::arg("step") = 1.0,
      py::arg("duration") = 5.0, py::arg("dt") = 1e-3,
      "Step of `step` m in x_d with the estimates frozen at m_hat, I_hat (Fig 5.5): dict t, pose, input.");
}

}  // namespace mobman::py_bind
