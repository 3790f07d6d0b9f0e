// Closed-form SRS inverse kinematics (ik, ik_nearest, arm_angle,
// arm_angle_intervals). The solver is built once per model and kept in a small
// cache keyed by the model's address and checked against the model's
// placements and limits, so a new model at a recycled address is never
// served a stale solver.
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <sstream>

#include "expose.hpp"
#include "mobman/kinematics/ik_srs.hpp"

namespace mobman::py_bind {
namespace {

std::vector<double> signature(const ArmModel& m) {
  std::vector<double> s;
  s.reserve(8 * 12 + 14);
  auto pose = [&](const Pose& P) {
    s.insert(s.end(), P.R.data(), P.R.data() + 9);
    s.insert(s.end(), P.p.data(), P.p.data() + 3);
  };
  for (const Joint& j : m.joints()) {
    pose(j.placement);
    s.push_back(j.limits.lower);
    s.push_back(j.limits.upper);
  }
  pose(m.tip_placement());
  return s;
}

struct CacheEntry {
  const ArmModel* model = nullptr;
  std::vector<double> signature;
  std::shared_ptr<const SrsIk> solver;  // null: not an SRS chain, see error
  std::string error;
};

// The GIL serialises access. Eight entries: a handful of arms per program.
const SrsIk& solver_for(const ArmModel& m) {
  static std::vector<CacheEntry> cache;
  static size_t next = 0;
  const std::vector<double> sig = signature(m);
  for (const CacheEntry& e : cache) {
    if (e.model != &m || e.signature != sig) continue;
    if (!e.solver) throw py::value_error(e.error);
    return *e.solver;
  }
  CacheEntry e{&m, sig, nullptr, ""};
  try {
    e.solver = std::make_shared<const SrsIk>(m);
  } catch (const ModelError& err) {
    e.error = "arm '" + m.name() + "': " + err.what();
  }
  if (cache.size() < 8) {
    cache.push_back(e);
  } else {
    cache[next] = e;
    next = (next + 1) % cache.size();
  }
  if (!e.solver) throw py::value_error(e.error);
  return *e.solver;
}

Vector7d vector7_arg(py::handle h, const char* name) {
  const Batch b = as_batch(h, name, {7});
  if (!b.batch_shape.empty()) throw py::value_error(std::string(name) + ": expected shape (7,), got " + shape_str(b.array));
  return Eigen::Map<const Vector7d>(b.array.data());
}

[[noreturn]] void fail(IkStatus s, double out_of_reach) {
  std::ostringstream m;
  m << "T: " << to_string(s);
  if (s == IkStatus::kTooFar || s == IkStatus::kTooClose) m << " by " << out_of_reach << " m";
  throw py::value_error(m.str());
}

}  // namespace

Pose pose_arg(py::handle h, const char* name) {
  const Batch b = as_batch(h, name, {4, 4});
  if (!b.batch_shape.empty())
    throw py::value_error(std::string(name) + ": expected one pose of shape (4,4), got " + shape_str(b.array));
  const Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>> T(b.array.data());
  const double bottom = (T.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff();
  if (bottom > 1e-9) throw py::value_error(std::string(name) + ": the last row must be [0, 0, 0, 1]");
  Pose P;
  P.R = T.topLeftCorner<3, 3>();
  P.p = T.topRightCorner<3, 1>();
  const double orth = (P.R.transpose() * P.R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orth > 1e-9 || P.R.determinant() < 0.0) {
    std::ostringstream s;
    s << name << ": the rotation block must be a proper rotation (orthonormal within 1e-9, det +1); "
      << "orthonormality error " << orth << ", det " << P.R.determinant();
    throw py::value_error(s.str());
  }
  return P;
}


void expose_ik(PyArm& arm) {
  arm.def(
         "ik",
         [](const ArmModel& a, py::handle T, const RealArg& psi) {
           const SrsIk& s = solver_for(a);
           const Pose P = pose_arg(T, "T");
           const double ps = real(psi, "psi");
           SrsIkResult r;
           s.ik(P, ps, r);
           if (r.status != IkStatus::kOk) fail(r.status, r.out_of_reach);
           Array Q(std::vector<py::ssize_t>{r.count, 7});
           py::array_t<bool> ok(r.count);
           for (int k = 0; k < r.count; ++k) {
             std::copy(r.q[k].data(), r.q[k].data() + 7, Q.mutable_data() + 7 * k);
             ok.mutable_data()[k] = r.within_limits[k];
           }
           return py::make_tuple(Q, ok);
         },
         py::arg("T"), py::arg("psi"),
         "Closed-form inverse kinematics of an SRS arm (seed 3.3-3.14, corrected) for the flange pose T (4,4) in "
         "the base frame and the arm angle psi [rad]: returns (Q, ok), Q (8,7) every solution [rad], ok (8,) "
         "True where all joints are within their limits. Row b = 4*elbow + 2*shoulder + wrist (each bit 0 for the "
         "positive branch: q4 - q4_stretched in [0, pi], sin(q2) >= 0, sin(q6) >= 0 for the LWA3). psi is the seed's "
         "elbow angle alpha_E (3.6-3.8): the elbow direction from the shoulder-wrist line is cos(psi) x_E + "
         "sin(psi) y_E, x_E = z_1 x z_E / |z_1 x z_E| (z_1: joint 1's axis), y_E = z_E x x_E; psi = pi/2 puts the "
         "elbow above the shoulder-wrist line. Raises ValueError if the arm is not SRS or T is out of reach (the "
         "message says by how many metres).")
      .def(
          "ik_nearest",
          [](const ArmModel& a, py::handle T, py::handle q_ref, py::handle weights) {
            const SrsIk& s = solver_for(a);
            const Pose P = pose_arg(T, "T");
            const Vector7d r = vector7_arg(q_ref, "q_ref");
            Vector7d w = Vector7d::Ones();
            if (!weights.is_none()) {
              w = vector7_arg(weights, "weights");
              if ((w.array() < 0.0).any()) throw py::value_error("weights: must be >= 0");
            }
            Vector7d q;
            double oor = 0.0;
            const IkStatus st = s.ik_nearest(P, r, w, q, &oor);
            if (st != IkStatus::kOk) fail(st, oor);
            Array out(std::vector<py::ssize_t>{7});
            std::copy(q.data(), q.data() + 7, out.mutable_data());
            return out;
          },
          py::arg("T"), py::arg("q_ref"), py::arg("weights") = py::none(),
          "The IK solution (7,) within the joint limits closest to q_ref in sum_i weights_i (q_i - q_ref_i)^2 over "
          "every branch and arm angle (joint angles shifted by 2 pi towards q_ref where the limits allow). "
          "weights (7,) >= 0, default ones. Raises ValueError if T is out of reach or no solution is within the "
          "limits.")
      .def(
          "arm_angle",
          [](const ArmModel& a, py::handle q) {
            const SrsIk& s = solver_for(a);
            Array out =
                map_configurations(a, q, "q", {}, kKinematicsDomain, [&](const auto& qk, double* o) { *o = s.arm_angle(qk); });
            if (out.ndim() == 0) return py::object(py::float_(out.data()[0]));
            return py::object(std::move(out));
          },
          py::arg("q"),
          "Arm angle psi [rad] in (-pi, pi] of configurations q (..., 7) -> (...) (a float for one q): the inverse "
          "of ik, "
          "ik(fk(q), arm_angle(q)) contains q (up to 2 pi).")
      .def(
          "arm_angle_intervals",
          [](const ArmModel& a, py::handle T) {
            const SrsIk& s = solver_for(a);
            const Pose P = pose_arg(T, "T");
            SrsIntervalsResult r;
            s.arm_angle_intervals(P, r);
            if (r.status != IkStatus::kOk) fail(r.status, r.out_of_reach);
            py::list out;
            for (const PsiIntervals& b : r.branch) {
              Array I(std::vector<py::ssize_t>{b.count, 2});
              for (int j = 0; j < b.count; ++j) {
                I.mutable_data()[2 * j] = b.interval[j][0];
                I.mutable_data()[2 * j + 1] = b.interval[j][1];
              }
              out.append(I);
            }
            return out;
          },
          py::arg("T"),
          "Feasible arm angles per branch for the flange pose T: a list of 8 arrays (m_b, 2), entry b for row b "
          "of ik's Q, each row [psi_lo, psi_hi] with -pi <= psi_lo <= psi_hi <= pi, sorted; every psi inside "
          "gives a solution of that branch within all joint limits, every psi outside does not (an interval "
          "through +-pi appears as [.., pi] and [-pi, ..]; the full circle as [[-pi, pi]]). Exact: breakpoints are "
          "the closed-form roots of the joint-limit crossing equations.");
}

}  // namespace mobman::py_bind
