#pragma once
// The mobile manipulator as a kinematic plant (the whole-body scenario's,
// seed §3.4): the state is q = [x, y, beta, q_1 .. q_7], the input the rate
// command eta_d = [v, omega, qd_a], integrated through the skid-steer
// velocity map (3.91, with x_ICR) and the joint rates. The limits act here, as
// a real drive enforces them whatever the controller asks:
//   - every wheel side's speed is clamped to the wheel-speed limit (the
//     drive saturates: v and omega follow from the clamped sides),
//   - |v| and |omega| are clamped to the base-speed and yaw-rate limits,
//   - every joint rate is clamped to its velocity limit, and a joint at a
//     position limit does not move further out (a hard stop).
// Frames: model/mobile_manipulator.hpp.
#include "mobman/model/mobile_manipulator.hpp"

namespace mobman {

namespace sim {
class Log;
class LogRow;
}  // namespace sim

class WholeBodyKinematicPlant {
 public:
  using State = Eigen::Matrix<double, 10, 1>;
  using Input = Eigen::Matrix<double, 9, 1>;
  using Measurement = State;
  static constexpr int kPositions = 10;  // every entry is a position: semi-implicit Euler is explicit Euler

  // Keeps a copy of the model; throws ModelError unless the arm has 7 joints.
  explicit WholeBodyKinematicPlant(MobileManipulator model);

  // The rates that act for a command u at q (the limits above).
  Input applied(const State& q, const Input& u) const noexcept;
  State derivative(const State& q, const Input& u, double t) const noexcept;
  Measurement measure(const State& q) const noexcept { return q; }
  // The joints' hard stops after every integration step: q_a within its limits.
  State constrain(const State& q) const noexcept;

  // q (10), eta (9, applied), wheel_speed (2, left and right [rad/s]),
  // ee_position (3, world [m]).
  void channels(sim::Log& log) const;
  void record(sim::LogRow& row, const State& q, const Input& u, double t) const noexcept;

  const MobileManipulator& model() const noexcept { return model_; }

 private:
  MobileManipulator model_;
  Vector7d lower_, upper_, rate_;
};

}  // namespace mobman
