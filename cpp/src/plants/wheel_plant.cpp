#include "mobman/plants/wheel_plant.hpp"

#include <cmath>

#include "mobman/base/slip.hpp"

namespace mobman {
namespace {
TrackOptions straight_track() { return TrackOptions{1.0, 0.0, 0.0, 0.0}; }
}  // namespace

double driving_resistance(const WheelOptions& w, double mass, double gravity, double u) noexcept {
  const double roll = w.roll_coefficient * mass * gravity * std::tanh(u / w.slip_floor);
  return roll + 0.5 * w.air_density * w.drag_coefficient * w.frontal_area * u * std::abs(u);
}

QuarterVehiclePlant::QuarterVehiclePlant(const QuarterVehicleOptions& options)
    : opt_((validate(options, "plant"), options)),
      tyre_(opt_.wheel.tyre, "plant.wheel.tyre"),
      road_(opt_.road, straight_track(), "plant.road") {}

double QuarterVehiclePlant::slip(const State& x) const noexcept {
  return longitudinal_slip(opt_.wheel_radius * x(2), x(1), opt_.wheel.slip_floor);
}

double QuarterVehiclePlant::tyre_force(const State& x, const Input& u, double t) const noexcept {
  const double rolling = opt_.wheel_radius * x(2);
  const double vs = sliding_speed(rolling, x(1), 0.0);
  return road_.scale(x(0), 0.0, t) * tyre_.forces(slip(x), 0.0, normal_load(u), vs).x();
}

QuarterVehiclePlant::State QuarterVehiclePlant::derivative(const State& x, const Input& u, double t) const noexcept {
  const double fx = tyre_force(x, u, t);
  const WheelOptions& w = opt_.wheel;
  const double v_dot = (fx - driving_resistance(w, opt_.mass, opt_.gravity, x(1))) / opt_.mass;
  const double omega_dot = (u(0) - opt_.wheel_radius * fx - w.wheel_damping * x(2)) / w.wheel_inertia;
  return State(x(1), v_dot, omega_dot);
}

void QuarterVehiclePlant::channels(sim::Log& log) const {
  log.add({{"omega", 1}, {"v", 1}, {"x", 1}, {"slip", 1}, {"mu_scale", 1}, {"fx", 1}, {"fz", 1}, {"tau", 1}});
}

void QuarterVehiclePlant::record(sim::LogRow& row, const State& x, const Input& u, double t) const noexcept {
  row.put(x(2), x(1), x(0), slip(x), road_.scale(x(0), 0.0, t), tyre_force(x, u, t), normal_load(u), u(0));
}

}  // namespace mobman
