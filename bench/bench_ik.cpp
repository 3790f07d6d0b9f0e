// Inverse kinematics of the LWA3: mobman's closed-form SrsIk (all 8 branches,
// ik_nearest, arm_angle) beside KDL's numeric ChainIkSolverPos_LMA and
// ChainIkSolverPos_NR_JL on the same 10,000 reachable poses (10 % of them
// within 1e-3 rad of the stretched elbow, theta_4 ~ 0). Success rate, median
// and 99th-percentile time per call; heap allocations in mobman's calls.
//   build/bench/bench/bench_ik [poses]
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>

#include "mobman/io/kdl_chain.hpp"
#include "mobman/io/urdf.hpp"
#include "mobman/kinematics/forward_kinematics.hpp"
#include "mobman/kinematics/ik_srs.hpp"

static std::atomic<long> g_allocs{0};
void* operator new(std::size_t n) {
  ++g_allocs;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

using Clock = std::chrono::steady_clock;
using mobman::Pose;
using mobman::Vector7d;

struct Stats {
  double median = 0, p99 = 0, mean = 0;
};
Stats stats(std::vector<double> t) {
  std::sort(t.begin(), t.end());
  Stats s;
  s.median = t[t.size() / 2];
  s.p99 = t[std::min(t.size() - 1, static_cast<size_t>(0.99 * static_cast<double>(t.size())))];
  for (double x : t) s.mean += x / static_cast<double>(t.size());
  return s;
}

double pose_error(const Pose& a, const Pose& b, double* rot) {
  const Eigen::Matrix3d E = a.R.transpose() * b.R;
  const Eigen::Vector3d v(E(2, 1) - E(1, 2), E(0, 2) - E(2, 0), E(1, 0) - E(0, 1));
  *rot = std::atan2(0.5 * v.norm(), 0.5 * (E.trace() - 1.0));
  return (a.p - b.p).norm();
}

KDL::Frame to_kdl(const Pose& P) {
  KDL::Frame F;
  for (int i = 0; i < 3; ++i) {
    F.p(i) = P.p(i);
    for (int j = 0; j < 3; ++j) F.M(i, j) = P.R(i, j);
  }
  return F;
}

template <class F>
double time_ns(F&& f) {
  const auto t0 = Clock::now();
  f();
  return std::chrono::duration<double, std::nano>(Clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 10000;
  const mobman::ArmModel arm = mobman::load_urdf_file(MOBMAN_LWA3_URDF, "base_link", "flange");
  const mobman::SrsIk ik(arm);
  std::mt19937 rng(42);
  std::vector<Vector7d> qs(static_cast<size_t>(n)), refs(static_cast<size_t>(n));
  std::vector<Pose> poses(static_cast<size_t>(n));
  std::normal_distribution<double> noise(0.0, 0.05);
  for (int s = 0; s < n; ++s) {
    Vector7d q;
    for (int i = 0; i < 7; ++i) {
      const double lo = std::max(arm.joint(i).limits.lower, -M_PI), hi = std::min(arm.joint(i).limits.upper, M_PI);
      q(i) = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    if (s % 10 == 0) q(3) = std::uniform_real_distribution<double>(-1e-3, 1e-3)(rng);  // near stretched
    qs[s] = q;
    for (int i = 0; i < 7; ++i) refs[s](i) = q(i) + noise(rng);  // tracking: previous solution nearby
    poses[s] = mobman::forward_kinematics(arm, q);
  }
  std::printf("IK benchmark: %d reachable LWA3 poses (%d near theta_4 = 0)\n\n", n, (n + 9) / 10);

  // ---- mobman: all-branch ik at the pose's own arm angle
  std::vector<double> psis(static_cast<size_t>(n));
  for (int s = 0; s < n; ++s) psis[s] = ik.arm_angle(qs[s]);
  mobman::SrsIkResult r;
  std::vector<double> t_ik, t_near, t_arm, t_iv;
  for (auto* v : {&t_ik, &t_near, &t_arm, &t_iv}) v->reserve(static_cast<size_t>(n));
  int ik_ok = 0, near_ok = 0;
  double max_pos = 0, max_rot = 0;
  const long a0 = g_allocs;
  for (int rep = 0; rep < 3; ++rep)  // warm-up passes, then the timed one
    for (int s = 0; s < n; ++s) ik.ik(poses[s], psis[s], r);
  for (int s = 0; s < n; ++s) t_ik.push_back(time_ns([&] { ik.ik(poses[s], psis[s], r); }));
  const auto tb0 = Clock::now();
  for (int rep = 0; rep < 10; ++rep)
    for (int s = 0; s < n; ++s) ik.ik(poses[s], psis[s], r);
  const double ik_batch = std::chrono::duration<double, std::nano>(Clock::now() - tb0).count() / (10.0 * n);
  const long a1 = g_allocs;
  for (int s = 0; s < n; ++s) {
    ik.ik(poses[s], psis[s], r);
    bool all = r.status == mobman::IkStatus::kOk;
    for (int k = 0; all && k < r.count; ++k) {
      double er;
      const double ep = pose_error(mobman::forward_kinematics(arm, r.q[k]), poses[s], &er);
      max_pos = std::max(max_pos, ep);
      max_rot = std::max(max_rot, er);
      all = ep < 1e-10 && er < 1e-10;
    }
    ik_ok += all;
  }
  const long a2 = g_allocs;
  Vector7d qn;
  for (int s = 0; s < n; ++s) {
    mobman::IkStatus st;
    t_near.push_back(time_ns([&] { st = ik.ik_nearest(poses[s], refs[s], Vector7d::Ones(), qn); }));
    if (st == mobman::IkStatus::kOk) {
      double er;
      near_ok += pose_error(mobman::forward_kinematics(arm, qn), poses[s], &er) < 1e-10 && er < 1e-10;
    }
  }
  double sink = 0;
  for (int s = 0; s < n; ++s) t_arm.push_back(time_ns([&] { sink += ik.arm_angle(qs[s]); }));
  const auto ta0 = Clock::now();
  for (int rep = 0; rep < 10; ++rep)
    for (int s = 0; s < n; ++s) sink += ik.arm_angle(qs[s]);
  const double arm_batch = std::chrono::duration<double, std::nano>(Clock::now() - ta0).count() / (10.0 * n);
  mobman::SrsIntervalsResult iv;
  for (int s = 0; s < n; ++s) t_iv.push_back(time_ns([&] { ik.arm_angle_intervals(poses[s], iv); }));
  const long a3 = g_allocs;
  // ik, ik_nearest, arm_angle, intervals: a1-a0 covers ik; a3-a2 the others (FK checks excluded).
  const long allocs = (a1 - a0) + (a3 - a2);

  // ---- KDL numeric solvers on the same poses
  const KDL::Chain chain = mobman::to_kdl_chain(arm);
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainIkSolverVel_pinv vel(chain);
  KDL::JntArray qmin(7), qmax(7);
  for (int i = 0; i < 7; ++i) {
    qmin(i) = arm.joint(i).limits.lower;
    qmax(i) = arm.joint(i).limits.upper;
  }
  KDL::ChainIkSolverPos_NR_JL nrjl(chain, qmin, qmax, fk, vel, 100, 1e-6);
  KDL::ChainIkSolverPos_LMA lma(chain);  // defaults: eps 1e-5, 500 iterations, orientation weight 0.01
  // Tight: unit weights, eps 1e-12 (the precision KDL's LMA can reach, ~1e-7 rad).
  KDL::ChainIkSolverPos_LMA lma_tight(chain, Eigen::Matrix<double, 6, 1>::Ones(), 1e-12, 500, 1e-15);
  struct Run {
    const char* name;
    std::vector<double> t;
    int ok = 0, rc_ok = 0;
  };
  auto run = [&](const char* name, auto& solver, bool warm) {
    Run R{name, {}, 0, 0};
    KDL::JntArray init(7), out(7);
    for (int s = 0; s < n; ++s) {
      if (warm)
        init.data = refs[s];
      else
        init.data << 0.0, 0.5, 0.0, 1.0, 0.0, 0.5, 0.0;  // a fixed, non-singular seed
      const KDL::Frame target = to_kdl(poses[s]);
      int rc = 0;
      R.t.push_back(time_ns([&] { rc = solver.CartToJnt(init, target, out); }));
      double er;
      const double ep = pose_error(mobman::forward_kinematics(arm, Vector7d(out.data)), poses[s], &er);
      R.ok += ep < 1e-5 && er < 1e-4;  // reached the pose, whatever the return code
      R.rc_ok += rc >= 0;
    }
    return R;
  };
  std::vector<Run> kdl;
  kdl.push_back(run("KDL LMA, seed q0", lma, false));
  kdl.push_back(run("KDL LMA, seed q_ref", lma, true));
  kdl.push_back(run("KDL LMA tight, seed q0", lma_tight, false));
  kdl.push_back(run("KDL LMA tight, seed q_ref", lma_tight, true));
  kdl.push_back(run("KDL NR_JL, seed q0", nrjl, false));
  kdl.push_back(run("KDL NR_JL, seed q_ref", nrjl, true));

  auto row = [&](const char* name, const std::vector<double>& t, int ok) {
    const Stats s = stats(t);
    std::printf("| %-34s | %7.2f %% | %10.0f | %10.0f |\n", name, 100.0 * ok / n, s.median, s.p99);
    return s;
  };
  std::printf("| solver | success | median ns | p99 ns |\n|---|---|---|---|\n");
  const Stats s_ik = row("mobman ik (8 branches)", t_ik, ik_ok);
  row("mobman ik_nearest (q_ref)", t_near, near_ok);
  row("mobman arm_angle", t_arm, n);
  row("mobman arm_angle_intervals", t_iv, n);
  std::vector<Stats> ks;
  for (const Run& R : kdl) ks.push_back(row(R.name, R.t, R.ok));
  for (const Run& R : kdl) std::printf("%s: return code >= 0 in %.2f %% of calls\n", R.name, 100.0 * R.rc_ok / n);
  std::printf("\nik batch mean %.0f ns/call, arm_angle batch mean %.0f ns/call\n", ik_batch, arm_batch);
  std::printf("max error over all %d x 8 solutions: %.3g m, %.3g rad\n", n, max_pos, max_rot);
  std::printf("success: mobman within 1e-10 m / 1e-10 rad for all 8 solutions; KDL within 1e-5 m / 1e-4 rad "
              "of the pose\n");
  std::printf("median-time ratio KDL LMA (seed q0) / mobman ik: %.0fx; (seed q_ref): %.0fx\n",
              ks[0].median / s_ik.median, ks[1].median / s_ik.median);
  std::printf("heap allocations in mobman's ik/ik_nearest/arm_angle/intervals calls: %ld\n", allocs);
  if (sink == 12345.678) std::printf(" ");
  return allocs == 0 ? 0 : 1;
}
