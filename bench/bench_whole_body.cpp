// Whole-body kinematics of the mobile manipulator side by side: mobman and
// Pinocchio (C++ headers of the pin wheel, compiled into this program with
// the same flags as mobman), on mobman.MobileManipulator.lwa3_rmp400() (the
// LWA3 on the RMP400, python/mobman/data/lwa3_rmp400.toml).
//
// The robot: C++ has no loader of that file, so the build writes its parts
// with the Python API (bench/whole_body_model.py, into MOBMAN_WHOLE_BODY_DIR)
// and this program rebuilds the MobileManipulator from them through the C++
// readers (load_urdf_file, ArmModel::from_dh, load_base_params,
// read_number_table); it refuses
// to run unless to_urdf() of the result is the text Python's mm.to_urdf()
// wrote, i.e. the same robot to 17 digits.
//
// Pinocchio's model is that URDF (to_urdf(const MobileManipulator&)) loaded
// by pinocchio::urdf::buildModelFromXML with a JointModelPlanar root: its
// configuration is [x, y, cos beta, sin beta, q_a] and its velocity
// [v_x, v_y, omega] in the base frame B, then qd_a. The eta -> velocity map
// of the skid-steer base is v_x = v, v_y = -x_ICR omega (3.87), so J_n's two
// base columns are J_pin's columns (0) and (-x_ICR (1) + (2)), and its arm
// columns are J_pin's: to_input_columns() writes them in place, and J_n is
// the last 2 + n columns of J_pin (no copy). Pinocchio's configurations are
// converted once, before timing (its own state representation).
//
// Every peer computes the same thing (checked once at start to 1e-12, the
// program refuses to run otherwise), on the same fixed set of random states
// cycled through, so that no result can be constant-folded (benchmarks
// whole_body_<quantity>/<peer>; bench/compare.py reports them):
//   fk           end-effector pose in the world
//                mobman whole_body_forward_kinematics; Pinocchio
//                forwardKinematics + updateFramePlacement(tip)
//   jacobian     J_n (6 x 9), world axes at the end-effector, columns eta
//                mobman whole_body_jacobian; Pinocchio computeFrameJacobian
//                (LOCAL_WORLD_ALIGNED) + to_input_columns
//   fk_jacobian  both (the goal of the issue: FK + J_n)
//                mobman whole_body_forward_kinematics + whole_body_jacobian;
//                Pinocchio computeFrameJacobian + to_input_columns alone
//                (it also leaves the tip pose in data.oMf: its cheapest way
//                to both, one kinematic pass; forwardKinematics before it
//                would time a second pass)
//   fk_jacobian_one_pass  the same, mobman's whole_body_jacobian(..., Jn, T)
//                giving both from one pass
#include <benchmark/benchmark.h>

#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "mobman/io/number_table.hpp"
#include "mobman/io/urdf.hpp"
#include "mobman/kinematics/whole_body_forward_kinematics.hpp"
#include "mobman/kinematics/whole_body_jacobian.hpp"

#ifdef MOBMAN_HAVE_PINOCCHIO
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/multibody.hpp>
#include <pinocchio/parsers/urdf.hpp>
#endif

