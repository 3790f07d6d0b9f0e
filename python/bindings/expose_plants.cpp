// mobman._core.plants: the plants (plants/) and their options.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "expose.hpp"
#include "mobman/plants/arm_plant.hpp"
#include "mobman/plants/constrained_plant.hpp"
#include "mobman/plants/decoupled_planar_plant.hpp"
#include "mobman/plants/free_body_plant.hpp"
#include "mobman/plants/whole_body_plant.hpp"
#include "mobman/sim/integrators.hpp"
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

  bind_options<FlangePayload>(m, "FlangePayload",
                              "A rigid payload held at the flange from pick_time to release_time (plants/whole_body_plant.hpp).");
  py::class_<WholeBodyPlant> whole_body(
      m, "WholeBodyPlant",
      "The mobile manipulator's coupled free-body plant: the 10-DOF rigid-body model, wheel loads from the whole "
      "robot, the base's drive, the arm's saturated torques (plants/whole_body_plant.hpp). State [x, y, beta, q_a, "
      "x', y', beta', qd_a, i_L, i_R] (world-frame rates), input [u_L, u_R, tau_a] ([V], [N m]).");
  whole_body.def(py::init<MobileManipulator, const std::optional<FlangePayload>&>(), py::arg("model"),
                 py::arg("payload") = py::none())
      .def_static(
          "state",
          [](py::handle q, py::handle nu, py::handle current) {
            const Eigen::Vector2d i = current.is_none() ? Eigen::Vector2d::Zero() : vecN<2>(current, "current");
            const Eigen::VectorXd s = WholeBodyPlant::state(vecN<10>(q, "q"), vecN<10>(nu, "nu"), i);
            check_finite_output(s.data(), s.size(), "q, nu, current", kPlantDomain);
            return s;
          },
          py::arg("q"), py::arg("nu"), py::arg("current") = py::none(),
          "The state at q = [x, y, beta, q_a], nu = [v_x, v_y, omega, qd_a] (body-frame base velocity) and side "
          "currents [A] (None: zero).")
      .def(
          "forces",
          [](const WholeBodyPlant& p, py::handle x, py::handle u, const RealArg& t) {
            const WholeBodyPlant::Forces f = p.forces(vecN<22>(x, "state"), vecN<9>(u, "input"), real(t, "t"));
            check_finite_output(f.nud.data(), f.nud.size(), "state, input, t", kPlantDomain);
            py::dict d;
            d["nud"] = Eigen::VectorXd(f.nud);
            d["wheel_load"] = Eigen::Vector4d(f.loads.normal);
            d["lifted"] = py::make_tuple(bool(f.loads.lifted & 1), bool(f.loads.lifted & 2), bool(f.loads.lifted & 4),
                                         bool(f.loads.lifted & 8));
            d["tip_margin"] = f.loads.margin;
            d["joint_torque"] = Vector7d(f.joint_torque);
            d["side_torque"] = Eigen::Vector2d(f.side_torque);
            return d;
          },
          py::arg("state"), py::arg("input"), py::arg("t") = 0.0,
          "What acts at (state, input, t): nud (10,), wheel_load (4,) [N], lifted (4 bools), tip_margin [m], "
          "joint_torque (7,) applied [N m], side_torque (2,) [N m].")
      .def(
          "energy",
          [](const WholeBodyPlant& p, py::handle x, const RealArg& t) {
            const double e = p.energy(vecN<22>(x, "state"), real(t, "t"));
            check_finite_output(&e, 1, "state, t", kPlantDomain);
            return e;
          },
          py::arg("state"), py::arg("t") = 0.0,
          "Kinetic + potential (m g z_com) + the armatures' magnetic energy at t [J].")
      .def(
          "mass_at",
          [](const WholeBodyPlant& p, const RealArg& t) {
            const MobileManipulator& m = p.model_at(real(t, "t"));
            return m.base().mass + m.arm().total_mass();
          },
          py::arg("t"), "The whole robot's mass at t, with the payload while it is held [kg].")
      .def(
          "advance",
          [](const WholeBodyPlant& p, py::handle x, py::handle u, const RealArg& t, const RealArg& dt, int substeps) {
            if (substeps < 1) throw py::value_error("substeps: must be >= 1, got " + std::to_string(substeps));
            const double h = real(dt, "dt") / substeps, t0 = real(t, "t");
            if (!(h > 0.0)) throw py::value_error("dt: must be > 0");
            WholeBodyPlant::State s = vecN<22>(x, "state");
            const WholeBodyPlant::Input in = vecN<9>(u, "input");
            for (int j = 0; j < substeps; ++j)
              s = sim::rk4_step([&](const WholeBodyPlant::State& y, double ty) { return p.derivative(y, in, ty); }, s,
                                t0 + j * h, h);
            check_finite_output(s.data(), s.size(), "state, input, t", kPlantDomain);
            return Eigen::VectorXd(s);
          },
          py::arg("state"), py::arg("input"), py::arg("t"), py::arg("dt"), py::arg("substeps") = 1,
          "The state after dt [s] under the input held from t: RK4 in `substeps` steps (sim/integrators.hpp).");
  add_dynamics<WholeBodyPlant>(whole_body);

  py::class_<DecoupledPlanarPlant> planar(m, "DecoupledPlanarPlant",
                                          "The seed's decoupled double integrators (4.11)-(4.13) "
                                          "(plants/decoupled_planar_plant.hpp). State [X, Y, theta, X', Y', theta'].");
  planar.def(py::init<const PlanarPlantOptions&>(), py::arg("options"));
  add_dynamics<DecoupledPlanarPlant>(planar);
}

}  // namespace mobman::py_bind
