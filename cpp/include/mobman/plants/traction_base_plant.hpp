#pragma once
// The four-wheel skid-steer base with its wheels' spin as states and tyre
// forces from the slip of each wheel (docs/traction.md, "Plants"): the
// chassis a planar rigid body (mass m, yaw inertia I_z of the vehicle,
// model/base_params.hpp) under the four tyre forces, the roll resistance
// F_f = f m g sgn~(u) and the wind F_w = rho C_0 A u |u| / 2 along body x,
//   m (u' - v r) = sum F_x - F_f - F_w,  m (v' + u r) = sum F_y,
//   I_z r' = sum (x_i F_y,i - y_i F_x,i),  J_w omega_i' = tau_i - R F_x,i - b omega_i,
// and normal loads from the COG height h under the body-frame acceleration:
//   F_z,i = F_z0,i -/+ m a_x h / (2 (l_f + l_r)) (front/rear) -/+ m a_y h / (4 c) (left/right)
// plus the input's load offsets (the loads stay an input: a plant that
// knows them better, the mobile manipulator's wheel loads, adds them). The
// tyre forces are linear in F_z at given slips, so (a_x, a_y) and the loads
// are solved together (a 2x2 linear system); a load below 0 is a lifted
// wheel (0). Wheels 1 rear-left, 2 front-left, 3 front-right, 4 rear-right
// (data/rmp400.toml), at body (x, y) = (-a, c), (b, c), (b, -c), (-a, -c).
// State [X, Y, psi, u, v, r, omega_1..4]; input [tau_1..4, dF_z,1..4].
// Channels: pose (3), body_velocity (3), omega (4), slip (4), mu_scale (4),
// fx (4), fz (4), tau (4), track_offset (2: the distance left of the track's centre
// line [m] and the heading against its tangent [rad], at the pose's x).
#include <Eigen/Core>
#include <string>

#include "mobman/base/tyre_model.hpp"
#include "mobman/model/base_params.hpp"
#include "mobman/options.hpp"
#include "mobman/plants/road_map.hpp"
#include "mobman/plants/wheel_plant.hpp"
#include "mobman/sim/log.hpp"

namespace mobman {

struct TractionBaseOptions {
  double cog_height = kUnset;  // h [m]
  WheelOptions wheel;
  RoadMapOptions road;
  static auto fields() {
    using S = TractionBaseOptions;
    using namespace options;
    return std::make_tuple(option("cog_height", &S::cog_height, non_negative(), "h, COG above the ground [m]"),
                           option("wheel", &S::wheel, "each wheel and its tyre"),
                           option("road", &S::road, "the road's friction over x, y, t"));
  }
};

class TractionBasePlant {
 public:
  using State = Eigen::Matrix<double, 10, 1>;
  using Input = Eigen::Matrix<double, 8, 1>;
  using Measurement = State;
  using Wheels = Eigen::Vector4d;
  static constexpr int kPositions = 3;

  // What the tyres do at a state: per wheel.
  struct Contact {
    Wheels slip, alpha, scale, fx, fy, fz;
    Eigen::Vector2d acceleration;  // body-frame (a_x, a_y) of the COG [m/s^2]
  };

  // Validates (ModelError naming plant.<key>); `track` is the road map's centre line.
  TractionBasePlant(const BaseParams& vehicle, const TractionBaseOptions& options, const TrackOptions& track);
  const TyreModel& tyre() const noexcept { return tyre_; }
  const RoadMap& road() const noexcept { return road_; }
  // Body (x, y) of wheel i.
  Eigen::Vector2d wheel_position(int i) const noexcept { return Eigen::Vector2d(wx_(i), wy_(i)); }
  Wheels static_loads() const noexcept { return fz0_; }
  // Moving straight at speed u along heading psi from (x, y), wheels rolling.
  State rolling(double x, double y, double psi, double u) const noexcept;

  Contact contact(const State& x, const Input& u, double t) const noexcept;
  Eigen::Vector2d track_offset(const State& x) const noexcept;
  State derivative(const State& x, const Input& u, double t) const noexcept;
  Measurement measure(const State& x) const noexcept { return x; }

  void channels(sim::Log& log) const;
  void record(sim::LogRow& row, const State& x, const Input& u, double t) const noexcept;

 private:
  BaseParams vehicle_;
  TractionBaseOptions opt_;
  TyreModel tyre_;
  RoadMap road_;
  Wheels wx_, wy_, fz0_, load_x_, load_y_;  // load_*: dF_z,i per unit a_x, a_y [kg]
};

}  // namespace mobman
