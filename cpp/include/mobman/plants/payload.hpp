#pragma once
// A payload put on board at once: from `time` on, the vehicle's mass and yaw
// inertia are those given here (the plants keep everything else).
#include "mobman/options.hpp"

namespace mobman {

struct Payload {
  double time = kUnset;         // [s]
  double mass = kUnset;         // mass after [kg]
  double yaw_inertia = kUnset;  // yaw inertia after [kg m^2]
  static auto fields() {
    using S = Payload;
    using namespace options;
    return std::make_tuple(option("time", &S::time, finite(), "when it is put on board [s]"),
                           option("mass", &S::mass, positive(), "the vehicle's mass from then on [kg]"),
                           option("yaw_inertia", &S::yaw_inertia, positive(),
                                  "the vehicle's yaw inertia from then on [kg m^2]"));
  }
};

}  // namespace mobman
