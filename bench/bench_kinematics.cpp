// Kinematics side by side: mobman, Pinocchio (C++ headers of the pin wheel,
// compiled into this program with the same flags as mobman) and Orocos KDL
// (Debian's liborocos-kdl, built with Debian's flags), on the LWA3 of
// python/mobman/data/lwa3.urdf.
//
// Every peer computes the same thing (checked once at start to 1e-12, the
// program refuses to run otherwise), on the same fixed set of random joint
// vectors cycled through, so that no result can be constant-folded:
//   fk        flange pose in the base frame
//             mobman forward_kinematics; Pinocchio forwardKinematics +
//             updateFramePlacement(flange); KDL ChainFkSolverPos_recursive
//   jacobian  6 x 7 geometric Jacobian of the flange, base-frame axes
//             mobman jacobian(kBase); Pinocchio computeFrameJacobian
//             (LOCAL_WORLD_ALIGNED); KDL ChainJntToJacSolver
//   frames    every joint frame and the flange
//             mobman joint_frames; Pinocchio forwardKinematics (it computes
//             every joint placement) + updateFramePlacement(flange); KDL
//             JntToCart into a vector of segment frames
//   com       whole-arm centre of mass in the base frame
//             mobman center_of_mass; Pinocchio centerOfMass (KDL has none)
//
// The Pinocchio model is built programmatically from the ArmModel loaded from
// the URDF (revolute-z joints at the same placements, the same inertials, an
// operational frame at the flange). That keeps Pinocchio header-only: the
// URDF parser lives in the wheel's libpinocchio_parsers.so, which is built
// against the wheel's urdfdom and generic flags (docs/design.md, "Build").
#include <benchmark/benchmark.h>

#include <cstdio>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <random>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "mobman/io/kdl_chain.hpp"
#include "mobman/io/urdf.hpp"
#include "mobman/kinematics/center_of_mass.hpp"
#include "mobman/kinematics/jacobian.hpp"
#include "kdl_support.hpp"

#ifdef MOBMAN_HAVE_PINOCCHIO
#include <pinocchio/algorithm/center-of-mass.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/multibody.hpp>
#endif

namespace {

using mobman::ArmModel;
using mobman::Pose;
using mobman::test::pose_error;  // against a KDL::Frame (the tests'); against Pinocchio below

constexpr int kSamples = 64;  // joint vectors cycled through (power of two)
using mobman_bench::Bench;
using mobman_bench::register_peers;
using mobman_bench::time_writes;

struct Fixture {
  ArmModel model = mobman::load_urdf_file(MOBMAN_LWA3_URDF, "base_link", "flange");
  std::vector<Eigen::VectorXd> q;
  KDL::Chain chain = mobman::to_kdl_chain(model);
  std::vector<KDL::JntArray> q_kdl;
  KDL::ChainFkSolverPos_recursive kdl_fk{chain};
  KDL::ChainJntToJacSolver kdl_jac{chain};
#ifdef MOBMAN_HAVE_PINOCCHIO
  pinocchio::Model pin_model;
  pinocchio::FrameIndex pin_flange = 0;
#endif

