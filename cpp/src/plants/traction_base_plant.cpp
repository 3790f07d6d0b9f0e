#include "mobman/plants/traction_base_plant.hpp"

#include <Eigen/LU>
#include <cmath>

#include "mobman/base/slip.hpp"
#include "mobman/base/wheel_friction.hpp"
#include "mobman/math/angles.hpp"

namespace mobman {

TractionBasePlant::TractionBasePlant(const BaseParams& vehicle, const TractionBaseOptions& options,
                                     const TrackOptions& track)
    : vehicle_((validate(vehicle, "vehicle"), vehicle)),
      opt_((validate(options, "plant"), options)),
      tyre_(opt_.wheel.tyre, "plant.wheel.tyre"),
      road_(opt_.road, track, "plant.road") {
  const double a = vehicle.rear_axle, b = vehicle.front_axle, c = vehicle.half_track, h = opt_.cog_height;
  const double m = vehicle.mass, L = vehicle.wheelbase();
  wx_ << -a, b, b, -a;
  wy_ << c, c, -c, -c;
  fz0_ = wheel_normal_loads(vehicle);  // (3.94)
  // Braking (a_x < 0) loads the front; turning left (a_y > 0) loads the right.
  load_x_ << 1.0, -1.0, -1.0, 1.0;
  load_x_ *= m * h / (2.0 * L);
  load_y_ << -1.0, -1.0, 1.0, 1.0;
  load_y_ *= m * h / (4.0 * c);
}

TractionBasePlant::State TractionBasePlant::rolling(double x, double y, double psi, double u) const noexcept {
  State s = State::Zero();
  s << x, y, psi, u, 0.0, 0.0, Wheels::Constant(u / vehicle_.wheel_radius);
  return s;
}

TractionBasePlant::Contact TractionBasePlant::contact(const State& x, const Input& in, double t) const noexcept {
  const double R = vehicle_.wheel_radius, m = vehicle_.mass, floor = opt_.wheel.slip_floor;
  const double cp = std::cos(x(2)), sp = std::sin(x(2)), u = x(3), v = x(4), r = x(5);
  Contact c;
  Wheels gx, gy;  // force per unit load
  for (int i = 0; i < 4; ++i) {
    const double vx = u - r * wy_(i), vy = v + r * wx_(i), rolling = R * x(6 + i);
    c.slip(i) = longitudinal_slip(rolling, vx, floor);
    c.alpha(i) = slip_angle(vx, vy, floor);
    c.scale(i) = road_.scale(x(0) + cp * wx_(i) - sp * wy_(i), x(1) + sp * wx_(i) + cp * wy_(i), t);
    const Eigen::Vector2d g = c.scale(i) * tyre_.forces(c.slip(i), c.alpha(i), 1.0, sliding_speed(rolling, vx, vy));
    gx(i) = g.x(), gy(i) = g.y();
  }
  const Wheels base = fz0_ + in.tail<4>();
  const double resist = driving_resistance(opt_.wheel, m, vehicle_.gravity, u);
  // m a = sum (F_z0 + dF_z + load_x a_x + load_y a_y) g - resistance: linear in (a_x, a_y).
  Eigen::Matrix2d A;
  A << m - load_x_.dot(gx), -load_y_.dot(gx), -load_x_.dot(gy), m - load_y_.dot(gy);
  const Eigen::Vector2d rhs(base.dot(gx) - resist, base.dot(gy));
  const double det = A.determinant();
  c.acceleration = std::abs(det) > 1e-6 * m * m ? Eigen::Vector2d(A.inverse() * rhs) : Eigen::Vector2d(rhs / m);
  c.fz = (base + load_x_ * c.acceleration.x() + load_y_ * c.acceleration.y()).cwiseMax(0.0);
  c.fx = c.fz.cwiseProduct(gx);
  c.fy = c.fz.cwiseProduct(gy);
  return c;
}

TractionBasePlant::State TractionBasePlant::derivative(const State& x, const Input& in, double t) const noexcept {
  const Contact c = contact(x, in, t);
  const double m = vehicle_.mass, R = vehicle_.wheel_radius;
  const double cp = std::cos(x(2)), sp = std::sin(x(2)), u = x(3), v = x(4), r = x(5);
  const double resist = driving_resistance(opt_.wheel, m, vehicle_.gravity, u);
  State d;
  d(0) = u * cp - v * sp;
  d(1) = u * sp + v * cp;
  d(2) = r;
  d(3) = (c.fx.sum() - resist) / m + v * r;
  d(4) = c.fy.sum() / m - u * r;
  d(5) = (wx_.dot(c.fy) - wy_.dot(c.fx)) / vehicle_.yaw_inertia;
  d.tail<4>() = (in.head<4>() - R * c.fx - opt_.wheel.wheel_damping * x.tail<4>()) / opt_.wheel.wheel_inertia;
  return d;
}

Eigen::Vector2d TractionBasePlant::track_offset(const State& x) const noexcept {
  const Eigen::Vector3d line = road_.track().line(x(0));
  return Eigen::Vector2d((x(1) - line(0)) / std::sqrt(1.0 + line(1) * line(1)), wrap_angle(x(2) - std::atan(line(1))));
}

void TractionBasePlant::channels(sim::Log& log) const {
  log.add({{"pose", 3}, {"body_velocity", 3}, {"omega", 4}, {"slip", 4}, {"mu_scale", 4}, {"fx", 4}, {"fz", 4},
           {"tau", 4}, {"track_offset", 2}});
}

void TractionBasePlant::record(sim::LogRow& row, const State& x, const Input& u, double t) const noexcept {
  const Contact c = contact(x, u, t);
  row.put(Eigen::Vector3d(x.head<3>()), Eigen::Vector3d(x.segment<3>(3)), Wheels(x.tail<4>()), c.slip, c.scale, c.fx,
          c.fz, Wheels(u.head<4>()), track_offset(x));
}

}  // namespace mobman
