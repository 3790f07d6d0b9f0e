// Whole-body kinematics of the mobile manipulator side by side: mobman and
// Pinocchio (C++ headers of the pin wheel, compiled into this program with
// the same flags as mobman), on mobman.MobileManipulator.lwa3_rmp400() (the
// LWA3 on the RMP400, python/mobman/data/lwa3_rmp400.toml).
//
// The robot and Pinocchio's model of it: bench/whole_body_robot.hpp. The
// eta -> velocity map of the skid-steer base is v_x = v, v_y = -x_ICR omega
// (3.87), so J_n's two base columns are J_pin's columns (0) and
// (-x_ICR (1) + (2)), and its arm columns are J_pin's: to_input_columns()
// writes them in place, and J_n is the last 2 + n columns of J_pin (no copy).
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
#include <string>

#include "bench_support.hpp"
#include "mobman/kinematics/whole_body_forward_kinematics.hpp"
#include "mobman/kinematics/whole_body_jacobian.hpp"
#include "whole_body_robot.hpp"

#ifdef MOBMAN_HAVE_PINOCCHIO
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#endif

namespace {

using mobman::MobileManipulator;
using mobman::Pose;
using mobman_bench::kSamples;

using mobman_bench::Bench;
using mobman_bench::register_peers;
using mobman_bench::time_writes;

struct Fixture : mobman_bench::WholeBodyRobot {
#ifdef MOBMAN_HAVE_PINOCCHIO
  pinocchio::FrameIndex pin_tip = pin_model.getFrameId(model.arm().tip_link());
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
  if (!f.urdf_is_pythons("bench_whole_body")) return false;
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
  time_writes<kSamples>(st, Jn.data(), [&](unsigned s) { mobman::whole_body_jacobian(f.model, f.q[s], Jn); });
}

void fk_jacobian_mobman(benchmark::State& st) {
  Fixture& f = fixture();
  mobman::WholeBodyJacobian Jn(6, f.model.input_size());
  Pose T;
  time_writes<kSamples>(st, Jn.data(), [&](unsigned s) {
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
  time_writes<kSamples>(st, Jn.data(), [&](unsigned s) {
    mobman::whole_body_jacobian(f.model, f.q[s], Jn, T);
    benchmark::DoNotOptimize(T);
  });
}

#ifdef MOBMAN_HAVE_PINOCCHIO
// ---------------------------------------------------------------- Pinocchio
void fk_pinocchio(benchmark::State& st) {
  Fixture& f = fixture();
  pinocchio::Data data(f.pin_model);
  time_writes<kSamples>(st, data.oMf[f.pin_tip], [&](unsigned s) {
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
  time_writes<kSamples>(st, J.data(), [&](unsigned s) {
    pinocchio::computeFrameJacobian(f.pin_model, data, f.q_pin[s], f.pin_tip, pinocchio::LOCAL_WORLD_ALIGNED, J);
    to_input_columns(x_icr, J);
    benchmark::DoNotOptimize(data.oMf[f.pin_tip]);
  });
}
#else
constexpr Bench fk_pinocchio = nullptr, jacobian_pinocchio = nullptr;  // not built
#endif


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
  register_peers("whole_body_fk", {{"mobman", fk_mobman}, {"pinocchio", fk_pinocchio}});
  register_peers("whole_body_jacobian", {{"mobman", jacobian_mobman}, {"pinocchio", jacobian_pinocchio}});
  // Pinocchio's Jacobian pass gives the pose too.
  register_peers("whole_body_fk_jacobian", {{"mobman", fk_jacobian_mobman}, {"pinocchio", jacobian_pinocchio}});
  register_peers("whole_body_fk_jacobian_one_pass", {{"mobman", fk_jacobian_one_pass_mobman}, {"pinocchio", jacobian_pinocchio}});
  benchmark::AddCustomContext("mobman_flags", MOBMAN_BENCH_FLAGS);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
