#include "mobman/control/whole_body/qp_resolution.hpp"

#include <algorithm>
#include <cmath>
#include <proxsuite/proxqp/dense/dense.hpp>

#include "mobman/control/whole_body/whole_body_resolver.hpp"
#include "mobman/kinematics/manipulability.hpp"

namespace mobman {

namespace pq = proxsuite::proxqp;
// ProxQP's dense matrices are row-major (proxqp/dense/fwd.hpp): a column-major
// argument would be copied into a temporary at every call.
using QpMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct QpResolution::Impl {
  Impl(const MobileManipulator& m, const QpOptions& o, const SecondaryObjectiveOptions& h)
      : model(m),
        options(o),
        objective(h),
        n(m.input_size()),
        dim(n + 6),
        n_in(2 + h.obstacle_count()),
        qp(dim, 6, n_in, true),
        H(QpMatrix::Zero(dim, dim)),
        g(Eigen::VectorXd::Zero(dim)),
        A(QpMatrix::Zero(6, dim)),
        b(Eigen::VectorXd::Zero(6)),
        C(QpMatrix::Zero(n_in, dim)),
        l(Eigen::VectorXd::Zero(n_in)),
        u(Eigen::VectorXd::Zero(n_in)),
        l_box(Eigen::VectorXd::Zero(dim)),
        u_box(Eigen::VectorXd::Zero(dim)) {
    qp.settings.eps_abs = o.tolerance;
    qp.settings.eps_rel = 0.0;
    qp.settings.max_iter = o.max_iterations;
    qp.settings.initial_guess = pq::InitialGuessStatus::WARM_START_WITH_PREVIOUS_RESULT;
    qp.settings.verbose = false;
    H.diagonal().head<2>().setConstant(o.base_weight);
    H.diagonal().segment(2, m.arm_dof()).setConstant(o.arm_weight);
    H.diagonal().tail<6>().setConstant(o.slack_weight);
    A.rightCols<6>().setIdentity();
    // The wheel speeds (v -/+ c omega) / r, left then right.
    const BaseParams& p = m.base();
    C(0, 0) = C(1, 0) = 1.0 / p.wheel_radius;
    C(0, 1) = -p.half_track / p.wheel_radius;
    C(1, 1) = p.half_track / p.wheel_radius;
    l.head<2>().setConstant(-m.limits().wheel_speed);
    u.head<2>().setConstant(m.limits().wheel_speed);
    const VectorJ lower = m.arm().lower_limits(), upper = m.arm().upper_limits(), rate = m.arm().velocity_limits();
    q_min = lower;
    q_max = upper;
    qd_max = rate;
    l_box.tail<6>().setConstant(-o.slack_limit);
    u_box.tail<6>().setConstant(o.slack_limit);
    l_box(0) = -m.limits().base_speed;
    u_box(0) = m.limits().base_speed;
    l_box(1) = -m.limits().base_yaw_rate;
    u_box(1) = m.limits().base_yaw_rate;
  }

  // The velocity damper's bound at distance rho from a limit (+inf outside rho_i).
  double damper(double rho) const noexcept {
    if (!(rho < options.damper_influence)) return std::numeric_limits<double>::infinity();
    return options.damper_gain * (rho - options.damper_stop) / (options.damper_influence - options.damper_stop);
  }

  void update_problem(const VectorRef& q, const Eigen::Vector3d& end_effector, const WholeBodyJacobian& Jn,
                      const Vector6d& nu) noexcept {
    const int dof = model.arm_dof();
    A.leftCols(n) = Jn;
    b = nu;
    WholeBodyRow row;
    g.setZero();
    if (options.heading_gain > 0) g(1) = -options.heading_gain * heading_angle(model, q, end_effector, Jn, row);
    if (options.manipulability_gain > 0) {
      VectorJ dm;
      manipulability_gradient(Jacobian(Jn.rightCols(dof)), dm);  // J_n's arm columns are the arm's Jacobian
      g.segment(2, dof) = -options.manipulability_gain * dm;
    }
    for (int i = 0; i < dof; ++i) {
      const double qi = q(3 + i);
      double hi = std::min(qd_max(i), damper(q_max(i) - qi));
      double lo = std::max(-qd_max(i), -damper(qi - q_min(i)));
      if (lo > hi) lo = hi = 0.5 * (lo + hi);  // both dampers bind (a range under 2 rho_s)
      l_box(2 + i) = lo;
      u_box(2 + i) = hi;
    }
    for (int k = 0; k < objective.obstacle_count(); ++k) {
      const double d = obstacle_clearance(model, objective.obstacle(k), objective.base_radius, q, row);
      C.row(2 + k).setZero();
      l(2 + k) = -std::numeric_limits<double>::infinity();
      u(2 + k) = std::numeric_limits<double>::infinity();
      if (d >= objective.obstacle_influence) continue;
      C.row(2 + k).head(n) = row;
      l(2 + k) = -options.obstacle_gain * (d - options.obstacle_stop) /
                 (objective.obstacle_influence - options.obstacle_stop);
    }
  }

  MobileManipulator model;
  QpOptions options;
  SecondaryObjectiveOptions objective;
  int n, dim, n_in;
  pq::dense::QP<double> qp;
  QpMatrix H;
  Eigen::VectorXd g;
  QpMatrix A;
  Eigen::VectorXd b;
  QpMatrix C;
  Eigen::VectorXd l, u, l_box, u_box;
  VectorJ q_min, q_max, qd_max;
  bool initialised = false;
};

QpResolution::QpResolution(const MobileManipulator& model, const QpOptions& options,
                           const SecondaryObjectiveOptions& objective)
    : impl_(std::make_unique<Impl>(model, options, objective)) {}

QpResolution::~QpResolution() = default;

bool QpResolution::solve(const VectorRef& q, const Eigen::Vector3d& end_effector, const WholeBodyJacobian& Jn,
                         const Vector6d& nu, WholeBodyInputs& eta, int& iterations) noexcept {
  Impl& s = *impl_;
  s.update_problem(q, end_effector, Jn, nu);
  try {
    if (!s.initialised) {
      s.qp.init(s.H, s.g, s.A, s.b, s.C, s.l, s.u, s.l_box, s.u_box);
      s.initialised = true;
    } else {
      // The vectors in place: ProxQP's update() copies each through a temporary (an
      // allocation per vector and period); its setup then reads them from the model.
      s.qp.model.g = s.g;
      s.qp.model.b = s.b;
      s.qp.model.l = s.l;
      s.qp.model.u = s.u;
      s.qp.update(s.H, std::nullopt, s.A, std::nullopt, s.C, std::nullopt, std::nullopt, s.l_box, s.u_box, false);
    }
    s.qp.solve();
  } catch (...) {  // ProxQP checks dimensions with exceptions; ours are fixed at construction
    iterations = 0;
    return false;
  }
  iterations = static_cast<int>(s.qp.results.info.iter);
  const bool solved = s.qp.results.info.status == pq::QPSolverOutput::PROXQP_SOLVED && s.qp.results.x.allFinite();
  // A failed solve leaves a result that is no start for the next period's (a cold start
  // then, else every later call may run to max_iterations from it).
  s.qp.settings.initial_guess =
      solved ? pq::InitialGuessStatus::WARM_START_WITH_PREVIOUS_RESULT : pq::InitialGuessStatus::NO_INITIAL_GUESS;
  if (!solved) return false;
  eta = s.qp.results.x.head(s.n);
  return true;
}

}  // namespace mobman
