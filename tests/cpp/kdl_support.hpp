#pragma once
// Orocos KDL as the oracle of the tests and the benchmarks (bench/ has this
// folder on its include path): joint vectors as KDL::JntArray, and how far a
// pose is from a KDL frame.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

#include "mobman/spatial/pose.hpp"

namespace mobman::test {

inline KDL::JntArray to_kdl(const Eigen::VectorXd& q) {
  KDL::JntArray j(static_cast<unsigned>(q.size()));
  j.data = q;
  return j;
}

// The largest |difference| of the positions' and the rotations' entries.
inline double pose_error(const Pose& a, const KDL::Frame& b) {
  double e = 0.0;
  for (int r = 0; r < 3; ++r) {
    e = std::max(e, std::abs(a.p(r) - b.p(r)));
    for (int c = 0; c < 3; ++c) e = std::max(e, std::abs(a.R(r, c) - b.M(r, c)));
  }
  return e;
}

}  // namespace mobman::test
