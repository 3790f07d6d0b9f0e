#pragma once
// Base references for step responses: a step of the desired pose, and no
// motion at all (for a velocity loop commanded directly,
// control/base/velocity_command.hpp). References (control/interface.hpp)
// with the base references' channels.
#include "mobman/references/base_reference_sample.hpp"

namespace mobman {

// q_d = (size, 0, 0) from t = t0 on (a step of `size` [m] in X_d), at rest.
struct PoseStep {
  using Sample = BaseReferenceSample;
  double size = 0.0;  // [m]
  Sample sample(double) const noexcept {
    Sample s;
    s.q.x() = size;
    return s;
  }
  void channels(sim::Log& log) const { base_reference_channels(log); }
  void record(sim::LogRow& row, const Sample& r) const noexcept { record_base_reference(row, r); }
};

// Every sample zero: the base is not asked to go anywhere.
struct NoBaseMotion {
  using Sample = BaseReferenceSample;
  Sample sample(double) const noexcept { return {}; }
  void channels(sim::Log& log) const { base_reference_channels(log); }
  void record(sim::LogRow& row, const Sample& r) const noexcept { record_base_reference(row, r); }
};

}  // namespace mobman
