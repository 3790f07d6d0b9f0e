#pragma once
// The whole-body kinematic tracking experiment (seed §3.4, (3.140), Fig 4.1's
// outer loop): the mobile manipulator as a kinematic plant with its limits
// (plants/whole_body_kinematic_plant.hpp), a redundancy resolver of
// control/whole_body/ as the controller and an end-effector task
// (references/whole_body_task.hpp), run and recorded by sim::run at the
// loop's rate. WholeBodyOptions is its configuration
// (python/mobman/data/whole_body.toml).
#include <optional>
#include <string>

#include "mobman/control/whole_body/whole_body_controller.hpp"
#include "mobman/options.hpp"
#include "mobman/sim/run.hpp"

namespace mobman {

struct WholeBodyOptions {
  sim::SimulationOptions simulation;
  ResolverKind resolver_kind = ResolverKind::kPinv;
  Eigen::Matrix<double, 10, 1> initial_configuration = Eigen::Matrix<double, 10, 1>::Constant(kUnset);  // q(0)
  WholeBodyTaskOptions task;
  WholeBodyResolverOptions resolver;
  static auto fields() {
    using S = WholeBodyOptions;
    using namespace options;
    return std::make_tuple(inline_options("simulation", &S::simulation, "duration, dt, substeps, integrator"),
                           option("resolver_kind", &S::resolver_kind, "the redundancy resolver: pinv, wpinv, dls, priority, rg, pg or qp"),
                           option("initial_configuration", &S::initial_configuration, finite(),
                                  "q(0) = [x, y, beta, q_1 .. q_7] [m, m, rad, rad]"),
                           option("task", &S::task, "the end-effector task"),
                           option("resolver", &S::resolver, "the resolvers' gains and objective"));
  }
};

// Whether the task stays within the heights the arm on the base can reach:
// the base moves in the plane, so the height bounds what is reachable. The
// bound: the arm's first joint origin (fixed on the base) +- the summed
// distances between consecutive joint origins up to the tip (the stretched
// arm), and not below the ground.
struct WholeBodyReach {
  bool feasible = true;
  double task_lowest = 0.0, task_highest = 0.0;    // the task's height range [m]
  double reach_lowest = 0.0, reach_highest = 0.0;  // what the arm reaches [m]
  std::string summary() const;  // "feasible" or why not, with the numbers
};

WholeBodyReach whole_body_reach(const MobileManipulator& model, const WholeBodyTask& task,
                                const sim::LoopSettings& loop);

struct WholeBodyResult {
  WholeBodyReach reach;
  std::optional<sim::RunResult> run;  // none when the task is out of reach
};

// Validates the options (ModelError naming the key) and the model (7 joints),
// checks the reach, and runs when the task is reachable.
WholeBodyResult run_whole_body(const MobileManipulator& model, const WholeBodyOptions& options);

}  // namespace mobman
