// Rigid-body dynamics of the arm (seed 3.23-3.58, 3.141-3.145): inverse and
// forward dynamics, mass and Coriolis matrices, gravity, friction, energy,
// linearisation, regressor. Every method takes batches (leading dimensions).
#include <cstring>

#include "expose.hpp"
#include "mobman/dynamics/coriolis_matrix.hpp"
#include "mobman/dynamics/energy.hpp"
#include "mobman/dynamics/forward_dynamics.hpp"
#include "mobman/dynamics/friction.hpp"
#include "mobman/dynamics/gravity.hpp"
#include "mobman/dynamics/linearization.hpp"
#include "mobman/dynamics/mass_matrix.hpp"
#include "mobman/dynamics/nonlinear_effects.hpp"
#include "mobman/dynamics/regressor.hpp"
#include "mobman/dynamics/rnea_derivatives.hpp"

namespace mobman::py_bind {
namespace {

// One fixed (unbatched) vector of `size` numbers, or `fallback` when None.
template <int Size>
Eigen::Matrix<double, Size, 1> fixed_vector(py::handle h, const char* name, const Eigen::Matrix<double, Size, 1>& fallback) {
  if (h.is_none()) return fallback;
  const Batch b = as_batch(h, name, {Size});
  if (!b.batch_shape.empty())
    throw py::value_error(std::string(name) + ": expected shape (" + std::to_string(Size) + ",), got " + shape_str(b.array));
  return Eigen::Map<const Eigen::Matrix<double, Size, 1>>(b.array.data());
}

// gravity (3,) [m/s^2] and the base's velocity and spatial acceleration, each
// (6,) = (linear, angular) in the base frame (BaseMotion).
Environment environment(py::handle gravity, py::handle base_velocity, py::handle base_acceleration) {
  Environment env;
  env.gravity = fixed_vector<3>(gravity, "gravity", kStandardGravity);
  using V6 = Eigen::Matrix<double, 6, 1>;
  const V6 v = fixed_vector<6>(base_velocity, "base_velocity", V6::Zero());
  const V6 a = fixed_vector<6>(base_acceleration, "base_acceleration", V6::Zero());
  env.base.linear_velocity = v.head<3>();
  env.base.angular_velocity = v.tail<3>();
  env.base.linear_acceleration = a.head<3>();
  env.base.angular_acceleration = a.tail<3>();
  return env;
}

template <class Mat>
void write_row_major(const Mat& M, double* o) {
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(o, M.rows(), M.cols()) = M;
}

void write_vector(const VectorJ& v, double* o) { std::memcpy(o, v.data(), sizeof(double) * static_cast<size_t>(v.size())); }

// The finiteness check of outputs computed together (map_states' for several outputs).
void check_outputs(std::initializer_list<Array> outputs, const char* inputs) {
  for (const Array& o : outputs) check_finite_output(o, inputs, kDynamicsDomain);
}

FrictionModel friction_model(bool smooth) { return smooth ? FrictionModel::kSmooth : FrictionModel::kExact; }

const char* kEnvDoc =
    " gravity: (3,) [m/s^2] in the base frame (default (0, 0, -9.81)); base_velocity, base_acceleration: (6,) "
    "(linear, angular) twist of the base and its time derivative in base-frame coordinates (the spatial "
    "acceleration: linear part = a_origin - omega x v_origin), default 0 (fixed base).";

std::string doc(const std::string& s, bool env = true) { return env ? s + kEnvDoc : s; }

}  // namespace

void expose_dynamics(PyArm& arm) {
  arm.def(
         "rnea",
         [](const ArmModel& a, py::handle q, py::handle qd, py::handle qdd, py::handle g, py::handle bv,
            py::handle ba) {
           const Environment env = environment(g, bv, ba);
           return map_states<3>(a, {{{q, "q"}, {qd, "qd"}, {qdd, "qdd"}}}, {a.dof()}, kDynamicsDomain,
                                [&](const auto& x, const auto& v, const auto& acc, double* o) {
                                  VectorJ tau;
                                  rnea(a, x, v, acc, tau, env);
                                  write_vector(tau, o);
                                });
         },
         py::arg("q"), py::arg("qd"), py::arg("qdd"), py::kw_only(), py::arg("gravity") = py::none(),
         py::arg("base_velocity") = py::none(), py::arg("base_acceleration") = py::none(),
         doc("Inverse dynamics (RNEA): joint torques tau = M qdd + C qd + g [N m] (seed 3.51, no friction), "
             "q, qd, qdd (..., dof) [rad, rad/s, rad/s^2] -> (..., dof).")
             .c_str())
      .def(
          "mass_matrix",
          [](const ArmModel& a, py::handle q) {
            return map_configurations(a, q, "q", {a.dof(), a.dof()}, kDynamicsDomain, [&](const auto& x, double* o) {
              MatrixJ M;
              mass_matrix(a, x, M);
              write_row_major(M, o);
            });
          },
          py::arg("q"), "Joint-space mass matrix M(q) (seed 3.36), CRBA, full symmetric: (..., dof) -> (..., dof, dof) [kg m^2].")
      .def(
          "coriolis_matrix",
          [](const ArmModel& a, py::handle q, py::handle qd) {
            return map_states<2>(a, {{{q, "q"}, {qd, "qd"}}}, {a.dof(), a.dof()}, kDynamicsDomain,
                                 [&](const auto& x, const auto& v, double* o) {
                                   MatrixJ C;
                                   coriolis_matrix(a, x, v, C);
                                   write_row_major(C, o);
                                 });
          },
          py::arg("q"), py::arg("qd"),
          "Coriolis matrix C(q, qd) of the Christoffel form (seed 3.48, 3.53; Mdot - 2C skew-symmetric), fixed "
          "base: (..., dof) x2 -> (..., dof, dof).")
      .def(
          "gravity",
          [](const ArmModel& a, py::handle q, py::handle g) {
            const Eigen::Vector3d gv = fixed_vector<3>(g, "gravity", kStandardGravity);
            return map_configurations(a, q, "q", {a.dof()}, kDynamicsDomain, [&](const auto& x, double* o) {
              VectorJ t;
              gravity(a, x, t, gv);
              write_vector(t, o);
            });
          },
          py::arg("q"), py::kw_only(), py::arg("gravity") = py::none(),
          "Generalised gravity g(q) = dP/dq (seed 3.49) [N m]: (..., dof) -> (..., dof); gravity (3,) [m/s^2] in the "
          "base frame, default (0, 0, -9.81).")
      .def(
          "nonlinear_effects",
          [](const ArmModel& a, py::handle q, py::handle qd, py::handle g, py::handle bv, py::handle ba) {
            const Environment env = environment(g, bv, ba);
            return map_states<2>(a, {{{q, "q"}, {qd, "qd"}}}, {a.dof()}, kDynamicsDomain, [&](const auto& x, const auto& v, double* o) {
              VectorJ h;
              nonlinear_effects(a, x, v, h, env);
              write_vector(h, o);
            });
          },
          py::arg("q"), py::arg("qd"), py::kw_only(), py::arg("gravity") = py::none(),
          py::arg("base_velocity") = py::none(), py::arg("base_acceleration") = py::none(),
          doc("C(q, qd) qd + g(q) (and the base-motion terms) [N m]: (..., dof) x2 -> (..., dof).").c_str())
      .def(
          "friction",
          [](const ArmModel& a, py::handle qd, bool smooth) {
            const FrictionModel fm = friction_model(smooth);
            return map_configurations(a, qd, "qd", {a.dof()}, kDynamicsDomain, [&](const auto& v, double* o) {
              VectorJ F;
              friction(a, v, F, fm);
              write_vector(F, o);
            });
          },
          py::arg("qd"), py::kw_only(), py::arg("smooth") = false,
          "Joint friction torques F(qd) (seed 3.57) [N m] opposing the motion: (..., dof) -> (..., dof). smooth=True "
          "replaces sgn(qd) by tanh(qd / smoothing_velocity) (for simulation).")
      .def(
          "forward_dynamics",
          [](const ArmModel& a, py::handle q, py::handle qd, py::handle tau, const std::string& method, py::handle g,
             py::handle bv, py::handle ba) {
            const Environment env = environment(g, bv, ba);
            if (method != "aba" && method != "cholesky" && method != "default")
              throw py::value_error("method: expected 'default', 'aba' or 'cholesky', got '" + method + "'");
            const bool chol = method == "cholesky";
            return map_states<3>(a, {{{q, "q"}, {qd, "qd"}, {tau, "tau"}}}, {a.dof()}, kDynamicsDomain,
                                 [&](const auto& x, const auto& v, const auto& t, double* o) {
                                   VectorJ qdd;
                                   if (chol)
                                     forward_dynamics_cholesky(a, x, v, t, qdd, env);
                                   else if (method == "aba")
                                     forward_dynamics_aba(a, x, v, t, qdd, env);
                                   else
                                     forward_dynamics(a, x, v, t, qdd, env);
                                   write_vector(qdd, o);
                                 });
          },
          py::arg("q"), py::arg("qd"), py::arg("tau"), py::kw_only(), py::arg("method") = "default",
          py::arg("gravity") = py::none(), py::arg("base_velocity") = py::none(),
          py::arg("base_acceleration") = py::none(),
          doc("Forward dynamics: joint accelerations qdd = M^-1 (tau - C qd - g) [rad/s^2] of the rigid arm (friction "
              "not included: pass tau - arm.friction(qd)): (..., dof) x3 -> (..., dof). method: 'default' (= 'cholesky' "
              "up to 7 joints, the faster there, bench/RESULTS.md; 'aba' for longer chains), 'aba' or 'cholesky'.")
              .c_str())
      .def(
          "energy",
          [](const ArmModel& a, py::handle q, py::handle qd, py::handle g, py::handle bv) {
            const Environment env = environment(g, bv, py::none());
            const StateBatch<2> s = as_states<2>(a, {{{q, "q"}, {qd, "qd"}}});
            Array T = new_output(s.batch_shape(), {}), P = new_output(s.batch_shape(), {});
            double *t = T.mutable_data(), *p = P.mutable_data();
            {
              const ReleaseGilFor unlocked(s.count());
              for (py::ssize_t k = 0; k < s.count(); ++k) {
                t[k] = kinetic_energy(a, s.item(0, k), s.item(1, k), env.base);
                p[k] = potential_energy(a, s.item(0, k), env.gravity);
              }
            }
            check_outputs({T, P}, "q, qd");
            return py::make_tuple(T, P);
          },
          py::arg("q"), py::arg("qd"), py::kw_only(), py::arg("gravity") = py::none(),
          py::arg("base_velocity") = py::none(),
          "(kinetic, potential) energy [J] of the links (seed 3.35, 3.38), each of the batch shape: kinetic "
          "1/2 qd^T M qd (plus the base's velocity, base_velocity (6,) = (linear, angular)), potential "
          "-sum m_i g . c_i with the CoMs c_i in the base frame (zero at the base origin).")
      .def(
          "rnea_derivatives",
          [](const ArmModel& a, py::handle q, py::handle qd, py::handle qdd, py::handle g, py::handle bv,
             py::handle ba) {
            const Environment env = environment(g, bv, ba);
            const StateBatch<3> s = as_states<3>(a, {{{q, "q"}, {qd, "qd"}, {qdd, "qdd"}}});
            const int n = a.dof();
            Array Dq = new_output(s.batch_shape(), {n, n}), Dv = new_output(s.batch_shape(), {n, n});
            double *dq_out = Dq.mutable_data(), *dv_out = Dv.mutable_data();
            {
              const ReleaseGilFor unlocked(s.count());
              for (py::ssize_t k = 0; k < s.count(); ++k) {
                MatrixJ dq, dv, M;
                rnea_derivatives(a, s.item(0, k), s.item(1, k), s.item(2, k), dq, dv, M, env);
                write_row_major(dq, dq_out + k * n * n);
                write_row_major(dv, dv_out + k * n * n);
              }
            }
            check_outputs({Dq, Dv}, "q, qd, qdd");
            return py::make_tuple(Dq, Dv);
          },
          py::arg("q"), py::arg("qd"), py::arg("qdd"), py::kw_only(), py::arg("gravity") = py::none(),
          py::arg("base_velocity") = py::none(), py::arg("base_acceleration") = py::none(),
          doc("Analytical (dtau/dq, dtau/dqd) of the RNEA (seed 3.142), each (..., dof, dof); dtau/dqdd is "
              "mass_matrix(q).")
              .c_str())
      .def(
          "linearize",
          [](const ArmModel& a, py::handle q, py::handle qd, py::handle qdd, py::handle fr, py::handle g,
             py::handle bv, py::handle ba) {
            const Environment env = environment(g, bv, ba);
            std::optional<FrictionModel> fm;
            if (!fr.is_none()) {
              const std::string f = py::str(fr);
              if (f != "smooth" && f != "exact")
                throw py::value_error("friction: expected None, 'smooth' or 'exact', got '" + f + "'");
              fm = friction_model(f == "smooth");
            }
            const StateBatch<3> s = as_states<3>(a, {{{q, "q"}, {qd, "qd"}, {qdd, "qdd"}}});
            const int n = a.dof();
            Array A = new_output(s.batch_shape(), {2 * n, 2 * n}), B = new_output(s.batch_shape(), {2 * n, n});
            double *a_out = A.mutable_data(), *b_out = B.mutable_data();
            {
              const ReleaseGilFor unlocked(s.count());
              for (py::ssize_t k = 0; k < s.count(); ++k) {
                StateMatrix Ak;
                InputMatrix Bk;
                linearize(a, s.item(0, k), s.item(1, k), s.item(2, k), Ak, Bk, env, fm);
                write_row_major(Ak, a_out + k * 4 * n * n);
                write_row_major(Bk, b_out + k * 2 * n * n);
              }
            }
            check_outputs({A, B}, "q, qd, qdd");
            return py::make_tuple(A, B);
          },
          py::arg("q"), py::arg("qd"), py::arg("qdd"), py::kw_only(), py::arg("friction") = py::none(),
          py::arg("gravity") = py::none(), py::arg("base_velocity") = py::none(),
          py::arg("base_acceleration") = py::none(),
          doc("State-space linearisation (seed 3.145) about (q, qd, qdd), x = [q; qd], u = tau: returns (A, B), "
              "A (..., 2 dof, 2 dof) = [[0, I], [-M^-1 dtau/dq, -M^-1 dtau/dqd]], B (..., 2 dof, dof) = [[0], [M^-1]]. "
              "friction: None (rigid body), 'smooth' or 'exact' adds dF/dqd to dtau/dqd.")
              .c_str())
      .def(
          "regressor",
          [](const ArmModel& a, py::handle q, py::handle qd, py::handle qdd, bool smooth, py::handle g,
             py::handle bv, py::handle ba) {
            const Environment env = environment(g, bv, ba);
            const FrictionModel fm = friction_model(smooth);
            const int n = a.dof();
            return map_states<3>(a, {{{q, "q"}, {qd, "qd"}, {qdd, "qdd"}}}, {n, kParametersPerJoint * n}, kDynamicsDomain,
                                 [&](const auto& x, const auto& v, const auto& acc, double* o) {
                                   RegressorMatrix Y;
                                   regressor(a, x, v, acc, Y, env, fm);
                                   write_row_major(Y, o);
                                 });
          },
          py::arg("q"), py::arg("qd"), py::arg("qdd"), py::kw_only(), py::arg("smooth") = false,
          py::arg("gravity") = py::none(), py::arg("base_velocity") = py::none(),
          py::arg("base_acceleration") = py::none(),
          doc("Regressor Y (..., dof, 13 dof) with Y @ arm.dynamic_parameters() = rnea + friction (seed 3.56): "
              "columns 10 i .. 10 i + 9 link i's inertial parameters (Pinocchio's order, first 10 dof columns = "
              "Pinocchio's joint torque regressor), then 3 friction columns per joint (b_v, b_d, b_s).")
              .c_str())
      .def(
          "dynamic_parameters",
          [](const ArmModel& a) {
            const ParameterVector pi = dynamic_parameters(a);
            Array out(std::vector<py::ssize_t>{pi.size()});
            std::memcpy(out.mutable_data(), pi.data(), sizeof(double) * static_cast<size_t>(pi.size()));
            return out;
          },
          "Parameter vector pi (13 dof,) of the regressor: per link m, m c_x, m c_y, m c_z, I_xx, I_xy, I_yy, I_xz, "
          "I_yz, I_zz (inertia about the link-frame origin, link axes; Pinocchio's dynamic parameters), then per "
          "joint viscous, coulomb, static friction.")
      .def(
          "inertial_parameters",
          [](const ArmModel& a) {
            const ParameterVector pi = dynamic_parameters(a);
            const py::ssize_t m = kInertialParameters * a.dof();
            Array out(std::vector<py::ssize_t>{m});
            std::memcpy(out.mutable_data(), pi.data(), sizeof(double) * static_cast<size_t>(m));
            return out;
          },
          "The first 10 dof entries of dynamic_parameters(): the links' standard inertial parameters.");
}

}  // namespace mobman::py_bind
