#pragma once
// A driven wheel with its spin as a state (docs/traction.md, "Plants"):
//   J_w omega' = tau - R F_x - b omega,
// F_x from the tyre model at the regularised slip (base/slip.hpp) times the
// road's scale (plants/road_map.hpp). WheelOptions is what every wheel of
// the traction plants shares; QuarterVehiclePlant is one wheel carrying its
// share m of the vehicle along x:
//   m v' = F_x - F_f - F_w,  F_f = f m g sgn~(v),  F_w = rho C_0 A v |v| / 2,
// with the normal load F_z = m g plus the input's load offset (the loads
// stay an input, for a plant that knows them better, e.g. the mobile
// manipulator's wheel loads). sgn~(v) = tanh(v / v_floor) keeps F_f smooth
// at standstill.
// State [x, v, omega] [m, m/s, rad/s]; input [tau, dF_z] [N m, N].
// Channels: omega, v, slip, mu_scale, fx, fz, tau.
#include <Eigen/Core>
#include <string>

#include "mobman/base/tyre_model.hpp"
#include "mobman/options.hpp"
#include "mobman/plants/road_map.hpp"
#include "mobman/sim/log.hpp"

namespace mobman {

struct WheelOptions {
  double wheel_inertia = kUnset;     // J_w [kg m^2] (with the drive's reflected inertia)
  double wheel_damping = kUnset;     // b [N m s/rad]
  double roll_coefficient = kUnset;  // f [-]
  double air_density = kUnset;       // rho [kg/m^3]
  double drag_coefficient = kUnset;  // C_0 [-]
  double frontal_area = kUnset;      // A [m^2]
  double slip_floor = kUnset;        // v_floor of the slip's denominator [m/s]
  TyreOptions tyre;
  static auto fields() {
    using S = WheelOptions;
    using namespace options;
    return std::make_tuple(option("wheel_inertia", &S::wheel_inertia, positive(), "J_w [kg m^2]"),
                           option("wheel_damping", &S::wheel_damping, non_negative(), "b [N m s/rad]"),
                           option("roll_coefficient", &S::roll_coefficient, non_negative(), "f [-]"),
                           option("air_density", &S::air_density, non_negative(), "rho [kg/m^3]"),
                           option("drag_coefficient", &S::drag_coefficient, non_negative(), "C_0 [-]"),
                           option("frontal_area", &S::frontal_area, non_negative(), "A [m^2]"),
                           option("slip_floor", &S::slip_floor, positive(), "v_floor of the slip ratio [m/s]"),
                           option("tyre", &S::tyre, "the tyre-road friction model"));
  }
};

struct QuarterVehicleOptions {
  double mass = kUnset;          // m carried by the wheel [kg]
  double wheel_radius = kUnset;  // R [m]
  double gravity = kUnset;       // g [m/s^2]
  WheelOptions wheel;
  RoadMapOptions road;
  static auto fields() {
    using S = QuarterVehicleOptions;
    using namespace options;
    return std::make_tuple(option("mass", &S::mass, positive(), "m carried by the wheel [kg]"),
                           option("wheel_radius", &S::wheel_radius, positive(), "R [m]"),
                           option("gravity", &S::gravity, positive(), "g [m/s^2]"),
                           option("wheel", &S::wheel, "the wheel and its tyre"),
                           option("road", &S::road, "the road's friction over x and t"));
  }
};

// The longitudinal resistance F_f + F_w [N] at speed u of a vehicle of mass m.
double driving_resistance(const WheelOptions& w, double mass, double gravity, double u) noexcept;

class QuarterVehiclePlant {
 public:
  using State = Eigen::Vector3d;  // [x, v, omega]
  using Input = Eigen::Vector2d;  // [tau, dF_z]
  using Measurement = State;
  static constexpr int kPositions = 1;

  // Validates (ModelError naming plant.<key>).
  explicit QuarterVehiclePlant(const QuarterVehicleOptions& options);
  const QuarterVehicleOptions& options() const noexcept { return opt_; }
  const TyreModel& tyre() const noexcept { return tyre_; }
  const RoadMap& road() const noexcept { return road_; }
  static State state(double x, double v, double omega) noexcept { return State(x, v, omega); }

  double slip(const State& x) const noexcept;
  double normal_load(const Input& u) const noexcept { return opt_.mass * opt_.gravity + u(1); }
  // F_x [N] at (x, u, t).
  double tyre_force(const State& x, const Input& u, double t) const noexcept;
  State derivative(const State& x, const Input& u, double t) const noexcept;
  Measurement measure(const State& x) const noexcept { return x; }

  void channels(sim::Log& log) const;
  void record(sim::LogRow& row, const State& x, const Input& u, double t) const noexcept;

 private:
  QuarterVehicleOptions opt_;
  TyreModel tyre_;
  RoadMap road_;
};

}  // namespace mobman
