#pragma once
// Shared fixtures of the whole-body tests: the LWA3 on the RMP400 (as data/lwa3_rmp400.toml) and a
// resolver configuration that exercises every option.
#include "mobman/control/whole_body/whole_body_resolver.hpp"
#include "mobman/io/number_table.hpp"
#include "test_support.hpp"

namespace mobman::test {

inline MobileManipulator lwa3_rmp400() {
  std::string p = MOBMAN_LWA3_URDF;
  const BaseParams base = load_base_params(p.substr(0, p.find_last_of('/') + 1) + "rmp400.toml");
  Pose mount;
  mount.p << 0.30, 0.0, 0.53;
  return MobileManipulator(lwa3(), base, BaseBody{0.265, 7.54, 12.61}, mount, WholeBodyLimits{1.5, 1.5, 30.4});
}

inline WholeBodyResolverOptions resolver_options() {
  WholeBodyResolverOptions o;
  o.position_gain = 5.0;
  o.orientation_gain = 5.0;
  o.null_space_gain = 1.0;
  o.null_space_share = 0.5;
  o.singular_threshold = 0.02;
  o.max_damping = 0.05;
  o.objective.manipulability = 1.0;
  o.objective.joint_limits = 1.0;
  o.objective.heading = 0.5;
  o.objective.obstacles = 10.0;
  o.objective.obstacle_circles.resize(3);
  o.objective.obstacle_circles << 1.5, 0.8, 0.3;
  o.objective.base_radius = 0.68;
  o.objective.obstacle_influence = 0.5;
  o.wpinv.base_weight = 5.0;
  o.priority.heading_gain = 1.0;
  o.priority.obstacle_gain = 1.0;
  o.priority.damping = 1e-3;
  o.rg.min_conditioning = 1e-3;
  o.qp.base_weight = 1.0;
  o.qp.arm_weight = 0.1;
  o.qp.slack_weight = 1e4;
  o.qp.slack_limit = 10.0;
  o.qp.damper_influence = 0.3;
  o.qp.damper_stop = 0.05;
  o.qp.damper_gain = 1.0;
  o.qp.obstacle_stop = 0.05;
  o.qp.obstacle_gain = 0.5;
  o.qp.manipulability_gain = 0.1;
  o.qp.heading_gain = 0.1;
  o.qp.max_iterations = 1000;
  o.qp.tolerance = 1e-9;
  return o;
}

}  // namespace mobman::test
