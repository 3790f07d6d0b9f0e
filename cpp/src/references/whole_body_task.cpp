#include "mobman/references/whole_body_task.hpp"

#include <cmath>

#include "mobman/sim/log.hpp"

namespace mobman {

double CornerPathOptions::length() const noexcept { return 2 * straight_length + radius * std::abs(turn_angle); }

WholeBodyTask::WholeBodyTask(const WholeBodyTaskOptions& o, const std::string& where) : options_(o) {
  if (o.kind == WholeBodyTaskKind::kHelix) {
    validate(o.helix, options::join(where, "helix"));
    helix_ = o.helix.path();
    helix_.validate((options::join(where, "helix")).c_str());
  } else {
    validate(o.corner, options::join(where, "corner"));
    corner_orientation_ = rotation_from_roll_pitch_yaw(o.corner.orientation_rpy);
  }
}

WholeBodyTaskSample WholeBodyTask::sample(double t) const noexcept {
  if (options_.kind == WholeBodyTaskKind::kCorner) return corner(t);
  Sample r;
  r.pose.R = helix_.orientation;
  r.pose.p = helix_.position(t);
  r.twist.head<3>() = helix_.velocity_at(t);
  return r;
}

WholeBodyTaskSample WholeBodyTask::corner(double t) const noexcept {
  const CornerPathOptions& c = options_.corner;
  const double L = c.straight_length, arc = c.radius * std::abs(c.turn_angle);
  const double s = std::min(std::max(t, 0.0) * c.speed, c.length());
  const double moving = t >= 0 && s < c.length() ? c.speed : 0.0;
  const double sign = c.turn_angle >= 0 ? 1.0 : -1.0;
  const Eigen::Vector3d t0(std::cos(c.heading), std::sin(c.heading), 0.0);
  const Eigen::Vector3d n0(-t0.y(), t0.x(), 0.0);  // left normal
  Sample r;
  double turned = 0.0, yaw_rate = 0.0;
  if (s <= L) {
    r.pose.p = c.start + s * t0;
  } else {
    const Eigen::Vector3d centre = c.start + L * t0 + sign * c.radius * n0;
    const double a = sign * std::min(s - L, arc) / c.radius;
    const Eigen::Vector3d from_centre = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) * (-sign * c.radius * n0);
    r.pose.p = centre + from_centre;
    turned = a;
    if (s < L + arc) {
      yaw_rate = sign * moving / c.radius;
    } else {
      r.pose.p += (s - L - arc) * (Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) * t0);
    }
  }
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(turned, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  r.pose.R = Rz * corner_orientation_;
  r.twist.head<3>() = moving * (Rz * t0);
  r.twist(5) = yaw_rate;
  return r;
}

void WholeBodyTask::channels(sim::Log& log) const { log.add({{"desired_position", 3}, {"desired_rpy", 3}}); }

void WholeBodyTask::record(sim::LogRow& row, const Sample& r) const noexcept {
  row.put(r.pose.p, roll_pitch_yaw(r.pose.R));
}

}  // namespace mobman
