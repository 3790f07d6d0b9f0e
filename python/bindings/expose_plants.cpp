// mobman._core.plants: the plants (plants/) and their options.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "expose.hpp"
#include "mobman/plants/arm_plant.hpp"
#include "mobman/plants/constrained_plant.hpp"
#include "mobman/plants/decoupled_planar_plant.hpp"
#include "mobman/plants/free_body_plant.hpp"
#include "options.hpp"

namespace mobman::py_bind {
namespace {

// derivative(x, u, t) and the state size of a plant class.
template <class Plant, class Class>
void add_dynamics(Class& cls) {
  constexpr int n = Plant::State::RowsAtCompileTime, m = Plant::Input::RowsAtCompileTime;
  cls.def_property_readonly_static("state_size", [](py::object) { return n; })
      .def_property_readonly_static("input_size", [](py::object) { return m; })
      .def(
          "derivative",
          [](const Plant& p, py::handle x, py::handle u, const RealArg& t) {
            const Eigen::VectorXd dx = p.derivative(vecN<n>(x, "state"), vecN<m>(u, "input"), real(t, "t"));
            check_finite_output(dx.data(), dx.size(), "state, input, t", kPlantDomain);
            return dx;
          },
          py::arg("state"), py::arg("input"), py::arg("t") = 0.0, "dx/dt of the state for the input at time t.");
}

// state(a, b): the static Plant::state of two vectors, of sizes A and B, named a and b.
template <class Plant, int A, int B, class Class>
void add_state(Class& cls, const char* a, const char* b, const char* doc = nullptr) {
  cls.def_static(
      "state",
      [a, b](py::handle x, py::handle y) {
        const Eigen::VectorXd s = Plant::state(vecN<A>(x, a), vecN<B>(y, b));
        check_finite_output(s.data(), s.size(), (std::string(a) + ", " + b).c_str(), kPlantDomain);
        return s;
      },
      py::arg(a), py::arg(b), doc);
}

}  // namespace

void expose_plants(py::module_& m) {
  bind_options<ArmDisturbance>(m, "ArmDisturbance", "Joint torque disturbance bias + amplitude sin(2 pi f t).");
  bind_options<ArmNoise>(m, "ArmNoise", "Gaussian joint position and rate noise from a seeded generator.");
  bind_options<Payload>(m, "Payload", "A payload put on board at once: mass and yaw inertia from `time` on.");
  bind_options<PlanarPlantOptions>(m, "PlanarPlantOptions", "The seed's decoupled planar plant (4.11)-(4.13).");

  py::class_<ArmPlant> arm(m, "ArmPlant",
                           "The 7-joint arm integrated with its true model: friction, saturation at the peak "
                           "torques, disturbance, measurement noise (plants/arm_plant.hpp). State [q; qd], input: "
                           "demanded joint torques [N m].");
  arm.def(py::init([](const ArmModel& model, const std::optional<ArmDisturbance>& d,
                      const std::optional<ArmNoise>& noise) {
            return ArmPlant(model, d.value_or(ArmDisturbance{}), noise.value_or(ArmNoise{}));
          }),
          py::arg("model"), py::arg("disturbance") = py::none(), py::arg("noise") = py::none(),
          "None: no disturbance, no noise.");
  add_state<ArmPlant, 7, 7>(arm, "q", "qd");
  add_dynamics<ArmPlant>(arm);

  py::class_<FreeBodyPlant> free_body(m, "FreeBodyPlant",
                                      "The skid-steer base as a free planar body with wheel friction, driven by its "
                                      "electrical drive (plants/free_body_plant.hpp). State [X, Y, theta, X', Y', "
                                      "theta', i_L, i_R] (world), input: side voltages [V].");
  free_body.def(py::init<const BaseParams&, const std::optional<Payload>&>(), py::arg("base"),
                py::arg("payload") = py::none());
  add_state<FreeBodyPlant, 3, 3>(free_body, "pose", "body_velocity",
                                 "The state at a world pose and a body velocity [v_x, v_y, omega].");
  add_dynamics<FreeBodyPlant>(free_body);

  py::class_<ConstrainedPlant> constrained(m, "ConstrainedPlant",
                                           "The skid-steer base on its constrained model (3.121) with the drive "
                                           "(plants/constrained_plant.hpp). State [X, Y, theta, v, omega, i_L, i_R].");
  constrained.def(py::init<const BaseParams&>(), py::arg("base"));
  add_state<ConstrainedPlant, 3, 2>(constrained, "pose", "eta", "The state at a world pose and eta = [v, omega].");
  add_dynamics<ConstrainedPlant>(constrained);

  py::class_<DecoupledPlanarPlant> planar(m, "DecoupledPlanarPlant",
                                          "The seed's decoupled double integrators (4.11)-(4.13) "
                                          "(plants/decoupled_planar_plant.hpp). State [X, Y, theta, X', Y', theta'].");
  planar.def(py::init<const PlanarPlantOptions&>(), py::arg("options"));
  add_dynamics<DecoupledPlanarPlant>(planar);
}

}  // namespace mobman::py_bind
