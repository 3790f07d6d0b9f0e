// The skid-steer base (mobman._core.SkidSteer): its parameters (model/
// base_params.hpp) and kinematics (base/), and the free-body plant's
// derivative and energy for arrays of states.
#include <pybind11/stl.h>

#include "expose.hpp"
#include "options.hpp"
#include "mobman/base/skid_steer_kinematics.hpp"
#include "mobman/base/wheel_friction.hpp"
#include "mobman/plants/free_body_plant.hpp"

namespace mobman::py_bind {
namespace {

// From the flat {key: value} of SkidSteer(params) and SkidSteer.params: each
// key put in the table its declaration names, then read as a vehicle file is
// (errors name "table.key"). A value that is not a real number is a
// TypeError, as at the array boundary.
BaseParams params_from_dict(const py::dict& flat) {
  std::map<std::string, const char*> table_of;
  std::set<std::string> keys;
  options::for_each_field<BaseParams>([&](const auto& f) { table_of[f.key] = f.table, keys.insert(f.key); });
  py::dict tables;
  for (const auto& [k, v] : flat) {
    const std::string key = py::str(k);
    const auto it = table_of.find(key);
    if (it == table_of.end()) detail::unknown_key(key, keys);
    if (!tables.contains(it->second)) tables[it->second] = py::dict();
    tables[it->second][k] = py::float_(as_number(v, std::string(it->second) + "." + key));
  }
  return detail::from_dict<BaseParams>(tables, "");
}

py::dict params_to_dict(const BaseParams& p) {
  py::dict d;
  options::for_each_field<BaseParams>([&](const auto& f) { d[f.key] = p.*(f.member); });
  return d;
}

// Batched map (..., NIn) -> (..., NOut), without the GIL for a large batch (f
// must not touch Python); non-finite outputs are a ValueError unless the
// function documents them (`may_be_non_finite`).
template <int NIn, int NOut, class F>
Array map_rows(py::handle x, const char* name, F&& f, bool may_be_non_finite = false) {
  const Batch b = as_batch(x, name, {NIn});
  Array out = new_output(b.batch_shape, {NOut});
  double* o = out.mutable_data();
  {
    const ReleaseGilFor unlocked(b.count);
    for (py::ssize_t k = 0; k < b.count; ++k) {
      const Eigen::Matrix<double, NOut, 1> y = f(Eigen::Map<const Eigen::Matrix<double, NIn, 1>>(b.item(k, NIn)));
      std::copy(y.data(), y.data() + NOut, o + k * NOut);
    }
  }
  if (!may_be_non_finite) check_finite_output(out, name, kBaseDomain);
  return out;
}

}  // namespace

void expose_base(py::module_& m) {
  py::class_<BaseParams> cls(m, "SkidSteer",
                             "Skid-steering base (seed §3.3): constant parameters and the C++ kernels. Body frame: "
                             "origin at the CoM, x forward, y left; world frame: X, Y, heading theta.");
  cls.def(py::init(&params_from_dict), py::arg("params"),
          "From a flat dict of parameters (keys: see `keys`); unknown, missing or invalid keys raise ValueError "
          "naming the key with its table in a vehicle file ('geometry.mass: must be ...').")
      .def(py::init([](const BaseParams& other) { return other; }), py::arg("model"), "Copy of another model.")
      .def_static(
          "from_dict", [](const py::dict& d, const std::string& where) { return detail::from_dict<BaseParams>(d, where); },
          py::arg("table"), py::arg("where") = "",
          "From the tables of a vehicle file ([geometry], [friction], [drive] as data/rmp400.toml); `where` prefixes "
          "the keys in errors.")
      .def("to_dict", &detail::to_dict<BaseParams>, "The parameters as a vehicle file's tables (from_dict(to_dict())).")
      .def_static("keys", [] {
        std::vector<std::string> k;
        options::for_each_field<BaseParams>([&](const auto& f) { k.push_back(f.key); });
        return k;
      }, "The parameter names, in declaration order.")
      .def_property_readonly("params", &params_to_dict, "The parameters as a dict (SI units).")
      .def_property_readonly("peak_wheel_torque", &BaseParams::peak_wheel_torque,
                             "n k_t i_peak: peak torque of one wheel [N m] (Table 2.10).")
      .def_property_readonly("continuous_wheel_torque", &BaseParams::continuous_wheel_torque,
                             "n k_t i_cont: continuous torque of one wheel [N m] (Table 2.10).")
      .def_property_readonly("normal_loads", [](const BaseParams& p) {
        const Eigen::Vector4d N = wheel_normal_loads(p);
        Array a(std::vector<py::ssize_t>{4});
        std::copy(N.data(), N.data() + 4, a.mutable_data());
        return a;
      }, "Static normal loads of wheels 1-4 (3.94) [N].")
      .def("_wheel_speeds", [](const BaseParams& p, py::handle eta) {
        return map_rows<2, 2>(eta, "v, w", [&](const auto& e) -> Eigen::Vector2d { return wheel_speeds(p, e(0), e(1)); });
      })
      .def("_body_velocity", [](const BaseParams& p, py::handle w) {
        return map_rows<2, 2>(w, "w_left, w_right", [&](const auto& s) -> Eigen::Vector2d { return body_velocity(p, s(0), s(1)); });
      })
      .def_static("_icr", [](py::handle v) {
        return map_rows<3, 2>(
            v, "v_x, v_y, omega", [](const auto& b) -> Eigen::Vector2d { return icr(b(0), b(1), b(2)); },
            /*may_be_non_finite=*/true);
      })
      .def("_lateral_slip", [](const BaseParams& p, py::handle v) {
        return map_rows<3, 4>(v, "body_velocity", [&](const auto& b) -> Eigen::Vector4d {
          return wheel_contact_velocities(p, b(0), b(1), b(2)).row(1).transpose();
        });
      })
      .def("free_body_derivative", [](const BaseParams& p, py::handle x, py::handle u) {
        const FreeBodyPlant plant(p);
        const Eigen::Vector2d uv = vecN<2>(u, "voltage");
        return map_rows<8, 8>(x, "state", [&](const auto& s) -> FreeBodyPlant::State { return plant.derivative(s, uv, 0.0); });
      }, py::arg("state"), py::arg("voltage"),
         "Time derivative of the free-body plant's state [X, Y, theta, X_dot, Y_dot, theta_dot, i_L, i_R] "
         "(batch (..., 8)) for side voltages [u_L, u_R] [V].")
      .def("free_body_energy", [](const BaseParams& p, py::handle x) {
        const FreeBodyPlant plant(p);
        return map_rows<8, 1>(x, "state", [&](const auto& s) { return Eigen::Matrix<double, 1, 1>(plant.energy(s)); });
      }, py::arg("state"), "Kinetic + magnetic energy of free-body plant states (..., 8) -> (..., 1) [J].");
  m.def("turning_radius",
        [](const RealArg& vo, const RealArg& vi, const RealArg& track) {
          return turning_radius(real(vo, "v_outer"), real(vi, "v_inner"), real(track, "track"));
        },
        py::arg("v_outer"), py::arg("v_inner"), py::arg("track"),
        "Turning radius (3.62, corrected: (V_o+V_i)/(V_o-V_i) d/2) [m]; inf for a straight line.");
}

}  // namespace mobman::py_bind
