// The direct form of the seed's MRAC (control/adaptive/direct_mrac.hpp) from Python:
// mobman._core.simulate_planar_direct_mrac and planar_direct_step_response,
// configured with the dicts of data/mrac.toml ([controller], [direct],
// [mass_estimator], [inertia_estimator]; docs/mrac.md, "Direct form").
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "binders.hpp"
#include "mobman/experiments/planar_direct_mrac.hpp"
#include "planar_mrac_args.hpp"
#include "scenario_args.hpp"

namespace mobman::py_bind {
namespace {

ParameterVector gains(const py::dict& d, const char* key, int n, const std::string& w) {
  const py::handle v = require(d, key, w);
  if (n == 1) {
    if (py::isinstance<py::float_>(v) || py::isinstance<py::int_>(v)) return ParameterVector::Constant(1, number(d, key, w));
    throw py::value_error(w + "." + key + ": the structured parametrisation has one gain (a number)");
  }
  const Eigen::Vector4d g = vecN<4>(v, w + "." + key);
  return ParameterVector(g);
}

// The priors (initial, lower, upper) of an estimator dict of the indirect form.
void priors(DirectMracOptions& o, const py::dict& est, const std::string& w) {
  o.mass_initial = number(est, "initial", w);
  o.mass_lower = number(est, "lower", w);
  o.mass_upper = number(est, "upper", w);
}

PlanarDirectMracOptions options_from_dicts(const py::dict& c, const py::dict& direct, const py::dict& mass,
                                           const py::dict& inertia) {
  const std::string w = "controller", wd = "direct";
  // filter_pole and mass_estimation belong to the indirect form: accepted, not used.
  refuse_unknown(c, {"wn", "zeta", "settling_time", "overshoot_pct", "lambda", "filter_pole", "mass_estimation",
                     "prefilter"}, w);
  refuse_unknown(direct, {"parametrization", "spr_pole", "box_margin", "mass_gamma", "inertia_gamma", "sigma",
                          "dead_zone"}, wd);
  DirectMracOptions axis;
  const bool specs = c.contains("settling_time") || c.contains("overshoot_pct");
  if (specs && (c.contains("wn") || c.contains("zeta")))
    throw py::value_error("controller: give either wn and zeta or settling_time and overshoot_pct, not both");
  axis.model = specs ? ReferenceModel::from_specs(number(c, "settling_time", w), number(c, "overshoot_pct", w))
                     : ReferenceModel(number(c, "wn", w), number(c, "zeta", w));
  axis.lambda = number(c, "lambda", w);
  const py::handle p = require(direct, "parametrization", wd);
  const std::string kind = py::isinstance<py::str>(p) ? p.cast<std::string>() : std::string("?");
  if (kind == "full") axis.parametrization = DirectParametrization::kFull;
  else if (kind == "structured") axis.parametrization = DirectParametrization::kStructured;
  else throw py::value_error("direct.parametrization: expected 'full' or 'structured', got " +
                             py::repr(p).cast<std::string>());
  axis.spr_pole = number(direct, "spr_pole", wd);
  axis.box_margin = number(direct, "box_margin", wd);
  axis.sigma = number(direct, "sigma", wd);
  axis.dead_zone = number(direct, "dead_zone", wd);
  const int n = axis.parametrization == DirectParametrization::kFull ? 4 : 1;
  PlanarDirectMracOptions o;
  o.mass = o.inertia = axis;
  o.mass.gamma = gains(direct, "mass_gamma", n, wd);
  o.inertia.gamma = gains(direct, "inertia_gamma", n, wd);
  priors(o.mass, mass, "mass_estimator");
  priors(o.inertia, inertia, "inertia_estimator");
  o.prefilter = boolean(c, "prefilter", w);
  return o;
}

}  // namespace

void bind_direct_mrac(py::module_& m) {
  m.def(
      "simulate_planar_direct_mrac",
      [](const py::dict& plant, const py::dict& controller, const py::dict& direct, const py::dict& mass,
         const py::dict& inertia, const py::dict& reference, double duration, double dt, int substeps,
         py::handle initial_pose, py::handle initial_velocity) {
        const DecoupledPlanarPlant p = plant_from_dict(plant);
        const PlanarDirectMracOptions o = options_from_dicts(controller, direct, mass, inertia);
        const BaseTrajectory ref = reference_from_dict(reference, 0.0);
        const sim::PlanarMracSettings s =
            planar_mrac_settings(duration, dt, substeps, initial_pose, initial_velocity);
        const sim::Log log = [&] {
          py::gil_scoped_release release;
          return sim::run_planar_direct_mrac(p, o, ref, s);
        }();
        return log_to_dict(log, log.rows());
      },
      py::arg("plant"), py::arg("controller"), py::arg("direct"), py::arg("mass_estimator"),
      py::arg("inertia_estimator"), py::arg("reference"), py::arg("duration"), py::arg("dt") = 1e-3,
      py::arg("substeps") = 1, py::arg("initial_pose") = Eigen::Vector3d::Zero(),
      py::arg("initial_velocity") = Eigen::Vector3d::Zero(),
      "The direct form of the seed's MRAC on its decoupled model (4.11)-(4.13): dict of logged arrays (t, pose, "
      "velocity, reference_pose, reference_input, input, estimates (implied m_x, m_y, I), mass_estimates, truth, "
      "parameters (theta1, theta2, theta3, c0 of x, y, theta), model_output).");
  m.def(
      "planar_direct_step_response",
      [](const py::dict& plant, const py::dict& controller, const py::dict& direct, const py::dict& mass,
         const py::dict& inertia, py::handle theta_x, double step, double duration, double dt) {
        const DecoupledPlanarPlant p = plant_from_dict(plant);
        const PlanarDirectMracOptions o = options_from_dicts(controller, direct, mass, inertia);
        const Eigen::Vector4d th = vecN<4>(theta_x, "theta_x");
        const sim::Log log = sim::planar_direct_step_response(p, o, th, step, loop_settings(duration, dt));
        return log_to_dict(log, log.rows());
      },
      py::arg("plant"), py::arg("controller"), py::arg("direct"), py::arg("mass_estimator"),
      py::arg("inertia_estimator"), py::arg("theta_x"), py::arg("step") = 1.0, py::arg("duration") = 5.0,
      py::arg("dt") = 1e-3,
      "Step of `step` m in x_d with the x law's parameters frozen at theta_x (Fig 5.5 for the direct form): "
      "dict t, pose, input.");
}

}  // namespace mobman::py_bind
