// Traction control (docs/traction.md): mobman._core.TyreModel and the
// options and experiments of the traction scenario in their submodules.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <array>

#include "expose.hpp"
#include "mobman/base/tyre_model.hpp"
#include "mobman/control/traction/mu_slip_estimator.hpp"
#include "mobman/experiments/traction.hpp"
#include "options.hpp"

namespace mobman::py_bind {
namespace {

constexpr const char* kTyreDomain = "the tyre models need slips and loads whose products stay within double range";

// The inputs' common batch shape: a scalar (count 1, no batch dimensions) broadcasts.
std::vector<py::ssize_t> common_shape(const std::vector<const Batch*>& in, const std::vector<const char*>& names) {
  const Batch* shaped = nullptr;
  size_t first = 0;
  for (size_t i = 0; i < in.size(); ++i) {
    if (in[i]->batch_shape.empty()) continue;
    if (!shaped) {
      shaped = in[i], first = i;
    } else if (in[i]->batch_shape != shaped->batch_shape) {
      throw py::value_error(std::string(names[i]) + ": shape " + shape_str(in[i]->array) + " does not match " +
                            names[first] + "'s " + shape_str(shaped->array) + " (a scalar broadcasts)");
    }
  }
  return shaped ? shaped->batch_shape : std::vector<py::ssize_t>{};
}

double at(const Batch& b, py::ssize_t k) { return b.batch_shape.empty() ? b.array.data()[0] : b.array.data()[k]; }

py::tuple forces(const TyreModel& t, py::handle kappa, py::handle alpha, py::handle fz, py::handle speed) {
  const Batch k = as_batch(kappa, "kappa", {}), a = as_batch(alpha, "alpha", {}), f = as_batch(fz, "fz", {}),
              v = as_batch(speed, "sliding_speed", {});
  const std::vector<py::ssize_t> shape = common_shape({&k, &a, &f, &v}, {"kappa", "alpha", "fz", "sliding_speed"});
  py::ssize_t n = 1;
  for (auto d : shape) n *= d;
  Array fx = new_output(shape, {}), fy = new_output(shape, {});
  double *px = fx.mutable_data(), *py_ = fy.mutable_data();
  {
    const ReleaseGilFor unlocked(n);
    for (py::ssize_t i = 0; i < n; ++i) {
      const Eigen::Vector2d F = t.forces(at(k, i), at(a, i), at(f, i), at(v, i));
      px[i] = F.x(), py_[i] = F.y();
    }
  }
  check_finite_output(fx, "kappa, alpha, fz", kTyreDomain);
  check_finite_output(fy, "kappa, alpha, fz", kTyreDomain);
  return py::make_tuple(fx, fy);
}

Array mu(const TyreModel& t, py::handle slip) {
  const Batch s = as_batch(slip, "slip", {});
  Array out = new_output(s.batch_shape, {});
  double* o = out.mutable_data();
  {
    const ReleaseGilFor unlocked(s.count);
    for (py::ssize_t i = 0; i < s.count; ++i) o[i] = t.mu(s.array.data()[i]);
  }
  return out;
}

// Each series of the batch from rest at its first wheel speed, one update per sample: (..., T) in, the
// estimate after each sample out.
py::dict run_estimator(MuSlipEstimator& e, py::handle omega, py::handle tau, py::handle fz, py::handle slip) {
  const Batch w = as_batch(omega, "omega", {}), t = as_batch(tau, "tau", {}), f = as_batch(fz, "fz", {}),
              k = as_batch(slip, "slip", {});
  if (w.batch_shape.empty()) throw py::value_error("omega: expected a series (..., T), got a scalar");
  const std::vector<py::ssize_t> shape = common_shape({&w, &t, &f, &k}, {"omega", "tau", "fz", "slip"});
  const py::ssize_t steps = shape.back(), rows = w.count / steps;
  const char* names[5] = {"mu", "slip", "peak_slip", "peak_mu", "slip_limit"};
  std::array<Array, 5> out;
  std::array<double*, 5> o;
  for (int c = 0; c < 5; ++c) out[c] = new_output(shape, {}), o[c] = out[c].mutable_data();
  {
    const ReleaseGilFor unlocked(w.count);
    for (py::ssize_t r = 0; r < rows; ++r) {
      e.reset(w.array.data()[r * steps]);
      for (py::ssize_t i = r * steps; i < (r + 1) * steps; ++i) {
        const MuSlipEstimate& x = e.update(w.array.data()[i], at(t, i), at(f, i), at(k, i));
        const double v[5] = {x.mu, x.slip, x.peak_slip, x.peak_mu, x.slip_limit};
        for (int c = 0; c < 5; ++c) o[c][i] = v[c];
      }
    }
  }
  py::dict d;
  for (int c = 0; c < 5; ++c) {
    check_finite_output(out[c], "omega, tau, fz, slip", kTyreDomain);
    d[names[c]] = out[c];
  }
  return d;
}

}  // namespace

void expose_traction(py::module_& m, py::module_& control, py::module_& plants, py::module_& references,
                     py::module_& experiments) {
  bind_options<BurckhardtParams>(plants, "BurckhardtParams", "Burckhardt's c1, c2, c3 (base/tyre_model.hpp).");
  bind_options<MagicFormulaParams>(plants, "MagicFormulaParams", "Pacejka's B, C, D, E (base/tyre_model.hpp).");
  bind_options<UniTireParams>(plants, "UniTireParams", "The seed's UniTire parameters (base/tyre_model.hpp).");
  bind_options<TyreOptions>(plants, "TyreOptions", "A tyre model: its kind and that kind's table.");
  bind_options<WheelOptions>(plants, "WheelOptions", "A driven wheel and its resistances (plants/wheel_plant.hpp).");
  bind_options<TrackOptions>(references, "TrackOptions", "A straight, then the seed's sine (references/track.hpp).");
  bind_options<RoadMapOptions>(plants, "RoadMapOptions", "The road's friction scale over x, y, t (plants/road_map.hpp).");
  bind_options<QuarterVehicleOptions>(plants, "QuarterVehicleOptions", "One wheel carrying its share of the vehicle.");
  bind_options<WheelReferenceOptions>(references, "WheelReferenceOptions", "A wheel's speed or slip reference.");
  bind_options<WheelSpeedMracOptions>(control, "WheelSpeedMracOptions",
                                      "The direct MRAC of a wheel's speed (control/traction/wheel_speed_mrac.hpp).");
  bind_options<WheelPiOptions>(control, "WheelPiOptions", "The PI baseline of a wheel's speed.");
  bind_options<MuSlipEstimatorOptions>(control, "MuSlipEstimatorOptions",
                                       "The online mu-slip curve and peak estimate (control/traction/mu_slip_estimator.hpp).");
  bind_options<WheelControlOptions>(control, "WheelControlOptions", "One wheel's traction controller.");
  bind_options<SingleWheelOptions>(experiments, "SingleWheelOptions", "The single-wheel experiment.");
  bind_options<TractionBaseOptions>(plants, "TractionBaseOptions",
                                    "The four-wheel base's wheels, COG height and road (plants/traction_base_plant.hpp).");
  bind_options<TractionBaseControlOptions>(control, "TractionBaseControlOptions",
                                           "Traction control of the four-wheel base (control/traction/).");
  bind_options<SplitMuOptions>(experiments, "SplitMuOptions", "The seed's 4WD split-mu experiment.");

  py::class_<TyreModel>(m, "TyreModel", "Tyre-road friction model (base/tyre_model.hpp, docs/traction.md).")
      .def(py::init<const TyreOptions&>(), py::arg("options"))
      .def_static(
          "burckhardt", [](const std::string& road) { return TyreModel::burckhardt(TyreModel::road(road, "road")); },
          py::arg("road"), "Burckhardt's published road set: dry_asphalt, wet_asphalt, concrete, snow or ice.")
      .def_static(
          "magic_formula",
          [](const RealArg& b, const RealArg& c, const RealArg& d, const RealArg& e) {
            return TyreModel::magic_formula({real(b, "B"), real(c, "C"), real(d, "D"), real(e, "E")});
          },
          py::arg("B"), py::arg("C"), py::arg("D"), py::arg("E") = 0.0, "Pacejka's Magic Formula.")
      .def_static(
          "unitire",
          [](const RealArg& mu0, const RealArg& v0, const RealArg& kx, const RealArg& ky, const RealArg& ey) {
            return TyreModel::unitire({real(mu0, "mu0"), real(v0, "v0"), real(kx, "kx"), real(ky, "ky"), real(ey, "ey")});
          },
          py::arg("mu0"), py::arg("v0"), py::arg("kx"), py::arg("ky"), py::arg("ey"),
          "UniTire from the seed's symbols mu_0, V_0, k_x, k_y, E_y.")
      .def_static("road_names", &TyreModel::road_names, "The names of Burckhardt's road sets.")
      .def_property_readonly("kind", [](const TyreModel& t) { return options::enum_name(t.kind()); })
      .def_property_readonly("options", &TyreModel::options)
      .def("mu", &mu, py::arg("slip"), "Pure longitudinal friction coefficient at the slip ratio (any shape).")
      .def("forces", &forces, py::arg("kappa"), py::arg("alpha"), py::arg("fz"), py::arg("sliding_speed") = 0.0,
           "(F_x, F_y) [N] at slip ratio kappa, slip angle alpha [rad] and load fz [N]; the inputs share a shape "
           "(a scalar broadcasts).")
      .def("peak", [](const TyreModel& t) { return py::make_tuple(t.peak_slip(), t.peak_mu()); },
           "(slip at the peak, peak coefficient) over slip in [0, 1].")
      .def("stiffness", &TyreModel::stiffness, "d mu / d slip at zero slip.")
      .def(
          "friction_bound", [](const TyreModel& t, const RealArg& v) { return t.friction_bound(real(v, "sliding_speed")); },
          py::arg("sliding_speed") = 0.0, "The bound |F| <= bound F_z.");

  py::class_<MuSlipEstimator>(control, "MuSlipEstimator",
                              "Online estimate of a wheel's mu-slip curve and its peak: the force from the wheel "
                              "dynamics, a bank of recursive least squares on Burckhardt's curve "
                              "(control/traction/mu_slip_estimator.hpp, docs/traction.md).")
      .def(py::init([](const MuSlipEstimatorOptions& o, const RealArg& j, const RealArg& b, const RealArg& r,
                       const RealArg& dt) {
             return MuSlipEstimator(o, {real(j, "wheel_inertia"), real(b, "wheel_damping"), real(r, "wheel_radius")},
                                    real(dt, "dt"));
           }),
           py::arg("options"), py::arg("wheel_inertia"), py::arg("wheel_damping"), py::arg("wheel_radius"),
           py::arg("dt"))
      .def("run", &run_estimator, py::arg("omega"), py::arg("tau"), py::arg("fz"), py::arg("slip"),
           "Series (..., T) of the wheel speed [rad/s], the torque held over the period ending at each sample "
           "[N m], the load [N] and the slip [-] (a scalar broadcasts); each series from the prior, at rest at "
           "its first speed. Returns the estimate after each sample: mu (F_x / F_z from the wheel dynamics), "
           "slip (filtered), peak_slip, peak_mu, slip_limit, each (..., T).");

  experiments.def("run_single_wheel", &run_single_wheel, py::arg("options"),
                  py::call_guard<py::gil_scoped_release>(), "One wheel on a changing road (experiments/traction.hpp).");
  experiments.def("run_split_mu", &run_split_mu, py::arg("vehicle"), py::arg("options"),
                  py::call_guard<py::gil_scoped_release>(),
                  "The four-wheel base on the track, the left side's friction dropping (experiments/traction.hpp).");
}

}  // namespace mobman::py_bind
