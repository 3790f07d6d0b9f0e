// Forward kinematics, joint frames, Jacobian, centre of mass.
#include <cstring>

#include "expose.hpp"
#include "mobman/kinematics/center_of_mass.hpp"
#include "mobman/kinematics/jacobian.hpp"
#include "mobman/kinematics/manipulability.hpp"
#include "mobman/kinematics/whole_body_forward_kinematics.hpp"
#include "mobman/kinematics/whole_body_jacobian.hpp"

namespace mobman::py_bind {
namespace {

void write_pose(const Pose& P, double* o) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) o[4 * r + c] = P.R(r, c);
    o[4 * r + 3] = P.p(r);
  }
  o[12] = o[13] = o[14] = 0.0;
  o[15] = 1.0;
}

JacobianFrame parse_frame(const std::string& f) {
  if (f == "base") return JacobianFrame::kBase;
  if (f == "ee" || f == "tip") return JacobianFrame::kTip;
  throw py::value_error("frame: expected 'base' or 'ee', got '" + f + "'");
}

// f(q, out) over a batch of whole-body configurations q (..., 3 + dof).
template <class F>
Array map_whole_body(const MobileManipulator& mm, py::handle q, ShapeRef out_shape, F&& f) {
  const std::array<std::pair<py::handle, const char*>, 1> in{{{q, "q"}}};
  return map_states(as_states<1>({mm.configuration_size()}, in),
                    in, std::vector<py::ssize_t>(out_shape.data, out_shape.data + out_shape.size), kKinematicsDomain,
                    std::forward<F>(f));
}

// f(q, eta, out) over batches of (q (..., 3 + dof), eta (..., 2 + dof)).
template <class F>
Array map_whole_body_motion(const MobileManipulator& mm, py::handle q, py::handle eta, ShapeRef out_shape, F&& f) {
  const std::array<std::pair<py::handle, const char*>, 2> in{{{q, "q"}, {eta, "eta"}}};
  return map_states(as_states<2>({mm.configuration_size(), mm.input_size()}, in), in,
                    std::vector<py::ssize_t>(out_shape.data, out_shape.data + out_shape.size), kKinematicsDomain,
                    std::forward<F>(f));
}

void expose_whole_body_kinematics(PyMobileManipulator& mm) {
  mm.def(
        "fk",
        [](const MobileManipulator& m, py::handle q) {
          return map_whole_body(m, q, {4, 4}, [&](const auto& qk, double* o) {
            write_pose(whole_body_forward_kinematics(m, qk), o);
          });
        },
        py::arg("q"),
        "End-effector (the arm's flange) pose in the world (3.133): q (..., 3 + dof) = [x, y, beta, q_a] "
        "[m, m, rad, rad] -> (..., 4, 4).")
      .def(
          "task_vector",
          [](const MobileManipulator& m, py::handle q) {
            return map_whole_body(m, q, {6}, [&](const auto& qk, double* o) {
              Eigen::Map<Vector6d>{o} = task_vector(whole_body_forward_kinematics(m, qk));
            });
          },
          py::arg("q"),
          "The seed's xi (3.131): (..., 6) = end-effector position [m] and roll, pitch, yaw [rad] of "
          "R = Rz(yaw) Ry(pitch) Rx(roll) (docs/seed-errata.md), pitch in [-pi/2, pi/2].")
      .def(
          "jacobian",
          [](const MobileManipulator& m, py::handle q) {
            const int n = m.input_size();
            return map_whole_body(m, q, {6, n}, [&](const auto& qk, double* o) {
              WholeBodyJacobian Jn;
              whole_body_jacobian(m, qk, Jn);
              Eigen::Map<Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor>>(o, 6, n) = Jn;
            });
          },
          py::arg("q"),
          "J_n (3.138): (..., 6, 2 + dof), xi' = J_n eta with eta = [v, omega, qd_a]; rows the end-effector "
          "origin's velocity [m/s] and the angular velocity [rad/s], world coordinates.")
      .def(
          "holonomic_jacobian",
          [](const MobileManipulator& m, py::handle q) {
            const int n = m.configuration_size();
            return map_whole_body(m, q, {6, n}, [&](const auto& qk, double* o) {
              HolonomicJacobian J;
              holonomic_jacobian(m, qk, J);
              Eigen::Map<Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor>>(o, 6, n) = J;
            });
          },
          py::arg("q"),
          "J: (..., 6, 3 + dof) over q' = [x', y', beta', qd_a], world coordinates; J_n = J blkdiag(S, I).")
      .def(
          "configuration_rate",
          [](const MobileManipulator& m, py::handle q, py::handle eta) {
            return map_whole_body_motion(m, q, eta, {m.configuration_size()},
                                         [&](const auto& qk, const auto& ek, double* o) {
                                           WholeBodyConfiguration r;
                                           configuration_rate(m, qk, ek, r);
                                           std::memcpy(o, r.data(), sizeof(double) * static_cast<size_t>(r.size()));
                                         });
          },
          py::arg("q"), py::arg("eta"),
          "q' = blkdiag(S(beta), I) eta: (..., 3 + dof), with S the skid-steer velocity map (3.91) (lateral body "
          "velocity -x_ICR omega; the seed's G of (3.135) at x_ICR = 0).")
      .def(
          "jacobian_derivative_times_eta",
          [](const MobileManipulator& m, py::handle q, py::handle eta) {
            return map_whole_body_motion(m, q, eta, {6}, [&](const auto& qk, const auto& ek, double* o) {
              Eigen::Map<Vector6d>{o} = whole_body_jacobian_derivative_times_velocity(m, qk, ek);
            });
          },
          py::arg("q"), py::arg("eta"),
          "J_n' eta: (..., 6), the end-effector's acceleration [m/s^2, rad/s^2] (world, its origin) at eta' = 0, "
          "so that xi'' = J_n eta' + J_n' eta.");
}

}  // namespace

