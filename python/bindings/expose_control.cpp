// mobman._core.control: the controllers (control/) and their options, and the
// adaptive building blocks (reference model, gradient estimator,
// model-reference gains).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "expose.hpp"
#include "mobman/control/adaptive/gradient_estimator.hpp"
#include "mobman/control/adaptive/indirect_mrac.hpp"
#include "mobman/control/adaptive/planar_direct_mrac.hpp"
#include "mobman/control/adaptive/planar_mrac.hpp"
#include "mobman/control/arm/computed_torque.hpp"
#include "mobman/control/arm/pd_gravity.hpp"
#include "mobman/control/base/base_tracking_controller.hpp"
#include "mobman/control/base/velocity_command.hpp"
#include "options.hpp"

namespace mobman::py_bind {
namespace {

ParameterVector parameter_vector(py::handle h, const char* name) {
  const Batch b = as_batch(h, name, {});
  if (b.batch_shape.size() > 1) throw py::value_error(std::string(name) + ": expected a 1-D array");
  if (b.count > kMaxParameters)
    throw py::value_error(std::string(name) + ": at most " + std::to_string(kMaxParameters) + " parameters");
  ParameterVector v(b.count);
  for (py::ssize_t i = 0; i < b.count; ++i) v(i) = b.array.data()[i];
  return v;
}

ParameterVector optional_vector(const py::object& h, const char* name, py::ssize_t n, double fill) {
  if (h.is_none()) return ParameterVector::Constant(n, fill);
  ParameterVector v = parameter_vector(h, name);
  if (v.size() == 1 && n > 1) return ParameterVector::Constant(n, v(0));
  return v;
}

}  // namespace

// The adaptive velocity loop's handles, on a controller that holds one.
template <class C, class Class>
void add_mrac_handles(Class& cls) {
  cls.def_property_readonly("estimates", [](const C& c) { return Eigen::Vector2d(c.velocity().estimates()); },
                            "[m_hat, J_hat].")
      .def(
          "set_estimates",
          [](C& c, py::handle theta) { c.velocity().set_estimates(vecN<2>(theta, "theta")); }, py::arg("theta"),
          "Sets [m_hat, J_hat] (projected onto the estimator's set).")
      .def(
          "set_frozen", [](C& c, bool frozen) { c.velocity().set_frozen(frozen); }, py::arg("frozen"),
          "While frozen the estimates do not move.")
      .def(
          "reset_model", [](C& c, py::handle eta) { c.velocity().reset_model(vecN<2>(eta, "eta")); }, py::arg("eta"),
          "Starts the reference model at eta = [v, omega] (e.g. the plant's initial velocity).");
}

void bind_controllers(py::module_& m) {
  bind_options<KinematicTrackingGains>(m, "KinematicTrackingGains", "Kanayama's tracking law (3.127).");
  bind_options<VelocityControllerGains>(m, "VelocityControllerGains", "The PI velocity loop on (3.121).");
  bind_options<BaseTrackingGains>(m, "BaseTrackingGains", "Fig 3.23: both laws' gains in one table.");
  bind_options<GradientEstimatorOptions>(m, "GradientEstimatorOptions",
                                         "Normalised gradient with projection (4.27-4.29 corrected).");
  bind_options<VelocityMracOptions>(m, "VelocityMracOptions", "MRAC of the base's eta = [v, omega] (docs/mrac.md).");
  bind_options<ReferenceModelOptions>(m, "ReferenceModelOptions", "W_m from wn, zeta or from specifications.")
      .def("model", &ReferenceModelOptions::model);
  bind_options<PlanarMracOptions>(m, "PlanarMracOptions", "The seed's indirect MRAC on the decoupled model.");
  bind_options<DirectMracOptions>(m, "DirectMracOptions", "The direct MRAC of one axis (control/adaptive/direct_mrac.hpp).");
  bind_options<PlanarDirectMracOptions>(m, "PlanarDirectMracOptions", "The direct MRAC on the decoupled model.");

  py::class_<ComputedTorque>(m, "ComputedTorque",
                             "Computed torque (3.60)-(3.61) corrected on the controller's model "
                             "(control/arm/computed_torque.hpp).")
      .def(py::init([](const ArmModel& model, py::handle w, py::handle zeta, bool friction, const RealArg& hold) {
             return ComputedTorque(model, JointGains::from_frequency(vecN<7>(w, "natural_frequency"),
                                                                     vecN<7>(zeta, "damping")),
                                   friction, real(hold, "hold_interval"));
           }),
           py::arg("model"), py::arg("natural_frequency"), py::arg("damping"), py::arg("friction_compensation") = true,
           py::arg("hold_interval") = 0.0,
           "K_P = w^2, K_D = 2 zeta w per joint; hold_interval: the control period of a zero-order-hold loop (0: the "
           "continuous law).");
  py::class_<PdGravity>(m, "PdGravity", "PD + gravity compensation (control/arm/pd_gravity.hpp).")
      .def(py::init([](const ArmModel& model, py::handle w, py::handle zeta, py::handle q0, bool friction) {
             return PdGravity(model, JointGains::from_frequency(vecN<7>(w, "natural_frequency"), vecN<7>(zeta, "damping")),
                              vecN<7>(q0, "q0"), friction);
           }),
           py::arg("model"), py::arg("natural_frequency"), py::arg("damping"), py::arg("q0"),
           py::arg("friction_compensation") = true, "Gains scaled by diag M(q0) (the computed-torque ones per joint).");

  py::class_<PiBaseTracking>(m, "BaseTrackingController",
                             "Fig 3.23: Kanayama's law and the PI velocity loop through the drive stage "
                             "(control/base/base_tracking_controller.hpp).")
      .def(py::init([](const BaseParams& model, const KinematicTrackingGains& k, const VelocityControllerGains& v,
                       const RealArg& dt) { return PiBaseTracking(model, k, v, real(dt, "dt")); }),
           py::arg("model"), py::arg("kinematic"), py::arg("velocity"), py::arg("dt"));
  py::class_<MracBaseTracking> mrac(m, "BaseMracController",
                                    "Fig 3.23 with the adaptive velocity loop (control/base/velocity_mrac.hpp).");
  mrac.def(py::init([](const BaseParams& model, const KinematicTrackingGains& k, const VelocityMracOptions& o,
                       const RealArg& dt) { return MracBaseTracking(model, k, o, real(dt, "dt")); }),
           py::arg("model"), py::arg("kinematic"), py::arg("mrac"), py::arg("dt"));
  add_mrac_handles<MracBaseTracking>(mrac);
  py::class_<MracVelocityStep> step(m, "MracVelocityStep",
                                    "The adaptive velocity loop commanded with a constant eta_c (step responses).");
  step.def(py::init([](const BaseParams& model, const VelocityMracOptions& o, const RealArg& dt, py::handle eta_c) {
             return MracVelocityStep(model, o, real(dt, "dt"), vecN<2>(eta_c, "eta_c"));
           }),
           py::arg("model"), py::arg("mrac"), py::arg("dt"), py::arg("eta_c"));
  add_mrac_handles<MracVelocityStep>(step);

  py::class_<PlanarMrac>(m, "PlanarMrac", "The seed's indirect MRAC (4.2)-(4.32) on the decoupled model.")
      .def(py::init<const PlanarMracOptions&>(), py::arg("options"))
      .def("set_frozen", &PlanarMrac::set_frozen, py::arg("frozen"));
  py::class_<PlanarDirectMrac>(m, "PlanarDirectMrac", "The direct form of the seed's MRAC on the decoupled model.")
      .def(py::init<const PlanarDirectMracOptions&>(), py::arg("options"))
      .def("set_frozen", &PlanarDirectMrac::set_frozen, py::arg("frozen"));
}

void expose_control(py::module_& m) {
  py::class_<ReferenceModel>(m, "ReferenceModel",
                             "Second-order reference model W_m = wn^2/(s^2 + 2 zeta wn s + wn^2) (seed 4.1).")
      .def(py::init([](const RealArg& wn, const RealArg& zeta) { return ReferenceModel(real(wn, "wn"), real(zeta, "zeta")); }),
           py::arg("wn"), py::arg("zeta"))
      .def_static(
          "from_specs",
          [](const RealArg& ts, const RealArg& overshoot, const RealArg& band) {
            return ReferenceModel::from_specs(real(ts, "settling_time"), real(overshoot, "overshoot_pct"),
                                              real(band, "band"));
          },
          py::arg("settling_time"), py::arg("overshoot_pct"), py::arg("band") = 0.02,
          "Exact wn, zeta for a settling time [s] (2 % band) and percent overshoot.")
      .def_property_readonly("wn", &ReferenceModel::wn)
      .def_property_readonly("zeta", &ReferenceModel::zeta)
      .def("step_response",
           [](const ReferenceModel& r, py::handle t) {
             const Batch b = as_batch(t, "t", {});
             Array out = new_output(b.batch_shape, {});
             double* o = out.mutable_data();
             {
               const ReleaseGilFor unlocked(b.count);
               for (py::ssize_t k = 0; k < b.count; ++k) o[k] = r.step_response(b.array.data()[k]);
             }
             check_finite_output(out, "t", kSignalDomain);
             return out;
           },
           py::arg("t"), "Unit step response at times t [s] (exact).")
      .def(
          "settling_time", [](const ReferenceModel& r, const RealArg& band) { return r.settling_time(real(band, "band")); },
          py::arg("band") = 0.02)
      .def_property_readonly("overshoot_pct", &ReferenceModel::overshoot_pct)
      .def(
          "inverse",
          [](const ReferenceModel& r, const RealArg& yd, const RealArg& yd_dot, const RealArg& yd_ddot) {
            const double u = r.inverse(real(yd, "yd"), real(yd_dot, "yd_dot"), real(yd_ddot, "yd_ddot"));
            check_finite_output(&u, 1, "yd, yd_dot, yd_ddot", kSignalDomain);
            return u;
          },
          py::arg("yd"), py::arg("yd_dot"), py::arg("yd_ddot"),
           "r = W_m^-1 y_d: the input that makes the model output follow y_d.")
      .def("__repr__", [](const ReferenceModel& r) {
        return "ReferenceModel(wn=" + std::to_string(r.wn()) + ", zeta=" + std::to_string(r.zeta()) + ")";
      });

  py::class_<MrcGains>(m, "MrcGains", "Model-reference gains for the plant 1/(m s^2) (seed 4.2-4.5, docs/seed-errata.md).")
      .def_static(
          "matching",
          [](const ReferenceModel& model, const RealArg& lambda, const RealArg& m) {
            const MrcGains g = MrcGains::matching(model, real(lambda, "lambda_"), real(m, "m"));
            const double values[] = {g.theta1, g.theta2, g.theta3, g.c0};
            check_finite_output(values, 4, "lambda_, m", kSignalDomain);
            return g;
          },
          py::arg("model"), py::arg("lambda_"), py::arg("m"))
      .def_readonly("theta1", &MrcGains::theta1)
      .def_readonly("theta2", &MrcGains::theta2)
      .def_readonly("theta3", &MrcGains::theta3)
      .def_readonly("c0", &MrcGains::c0);

  py::class_<GradientEstimator>(m, "GradientEstimator",
                                "Normalised gradient estimator with projection for z = theta^T phi "
                                "(seed 4.27-4.29 corrected).")
      .def(py::init([](py::handle gamma, py::handle initial, py::object lower, py::object upper,
                       py::object ball_center, const RealArg& ball_radius, const RealArg& alpha, const RealArg& sigma,
                       const RealArg& dead_zone) {
             GradientEstimatorOptions o;
             o.initial = parameter_vector(initial, "initial");
             const auto n = o.initial.size();
             o.gamma = optional_vector(py::reinterpret_borrow<py::object>(gamma), "gamma", n, 1.0);
             o.lower = optional_vector(lower, "lower", n, -std::numeric_limits<double>::infinity());
             o.upper = optional_vector(upper, "upper", n, std::numeric_limits<double>::infinity());
             if (!ball_center.is_none()) o.ball_center = parameter_vector(ball_center, "ball_center");
             o.ball_radius = real(ball_radius, "ball_radius");
             o.alpha = real(alpha, "alpha");
             o.sigma = real(sigma, "sigma");
             o.dead_zone = real(dead_zone, "dead_zone");
             return GradientEstimator(o);
           }),
           py::arg("gamma"), py::arg("initial"), py::arg("lower") = py::none(), py::arg("upper") = py::none(),
           py::arg("ball_center") = py::none(), py::arg("ball_radius") = 0.0, py::arg("alpha") = 1.0,
           py::arg("sigma") = 0.0, py::arg("dead_zone") = 0.0)
      .def_property_readonly("estimate", [](const GradientEstimator& e) { return Eigen::VectorXd(e.estimate()); })
      .def("update",
           [](GradientEstimator& e, const RealArg& z, py::handle phi, const RealArg& dt) {
             const ParameterVector p = parameter_vector(phi, "phi");
             e.require_size(p, "phi");
             const double zv = real(z, "z"), step = real(dt, "dt");
             if (!(step > 0.0)) throw py::value_error("dt: must be finite and > 0");
             e.update(zv, p, step);
           },
           py::arg("z"), py::arg("phi"), py::arg("dt"))
      .def(
          "contains",
          [](const GradientEstimator& e, py::handle t) {
            const ParameterVector theta = parameter_vector(t, "theta");
            e.require_size(theta, "theta");
            return e.contains(theta);
          },
          py::arg("theta"), "Whether theta (as many entries as the estimator has parameters) lies in the set.")
      .def_property("frozen", &GradientEstimator::frozen, &GradientEstimator::set_frozen);
  bind_controllers(m);
}

}  // namespace mobman::py_bind
