// The arm's computed-torque tracking experiment (seed §3.2.7-3.2.8) from
// Python: mobman._core.arm_trajectory_feasibility and simulate_arm_tracking,
// configured with dicts laid out as data/arm_tracking.toml.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <optional>

#include "binders.hpp"
#include "mobman/model/model_scaling.hpp"
#include "mobman/experiments/arm_tracking.hpp"
#include "scenario_args.hpp"

namespace mobman::py_bind {
namespace {

Vector7d vec7(const py::dict& d, const char* key, const std::string& w) {
  return vecN<7>(require(d, key, w), w + "." + key);
}
Eigen::Vector3d vec3(const py::dict& d, const char* key, const std::string& w) {
  return vecN<3>(require(d, key, w), w + "." + key);
}

sim::CartesianPath path_from_dict(const py::dict& d, sim::JointReferenceOptions& o) {
  const std::string w = "trajectory";
  refuse_unknown(d, {"centre", "velocity", "amplitude", "phase", "angular_frequency", "orientation_rpy",
                     "initial_guess", "ik_weights"}, w);
  sim::CartesianPath p;
  p.centre = vec3(d, "centre", w);
  p.velocity = vec3(d, "velocity", w);
  p.amplitude = vec3(d, "amplitude", w);
  p.phase = vec3(d, "phase", w);
  p.angular_frequency = number(d, "angular_frequency", w);
  const Eigen::Vector3d rpy = vec3(d, "orientation_rpy", w);
  p.orientation = sim::rotation_from_rpy(rpy);
  p.validate("trajectory");
  o.initial_guess = vec7(d, "initial_guess", w);
  o.weights = vec7(d, "ik_weights", w);
  return p;
}

sim::LoopSettings loop_from(const py::dict& d) {
  const std::string w = "simulation";
  const double sub = number(d, "substeps", w);
  if (sub != std::floor(sub) || !std::isfinite(sub))
    throw py::value_error("simulation.substeps: must be an integer in [1, 1000], got " + std::to_string(sub));
  sim::LoopSettings s = loop_settings(number(d, "duration", w), number(d, "dt", w),
                                      static_cast<int>(std::clamp(sub, -1.0, 1001.0)));
  const py::handle in = require(d, "integrator", w);
  const std::string name = py::isinstance<py::str>(in) ? in.cast<std::string>() : "?";
  if (name == "rk4") s.integrator = sim::Integrator::kRk4;
  else if (name == "semi_implicit_euler") s.integrator = sim::Integrator::kSemiImplicitEuler;
  else throw py::value_error("simulation.integrator: expected 'rk4' or 'semi_implicit_euler', got " +
                             py::repr(in).cast<std::string>());
  return s;
}

py::dict report_to_dict(const sim::FeasibilityReport& r) {
  py::list violations;
  for (const sim::LimitViolation& v : r.violations)
    violations.append(py::dict(py::arg("kind") = v.kind, py::arg("joint") = v.joint >= 0 ? py::object(py::int_(v.joint + 1)) : py::object(py::none()),
                               py::arg("time_s") = v.time, py::arg("value") = v.value, py::arg("limit") = v.limit,
                               py::arg("message") = v.message()));
  return py::dict(py::arg("feasible") = r.feasible, py::arg("complete") = r.complete,
                  py::arg("violations") = violations, py::arg("max_out_of_reach_m") = r.max_out_of_reach,
                  py::arg("max_velocity_ratio") = Eigen::VectorXd(r.max_velocity_ratio),
                  py::arg("max_acceleration_ratio") = Eigen::VectorXd(r.max_acceleration_ratio),
                  py::arg("max_torque_ratio") = Eigen::VectorXd(r.max_torque_ratio),
                  py::arg("arm_angle_rad") = r.psi, py::arg("ik_branch") = r.branch,
                  py::arg("summary") = r.summary());
}

sim::JointReferenceOptions grid_of(const sim::LoopSettings& s) {
  sim::JointReferenceOptions o;
  o.t0 = s.t0;
  o.dt = s.dt;
  o.steps = s.steps;
  return o;
}

}  // namespace

void bind_arm_tracking(py::module_& m) {
  m.def(
      "arm_trajectory_feasibility",
      [](const ArmModel& arm, const py::dict& trajectory, double duration, double dt) {
        py::dict sim_d;
        sim_d["duration"] = duration;
        sim_d["dt"] = dt;
        sim_d["substeps"] = 1;
        sim_d["integrator"] = "rk4";
        sim::JointReferenceOptions o = grid_of(loop_from(sim_d));
        const sim::CartesianPath path = path_from_dict(trajectory, o);
        const sim::FeasibilityReport r = [&] {
          py::gil_scoped_release release;
          return sim::check_feasibility(arm, path, o);
        }();
        return report_to_dict(r);
      },
      py::arg("arm"), py::arg("trajectory"), py::arg("duration"), py::arg("dt") = 1e-3,
      "Feasibility of a flange path (dict as data/arm_tracking.toml [trajectory]) sampled every dt over duration: "
      "reach, joint position, velocity, acceleration and torque limits, first violation per kind and joint.");
  m.def(
      "simulate_arm_tracking",
      [](const ArmModel& arm, const py::dict& trajectory, const py::dict& controller, const py::dict& model,
         const py::dict& plant, const py::dict& noise, const py::dict& simulation) {
        refuse_unknown(controller, {"kind", "natural_frequency", "damping", "friction_compensation", "hold_compensation"},
                       "controller");
        refuse_unknown(model, {"mass_scale", "inertia_scale", "friction_scale"}, "model");
        refuse_unknown(plant, {"friction_smoothing_velocity", "friction_scale", "disturbance_bias", "disturbance_amplitude",
                               "disturbance_frequency"}, "plant");
        refuse_unknown(noise, {"position_std", "velocity_std", "seed"}, "noise");
        refuse_unknown(simulation, {"duration", "dt", "substeps", "integrator", "initial_error"}, "simulation");
        sim::ArmTrackingSettings s;
        s.loop = loop_from(simulation);
        s.initial_error = vec7(simulation, "initial_error", "simulation");
        const py::handle kind = require(controller, "kind", "controller");
        const std::string k = py::isinstance<py::str>(kind) ? kind.cast<std::string>() : "?";
        if (k == "computed_torque") s.controller = sim::ArmControllerKind::kComputedTorque;
        else if (k == "pd_gravity") s.controller = sim::ArmControllerKind::kPdGravity;
        else throw py::value_error("controller.kind: expected 'computed_torque' or 'pd_gravity', got " +
                                   py::repr(kind).cast<std::string>());
        s.gains = JointGains::from_frequency(vec7(controller, "natural_frequency", "controller"),
                                             vec7(controller, "damping", "controller"));
        s.friction_compensation = boolean(controller, "friction_compensation", "controller");
        s.hold_compensation = boolean(controller, "hold_compensation", "controller");
        s.disturbance.bias = vec7(plant, "disturbance_bias", "plant");
        s.disturbance.amplitude = vec7(plant, "disturbance_amplitude", "plant");
        s.disturbance.frequency = number(plant, "disturbance_frequency", "plant");
        s.noise.position_std = vec7(noise, "position_std", "noise");
        s.noise.velocity_std = vec7(noise, "velocity_std", "noise");
        const double seed = number(noise, "seed", "noise");
        if (!(seed >= 0 && seed == std::floor(seed) && seed < 4294967296.0))
          throw py::value_error("noise.seed: must be an integer in [0, 2^32), got " + std::to_string(seed));
        s.noise.seed = static_cast<unsigned>(seed);
        const ArmModel truth =
            scaled_model(with_friction_smoothing(arm, number(plant, "friction_smoothing_velocity", "plant")),
                         {1.0, 1.0, number(plant, "friction_scale", "plant")}, "plant");
        const ArmModel belief = scaled_model(truth, {number(model, "mass_scale", "model"),
                                                     number(model, "inertia_scale", "model"),
                                                     number(model, "friction_scale", "model")});
        sim::JointReferenceOptions o = grid_of(s.loop);
        const sim::CartesianPath path = path_from_dict(trajectory, o);
        py::dict out;
        sim::FeasibilityReport report;
        py::gil_scoped_release release;
        const sim::JointReference ref(truth, path, o, report);
        std::optional<sim::ArmTrackingResult> res;
        if (report.complete) res = sim::run_arm_tracking(truth, belief, ref, s);
        py::gil_scoped_acquire acquire;
        out["report"] = report_to_dict(report);
        out["log"] = res ? py::object(log_to_dict(res->log, res->loop.steps_done)) : py::object(py::none());
        out["status"] = !res ? "not_simulated" : res->loop.status == sim::LoopStatus::kOk ? "ok" : "non_finite";
        return out;
      },
      py::arg("arm"), py::arg("trajectory"), py::arg("controller"), py::arg("model"), py::arg("plant"),
      py::arg("noise"), py::arg("simulation"),
      "Computed-torque (3.60)-(3.61) corrected, or PD + gravity, tracking of a flange path on the arm: dict with "
      "report (feasibility), log (t, q, qd, q_d, qd_d, qdd_d, tau, tau_demand, ee_position, ee_desired; None when "
      "the path cannot be turned into a joint reference) and status. The dicts are the tables of "
      "data/arm_tracking.toml.");
}

}  // namespace mobman::py_bind
