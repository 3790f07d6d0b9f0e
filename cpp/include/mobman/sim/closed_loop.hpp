#pragma once
// A continuous-time controller integrated together with its plant, as one
// Plant of the loop (sim/loop.hpp). The seed's MRAC is a continuous-time
// design (filters 1/(s+1), (s+1)^-2, s^2/(s+1)^-2 and an estimator ODE): run
// this way, its closed loop is exactly W_m when the parameters are known,
// instead of a zero-order-hold approximation of it. The ContinuousController
// concept is in control/interface.hpp.
//
// ClosedLoop's State is [plant state; controller state]; its Input is an
// extra input added to the controller's (a disturbance, or a sampled outer
// loop; ZeroInput gives none). It records the plant's channels (with the
// input the plant receives) and the controller's.
#include <Eigen/Core>

#include "mobman/control/interface.hpp"
#include "mobman/sim/log.hpp"

namespace mobman::sim {

template <class Plant, class Controller, class Reference>
class ClosedLoop {
 public:
  static constexpr int kPlantStates = Plant::State::RowsAtCompileTime;
  static constexpr int kControllerStates = Controller::State::RowsAtCompileTime;
  static constexpr int kPositions = Plant::kPositions;
  using State = Eigen::Matrix<double, kPlantStates + kControllerStates, 1>;
  using Input = typename Plant::Input;
  using Measurement = typename Plant::Measurement;

  // Keeps references: plant, controller and reference must outlive this.
  ClosedLoop(const Plant& plant, const Controller& controller, const Reference& reference) noexcept
      : plant_(plant), controller_(controller), reference_(reference) {}

  static State state(const typename Plant::State& xp, const typename Controller::State& xc) noexcept {
    State x;
    x << xp, xc;
    return x;
  }
  static typename Plant::State plant_state(const State& x) noexcept { return x.template head<kPlantStates>(); }
  static typename Controller::State controller_state(const State& x) noexcept {
    return x.template tail<kControllerStates>();
  }

  // The controller's output at (x, t): what the actuators receive, besides the extra input.
  Input control(const State& x, double t) const noexcept {
    return controller_.output(controller_state(x), plant_.measure(plant_state(x)), reference_.sample(t), t);
  }

  State derivative(const State& x, const Input& extra, double t) const noexcept {
    const typename Plant::State xp = plant_state(x);
    const typename Controller::State xc = controller_state(x);
    const Measurement y = plant_.measure(xp);
    const auto r = reference_.sample(t);
    const Input u = controller_.output(xc, y, r, t);
    State d;
    d << plant_.derivative(xp, Input(u + extra), t), controller_.derivative(xc, y, u, r, t);
    return d;
  }

  Measurement measure(const State& x) const noexcept { return plant_.measure(plant_state(x)); }

  State constrain(const State& x) const noexcept {
    State c = x;
    c.template tail<kControllerStates>() = controller_.constrain(controller_state(x));
    return c;
  }

  void channels(Log& log) const {
    if constexpr (has_channels<Plant>::value) plant_.channels(log);
    if constexpr (has_channels<Controller>::value) controller_.channels(log);
  }
  void record(LogRow& row, const State& x, const Input& extra, double t) const noexcept {
    if constexpr (has_channels<Plant>::value) plant_.record(row, plant_state(x), Input(control(x, t) + extra), t);
    if constexpr (has_channels<Controller>::value) controller_.record(row, controller_state(x), reference_.sample(t));
  }

 private:
  const Plant& plant_;
  const Controller& controller_;
  const Reference& reference_;
};

// The loop's sampled controller when everything is continuous: no extra input.
template <class Input>
struct ZeroInput {
  template <class Measurement, class Sample>
  Input step(const Measurement&, const Sample&, double) noexcept {
    return Input::Zero();
  }
};

}  // namespace mobman::sim
