#include "mobman/experiments/whole_body.hpp"

#include <algorithm>
#include <sstream>

#include "mobman/kinematics/forward_kinematics.hpp"

namespace mobman {

std::string WholeBodyReach::summary() const {
  if (feasible) return "feasible";
  std::ostringstream s;
  s << "out of reach: the task's end-effector height spans [" << task_lowest << ", " << task_highest
    << "] m, the arm on the base reaches [" << reach_lowest << ", " << reach_highest << "] m";
  return s.str();
}

WholeBodyReach whole_body_reach(const MobileManipulator& model, const WholeBodyTask& task,
                                const sim::LoopSettings& loop) {
  FrameArray frames;
  joint_frames(model.arm(), Eigen::VectorXd::Zero(model.arm_dof()), frames);
  const double reach = model.arm().stretched_reach();
  // The first joint's origin is fixed on the base: its height in the world does not depend on q.
  const double centre = (model.mount() * frames[0]).p.z();
  WholeBodyReach r;
  r.reach_lowest = std::max(0.0, centre - reach);
  r.reach_highest = centre + reach;
  r.task_lowest = r.task_highest = task.sample(loop.t0).pose.p.z();
  for (sim::StepCount k = 0; k < loop.steps; ++k) {
    const double z = task.sample(loop.t0 + static_cast<double>(k) * loop.dt).pose.p.z();
    r.task_lowest = std::min(r.task_lowest, z);
    r.task_highest = std::max(r.task_highest, z);
  }
  r.feasible = r.task_lowest >= r.reach_lowest && r.task_highest <= r.reach_highest;
  return r;
}

WholeBodyResult run_whole_body(const MobileManipulator& model, const WholeBodyOptions& o) {
  validate(o);
  const WholeBodyKinematicPlant plant(model);
  const sim::LoopSettings loop = o.simulation.loop();
  const WholeBodyTask task(o.task);
  WholeBodyResult res;
  res.reach = whole_body_reach(model, task, loop);
  if (!res.reach.feasible) return res;
  WholeBodyController controller(model, o.resolver_kind, o.resolver);
  res.run = sim::run(plant, controller, task, plant.constrain(o.initial_configuration), loop);
  return res;
}

}  // namespace mobman
