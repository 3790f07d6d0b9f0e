#pragma once
// The four wheels' normal loads of a base that stays flat, and its tip-over
// margin, from the support wrench of the coupled inverse dynamics
// (WholeBodyWrenches::support, dynamics/whole_body_rnea.hpp): its f_z and
// roll and pitch moments n_x, n_y about B's origin on the ground are what the
// normal loads N_i at the contact points (x_i, y_i, 0) carry,
//   sum N_i = f_z,   sum y_i N_i = n_x,   -sum x_i N_i = n_y
// (the wheels' ground-plane forces act at z = 0 and add no roll or pitch
// moment about B's origin). Four wheels make the loads statically
// indeterminate; the closure is a rigid chassis on four equal vertical
// springs (docs/mobile-manipulator.md): the deflections, hence the loads, are
// a linear function of the contact position, N_i = alpha + beta x_i +
// gamma y_i. That reproduces (3.94) at rest. A wheel whose load would be
// negative leaves the ground (a spring cannot pull): the other three carry
// f_z, n_x, n_y alone (statically determinate). The zero-moment point
// (x, y) = (-n_y, n_x) / f_z is where the resultant normal force acts; a
// ZMP outside the support rectangle [-a, b] x [-c, c] means the base tips
// (about the nearest edge: the loads are then those of the ZMP moved onto
// it). Wheel numbering and (a, b, c) as in model/base_params.hpp.
// noexcept, allocation-free.
#include <Eigen/Core>

#include "mobman/model/base_params.hpp"
#include "mobman/spatial/motion.hpp"

namespace mobman {

struct WheelLoads {
  Eigen::Vector4d normal = Eigen::Vector4d::Zero();  // N_1..N_4 [N], >= 0
  int lifted = 0;                // bit i set: wheel i + 1 carries nothing (it leaves the ground)
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();  // zero-moment point (x, y) in B [m] (0 when airborne)
  // Signed distance of the ZMP to the support rectangle's boundary [m]:
  // positive inside, negative outside (the base tips), -infinity when the
  // ground carries nothing (f_z <= 0: the robot would leave the ground).
  double margin = 0.0;
  bool tipping() const noexcept { return !(margin >= 0.0); }
};

WheelLoads wheel_loads(const BaseParams& base, const spatial::Force& support) noexcept;

// The loads as a linear map of (f_z, n_x, n_y) for a given set of wheels in
// the air (`lifted`: 0, the four-wheel closure, or one wheel's bit, the other
// three's statics): N = L (f_z, n_x, n_y) while that set holds. The coupled
// plant solves its acceleration with it (plants/whole_body_plant.hpp).
using LoadMap = Eigen::Matrix<double, 4, 3>;
LoadMap load_map(const BaseParams& base, int lifted) noexcept;

// The signed distance of (x, y) [m] to the boundary of the support rectangle
// [-a, b] x [-c, c] of the wheels' contact points: positive inside.
double support_margin(const BaseParams& base, const Eigen::Vector2d& point) noexcept;

}  // namespace mobman
