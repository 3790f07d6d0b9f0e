#pragma once
// The mobile manipulator's coupled free-body plant (docs/mobile-manipulator.md,
// "Coupled dynamics"): the 10-DOF rigid-body model of
// dynamics/whole_body_rnea.hpp,
//   M(q_a) nud + h(q_a, nu) = [traction - ground resistance(N); sat(tau_a) - F_a(qd_a)],
// driven through the base's electric drive (3.70)-(3.71) and the arm's joint
// torques saturated at the model's peak torques (Table 2.2). The wheels roll
// without longitudinal slip, as in plants/free_body_plant.hpp: a side's
// torque tau_s gives the forward force tau_s / r, its two wheels share it,
// and the ground resists each contact point's velocity with Coulomb forces
// proportional to that wheel's normal load (3.95)-(3.99). The loads come
// from the whole robot's motion (dynamics/wheel_loads.hpp), so they depend
// on the acceleration: the plant solves M nud + h = Q - G(nu) L (s_0 + A nud)
// for nud exactly (G the resistance per newton of load, L the load map of
// the wheels on the ground, s_0 + A nud the support's f_z, n_x, n_y), a wheel
// that the solution would pull leaves the ground and the system is solved
// again without it. A tipping base (ZMP outside the support) leaves the
// model's assumption of a flat base: the plant then uses the loads of the
// tipping edge and says so (channel tip_margin < 0).
//
// State (22) x = [x, y, beta, q_a (7), x', y', beta', qd_a (7), i_L, i_R]:
// world-frame pose and rates (as FreeBodyPlant's) and the side currents [A];
// input (9) u = [u_L, u_R (side voltages [V]), tau_a (7, demanded [N m])].
// Optional payload held at the flange between two times (FlangePayload).
// A Plant (control/interface.hpp); derivative and measure are noexcept and
// allocation-free.
#include <optional>

#include "mobman/dynamics/wheel_loads.hpp"
#include "mobman/model/mobile_manipulator.hpp"
#include "mobman/options.hpp"

namespace mobman {

namespace sim {
class Log;
class LogRow;
}  // namespace sim

// A rigid payload at the flange, held from pick_time to release_time.
struct FlangePayload {
  double mass = kUnset;                                                   // [kg]
  Eigen::Vector3d com = Eigen::Vector3d::Constant(kUnset);                // in the flange frame [m]
  Eigen::Vector3d principal_inertia = Eigen::Vector3d::Constant(kUnset);  // about the CoM, flange axes [kg m^2]
  double pick_time = kUnset;                                              // [s]
  double release_time = kUnset;                                           // [s] (> pick_time; infinity: kept)
  static auto fields() {
    using S = FlangePayload;
    using namespace options;
    return std::make_tuple(
        option("mass", &S::mass, positive(), "[kg]"),
        option("com", &S::com, finite(), "centre of mass in the flange frame [m]"),
        option("principal_inertia", &S::principal_inertia, non_negative(),
               "inertia about the CoM along the flange axes [kg m^2] (zeros: a point mass)"),
        option("pick_time", &S::pick_time, non_negative(), "when the gripper takes it [s]"),
        option("release_time", &S::release_time, extended(non_negative()), "when it is put down [s] (inf: never)"));
  }
  void check(const std::string& where) const;
  Inertial inertial() const;
};

struct WholeBodyMeasurement {
  Eigen::Matrix<double, 10, 1> q;   // [x, y, beta, q_a]
  Eigen::Matrix<double, 10, 1> nu;  // [v_x, v_y, omega, qd_a] (body-frame base velocity)
  Eigen::Vector2d current;          // side currents [A]
  Eigen::Vector2d wheel_speed;      // side wheel speeds [rad/s]
};

class WholeBodyPlant {
 public:
  using State = Eigen::Matrix<double, 22, 1>;
  using Input = Eigen::Matrix<double, 9, 1>;
  using Measurement = WholeBodyMeasurement;
  static constexpr int kPositions = 10;

  // Validates (ModelError): a 7-joint arm, the payload (where "payload").
  explicit WholeBodyPlant(MobileManipulator model, const std::optional<FlangePayload>& payload = std::nullopt);

  // The state at pose q, body-frame velocity nu and side currents.
  static State state(const Eigen::Matrix<double, 10, 1>& q, const Eigen::Matrix<double, 10, 1>& nu,
                     const Eigen::Vector2d& current = Eigen::Vector2d::Zero()) noexcept;

  // What acts at (x, u, t): the acceleration nud, the wheels' loads, the applied joint torques.
  struct Forces {
    WholeBodyVelocity nud;
    WheelLoads loads;
    Vector7d joint_torque;        // sat(u_a) [N m]
    Eigen::Vector2d side_torque;  // (3.70) [N m]
  };
  Forces forces(const State& x, const Input& u, double t) const noexcept;

  State derivative(const State& x, const Input& u, double t) const noexcept;
  Measurement measure(const State& x) const noexcept;

  // Kinetic energy 1/2 nu^T M nu, potential m g z_com and the armatures'
  // magnetic energy L_a i^2 per side (its two motors, 1/2 L_a i^2 each, as
  // FreeBodyPlant's) at t [J].
  double energy(const State& x, double t) const noexcept;

  // The model at t (with the payload while it is held).
  const MobileManipulator& model_at(double t) const noexcept;
  const MobileManipulator& model() const noexcept { return empty_; }

  // q, nu, current, voltage, side_torque, joint_torque, wheel_load (4),
  // lifted (4, 1 = in the air), tip_margin [m], mass [kg], yaw_inertia [kg m^2] (about B's vertical axis).
  void channels(sim::Log& log) const;
  void record(sim::LogRow& row, const State& x, const Input& u, double t) const noexcept;

 private:
  MobileManipulator empty_, loaded_;
  double pick_ = 0.0, release_ = 0.0;  // an empty interval: no payload
  Vector7d torque_limit_;
};

}  // namespace mobman
