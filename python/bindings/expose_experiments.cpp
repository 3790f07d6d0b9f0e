// mobman._core.experiments: the experiments the scenarios run
// (experiments/), each a function of typed options.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "expose.hpp"
#include "mobman/experiments/arm_tracking.hpp"
#include "mobman/experiments/base_mrac.hpp"
#include "mobman/experiments/base_tracking.hpp"
#include "mobman/experiments/planar_mrac.hpp"
#include "options.hpp"

namespace mobman::py_bind {

void expose_experiments(py::module_& m) {
  bind_options<ArmControllerOptions>(m, "ArmControllerOptions", "The arm's joint-torque controller.");
  bind_options<ArmTrackingPlantOptions>(m, "ArmTrackingPlantOptions", "The true arm of the tracking experiment.");
  bind_options<ArmTrackingOptions>(m, "ArmTrackingOptions",
                                   "The arm's computed-torque tracking (experiments/arm_tracking.hpp).");
  bind_options<BaseTrackingOptions>(m, "BaseTrackingOptions", "The base's tracking (experiments/base_tracking.hpp).");
  bind_options<BaseMracOptions>(m, "BaseMracOptions", "MRAC of the real base (experiments/base_mrac.hpp).");
  bind_options<StepOptions>(m, "StepOptions", "A step response of a frozen adaptive loop.");
  bind_options<PlanarRunOptions>(m, "PlanarRunOptions", "A run of the seed's decoupled model.");

  const auto release = py::call_guard<py::gil_scoped_release>();
  m.def(
      "run_arm_tracking",
      [](const ArmModel& arm, const ArmTrackingOptions& o) {
        ArmTrackingResult r = [&] {
          py::gil_scoped_release unlocked;
          return run_arm_tracking(arm, o);
        }();
        return py::make_tuple(report_to_dict(r.report), r.run ? py::cast(std::move(*r.run)) : py::none());
      },
      py::arg("arm"), py::arg("options"),
      "(report, run): the path's feasibility on the true arm and the run, None when the path has no joint "
      "reference (out of reach).");
  m.def(
      "run_arm_joint_tracking",
      [](const ArmModel& truth, const ArmModel& model, py::handle q_d, py::handle qd_d, py::handle qdd_d,
         const RealArg& t0, const RealArg& dt, const ArmControllerOptions& controller,
         const sim::SimulationOptions& simulation) {
        const double start = real(t0, "t0"), period = real(dt, "dt");
        std::vector<Vector7d> samples[3];
        const char* names[3] = {"q_d", "qd_d", "qdd_d"};
        const py::handle given[3] = {q_d, qd_d, qdd_d};
        for (int j = 0; j < 3; ++j) {
          const Batch b = as_batch(given[j], names[j], {7});
          if (b.batch_shape.size() != 1)
            throw py::value_error(std::string(names[j]) + ": must have shape (samples, 7), got " +
                                  shape_str(b.array));
          samples[j].resize(static_cast<size_t>(b.count));
          for (py::ssize_t k = 0; k < b.count; ++k)
            samples[j][static_cast<size_t>(k)] = Eigen::Map<const Vector7d>(b.item(k, 7));
        }
        py::gil_scoped_release unlocked;
        const JointReference reference(truth, start, period, std::move(samples[0]), std::move(samples[1]),
                                       std::move(samples[2]));
        return run_arm_joint_tracking(truth, model, reference, controller, simulation);
      },
      py::arg("truth"), py::arg("model"), py::arg("q_d"), py::arg("qd_d"), py::arg("qdd_d"), py::kw_only(),
      py::arg("t0"), py::arg("dt"), py::arg("controller"), py::arg("simulation"),
      "The true arm following the sampled joint reference q_d, qd_d, qdd_d (samples, 7) on the grid t0 + k dt "
      "under `controller`'s law on `model`, from the first sample (no disturbance, no noise): the run "
      "(its log: the plant's q, qd, tau, tau_demand, the reference's q_d, ...).");
  m.def(
      "arm_path_feasibility",
      [](const ArmModel& arm, const ArmPathOptions& path, const RealArg& duration, const RealArg& dt) {
        const double d = real(duration, "duration"), h = real(dt, "dt");
        const FeasibilityReport r = [&] {
          py::gil_scoped_release unlocked;
          return arm_path_feasibility(arm, path, d, h);
        }();
        return report_to_dict(r);
      },
      py::arg("arm"), py::arg("trajectory"), py::arg("duration"), py::arg("dt"),
      "Reach, joint position, velocity, acceleration and torque limits of a flange path sampled every dt.");
  m.def("run_base_tracking", &run_base_tracking, py::arg("plant"), py::arg("model"), py::arg("reference"),
        py::arg("options"), release, "`plant`: the true vehicle, `model`: the controller's.");
  m.def("run_base_mrac", &run_base_mrac, py::arg("plant"), py::arg("model"), py::arg("reference"), py::arg("options"),
        release);
  m.def(
      "base_mrac_step_response",
      [](const BaseParams& plant, const BaseParams& model, const VelocityMracOptions& controller, py::handle theta,
         const StepOptions& step, const RealArg& dt) {
        const Eigen::Vector2d th = vecN<2>(theta, "theta");
        const double h = real(dt, "dt");
        py::gil_scoped_release unlocked;
        return base_mrac_step_response(plant, model, controller, th, step, h);
      },
      py::arg("plant"), py::arg("model"), py::arg("controller"), py::arg("theta"), py::arg("step"), py::arg("dt"),
        "Step of v from rest with the estimates frozen at theta = [m_hat, J_hat].");
  m.def("run_planar_mrac", &run_planar_mrac, py::arg("plant"), py::arg("controller"), py::arg("reference"),
        py::arg("run"), release);
  m.def("run_planar_direct_mrac", &run_planar_direct_mrac, py::arg("plant"), py::arg("controller"),
        py::arg("reference"), py::arg("run"), release);
  m.def(
      "planar_step_response",
      [](const PlanarPlantOptions& plant, const PlanarMracOptions& controller, const RealArg& m_hat,
         const RealArg& I_hat, const StepOptions& step, const RealArg& dt) {
        const double m_v = real(m_hat, "m_hat"), i_v = real(I_hat, "I_hat"), h = real(dt, "dt");
        py::gil_scoped_release unlocked;
        return planar_step_response(plant, controller, m_v, i_v, step, h);
      },
      py::arg("plant"), py::arg("controller"), py::arg("m_hat"), py::arg("I_hat"), py::arg("step"), py::arg("dt"),
        "Step of x_d with the estimators frozen at (m_hat, I_hat) (Fig 5.5).");
  m.def(
      "planar_direct_step_response",
      [](const PlanarPlantOptions& plant, const PlanarDirectMracOptions& controller, py::handle theta_x,
         const StepOptions& step, const RealArg& dt) {
        const Eigen::Vector4d th = vecN<4>(theta_x, "theta_x");
        const double h = real(dt, "dt");
        py::gil_scoped_release unlocked;
        return planar_direct_step_response(plant, controller, th, step, h);
      },
      py::arg("plant"), py::arg("controller"), py::arg("theta_x"), py::arg("step"), py::arg("dt"),
        "Step of x_d with the x law's parameters frozen at theta_x.");
}

}  // namespace mobman::py_bind
