#pragma once
// Shared fixtures of the C++ tests: the packaged LWA3 model and random chains.
#include <initializer_list>
#include <random>
#include <string>
#include <vector>

#include "mobman/io/urdf.hpp"
#include "mobman/model/arm_model.hpp"

namespace mobman::test {

// The message of the ModelError that f throws ("" if none).
template <class F>
std::string refusal(F&& f) {
  try {
    f();
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

inline const ArmModel& lwa3() {
  static const ArmModel model = load_urdf_file(MOBMAN_LWA3_URDF, "base_link", "flange");
  return model;
}

inline Eigen::VectorXd random_q(const ArmModel& m, std::mt19937& rng) {
  Eigen::VectorXd q(m.dof());
  for (int i = 0; i < m.dof(); ++i) {
    const double lo = std::max(m.joint(i).limits.lower, -M_PI), hi = std::min(m.joint(i).limits.upper, M_PI);
    q(i) = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

// Uniform in [-scale, scale]^n.
inline Eigen::VectorXd random_vector(int n, std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x(i) = u(rng);
  return x;
}

inline Pose random_pose(std::mt19937& rng, double scale = 0.3) {
  std::normal_distribution<double> n(0.0, 1.0);
  Pose P;
  P.R = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
  P.p << scale * n(rng), scale * n(rng), scale * n(rng);
  return P;
}

// A random valid chain: random placements, masses, CoMs and principal
// moments satisfying the triangle inequality, rotated randomly.
inline ArmModel random_chain(std::mt19937& rng, int dof) {
  std::uniform_real_distribution<double> u(0.1, 1.0);
  std::vector<Joint> joints(static_cast<size_t>(dof));
  for (int i = 0; i < dof; ++i) {
    Joint& j = joints[static_cast<size_t>(i)];
    j.name = "j" + std::to_string(i + 1);
    j.link_name = "l" + std::to_string(i + 1);
    j.placement = random_pose(rng);
    j.limits.lower = -3.0;
    j.limits.upper = 3.0;
    j.link.mass = u(rng) * 5.0;
    j.link.com = random_pose(rng, 0.1).p;
    const double a = u(rng), b = u(rng);
    const Eigen::Vector3d d(a, b, std::abs(a - b) + u(rng) * std::min(a, b));  // |a-b| <= c <= a+b
    const Eigen::Matrix3d R = random_pose(rng).R;
    j.link.inertia = 0.01 * R * d.asDiagonal() * R.transpose();
  }
  return ArmModel("random", "base", "tip", joints, random_pose(rng));
}

// A DH chain of `dof` joints (random table, alpha in {0, +-90 deg, random},
// no theta offsets): its placements are about x
// (ArmModel::placements_rotate_about_x), the kernels' cheaper path.
inline ArmModel random_dh_chain(std::mt19937& rng, int dof) {
  const ArmModel base = random_chain(rng, dof);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  const double alphas[4] = {0.0, M_PI_2, -M_PI_2, u(rng) * 4};
  std::vector<DHRow> dh(static_cast<size_t>(dof));
  for (int i = 0; i < dof; ++i) dh[static_cast<size_t>(i)] = {u(rng), u(rng), alphas[(i + dof) % 4], 0.0};
  return ArmModel::from_dh("dh", dh, base.joints());
}

// The models a kernel is compared on: the LWA3, then random chains and random
// DH chains of the given joint counts, drawn in that order from one seed.
inline std::vector<ArmModel> models(unsigned seed, std::initializer_list<int> chain_dofs,
                                    std::initializer_list<int> dh_chain_dofs) {
  std::vector<ArmModel> out{lwa3()};
  std::mt19937 rng(seed);
  for (int n : chain_dofs) out.push_back(random_chain(rng, n));
  for (int n : dh_chain_dofs) out.push_back(random_dh_chain(rng, n));
  return out;
}

}  // namespace mobman::test
