#include "mobman/plants/whole_body_plant.hpp"

#include <Eigen/LU>
#include <bitset>
#include <cmath>
#include <limits>

#include "mobman/base/electric_drive.hpp"
#include "mobman/base/wheel_friction.hpp"
#include "mobman/dynamics/effective_base_parameters.hpp"
#include "mobman/dynamics/friction.hpp"
#include "mobman/dynamics/whole_body_mass_matrix.hpp"
#include "mobman/dynamics/whole_body_rnea.hpp"
#include "mobman/sim/log.hpp"

namespace mobman {

void FlangePayload::check(const std::string& where) const {
  if (!(release_time > pick_time))
    throw ModelError(options::join(where, "release_time") + ": must be > pick_time (" + format_value(pick_time) +
                     " s), got " + format_value(release_time));
}

Inertial FlangePayload::inertial() const {
  Inertial in;
  in.mass = mass;
  in.com = com;
  in.inertia = principal_inertia.asDiagonal();
  return in;
}

namespace {

MobileManipulator carrying(const MobileManipulator& model, const std::optional<FlangePayload>& payload) {
  if (!payload) return model;
  validate(*payload, "payload");
  return with_flange_payload(model, payload->inertial(), "payload");
}

using Vector10d = Eigen::Matrix<double, 10, 1>;

Vector10d body_velocity(const WholeBodyPlant::State& x) noexcept {
  const double c = std::cos(x(2)), s = std::sin(x(2));
  Vector10d nu;
  nu << c * x(10) + s * x(11), -s * x(10) + c * x(11), x(12), x.segment<7>(13);
  return nu;
}

spatial::Force support_force(const Eigen::Vector3d& s) noexcept {
  spatial::Force f;
  f.f.z() = s(0);
  f.n.x() = s(1);
  f.n.y() = s(2);
  return f;
}

}  // namespace

WholeBodyPlant::WholeBodyPlant(MobileManipulator model, const std::optional<FlangePayload>& payload)
    : empty_(std::move(model)), loaded_(carrying(empty_, payload)) {
  if (empty_.arm_dof() != 7)
    throw ModelError("WholeBodyPlant: the arm must have 7 joints, got " + std::to_string(empty_.arm_dof()));
  if (payload) pick_ = payload->pick_time, release_ = payload->release_time;
  torque_limit_ = empty_.arm().torque_limits();
}

const MobileManipulator& WholeBodyPlant::model_at(double t) const noexcept {
  return t >= pick_ && t < release_ ? loaded_ : empty_;
}

WholeBodyPlant::State WholeBodyPlant::state(const Vector10d& q, const Vector10d& nu,
                                            const Eigen::Vector2d& current) noexcept {
  const double c = std::cos(q(2)), s = std::sin(q(2));
  State x;
  x << q, c * nu(0) - s * nu(1), s * nu(0) + c * nu(1), nu.tail<8>(), current;
  return x;
}

WholeBodyPlant::Forces WholeBodyPlant::forces(const State& x, const Input& u, double t) const noexcept {
  const MobileManipulator& m = model_at(t);
  const BaseParams& p = m.base();
  const Vector10d q = x.head<10>(), nu = body_velocity(x);
  Forces out;
  out.side_torque = side_torques(p, x.tail<2>());
  out.joint_torque = u.tail<7>().cwiseMax(-torque_limit_).cwiseMin(torque_limit_);
  VectorJ friction_torque;
  friction(m.arm(), nu.tail<7>(), friction_torque, FrictionModel::kSmooth);
  // Q - h: traction (3.111) and joint torques, less h and the support at nud = 0.
  WholeBodyVelocity rhs(10), h;
  rhs << out.side_torque.sum() / p.wheel_radius, 0.0,
      p.half_track * (out.side_torque(1) - out.side_torque(0)) / p.wheel_radius, out.joint_torque - friction_torque;
  WholeBodyWrenches w;
  const Vector10d zero = Vector10d::Zero();
  whole_body_rnea(m, q, nu, zero, h, w);
  rhs -= h;
  WholeBodyMassMatrix M;
  MomentumMatrix A;
  whole_body_mass_matrix(m, q, M, A);
  const Eigen::Vector3d s0(w.support.f.z(), w.support.n.x(), w.support.n.y());
  Eigen::Matrix<double, 3, 10> dsupport;  // d(f_z, n_x, n_y)/d(nud)
  dsupport << A.row(2), A.row(3), A.row(4);
  const Eigen::Matrix<double, 3, 4> G = ground_resistance_per_load(p, nu(0), nu(1), nu(2));
  // The loads are linear in nud while the set of wheels on the ground holds:
  // solve with the set of the previous guess until the solution keeps it.
  out.loads = wheel_loads(p, w.support);
  for (int attempt = 0; attempt < 4; ++attempt) {
    const int set = out.loads.lifted;
    if (std::bitset<4>(static_cast<unsigned>(set)).count() <= 1 && !out.loads.tipping()) {
      const Eigen::Matrix<double, 3, 3> GL = G * load_map(p, set);  // resistance per (f_z, n_x, n_y)
      WholeBodyMassMatrix K = M;
      K.topRows<3>() += GL * dsupport;
      WholeBodyVelocity b = rhs;
      b.head<3>() -= GL * s0;
      out.nud = Eigen::PartialPivLU<WholeBodyMassMatrix>(K).solve(b);
    } else {  // tipping or airborne: the loads of the last guess (outside the flat-base model)
      WholeBodyVelocity b = rhs;
      b.head<3>() -= G * out.loads.normal;
      out.nud = M.llt().solve(b);
    }
    const WheelLoads next = wheel_loads(p, support_force(s0 + dsupport * out.nud));
    const bool settled = next.lifted == set || (next.tipping() && out.loads.tipping());
    out.loads = next;
    if (settled) break;
  }
  return out;
}

WholeBodyPlant::State WholeBodyPlant::derivative(const State& x, const Input& u, double t) const noexcept {
  const Forces f = forces(x, u, t);
  const BaseParams& p = empty_.base();
  const double c = std::cos(x(2)), s = std::sin(x(2)), w = x(12);
  State dx;
  dx.head<10>() = x.segment<10>(10);
  // d/dt (R(beta) [v_x, v_y]) = R [v_x', v_y'] + omega [-y', x'].
  dx(10) = c * f.nud(0) - s * f.nud(1) - w * x(11);
  dx(11) = s * f.nud(0) + c * f.nud(1) + w * x(10);
  dx.segment<8>(12) = f.nud.tail<8>();
  const Vector10d nu = body_velocity(x);
  dx.tail<2>() = current_rate(p, u.head<2>(), x.tail<2>(), wheel_speeds(p, nu(0), nu(2)));
  return dx;
}

WholeBodyPlant::Measurement WholeBodyPlant::measure(const State& x) const noexcept {
  Measurement y;
  y.q = x.head<10>();
  y.nu = body_velocity(x);
  y.current = x.tail<2>();
  y.wheel_speed = wheel_speeds(empty_.base(), y.nu(0), y.nu(2));
  return y;
}

double WholeBodyPlant::energy(const State& x, double t) const noexcept {
  const MobileManipulator& m = model_at(t);
  const Vector10d nu = body_velocity(x);
  WholeBodyMassMatrix M;
  whole_body_mass_matrix(m, x.head<10>(), M);
  const EffectiveBaseParameters e = effective_base_parameters(m, x.segment<7>(3), nu.tail<7>());
  return 0.5 * nu.dot(M * nu) + e.mass * m.base().gravity * e.com.z() +
         m.base().armature_inductance * x.tail<2>().squaredNorm();
}

void WholeBodyPlant::channels(sim::Log& log) const {
  log.add({{"q", 10}, {"nu", 10}, {"current", 2}, {"voltage", 2}, {"side_torque", 2}, {"joint_torque", 7},
           {"wheel_load", 4}, {"lifted", 4}, {"tip_margin", 1}, {"mass", 1}, {"yaw_inertia", 1}});
}

void WholeBodyPlant::record(sim::LogRow& row, const State& x, const Input& u, double t) const noexcept {
  const Forces f = forces(x, u, t);
  const MobileManipulator& m = model_at(t);
  const EffectiveBaseParameters e = effective_base_parameters(m, x.segment<7>(3), x.segment<7>(13));
  Eigen::Vector4d lifted;
  for (int i = 0; i < 4; ++i) lifted(i) = (f.loads.lifted >> i) & 1;
  // A margin of -infinity (nothing on the ground) is logged as the most negative finite number.
  const double margin = std::isfinite(f.loads.margin) ? f.loads.margin : -std::numeric_limits<double>::max();
  row.put(x.head<10>(), body_velocity(x), x.tail<2>(), u.head<2>(), f.side_torque, f.joint_torque, f.loads.normal,
          lifted, margin, e.mass, e.yaw_inertia);
}

}  // namespace mobman
