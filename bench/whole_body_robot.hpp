#pragma once
// What the whole-body benchmarks (bench_whole_body, bench_whole_body_dynamics)
// share: mobman.MobileManipulator.lwa3_rmp400() rebuilt in C++ and the same
// robot in Pinocchio, with random states.
//
// The robot: C++ has no loader of its data file, so the build writes its
// parts with the Python API (bench/whole_body_model.py, into
// MOBMAN_WHOLE_BODY_DIR) and WholeBodyRobot rebuilds the MobileManipulator
// from them through the C++ readers (load_urdf_file, ArmModel::from_dh,
// load_base_params, read_number_table); urdf_is_pythons() says whether
// to_urdf() of the result is the text Python's mm.to_urdf() wrote, i.e. the
// same robot to 17 digits (the programs refuse to run otherwise).
//
// Pinocchio's model is that URDF (to_urdf(const MobileManipulator&)) loaded
// by pinocchio::urdf::buildModelFromXML with a JointModelPlanar root: its
// configuration is [x, y, cos beta, sin beta, q_a] and its velocity
// [v_x, v_y, omega] in the base frame B, then qd_a (mobman's nu). Pinocchio's
// configurations are converted once, before timing (its own state
// representation).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "mobman/io/number_table.hpp"
#include "mobman/io/urdf.hpp"

#ifdef MOBMAN_HAVE_PINOCCHIO
#include <pinocchio/multibody.hpp>
#include <pinocchio/parsers/urdf.hpp>
#endif

namespace mobman_bench {

constexpr int kSamples = 64;  // states cycled through (power of two)

inline std::string model_file(const char* name) { return std::string(MOBMAN_WHOLE_BODY_DIR) + "/" + name; }

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw mobman::ModelError(path + ": cannot open (the bench build writes it: bench/whole_body_model.py)");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// An options struct (BaseBody, WholeBodyLimits) from the keys "table.<key>"
// of a number table, by its declaration; the MobileManipulator validates it.
template <class O>
O from_table(const std::map<std::string, double>& values, const std::string& table) {
  O o;
  mobman::options::for_each_field<O>([&](const auto& field) {
    const auto it = values.find(table + "." + field.key);
    if (it == values.end()) throw mobman::ModelError(model_file("whole_body.toml") + ": missing " + table + "." + field.key);
    o.*(field.member) = it->second;
  });
  return o;
}

inline mobman::Pose mount_from_table(const std::map<std::string, double>& values) {
  mobman::Pose m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m.R(i, j) = values.at("mount.r" + std::to_string(i) + std::to_string(j));
    m.p(i) = values.at("mount.p" + std::to_string(i));
  }
  return m;
}

// The arm's joints from its URDF; with a DH table (dh.toml not empty), the
// placements from it, as ArmModel::from_dh builds the arm of a DH data file.
inline mobman::ArmModel arm_model(const std::string& base_link, const std::string& tip_link) {
  mobman::ArmModel urdf = mobman::load_urdf_file(model_file("arm.urdf"), base_link, tip_link);
  const std::map<std::string, double> table = mobman::read_number_table(model_file("dh.toml"));
  if (table.empty()) return urdf;
  std::vector<mobman::DHRow> dh(static_cast<size_t>(urdf.dof()));
  for (int i = 0; i < urdf.dof(); ++i) {
    const std::string row = "row" + std::to_string(i) + ".";
    dh[static_cast<size_t>(i)] = {table.at(row + "d"), table.at(row + "a"), table.at(row + "alpha"),
                                  table.at(row + "theta_offset")};
  }
  return mobman::ArmModel::from_dh(urdf.name(), dh, urdf.joints(), base_link, tip_link);
}

