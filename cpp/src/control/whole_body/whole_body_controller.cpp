#include "mobman/control/whole_body/whole_body_controller.hpp"

#include <chrono>

#include "mobman/sim/log.hpp"

namespace mobman {

WholeBodyKinematicPlant::Input WholeBodyController::step(const WholeBodyKinematicPlant::Measurement& q,
                                                         const WholeBodyTaskSample& r, double /*t*/) noexcept {
  const auto start = std::chrono::steady_clock::now();
  resolver_.step(q, r.pose, r.twist, eta_);
  step_ns_ = static_cast<double>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start).count());
  return eta_;
}

void WholeBodyController::channels(sim::Log& log) const {
  log.add({{"eta_d", 9},
           {"pose_error", 6},
           {"min_singular_value", 1},
           {"damping", 1},
           {"rate_scale", 1},
           {"objective", 1},
           {"singular", 1},
           {"qp_solved", 1},
           {"qp_iterations", 1},
           {"step_ns", 1}});
}

void WholeBodyController::record(sim::LogRow& row) const noexcept {
  const ResolverReport& r = resolver_.report();
  row.put(eta_, r.pose_error, r.min_singular_value, r.damping, r.rate_scale, r.objective, r.singular, r.solved,
          static_cast<double>(r.iterations), step_ns_);
}

}  // namespace mobman
