// The mobile manipulator's whole-body control, seen from Python: the
// redundancy resolvers (mobman._core.control.WholeBodyResolver and its
// options), the null space of J_n, the kinematic plant, the end-effector
// tasks, and the whole-body experiment.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "expose.hpp"
#include "mobman/experiments/mobile_manipulation.hpp"
#include "mobman/experiments/whole_body.hpp"
#include "mobman/kinematics/null_space.hpp"
#include "mobman/kinematics/whole_body_jacobian.hpp"
#include "options.hpp"

namespace mobman::py_bind {
namespace {

ResolverKind resolver_kind(const std::string& name) {
  for (const auto& [kind, text] : options::EnumNames<ResolverKind>::values)
    if (name == text) return kind;
  throw py::value_error("kind: must be one of " + options::enum_choices<ResolverKind>() + ", got '" + name + "'");
}

py::dict report_dict(const ResolverReport& r) {
  py::dict d;
  d["min_singular_value"] = r.min_singular_value;
  d["damping"] = r.damping;
  d["rate_scale"] = r.rate_scale;
  d["objective"] = r.objective;
  d["singular"] = r.singular;
  d["solved"] = r.solved;
  d["iterations"] = r.iterations;
  d["pose_error"] = Vector6d(r.pose_error);
  return d;
}

// One configuration (3 + dof) as an Eigen vector, its name in errors.
Eigen::VectorXd configuration_arg(const MobileManipulator& mm, py::handle q, const char* name) {
  const Batch b = as_batch(q, name, {mm.configuration_size()});
  if (!b.batch_shape.empty())
    throw py::value_error(std::string(name) + ": expected one configuration of shape (" +
                          std::to_string(mm.configuration_size()) + ",), got " + shape_str(b.array));
  return Eigen::Map<const Eigen::VectorXd>(b.array.data(), mm.configuration_size());
}

// A desired pose: a (4, 4) transform or the seed's task vector (6,) of (3.131).
Pose desired_arg(py::handle h) {
  const Array a = as_float_array(h, "xi_d");
  if (a.ndim() == 1 && a.shape(0) == 6) {
    const Vector6d xi = vecN<6>(h, "xi_d");
    Pose P;
    P.p = xi.head<3>();
    P.R = rotation_from_roll_pitch_yaw(xi.tail<3>());
    return P;
  }
  return pose_arg(h, "xi_d");
}

void expose_resolver(py::module_& control) {
  bind_options<SecondaryObjectiveOptions>(control, "SecondaryObjectiveOptions",
                                          "The secondary objective H (control/whole_body/secondary_objective.hpp).");
  bind_options<WeightedPinvOptions>(control, "WeightedPinvOptions", "The weighted pseudo-inverse's base weight.");
  bind_options<PriorityOptions>(control, "PriorityOptions", "The second level of the task-priority resolver.");
  bind_options<ReducedGradientOptions>(control, "ReducedGradientOptions", "The reduced gradient's partition.");
  bind_options<QpOptions>(control, "QpOptions", "The whole-body QP (control/whole_body/qp_resolution.hpp).");
  bind_options<WholeBodyResolverOptions>(control, "WholeBodyResolverOptions",
                                         "Gains and objective of the whole-body resolvers "
                                         "(control/whole_body/whole_body_resolver.hpp).");
  py::class_<WholeBodyResolver>(control, "WholeBodyResolver",
                                "Redundancy resolution of the mobile manipulator (seed 3.139-3.140): (q, xi_d, "
                                "xi_d') -> eta_d (control/whole_body/whole_body_resolver.hpp).")
      .def(py::init([](const MobileManipulator& mm, const std::string& kind, const WholeBodyResolverOptions& o) {
             return WholeBodyResolver(mm, resolver_kind(kind), o);
           }),
           py::arg("model"), py::arg("kind"), py::arg("options"),
           "kind: 'pinv', 'wpinv', 'dls', 'priority', 'rg', 'pg' or 'qp'.")
      .def(
          "step",
          [](WholeBodyResolver& r, py::handle q, py::handle xi_d, py::handle xi_d_dot) {
            const Eigen::VectorXd qv = configuration_arg(r.model(), q, "q");
            const Pose desired = desired_arg(xi_d);
            const Vector6d twist = vecN<6>(xi_d_dot, "xi_d_dot");
            // Inputs whose task command leaves double range are refused here (the kernel
            // would answer them with eta = 0 and solved = false).
            const Vector6d nu = r.task_command(qv, desired, twist);
            check_finite_output(nu.data(), 6, "q, xi_d, xi_d_dot", kKinematicsDomain);
            WholeBodyInputs eta;
            r.step(qv, desired, twist, eta);
            return Eigen::VectorXd(eta);
          },
          py::arg("q"), py::arg("xi_d"), py::arg("xi_d_dot"),
          "eta_d (2 + dof) = [v, omega, qd_a] at q (3 + dof) for the desired end-effector pose xi_d -- a (4, 4) "
          "world transform or the task vector (6,) [x, y, z, roll, pitch, yaw] of (3.131) -- and its twist "
          "xi_d_dot (6,) = [v; w] in the world (the rows of J_n, not Euler-angle rates). Stateful: the qp "
          "warm-starts from the previous step, rg keeps its partition.")
      .def(
          "task_command",
          [](const WholeBodyResolver& r, py::handle q, py::handle xi_d, py::handle xi_d_dot) {
            const Vector6d nu = r.task_command(configuration_arg(r.model(), q, "q"), desired_arg(xi_d),
                                               vecN<6>(xi_d_dot, "xi_d_dot"));
            check_finite_output(nu.data(), 6, "q, xi_d, xi_d_dot", kKinematicsDomain);
            return nu;
          },
          py::arg("q"), py::arg("xi_d"), py::arg("xi_d_dot"),
          "nu = xi_d' + K e (6,): the twist the resolvers realise, e = [p_d - p; rotation vector of R_d R^T].")
      .def_property_readonly("report", [](const WholeBodyResolver& r) { return report_dict(r.report()); },
                             "What the last step found: min_singular_value, damping, rate_scale, objective, "
                             "singular, solved, iterations.")
      .def_property_readonly("kind", [](const WholeBodyResolver& r) { return std::string(options::enum_name(r.kind())); })
      .def_property_readonly("options", &WholeBodyResolver::options);
}

void expose_null_space(py::module_& m) {
  py::class_<MobileManipulator> mm = py::reinterpret_borrow<py::class_<MobileManipulator>>(m.attr("MobileManipulator"));
  mm.def(
      "null_space",
      [](const MobileManipulator& model, py::handle q) {
        const int n = model.input_size(), k = n - 6;
        const Batch b = as_batch(q, "q", {model.configuration_size()});
        std::vector<py::ssize_t> trailing{n, k};
        Array out = new_output(b.batch_shape, trailing);
        for (py::ssize_t i = 0; i < b.count; ++i) {
          const Eigen::Map<const Eigen::VectorXd> qi(b.item(i, model.configuration_size()), model.configuration_size());
          WholeBodyJacobian Jn;
          whole_body_jacobian(model, qi, Jn);
          WholeBodyMatrix N;
          null_space_basis(Jn, N);
          Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
              out.mutable_data() + i * n * k, n, k) = N.rightCols(k);
        }
        check_finite_output(out, "q", kKinematicsDomain);
        return out;
      },
      py::arg("q"),
      "An orthonormal basis of J_n's null space (..., 2 + dof, dof - 4): the input rates that leave the "
      "end-effector still (J_n N = 0, seed 3.139). At a singular configuration the null space is larger and "
      "these are the dof - 4 right singular vectors of the smallest singular values (still J_n N = 0).");
}

void expose_loop_parts(py::module_& plants, py::module_& references) {
  py::class_<WholeBodyKinematicPlant>(plants, "WholeBodyKinematicPlant",
                                      "The mobile manipulator as a kinematic plant with its drive's limits "
                                      "(plants/whole_body_kinematic_plant.hpp).")
      .def(py::init<MobileManipulator>(), py::arg("model"))
      .def(
          "applied",
          [](const WholeBodyKinematicPlant& p, py::handle q, py::handle u) {
            return Eigen::Matrix<double, 9, 1>(p.applied(vecN<10>(q, "q"), vecN<9>(u, "u")));
          },
          py::arg("q"), py::arg("u"), "The rates that act for a command u at q: wheel, base and joint limits.");
  bind_options<CornerPathOptions>(references, "CornerPathOptions", "A path around a corner (references/whole_body_task.hpp).");
  bind_options<WholeBodyTaskOptions>(references, "WholeBodyTaskOptions", "An end-effector task in the world.");
  py::class_<WholeBodyTask>(references, "WholeBodyTask", "An end-effector task in the world with its twist.")
      .def(py::init<const WholeBodyTaskOptions&, const std::string&>(), py::arg("options"), py::arg("where") = "task")
      .def(
          "sample",
          [](const WholeBodyTask& task, const RealArg& t) {
            const WholeBodyTaskSample s = task.sample(real(t, "t"));
            const Eigen::Matrix4d T = s.pose.matrix();
            check_finite_output(T.data(), 16, "t", kSignalDomain);
            check_finite_output(s.twist.data(), 6, "t", kSignalDomain);
            return py::make_tuple(T, Vector6d(s.twist));
          },
          py::arg("t"), "(pose (4, 4), twist (6,)) at time t [s], world frame.");
}

}  // namespace