void expose_kinematics(PyArm& arm, PyMobileManipulator& mm) {
  expose_whole_body_kinematics(mm);
  arm.def(
         "fk",
         [](const ArmModel& a, py::handle q) {
           return map_configurations(a, q, "q", {4, 4}, kKinematicsDomain, [&](const auto& qk, double* o) {
             write_pose(forward_kinematics(a, qk), o);
           });
         },
         py::arg("q"),
         "Tip (flange) pose in the base frame: q (..., dof) [rad] -> (..., 4, 4) homogeneous transforms [m].")
      .def(
          "frames",
          [](const ArmModel& a, py::handle q) {
            const int n = a.dof();
            return map_configurations(a, q, "q", {n + 1, 4, 4}, kKinematicsDomain, [&](const auto& qk, double* o) {
              FrameArray F;
              joint_frames(a, qk, F);
              for (int i = 0; i <= n; ++i) write_pose(F[static_cast<size_t>(i)], o + 16 * i);
            });
          },
          py::arg("q"),
          "Every joint frame and the tip in the base frame: q (..., dof) -> (..., dof+1, 4, 4). Frame i < dof is "
          "joint i+1's frame (z along its axis; DH frame i for a DH model), frame dof the flange.")
      .def(
          "jacobian",
          [](const ArmModel& a, py::handle q, const std::string& frame) {
            const JacobianFrame f = parse_frame(frame);
            const int n = a.dof();
            return map_configurations(a, q, "q", {6, n}, kKinematicsDomain, [&](const auto& qk, double* o) {
              Jacobian J;
              jacobian(a, qk, J, f);
              Eigen::Map<Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor>>(o, 6, n) = J;
            });
          },
          py::arg("q"), py::arg("frame") = "base",
          "Geometric Jacobian (..., 6, dof) of the flange: rows v_x, v_y, v_z [m/s per rad/s] of the flange origin "
          "and w_x, w_y, w_z, in base-frame coordinates (frame='base') or flange-frame coordinates (frame='ee').")
      .def(
          "com",
          [](const ArmModel& a, py::handle q) {
            return map_configurations(a, q, "q", {3}, kKinematicsDomain, [&](const auto& qk, double* o) {
              const Eigen::Vector3d c = center_of_mass(a, qk);
              std::memcpy(o, c.data(), 3 * sizeof(double));
            });
          },
          py::arg("q"), "Whole-arm centre of mass in the base frame (seed 3.15-3.22): (..., dof) -> (..., 3) [m].")
      .def(
          "manipulability",
          [](const ArmModel& a, py::handle q) {
            return map_configurations(a, q, "q", {}, kKinematicsDomain,
                                      [&](const auto& qk, double* o) { *o = manipulability(a, qk); });
          },
          py::arg("q"),
          "Yoshikawa's manipulability (..., ): the product of the Jacobian's singular values, sqrt(det(J J^T)) "
          "for dof >= 6.")
      .def(
          "manipulability_gradient",
          [](const ArmModel& a, py::handle q) {
            const int n = a.dof();
            return map_configurations(a, q, "q", {n}, kKinematicsDomain, [&](const auto& qk, double* o) {
              VectorJ g;
              manipulability_gradient(a, qk, g);
              std::memcpy(o, g.data(), sizeof(double) * static_cast<size_t>(n));
            });
          },
          py::arg("q"), "d manipulability / dq: (..., dof) [1/rad].");
}

}  // namespace mobman::py_bind
