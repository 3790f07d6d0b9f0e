#pragma once
// A payload put on board at once: from `time` on, the vehicle's mass and yaw
// inertia are those given here (the plants keep everything else). Runs
// start at t = 0, so an event before then is not one.
#include <string>

#include "mobman/model/model_error.hpp"
#include "mobman/options.hpp"

namespace mobman {

struct Payload {
  double time = kUnset;         // [s]
  double mass = kUnset;         // mass after [kg]
  double yaw_inertia = kUnset;  // yaw inertia after [kg m^2]
  static auto fields() {
    using S = Payload;
    using namespace options;
    return std::make_tuple(option("time", &S::time, non_negative(), "when it is put on board [s]"),
                           option("mass", &S::mass, positive(), "the vehicle's mass from then on [kg]"),
                           option("yaw_inertia", &S::yaw_inertia, positive(),
                                  "the vehicle's yaw inertia from then on [kg m^2]"));
  }
  // ModelError naming where.time unless the payload comes on board before
  // `end` [s], the end of the run (else the run would silently never carry it).
  void require_within(double end, const std::string& where) const {
    if (!(time < end))
      throw ModelError(options::join(where, "time") + ": must be < " + format_value(end) +
                       " s, the end of the run (it would never be put on board), got " + format_value(time));
  }
};

}  // namespace mobman