  Fixture() {
    std::mt19937 rng(2024);
    for (int s = 0; s < kSamples; ++s) {
      Eigen::VectorXd qs(model.dof());
      for (int i = 0; i < model.dof(); ++i) {
        const double lo = std::max(model.joint(i).limits.lower, -M_PI);
        const double hi = std::min(model.joint(i).limits.upper, M_PI);
        qs(i) = std::uniform_real_distribution<double>(lo, hi)(rng);
      }
      q.push_back(qs);
      KDL::JntArray j(static_cast<unsigned>(model.dof()));
      j.data = qs;
      q_kdl.push_back(j);
    }
#ifdef MOBMAN_HAVE_PINOCCHIO
    pinocchio::JointIndex parent = 0;
    for (int i = 0; i < model.dof(); ++i) {
      const mobman::Joint& j = model.joint(i);
      parent = pin_model.addJoint(parent, pinocchio::JointModelRZ(), pinocchio::SE3(j.placement.R, j.placement.p),
                                  j.name);
      pin_model.appendBodyToJoint(parent, pinocchio::Inertia(j.link.mass, j.link.com, pinocchio::Symmetric3(j.link.inertia)),
                                  pinocchio::SE3::Identity());
    }
    const Pose& tip = model.tip_placement();
    pin_flange = pin_model.addFrame(
        pinocchio::Frame(model.tip_link(), parent, pinocchio::SE3(tip.R, tip.p), pinocchio::OP_FRAME));
#endif
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

#ifdef MOBMAN_HAVE_PINOCCHIO
double pose_error(const Pose& a, const pinocchio::SE3& b) {
  return std::max((a.R - b.rotation()).cwiseAbs().maxCoeff(), (a.p - b.translation()).cwiseAbs().maxCoeff());
}
#endif

// The peers must compute the same numbers, or the timings compare different work.
bool peers_agree() {
  Fixture& f = fixture();
  const int n = f.model.dof();
  double err = 0.0;
  std::vector<KDL::Frame> kdl_frames(f.chain.getNrOfSegments());
#ifdef MOBMAN_HAVE_PINOCCHIO
  pinocchio::Data data(f.pin_model);
  pinocchio::Data::Matrix6x Jp = pinocchio::Data::Matrix6x::Zero(6, f.pin_model.nv);
#endif
  for (int s = 0; s < kSamples; ++s) {
    const Pose T = mobman::forward_kinematics(f.model, f.q[s]);
    mobman::Jacobian J;
    mobman::jacobian(f.model, f.q[s], J);
    mobman::FrameArray frames;
    mobman::joint_frames(f.model, f.q[s], frames);
    const Eigen::Vector3d com = mobman::center_of_mass(f.model, f.q[s]);

    KDL::Frame Tk;
    f.kdl_fk.JntToCart(f.q_kdl[s], Tk);
    err = std::max(err, pose_error(T, Tk));
    KDL::Jacobian Jk(static_cast<unsigned>(n));
    f.kdl_jac.JntToJac(f.q_kdl[s], Jk);
    err = std::max(err, (J - Jk.data).cwiseAbs().maxCoeff());
    f.kdl_fk.JntToCart(f.q_kdl[s], kdl_frames);
    for (int i = 0; i < n; ++i) {  // KDL segment i's tip = link i+1 frame = frames[i] Rz(q_{i+1})
      const Eigen::VectorXd& q = f.q[s];
      err = std::max(err, pose_error(mobman::rotate_z(frames[i], std::cos(q(i)), std::sin(q(i))), kdl_frames[i]));
    }
    err = std::max(err, pose_error(frames[n], kdl_frames.back()));
#ifdef MOBMAN_HAVE_PINOCCHIO
    pinocchio::forwardKinematics(f.pin_model, data, f.q[s]);
    pinocchio::updateFramePlacement(f.pin_model, data, f.pin_flange);
    err = std::max(err, pose_error(T, data.oMf[f.pin_flange]));
    for (int i = 0; i < n; ++i) {
      const Eigen::VectorXd& q = f.q[s];
      err = std::max(err, pose_error(mobman::rotate_z(frames[i], std::cos(q(i)), std::sin(q(i))), data.oMi[i + 1]));
    }
    pinocchio::computeFrameJacobian(f.pin_model, data, f.q[s], f.pin_flange, pinocchio::LOCAL_WORLD_ALIGNED, Jp);
    err = std::max(err, (J - Jp).cwiseAbs().maxCoeff());
    err = std::max(err, (com - pinocchio::centerOfMass(f.pin_model, data, f.q[s])).cwiseAbs().maxCoeff());
#endif
  }
  std::fprintf(stderr, "peers agree on fk, jacobian, frames, com: max |difference| = %.3g (limit 1e-12)\n", err);
  return err < 1e-12;
}

// ------------------------------------------------------------------- mobman
void fk_mobman(benchmark::State& st) {
  Fixture& f = fixture();
  unsigned k = 0;
  for (auto _ : st) {
    Pose T = mobman::forward_kinematics(f.model, f.q[k++ & (kSamples - 1)]);
    benchmark::DoNotOptimize(T);
  }
}

void jacobian_mobman(benchmark::State& st) {
  Fixture& f = fixture();
  mobman::Jacobian J;
  time_writes<kSamples>(st, J.data(), [&](unsigned s) { mobman::jacobian(f.model, f.q[s], J); });
}

void frames_mobman(benchmark::State& st) {
  Fixture& f = fixture();
  mobman::FrameArray frames;
  time_writes<kSamples>(st, frames.data(), [&](unsigned s) { mobman::joint_frames(f.model, f.q[s], frames); });
}

void com_mobman(benchmark::State& st) {
  Fixture& f = fixture();
  unsigned k = 0;
  for (auto _ : st) {
    Eigen::Vector3d c = mobman::center_of_mass(f.model, f.q[k++ & (kSamples - 1)]);
    benchmark::DoNotOptimize(c);
  }
}

// ---------------------------------------------------------------------- KDL
void fk_kdl(benchmark::State& st) {
  Fixture& f = fixture();
  KDL::Frame T;
  time_writes<kSamples>(st, T, [&](unsigned s) { f.kdl_fk.JntToCart(f.q_kdl[s], T); });
}

void jacobian_kdl(benchmark::State& st) {
  Fixture& f = fixture();
  KDL::Jacobian J(f.chain.getNrOfJoints());
  time_writes<kSamples>(st, J.data.data(), [&](unsigned s) { f.kdl_jac.JntToJac(f.q_kdl[s], J); });
}

void frames_kdl(benchmark::State& st) {
  Fixture& f = fixture();
  std::vector<KDL::Frame> frames(f.chain.getNrOfSegments());
  time_writes<kSamples>(st, frames.data(), [&](unsigned s) { f.kdl_fk.JntToCart(f.q_kdl[s], frames); });
}

#ifdef MOBMAN_HAVE_PINOCCHIO
// ---------------------------------------------------------------- Pinocchio
void fk_pinocchio(benchmark::State& st) {
  Fixture& f = fixture();
  pinocchio::Data data(f.pin_model);
  time_writes<kSamples>(st, data.oMf[f.pin_flange], [&](unsigned s) {
    pinocchio::forwardKinematics(f.pin_model, data, f.q[s]);
    pinocchio::updateFramePlacement(f.pin_model, data, f.pin_flange);
  });
}

void jacobian_pinocchio(benchmark::State& st) {
  Fixture& f = fixture();
  pinocchio::Data data(f.pin_model);
  pinocchio::Data::Matrix6x J = pinocchio::Data::Matrix6x::Zero(6, f.pin_model.nv);
  time_writes<kSamples>(st, J.data(), [&](unsigned s) {
    pinocchio::computeFrameJacobian(f.pin_model, data, f.q[s], f.pin_flange, pinocchio::LOCAL_WORLD_ALIGNED, J);
  });
}

void com_pinocchio(benchmark::State& st) {
  Fixture& f = fixture();
  pinocchio::Data data(f.pin_model);
  time_writes<kSamples>(st, data.com[0], [&](unsigned s) { pinocchio::centerOfMass(f.pin_model, data, f.q[s]); });
}
#else
constexpr Bench fk_pinocchio = nullptr, jacobian_pinocchio = nullptr, com_pinocchio = nullptr;  // not built
#endif


}  // namespace

int main(int argc, char** argv) {
  if (!peers_agree()) {
    std::fprintf(stderr, "bench_kinematics: the peers disagree; the timings would compare different work\n");
    return 1;
  }
  register_peers("fk", {{"mobman", fk_mobman}, {"pinocchio", fk_pinocchio}, {"kdl", fk_kdl}});
  register_peers("jacobian", {{"mobman", jacobian_mobman}, {"pinocchio", jacobian_pinocchio}, {"kdl", jacobian_kdl}});
  register_peers("frames", {{"mobman", frames_mobman}, {"pinocchio", fk_pinocchio}, {"kdl", frames_kdl}});  // Pinocchio's fk computes every frame
  register_peers("com", {{"mobman", com_mobman}, {"pinocchio", com_pinocchio}});          // KDL has no centre of mass
  benchmark::AddCustomContext("mobman_flags", MOBMAN_BENCH_FLAGS);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
