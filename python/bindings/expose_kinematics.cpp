// Forward kinematics, joint frames, Jacobian, centre of mass.
#include <cstring>

#include "expose.hpp"
#include "mobman/kinematics/center_of_mass.hpp"
#include "mobman/kinematics/jacobian.hpp"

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

}  // namespace

void expose_kinematics(PyArm& arm) {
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
          py::arg("q"), "Whole-arm centre of mass in the base frame (seed 3.15-3.22): (..., dof) -> (..., 3) [m].");
}

}  // namespace mobman::py_bind
