#pragma once
// The seed's adaptive whole-body experiment (Fig 4.1, §4.1): the coupled
// plant (plants/whole_body_plant.hpp) picking up a payload at the flange and
// putting it down, driven by the adaptive whole-body loop
// (control/whole_body/mobile_manipulation_controller.hpp) along an
// end-effector task (references/whole_body_task.hpp), run and recorded by
// sim::run. MobileManipulationOptions is its configuration
// (python/mobman/data/mobile_manipulation.toml).
#include <optional>

#include "mobman/control/whole_body/mobile_manipulation_controller.hpp"
#include "mobman/experiments/whole_body.hpp"
#include "mobman/options.hpp"
#include "mobman/sim/run.hpp"

namespace mobman {

struct MobileManipulationOptions {
  sim::SimulationOptions simulation;
  Eigen::Matrix<double, 10, 1> initial_configuration = Eigen::Matrix<double, 10, 1>::Constant(kUnset);  // q(0)
  WholeBodyTaskOptions task;
  double friction_smoothing_velocity = kUnset;  // delta of the arm's smooth joint friction [rad/s]
  MobileManipulationControllerOptions controller;
  std::optional<FlangePayload> payload;
  static auto fields() {
    using S = MobileManipulationOptions;
    using namespace options;
    return std::make_tuple(inline_options("simulation", &S::simulation, "duration, dt, substeps, integrator"),
                           option("initial_configuration", &S::initial_configuration, finite(),
                                  "q(0) = [x, y, beta, q_1 .. q_7] [m, m, rad, rad], at rest"),
                           option("task", &S::task, "the end-effector task"),
                           option("friction_smoothing_velocity", &S::friction_smoothing_velocity, positive(),
                                  "delta of the arm's joint friction tanh(qd/delta), plant and controller [rad/s]"),
                           option("controller", &S::controller, "the adaptive whole-body loop"),
                           option("payload", &S::payload, "picked up at the flange and put down (absent: none)"));
  }
  // The base loop's rate at dt, the payload's events within the run and in order.
  void check(const std::string& where) const;
};

// Validates the options and the model (7 joints), and refuses a task out of
// the arm's reach on the base (ModelError naming task, with the heights:
// experiments/whole_body.hpp's whole_body_reach); then runs from q(0) at rest.
// The plant and the controller use `model` with the arm's friction smoothed
// at friction_smoothing_velocity (the model's own delta, 1e-3 rad/s for the
// LWA3, makes the joint friction switch within an integration step at 1 kHz).
sim::RunResult run_mobile_manipulation(const MobileManipulator& model, const MobileManipulationOptions& options);

}  // namespace mobman
