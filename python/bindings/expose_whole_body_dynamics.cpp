// The mobile manipulator's coupled dynamics (dynamics/whole_body_*.hpp,
// wheel_loads.hpp, effective_base_parameters.hpp), batched over leading
// dimensions: q (..., 3 + dof), nu and nud (..., 3 + dof), eta (..., 2 + dof).
#include "expose.hpp"
#include "mobman/dynamics/effective_base_parameters.hpp"
#include "mobman/dynamics/whole_body_forward_dynamics.hpp"
#include "mobman/dynamics/whole_body_mass_matrix.hpp"
#include "mobman/dynamics/whole_body_reduced_dynamics.hpp"
#include "mobman/dynamics/whole_body_rnea.hpp"

namespace mobman::py_bind {
namespace {

using In = std::pair<py::handle, const char*>;

// f(x_0, ..., out) over K batched whole-body inputs of the given widths.
template <size_t K, class F>
Array map_whole_body(const std::array<int, K>& widths, const std::array<In, K>& in, std::vector<py::ssize_t> out_shape,
                     F&& f) {
  return map_states(as_states<K>(widths, in), in, out_shape, kDynamicsDomain, std::forward<F>(f));
}

template <class Matrix>
void write_rows(const Matrix& M, double* o) {
  for (Eigen::Index r = 0; r < M.rows(); ++r)
    for (Eigen::Index c = 0; c < M.cols(); ++c) *o++ = M(r, c);
}

}  // namespace

void expose_whole_body_dynamics(PyMobileManipulator& mm) {
  mm.def(
        "mass_matrix",
        [](const MobileManipulator& m, py::handle q) {
          const int n = m.configuration_size();
          return map_whole_body<1>({n}, {{{q, "q"}}}, {n, n}, [&](const auto& qk, double* o) {
            WholeBodyMassMatrix M;
            whole_body_mass_matrix(m, qk, M);
            write_rows(M, o);
          });
        },
        py::arg("q"),
        "Mass matrix M(q_a) of the coupled dynamics over nu = [v_x, v_y, omega, qd_a] (the base's body-frame "
        "velocity of B's origin, its yaw rate, the joint rates): q (..., 3 + dof) -> (..., 3 + dof, 3 + dof).")
      .def(
          "inverse_dynamics",
          [](const MobileManipulator& m, py::handle q, py::handle nu, py::handle nud) {
            const int n = m.configuration_size();
            return map_whole_body<3>({n, n, n}, {{{q, "q"}, {nu, "nu"}, {nud, "nud"}}}, {n},
                                     [&](const auto& qk, const auto& v, const auto& a, double* o) {
                                       WholeBodyVelocity tau;
                                       whole_body_rnea(m, qk, v, a, tau);
                                       Eigen::Map<Eigen::VectorXd>(o, n) = tau;
                                     });
          },
          py::arg("q"), py::arg("nu"), py::arg("nud"),
          "tau = M nud + h: the ground's force along B's x, y and moment about its vertical axis on the base "
          "[N, N, N m], then the joint torques [N m] (no friction): (..., 3 + dof).")
      .def(
          "forward_dynamics",
          [](const MobileManipulator& m, py::handle q, py::handle nu, py::handle tau) {
            const int n = m.configuration_size();
            return map_whole_body<3>({n, n, n}, {{{q, "q"}, {nu, "nu"}, {tau, "tau"}}}, {n},
                                     [&](const auto& qk, const auto& v, const auto& t, double* o) {
                                       WholeBodyVelocity nud;
                                       const bool ok = whole_body_forward_dynamics(m, qk, v, t, nud);
                                       Eigen::Map<Eigen::VectorXd>(o, n) = ok ? nud : WholeBodyVelocity::Constant(n, NAN);
                                     });
          },
          py::arg("q"), py::arg("nu"), py::arg("tau"),
          "nud = M^-1 (tau - h): the coupled model's acceleration under generalized forces tau (..., 3 + dof) "
          "(planar forces on the base [N, N, N m] and joint torques [N m], friction included by the caller).")
      .def(
          "nonlinear_effects",
          [](const MobileManipulator& m, py::handle q, py::handle nu) {
            const int n = m.configuration_size();
            return map_whole_body<2>({n, n}, {{{q, "q"}, {nu, "nu"}}}, {n},
                                     [&](const auto& qk, const auto& v, double* o) {
                                       WholeBodyVelocity h;
                                       whole_body_nonlinear_effects(m, qk, v, h);
                                       Eigen::Map<Eigen::VectorXd>(o, n) = h;
                                     });
          },
          py::arg("q"), py::arg("nu"), "h(q_a, nu) = C nu + g: inverse_dynamics at nud = 0, (..., 3 + dof).")
      .def(
          "reaction_wrench",
          [](const MobileManipulator& m, py::handle q, py::handle nu, py::handle nud) {
            const int n = m.configuration_size();
            return map_whole_body<3>({n, n, n}, {{{q, "q"}, {nu, "nu"}, {nud, "nud"}}}, {6},
                                     [&](const auto& qk, const auto& v, const auto& a, double* o) {
                                       WholeBodyVelocity tau;
                                       WholeBodyWrenches w;
                                       whole_body_rnea(m, qk, v, a, tau, w);
                                       Eigen::Map<Eigen::Vector3d>{o} = w.mount.f;
                                       Eigen::Map<Eigen::Vector3d>(o + 3) = w.mount.n;
                                     });
          },
          py::arg("q"), py::arg("nu"), py::arg("nud"),
          "Wrench exerted by the arm on the base at the mount: (..., 6) = force [N] and moment [N m] about the "
          "origin of the arm's base frame A, in A's axes (a force-torque sensor between them).")
      .def(
          "_support",
          [](const MobileManipulator& m, py::handle q, py::handle nu, py::handle nud) {
            const int n = m.configuration_size();
            return map_whole_body<3>({n, n, n}, {{{q, "q"}, {nu, "nu"}, {nud, "nud"}}}, {12},
                                     [&](const auto& qk, const auto& v, const auto& a, double* o) {
                                       WholeBodyVelocity tau;
                                       WholeBodyWrenches w;
                                       whole_body_rnea(m, qk, v, a, tau, w);
                                       const WheelLoads L = wheel_loads(m.base(), w.support);
                                       for (int i = 0; i < 4; ++i) o[i] = L.normal(i), o[4 + i] = (L.lifted >> i) & 1;
                                       o[8] = L.zmp.x(), o[9] = L.zmp.y();
                                       const bool airborne = L.lifted == 0xF && !std::isfinite(L.margin);
                                       o[10] = airborne ? 0.0 : L.margin;  // -inf restored in Python
                                       o[11] = airborne;
                                     });
          },
          py::arg("q"), py::arg("nu"), py::arg("nud"),
          "(..., 12): wheel loads N_1..N_4 [N], lifted flags (4), ZMP (x, y) in B [m], margin [m] (0 when "
          "airborne), airborne flag (mobman.MobileManipulator.support).")
      .def(
          "_effective_base_parameters",
          [](const MobileManipulator& m, py::handle q_a, py::handle qd_a) {
            const int n = m.arm_dof();
            return map_whole_body<2>({n, n}, {{{q_a, "q_a"}, {qd_a, "qd_a"}}}, {7},
                                     [&](const auto& qk, const auto& vk, double* o) {
                                       const EffectiveBaseParameters p = effective_base_parameters(m, qk, vk);
                                       o[0] = p.mass;
                                       Eigen::Map<Eigen::Vector3d>(o + 1) = p.com;
                                       o[4] = p.yaw_inertia, o[5] = p.yaw_inertia_about_com, o[6] = p.yaw_inertia_rate;
                                     });
          },
          py::arg("q_a"), py::arg("qd_a"),
          "(..., 7): mass [kg], CoM (3,) in B [m], yaw inertia about B's vertical axis and about the CoM's "
          "[kg m^2], its rate [kg m^2/s] (mobman.MobileManipulator.effective_base_parameters).")
      .def(
          "_reduced_dynamics",
          [](const MobileManipulator& m, py::handle q, py::handle eta, py::handle eta_dot) {
            const int nq = m.configuration_size(), ne = m.input_size();
            return map_whole_body<3>({nq, ne, ne}, {{{q, "q"}, {eta, "eta"}, {eta_dot, "eta_dot"}}},
                                     {2 * ne * ne + 2 * ne},
                                     [&](const auto& qk, const auto& e, const auto& ed, double* o) {
                                       WholeBodyReducedDynamics d;
                                       whole_body_reduced_dynamics(m, qk, e, ed, d);
                                       write_rows(d.M, o);
                                       o += ne * ne;
                                       write_rows(d.C_eta, o);
                                       write_rows(d.R, o + ne);
                                       write_rows(d.B, o + 2 * ne);
                                     });
          },
          py::arg("q"), py::arg("eta"), py::arg("eta_dot"),
          "(..., 2 n^2 + 2 n), n = 2 + dof: Mbar, Cbar eta, Rbar, Bbar packed by rows "
          "(mobman.MobileManipulator.reduced_dynamics).")
      .def(
          "constrained_velocity",
          [](const MobileManipulator& m, py::handle eta) {
            const int n = m.configuration_size();
            return map_whole_body<1>({m.input_size()}, {{{eta, "eta"}}}, {n}, [&](const auto& e, double* o) {
              WholeBodyVelocity nu;
              constrained_velocity(m, e, nu);
              Eigen::Map<Eigen::VectorXd>(o, n) = nu;
            });
          },
          py::arg("eta"),
          "nu = [v, -x_ICR omega, omega, qd_a] of eta = [v, omega, qd_a]: the coupled model's velocity of a base "
          "that obeys the skid-steer constraint (3.87).");
}

}  // namespace mobman::py_bind