void expose_whole_body(py::module_& m, py::module_& control, py::module_& plants, py::module_& references,
                       py::module_& experiments) {
  expose_null_space(m);
  expose_resolver(control);
  expose_loop_parts(plants, references);
  py::class_<WholeBodyController>(control, "WholeBodyController",
                                  "A WholeBodyResolver as the loop's controller of the kinematic plant.")
      .def(py::init([](const MobileManipulator& mm, const std::string& kind, const WholeBodyResolverOptions& o) {
             return WholeBodyController(mm, resolver_kind(kind), o);
           }),
           py::arg("model"), py::arg("kind"), py::arg("options"));
  bind_options<WholeBodyOptions>(experiments, "WholeBodyOptions",
                                 "The whole-body tracking experiment (experiments/whole_body.hpp).");
  experiments.def(
      "run_whole_body",
      [](const MobileManipulator& mm, const WholeBodyOptions& o) {
        WholeBodyResult r = [&] {
          py::gil_scoped_release unlocked;
          return run_whole_body(mm, o);
        }();
        py::dict reach;
        reach["feasible"] = r.reach.feasible;
        reach["task_lowest_m"] = r.reach.task_lowest;
        reach["task_highest_m"] = r.reach.task_highest;
        reach["reach_lowest_m"] = r.reach.reach_lowest;
        reach["reach_highest_m"] = r.reach.reach_highest;
        reach["summary"] = r.reach.summary();
        return py::make_tuple(reach, r.run ? py::cast(std::move(*r.run)) : py::none());
      },
      py::arg("model"), py::arg("options"),
      "(reach, run): whether the task's heights are within the arm's reach on the base, and the run (None "
      "when out of reach).");
  bind_options<MobileManipulationControllerOptions>(
      control, "MobileManipulationControllerOptions",
      "The adaptive whole-body loop (control/whole_body/mobile_manipulation_controller.hpp).");
  bind_options<MobileManipulationOptions>(experiments, "MobileManipulationOptions",
                                          "The adaptive whole-body experiment (experiments/mobile_manipulation.hpp).");
  experiments.def("run_mobile_manipulation", &run_mobile_manipulation, py::arg("model"), py::arg("options"),
                  py::call_guard<py::gil_scoped_release>(),
                  "The coupled plant with the adaptive whole-body loop; ValueError for a task out of reach.");
}

}  // namespace mobman::py_bind
