#include "expose.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>

#include "mobman/references/base_steps.hpp"
#include "options.hpp"

namespace mobman::py_bind {
namespace {

void refuse_unknown(const py::dict& d, std::initializer_list<const char*> known, const std::string& where) {
  for (const auto& [k, _] : d) {
    const std::string key = py::str(k);
    bool ok = false;
    std::string allowed;
    for (const char* kn : known) ok = ok || key == kn, allowed += (allowed.empty() ? "" : ", ") + std::string(kn);
    if (!ok) throw py::value_error(where + "." + key + ": unknown key; allowed: " + allowed);
  }
}

py::handle require(const py::dict& d, const char* key, const std::string& where) {
  if (!d.contains(key)) throw py::value_error(where + "." + key + ": missing");
  return d[key];
}

double number(const py::dict& d, const char* key, const std::string& where) {
  const py::handle v = require(d, key, where);
  if (py::isinstance<py::bool_>(v) || !(py::isinstance<py::float_>(v) || py::isinstance<py::int_>(v)))
    throw py::value_error(where + "." + key + ": expected a number, got " + py::repr(v).cast<std::string>());
  return v.cast<double>();
}

bool boolean(const py::dict& d, const char* key, const std::string& where) {
  const py::handle v = require(d, key, where);
  if (!py::isinstance<py::bool_>(v)) throw py::value_error(where + "." + key + ": expected true or false");
  return v.cast<bool>();
}

Eigen::Vector2d vec2(py::handle v, const std::string& name) {
  const Batch b = as_batch(v, name.c_str(), {2});
  if (!b.batch_shape.empty()) throw py::value_error(name + ": expected 2 numbers");
  return {b.array.data()[0], b.array.data()[1]};
}

}  // namespace

BaseTrajectory reference_from_dict(const py::dict& d, double x_icr, const std::string& where) {
  const std::string& w = where;
  const py::handle kind_h = require(d, "type", w);
  if (!py::isinstance<py::str>(kind_h)) throw py::value_error(w + ".type: expected a string");
  const std::string kind = kind_h.cast<std::string>();
  BaseTrajectory r = [&] {
    if (kind == "line") {
      refuse_unknown(d, {"type", "start", "heading", "speed"}, w);
      return BaseTrajectory::line(vec2(require(d, "start", w), w + ".start"), number(d, "heading", w),
                                  number(d, "speed", w));
    }
    if (kind == "circle") {
      refuse_unknown(d, {"type", "centre", "radius", "speed", "phase", "ccw"}, w);
      return BaseTrajectory::circle(vec2(require(d, "centre", w), w + ".centre"), number(d, "radius", w),
                                    number(d, "speed", w), number(d, "phase", w), boolean(d, "ccw", w));
    }
    if (kind == "figure_eight") {
      refuse_unknown(d, {"type", "centre", "amplitude", "period"}, w);
      return BaseTrajectory::figure_eight(vec2(require(d, "centre", w), w + ".centre"),
                                          number(d, "amplitude", w), number(d, "period", w));
    }
    if (kind == "sine") {
      refuse_unknown(d, {"type", "start", "speed", "amplitude", "wavenumber"}, w);
      return BaseTrajectory::sine(vec2(require(d, "start", w), w + ".start"), number(d, "speed", w),
                                  number(d, "amplitude", w), number(d, "wavenumber", w));
    }
    if (kind == "waypoints") {
      refuse_unknown(d, {"type", "t", "points", "start_velocity", "end_velocity", "min_speed"}, w);
      const Batch t = as_batch(require(d, "t", w), (w + ".t").c_str(), {});
      const Batch p = as_batch(require(d, "points", w), (w + ".points").c_str(), {2});
      if (t.batch_shape.size() != 1) throw py::value_error(w + ".t: expected a list of times");
      if (p.batch_shape.size() != 1) throw py::value_error(w + ".points: expected a list of [x, y]");
      std::vector<double> tv(t.array.data(), t.array.data() + t.count);
      std::vector<Eigen::Vector2d> pv;
      for (py::ssize_t i = 0; i < p.count; ++i) pv.emplace_back(p.item(i, 2)[0], p.item(i, 2)[1]);
      return BaseTrajectory::waypoints(tv, pv, vec2(require(d, "start_velocity", w), w + ".start_velocity"),
                                       vec2(require(d, "end_velocity", w), w + ".end_velocity"),
                                       number(d, "min_speed", w));
    }
    throw py::value_error(w + ".type: unknown '" + kind +
                          "'; allowed: line, circle, figure_eight, sine, waypoints");
  }();
  r.with_x_icr(x_icr);
  return r;
}

py::dict report_to_dict(const FeasibilityReport& r) {
  py::list violations;
  for (const LimitViolation& v : r.violations)
    violations.append(py::dict(py::arg("kind") = v.kind,
                               py::arg("joint") = v.joint >= 0 ? py::object(py::int_(v.joint + 1)) : py::object(py::none()),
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

namespace {

py::dict samples_at(const BaseTrajectory& ref, py::handle t_h) {
  const Batch t = as_batch(t_h, "t", {});
  Array q = new_output(t.batch_shape, {3}), qd = new_output(t.batch_shape, {3}), qdd = new_output(t.batch_shape, {3}),
        eta = new_output(t.batch_shape, {2}), etad = new_output(t.batch_shape, {2});
  for (py::ssize_t k = 0; k < t.count; ++k) {
    const BaseReferenceSample s = ref.sample(t.array.data()[k]);
    for (int i = 0; i < 3; ++i) {
      q.mutable_data()[3 * k + i] = s.q(i);
      qd.mutable_data()[3 * k + i] = s.q_dot(i);
      qdd.mutable_data()[3 * k + i] = s.q_ddot(i);
    }
    for (int i = 0; i < 2; ++i) eta.mutable_data()[2 * k + i] = s.eta(i), etad.mutable_data()[2 * k + i] = s.eta_dot(i);
  }
  py::dict out;
  out["q"] = q, out["q_dot"] = qd, out["q_ddot"] = qdd, out["eta"] = eta, out["eta_dot"] = etad;
  return out;
}

}  // namespace

void expose_references(py::module_& m) {
  bind_options<CartesianPathOptions>(m, "CartesianPathOptions",
                                     "A flange path p_i(t) = centre_i + velocity_i t + amplitude_i sin(w t + phase_i) "
                                     "at a constant orientation, base frame (references/cartesian_path.hpp).");
  bind_options<ArmPathOptions>(m, "ArmPathOptions",
                               "The [trajectory] table of an arm experiment: the flange path (its keys inline) and "
                               "the IK start of its joint reference.");

  py::class_<BaseTrajectory>(m, "BaseTrajectory",
                             "A base reference with analytic derivatives (references/base_trajectory.hpp): the guide "
                             "point's path, its heading and eta_d = [v_d, omega_d]; world frame, SI units.")
      .def_static("from_dict", &reference_from_dict, py::arg("table"), py::arg("x_icr") = 0.0,
                  py::arg("where") = "reference",
                  "From a table: type = 'line' (start, heading, speed), 'circle' (centre, radius, speed, phase, ccw), "
                  "'figure_eight' (centre, amplitude, period), 'sine' (start, speed, amplitude, wavenumber) or "
                  "'waypoints' (t, points, start_velocity, end_velocity, min_speed); x_icr: the base's guide point.")
      .def_property_readonly("end_time", &BaseTrajectory::end_time, "End of the definition [s] (inf: unbounded).")
      .def("sample", &samples_at, py::arg("t"),
           "Samples at times t (any shape): dict q, q_dot, q_ddot (CoM pose, world), eta, eta_dot.");
  py::class_<PoseStep>(m, "PoseStep", "q_d = (size, 0, 0) at rest: a step of X_d [m] (references/base_steps.hpp).")
      .def(py::init([](double size) {
             if (!std::isfinite(size)) throw py::value_error("size: must be finite");
             return PoseStep{size};
           }),
           py::arg("size"))
      .def_readonly("size", &PoseStep::size);
  py::class_<NoBaseMotion>(m, "NoBaseMotion", "Every sample zero: a velocity loop commanded directly.")
      .def(py::init<>());
  py::class_<JointReference>(m, "JointReference",
                             "The arm's joint reference of a flange path on the loop's time grid, at a constant arm "
                             "angle and IK branch (references/joint_reference.hpp). Check `report` before running: "
                             "an incomplete reference (out of reach) cannot be run.")
      .def(py::init([](const ArmModel& arm, const ArmPathOptions& path, double t0, double dt, sim::StepCount steps) {
             const CartesianPath p = path.path.path();
             p.validate("trajectory");
             py::gil_scoped_release release;
             return JointReference(arm, p, path.on_grid(t0, dt, steps));
           }),
           py::arg("arm"), py::arg("trajectory"), py::arg("t0"), py::arg("dt"), py::arg("steps"))
      .def_property_readonly("report", [](const JointReference& r) { return report_to_dict(r.report()); },
                             "Feasibility: reach, joint limits, torques, singularity (first violation per kind).")
      .def_property_readonly("steps", &JointReference::steps, "Samples on the grid (fewer when incomplete).")
      .def(
          "sample",
          [](const JointReference& ref, py::handle t_h) {
            const Batch t = as_batch(t_h, "t", {});
            Array q = new_output(t.batch_shape, {7}), qd = new_output(t.batch_shape, {7}),
                  qdd = new_output(t.batch_shape, {7}), p = new_output(t.batch_shape, {3});
            for (py::ssize_t k = 0; k < t.count; ++k) {
              const ArmReferenceSample s = ref.sample(t.array.data()[k]);
              std::copy(s.q.data(), s.q.data() + 7, q.mutable_data() + 7 * k);
              std::copy(s.qd.data(), s.qd.data() + 7, qd.mutable_data() + 7 * k);
              std::copy(s.qdd.data(), s.qdd.data() + 7, qdd.mutable_data() + 7 * k);
              std::copy(s.position.data(), s.position.data() + 3, p.mutable_data() + 3 * k);
            }
            py::dict out;
            out["q"] = q, out["qd"] = qd, out["qdd"] = qdd, out["position"] = p;
            return out;
          },
          py::arg("t"),
          "The grid samples nearest to t (any shape): dict q, qd, qdd [rad, rad/s, rad/s^2], position (the "
          "flange's, base frame) [m].");
}

}  // namespace mobman::py_bind