// mobman.MobileManipulator.lwa3_rmp400() rebuilt from the files Python wrote,
// as the binding builds it (MobileManipulator(arm, base, body, mount, limits, name, base_link)).
inline mobman::MobileManipulator lwa3_rmp400() {
  std::istringstream names(read_text(model_file("names.txt")));
  std::string name, base_link, arm_base, arm_tip;
  std::getline(names, name);
  std::getline(names, base_link);
  std::getline(names, arm_base);
  std::getline(names, arm_tip);
  const std::map<std::string, double> values = mobman::read_number_table(model_file("whole_body.toml"));
  return mobman::MobileManipulator(arm_model(arm_base, arm_tip), mobman::load_base_params(model_file("base.toml")),
                                   from_table<mobman::BaseBody>(values, "base_body"), mount_from_table(values),
                                   from_table<mobman::WholeBodyLimits>(values, "limits"), name, base_link);
}

struct WholeBodyRobot {
  std::mt19937 rng{2024};  // the states' (a program draws more from it: velocities, accelerations)
  mobman::MobileManipulator model = lwa3_rmp400();
  std::string urdf = mobman::to_urdf(model);
  std::vector<Eigen::VectorXd> q;  // [x, y, beta, q_a]
#ifdef MOBMAN_HAVE_PINOCCHIO
  pinocchio::Model pin_model;
  std::vector<Eigen::VectorXd> q_pin;  // [x, y, cos beta, sin beta, q_a]
#endif

  // kSamples configurations: x, y in +-5 m, beta in +-pi, q_a within the limits (and +-pi).
  WholeBodyRobot() {
    const mobman::ArmModel& arm = model.arm();
    for (int s = 0; s < kSamples; ++s) {
      Eigen::VectorXd qs(model.configuration_size());
      qs(0) = std::uniform_real_distribution<double>(-5.0, 5.0)(rng);
      qs(1) = std::uniform_real_distribution<double>(-5.0, 5.0)(rng);
      qs(2) = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
      for (int i = 0; i < arm.dof(); ++i) {
        const double lo = std::max(arm.joint(i).limits.lower, -M_PI);
        const double hi = std::min(arm.joint(i).limits.upper, M_PI);
        qs(3 + i) = std::uniform_real_distribution<double>(lo, hi)(rng);
      }
      q.push_back(qs);
    }
#ifdef MOBMAN_HAVE_PINOCCHIO
    pinocchio::urdf::buildModelFromXML(urdf, pinocchio::JointModelPlanar(), pin_model);
    for (const Eigen::VectorXd& qs : q) q_pin.push_back(pinocchio_configuration(qs));
#endif
  }

  // Whether the C++ robot is Python's (its URDF, character for character);
  // if not, writes it beside Python's and says so on stderr.
  bool urdf_is_pythons(const char* program) const {
    if (urdf == read_text(model_file("robot.urdf"))) return true;
    const std::string written = model_file("robot.cpp.urdf");
    std::ofstream(written) << urdf;
    std::fprintf(stderr, "%s: the C++ robot's URDF (%s) is not Python's lwa3_rmp400().to_urdf() (%s)\n", program,
                 written.c_str(), model_file("robot.urdf").c_str());
    return false;
  }

#ifdef MOBMAN_HAVE_PINOCCHIO
  // mobman's q as Pinocchio's: the planar root (cos, sin) of beta; an arm
  // joint of two coordinates (continuous) as (cos, sin) of its angle.
  Eigen::VectorXd pinocchio_configuration(const Eigen::VectorXd& qs) const {
    Eigen::VectorXd out(pin_model.nq);
    out.head<4>() << qs(0), qs(1), std::cos(qs(2)), std::sin(qs(2));
    for (pinocchio::JointIndex j = 2; j < static_cast<pinocchio::JointIndex>(pin_model.njoints); ++j) {
      const int k = pin_model.joints[j].idx_q(), i = 3 + static_cast<int>(j) - 2;
      if (pin_model.joints[j].nq() == 2) {
        out.segment<2>(k) << std::cos(qs(i)), std::sin(qs(i));
      } else {
        out(k) = qs(i);
      }
    }
    return out;
  }
#endif
};

}  // namespace mobman_bench
