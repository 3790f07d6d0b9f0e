#include "expose.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "mobman/references/base_steps.hpp"
#include "options.hpp"

namespace mobman::py_bind {
namespace {

py::handle require(const py::dict& d, const char* key, const std::string& where) {
  if (!d.contains(key)) throw py::value_error(where + "." + key + ": missing");
  return d[key];
}

// The table without `keys` (the ones read apart from the declared fields).
py::dict without(const py::dict& d, std::initializer_list<const char*> keys) {
  py::dict rest;
  for (const auto& [k, v] : d) {
    const std::string key = py::str(k);
    if (std::none_of(keys.begin(), keys.end(), [&](const char* x) { return key == x; })) rest[k] = v;
  }
  return rest;
}

}  // namespace

// A base trajectory from a table: its type, then the declared options of that
// kind (references/base_trajectory.hpp), every error naming where.<key>.
BaseTrajectory reference_from_dict(const py::dict& d, double x_icr, const std::string& where) {
  const std::string& w = where;
  const py::handle kind_h = require(d, "type", w);
  if (!py::isinstance<py::str>(kind_h)) throw py::value_error(w + ".type: expected a string");
  const std::string kind = kind_h.cast<std::string>();
  const py::dict rest = without(d, {"type"});
  BaseTrajectory r = [&] {
    if (kind == "line") return BaseTrajectory::line(detail::from_dict<BaseLineOptions>(rest, w), w);
    if (kind == "circle") return BaseTrajectory::circle(detail::from_dict<BaseCircleOptions>(rest, w), w);
    if (kind == "figure_eight")
      return BaseTrajectory::figure_eight(detail::from_dict<BaseFigureEightOptions>(rest, w), w);
    if (kind == "sine") return BaseTrajectory::sine(detail::from_dict<BaseSineOptions>(rest, w), w);
    if (kind == "waypoints") {
      const BaseWaypointOptions ends = detail::from_dict<BaseWaypointOptions>(without(rest, {"t", "points"}), w);
      const Batch t = as_batch(require(d, "t", w), (w + ".t").c_str(), {});
      const Batch p = as_batch(require(d, "points", w), (w + ".points").c_str(), {2});
      if (t.batch_shape.size() != 1) throw py::value_error(w + ".t: expected a list of times");
      if (p.batch_shape.size() != 1) throw py::value_error(w + ".points: expected a list of [x, y]");
      std::vector<double> tv(t.array.data(), t.array.data() + t.count);
      std::vector<Eigen::Vector2d> pv;
      for (py::ssize_t i = 0; i < p.count; ++i) pv.emplace_back(p.item(i, 2)[0], p.item(i, 2)[1]);
      return BaseTrajectory::waypoints(tv, pv, ends, w);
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

// The dict of named outputs of a batch of times: f(t_k, pointers) writes item k of each.
template <size_t N, class F>
py::dict sample_times(py::handle t_h, const std::array<std::pair<const char*, py::ssize_t>, N>& outputs, F&& f) {
  const Batch t = as_batch(t_h, "t", {});
  std::array<Array, N> arrays;
  std::array<double*, N> data;
  for (size_t i = 0; i < N; ++i) {
    arrays[i] = new_output(t.batch_shape, {outputs[i].second});
    data[i] = arrays[i].mutable_data();
  }
  {
    const ReleaseGilFor unlocked(t.count);
    for (py::ssize_t k = 0; k < t.count; ++k) f(t.array.data()[k], k, data);
  }
  py::dict out;
  for (size_t i = 0; i < N; ++i) {
    check_finite_output(arrays[i], "t", kSignalDomain);
    out[outputs[i].first] = arrays[i];
  }
  return out;
}

template <class V>
void put(const V& v, double* o, py::ssize_t k) {
  std::copy(v.data(), v.data() + v.size(), o + k * v.size());
}

py::dict samples_at(const BaseTrajectory& ref, py::handle t_h) {
  return sample_times<5>(t_h, {{{"q", 3}, {"q_dot", 3}, {"q_ddot", 3}, {"eta", 2}, {"eta_dot", 2}}},
                         [&](double t, py::ssize_t k, const auto& o) {
                           const BaseReferenceSample s = ref.sample(t);
                           put(s.q, o[0], k), put(s.q_dot, o[1], k), put(s.q_ddot, o[2], k);
                           put(s.eta, o[3], k), put(s.eta_dot, o[4], k);
                         });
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
      .def_static(
          "from_dict",
          [](const py::dict& table, const RealArg& x_icr, const std::string& where) {
            return reference_from_dict(table, real(x_icr, "x_icr"), where);
          },
          py::arg("table"), py::arg("x_icr") = 0.0,
                  py::arg("where") = "reference",
                  "From a table: type = 'line' (start, heading, speed), 'circle' (centre, radius, speed, phase, ccw), "
                  "'figure_eight' (centre, amplitude, period), 'sine' (start, speed, amplitude, wavenumber) or "
                  "'waypoints' (t, points, start_velocity, end_velocity, min_speed); x_icr: the base's guide point.")
      .def_property_readonly("end_time", &BaseTrajectory::end_time, "End of the definition [s] (inf: unbounded).")
      .def("sample", &samples_at, py::arg("t"),
           "Samples at times t (any shape): dict q, q_dot, q_ddot (CoM pose, world), eta, eta_dot.");
  py::class_<PoseStep>(m, "PoseStep", "q_d = (size, 0, 0) at rest: a step of X_d [m] (references/base_steps.hpp).")
      .def(py::init([](const RealArg& size) { return PoseStep{real(size, "size")}; }),
           py::arg("size"))
      .def_readonly("size", &PoseStep::size);
  py::class_<NoBaseMotion>(m, "NoBaseMotion", "Every sample zero: a velocity loop commanded directly.")
      .def(py::init<>());
  py::class_<JointReference>(m, "JointReference",
                             "The arm's joint reference of a flange path on the loop's time grid, at a constant arm "
                             "angle and IK branch (references/joint_reference.hpp). Check `report` before running: "
                             "an incomplete reference (out of reach) cannot be run.")
      .def(py::init([](const ArmModel& arm, const ArmPathOptions& path, const RealArg& t0, const RealArg& dt, sim::StepCount steps) {
             const CartesianPath p = path.path.path();
             p.validate("trajectory");
             const auto grid = path.on_grid(real(t0, "t0"), real(dt, "dt"), steps);
             py::gil_scoped_release release;
             return JointReference(arm, p, grid);
           }),
           py::arg("arm"), py::arg("trajectory"), py::arg("t0"), py::arg("dt"), py::arg("steps"))
      .def_property_readonly("report", [](const JointReference& r) { return report_to_dict(r.report()); },
                             "Feasibility: reach, joint limits, torques, singularity (first violation per kind).")
      .def_property_readonly("steps", &JointReference::steps, "Samples on the grid (fewer when incomplete).")
      .def(
          "sample",
          [](const JointReference& ref, py::handle t_h) {
            return sample_times<4>(t_h, {{{"q", 7}, {"qd", 7}, {"qdd", 7}, {"position", 3}}},
                                   [&](double t, py::ssize_t k, const auto& o) {
                                     const ArmReferenceSample s = ref.sample(t);
                                     put(s.q, o[0], k), put(s.qd, o[1], k), put(s.qdd, o[2], k);
                                     put(s.position, o[3], k);
                                   });
          },
          py::arg("t"),
          "The grid samples nearest to t (any shape): dict q, qd, qdd [rad, rad/s, rad/s^2], position (the "
          "flange's, base frame) [m].");
}

}  // namespace mobman::py_bind