namespace {

using mobman::MobileManipulator;
using mobman::Pose;

constexpr int kSamples = 64;  // states cycled through (power of two)
using Bench = void (*)(benchmark::State&);

std::string model_file(const char* name) { return std::string(MOBMAN_WHOLE_BODY_DIR) + "/" + name; }

std::string read_text(const std::string& path) {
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

Pose mount_from_table(const std::map<std::string, double>& values) {
  Pose m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m.R(i, j) = values.at("mount.r" + std::to_string(i) + std::to_string(j));
    m.p(i) = values.at("mount.p" + std::to_string(i));
  }
  return m;
}

// The arm's joints from its URDF; with a DH table (dh.toml not empty), the
// placements from it, as ArmModel::from_dh builds the arm of a DH data file.
mobman::ArmModel arm_model(const std::string& base_link, const std::string& tip_link) {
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
MobileManipulator lwa3_rmp400() {
  std::istringstream names(read_text(model_file("names.txt")));
  std::string name, base_link, arm_base, arm_tip;
  std::getline(names, name);
  std::getline(names, base_link);
  std::getline(names, arm_base);
  std::getline(names, arm_tip);
  const std::map<std::string, double> values = mobman::read_number_table(model_file("whole_body.toml"));
  return MobileManipulator(arm_model(arm_base, arm_tip),
                           mobman::load_base_params(model_file("base.toml")),
                           from_table<mobman::BaseBody>(values, "base_body"), mount_from_table(values),
                           from_table<mobman::WholeBodyLimits>(values, "limits"), name, base_link);
}

struct Fixture {
  MobileManipulator model = lwa3_rmp400();
  std::string urdf = mobman::to_urdf(model);
  std::vector<Eigen::VectorXd> q;  // [x, y, beta, q_a]
#ifdef MOBMAN_HAVE_PINOCCHIO
  pinocchio::Model pin_model;
  pinocchio::FrameIndex pin_tip = 0;
  std::vector<Eigen::VectorXd> q_pin;  // [x, y, cos beta, sin beta, q_a]
#endif

  Fixture() {
    std::mt19937 rng(2024);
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
    pin_tip = pin_model.getFrameId(arm.tip_link());
    for (const Eigen::VectorXd& qs : q) q_pin.push_back(pinocchio_configuration(qs));
#endif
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

Fixture& fixture() {
  static Fixture f;
  return f;
}

#ifdef MOBMAN_HAVE_PINOCCHIO
double pose_error(const Pose& a, const pinocchio::SE3& b) {
  return std::max((a.R - b.rotation()).cwiseAbs().maxCoeff(), (a.p - b.translation()).cwiseAbs().maxCoeff());
}

// J_pin's velocity columns [v_x, v_y, omega, qd_a] turned into eta's
// [v, omega, qd_a] in place: v_x = v, v_y = -x_ICR omega. J_n is then
// J.rightCols(2 + dof).
void to_input_columns(double x_icr, pinocchio::Data::Matrix6x& J) noexcept {
  J.col(2) -= x_icr * J.col(1);
  J.col(1) = J.col(0);
}
#endif

// The peers must compute the same numbers, or the timings compare different work.
bool peers_agree() {
  Fixture& f = fixture();
  const std::string python_urdf = read_text(model_file("robot.urdf"));
  if (f.urdf != python_urdf) {
    const std::string written = model_file("robot.cpp.urdf");
    std::ofstream(written) << f.urdf;
    std::fprintf(stderr, "bench_whole_body: the C++ robot's URDF (%s) is not Python's lwa3_rmp400().to_urdf() (%s)\n",
                 written.c_str(), model_file("robot.urdf").c_str());
    return false;
  }
#ifdef MOBMAN_HAVE_PINOCCHIO
  const int n = f.model.arm_dof(), m = f.model.input_size();
  if (f.pin_model.nq != 4 + n || f.pin_model.nv != 3 + n || f.pin_tip >= f.pin_model.frames.size()) {
    std::fprintf(stderr, "bench_whole_body: Pinocchio's model has nq %d, nv %d (expected %d, %d), tip frame %zu\n",
                 f.pin_model.nq, f.pin_model.nv, 4 + n, 3 + n, f.pin_tip);
    return false;
  }
  pinocchio::Data data(f.pin_model), data_fk(f.pin_model);
  pinocchio::Data::Matrix6x Jp = pinocchio::Data::Matrix6x::Zero(6, f.pin_model.nv);
  double err = 0.0;
  for (int s = 0; s < kSamples; ++s) {
    const Pose T = mobman::whole_body_forward_kinematics(f.model, f.q[s]);
    mobman::WholeBodyJacobian Jn;
    mobman::whole_body_jacobian(f.model, f.q[s], Jn);

    pinocchio::forwardKinematics(f.pin_model, data_fk, f.q_pin[s]);
    pinocchio::updateFramePlacement(f.pin_model, data_fk, f.pin_tip);
    err = std::max(err, pose_error(T, data_fk.oMf[f.pin_tip]));
    pinocchio::computeFrameJacobian(f.pin_model, data, f.q_pin[s], f.pin_tip, pinocchio::LOCAL_WORLD_ALIGNED, Jp);
    to_input_columns(f.model.base().x_icr, Jp);
    err = std::max(err, (Jn - Jp.rightCols(m)).cwiseAbs().maxCoeff());
    err = std::max(err, pose_error(T, data.oMf[f.pin_tip]));  // the pose fk_jacobian/pinocchio leaves
    Pose T_one_pass;
    mobman::whole_body_jacobian(f.model, f.q[s], Jn, T_one_pass);
    err = std::max(err, pose_error(T_one_pass, data.oMf[f.pin_tip]));
    err = std::max(err, (Jn - Jp.rightCols(m)).cwiseAbs().maxCoeff());
  }
  std::fprintf(stderr, "peers agree on fk, J_n: max |difference| = %.3g over %d states (limit 1e-12)\n", err, kSamples);
  return err < 1e-12;
#else
  return true;
#endif
}

// Times compute(s) over the cycled samples s, one per iteration, for a
// computation that writes its result: DoNotOptimize(written) and
// ClobberMemory keep the writes.
template <class Written, class Compute>
void time_writes(benchmark::State& st, const Written& written, Compute compute) {
  unsigned k = 0;
  for (auto _ : st) {
    compute(k++ & (kSamples - 1));
    benchmark::DoNotOptimize(written);
    benchmark::ClobberMemory();
  }
}

// ------------------------------------------------------------------- mobman
void fk_mobman(benchmark::State& st) {
  Fixture& f = fixture();
  unsigned k = 0;
  for (auto _ : st) {
    Pose T = mobman::whole_body_forward_kinematics(f.model, f.q[k++ & (kSamples - 1)]);
    benchmark::DoNotOptimize(T);
  }
}

void jacobian_mobman(benchmark::State& st) {
  Fixture& f = fixture();
  mobman::WholeBodyJacobian Jn(6, f.model.input_size());
  time_writes(st, Jn.data(), [&](unsigned s) { mobman::whole_body_jacobian(f.model, f.q[s], Jn); });
}

void fk_jacobian_mobman(benchmark::State& st) {
  Fixture& f = fixture();
  mobman::WholeBodyJacobian Jn(6, f.model.input_size());
  Pose T;
  time_writes(st, Jn.data(), [&](unsigned s) {
    T = mobman::whole_body_forward_kinematics(f.model, f.q[s]);
    benchmark::DoNotOptimize(T);
    mobman::whole_body_jacobian(f.model, f.q[s], Jn);
  });
}

// whole_body_jacobian with the pose: one pass for both.
void fk_jacobian_one_pass_mobman(benchmark::State& st) {
  Fixture& f = fixture();
  mobman::WholeBodyJacobian Jn(6, f.model.input_size());
  Pose T;
  time_writes(st, Jn.data(), [&](unsigned s) {
    mobman::whole_body_jacobian(f.model, f.q[s], Jn, T);
    benchmark::DoNotOptimize(T);
  });
}

#ifdef MOBMAN_HAVE_PINOCCHIO
// ---------------------------------------------------------------- Pinocchio
void fk_pinocchio(benchmark::State& st) {
  Fixture& f = fixture();
  pinocchio::Data data(f.pin_model);
  time_writes(st, data.oMf[f.pin_tip], [&](unsigned s) {
    pinocchio::forwardKinematics(f.pin_model, data, f.q_pin[s]);
    pinocchio::updateFramePlacement(f.pin_model, data, f.pin_tip);
  });
}

// Also fk_jacobian: computeFrameJacobian(LOCAL_WORLD_ALIGNED) leaves the tip pose in data.oMf.
void jacobian_pinocchio(benchmark::State& st) {
  Fixture& f = fixture();
  pinocchio::Data data(f.pin_model);
  pinocchio::Data::Matrix6x J = pinocchio::Data::Matrix6x::Zero(6, f.pin_model.nv);
  const double x_icr = f.model.base().x_icr;
  time_writes(st, J.data(), [&](unsigned s) {
    pinocchio::computeFrameJacobian(f.pin_model, data, f.q_pin[s], f.pin_tip, pinocchio::LOCAL_WORLD_ALIGNED, J);
    to_input_columns(x_icr, J);
    benchmark::DoNotOptimize(data.oMf[f.pin_tip]);
  });
}
#else
constexpr Bench fk_pinocchio = nullptr, jacobian_pinocchio = nullptr;  // not built
#endif

// Registers quantity/mobman and quantity/pinocchio (left out when not built).
void register_peers(const std::string& quantity, Bench mobman, Bench pinocchio) {
  benchmark::RegisterBenchmark((quantity + "/mobman").c_str(), mobman);
  if (pinocchio) benchmark::RegisterBenchmark((quantity + "/pinocchio").c_str(), pinocchio);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (!peers_agree()) {
      std::fprintf(stderr, "bench_whole_body: the peers disagree; the timings would compare different work\n");
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_whole_body: %s\n", e.what());
    return 1;
  }
  register_peers("whole_body_fk", fk_mobman, fk_pinocchio);
  register_peers("whole_body_jacobian", jacobian_mobman, jacobian_pinocchio);
  // Pinocchio's Jacobian pass gives the pose too.
  register_peers("whole_body_fk_jacobian", fk_jacobian_mobman, jacobian_pinocchio);
  register_peers("whole_body_fk_jacobian_one_pass", fk_jacobian_one_pass_mobman, jacobian_pinocchio);
  benchmark::AddCustomContext("mobman_flags", MOBMAN_BENCH_FLAGS);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
