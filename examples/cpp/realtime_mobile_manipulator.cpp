// The adaptive whole-body loop (mobman's Fig 4.1, control/whole_body/mobile_manipulation_controller.hpp)
// at 1 kHz on an absolute-time clock, with the coupled plant in the same process:
// every period the controller's step (resolver, base MRAC, arm computed torque) runs on the
// measurement, then the plant advances one period (RK4), then the thread sleeps until the next
// period's start (clock_nanosleep, TIMER_ABSTIME). Reports the step's compute time (p50, p99, p99.9,
// max), the wake-up jitter, and the heap allocations after the start (counted; must be 0).
//   realtime_mobile_manipulator SHARE_DIR [SECONDS] [RESOLVER] [WAIT]
// SHARE_DIR: the installed share/mobman (lwa3.urdf, rmp400.toml); RESOLVER: pinv (default), wpinv,
// dls, priority, rg, pg or qp. WAIT: how the thread waits for the next period —
//   sleep  (default) clock_nanosleep to the period's start: the core idles in between;
//   hybrid clock_nanosleep to 200 us before it, then polls the clock: the wake-up's latency is
//          absorbed before the period starts;
//   spin   polls the clock the whole time: the core never idles, so the caches, the branch
//          predictors and the core's clock stay warm, at the price of a whole core.
// The memory is locked (mlockall) when the process may, so that no page fault lands in a period.
// The configuration below is the
// values of python/mobman/data/mobile_manipulation.toml, set in code as a C++ user would.
#include <sys/mman.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <mobman/control/whole_body/mobile_manipulation_controller.hpp>
#include <mobman/io/number_table.hpp>
#include <mobman/io/urdf.hpp>
#include <mobman/sim/integrators.hpp>

// Every heap allocation is counted: the malloc family interposes glibc's and forwards to its
// __libc_* entry points (operator new and Eigen's aligned_malloc both end there).
namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
void count() noexcept {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void* malloc(std::size_t n) {
  count();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  count();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  count();
  return __libc_realloc(p, n);
}
void* memalign(std::size_t alignment, std::size_t n) {
  count();
  return __libc_memalign(alignment, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) {
  count();
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
  count();
  void* p = __libc_memalign(alignment, n);
  if (!p) return 12;  // ENOMEM
  *out = p;
  return 0;
}
}

namespace {

using namespace mobman;

MobileManipulator robot(const std::string& share) {
  Pose mount;
  mount.p << 0.45, 0.0, 0.53;  // ahead of the front axle (docs/mobile-manipulator.md, "The adaptive loop")
  return MobileManipulator(load_urdf_file(share + "/lwa3.urdf", "base_link", "flange"),
                           load_base_params(share + "/rmp400.toml"), BaseBody{0.265, 7.54, 12.61}, mount,
                           WholeBodyLimits{1.5, 1.5, 30.4});
}

MobileManipulationControllerOptions controller_options(ResolverKind kind) {
  MobileManipulationControllerOptions o;
  o.resolver_kind = kind;
  o.natural_frequency = Vector7d::Constant(20.0);
  o.damping = Vector7d::Ones();
  o.x_icr = 0.21;
  WholeBodyResolverOptions& r = o.resolver;
  r.position_gain = r.orientation_gain = 5.0;
  r.null_space_gain = 1.0;
  r.null_space_share = 0.3;
  r.singular_threshold = 0.02;
  r.max_damping = 0.05;
  r.objective.manipulability = 1.0;
  r.objective.joint_limits = 100.0;
  r.objective.heading = 0.1;
  r.objective.obstacles = 10.0;
  r.objective.base_radius = 0.68;
  r.objective.obstacle_influence = 0.5;
  r.wpinv.base_weight = 5.0;
  r.priority.heading_gain = 0.1;
  r.priority.obstacle_gain = 1.0;
  r.priority.damping = 1e-3;
  r.rg.min_conditioning = 1e-3;
  r.qp.base_weight = 1.0;
  r.qp.arm_weight = 0.1;
  r.qp.slack_weight = 1e4;
  r.qp.slack_limit = 10.0;
  r.qp.damper_influence = 0.3;
  r.qp.damper_stop = 0.05;
  r.qp.damper_gain = 1.0;
  r.qp.obstacle_stop = 0.05;
  r.qp.obstacle_gain = 0.5;
  r.qp.manipulability_gain = 0.1;
  r.qp.heading_gain = 0.1;
  r.qp.max_iterations = 1000;
  r.qp.tolerance = 1e-9;
  o.kinematic = {2.0, 50.0, 10.0};
  o.base.settling_time_v = o.base.settling_time_w = 0.4;
  o.base.filter_pole = 1.0;
  o.base.current_bandwidth = 300.0;
  GradientEstimatorOptions& e = o.base.estimator;
  e.gamma = ParameterVector::Constant(2, 20.0);
  e.gamma(1) = 50.0;
  e.initial = ParameterVector::Constant(2, 100.0);
  e.initial(1) = 19.88;
  e.lower = ParameterVector::Constant(2, 50.0);
  e.lower(1) = 5.0;
  e.upper = ParameterVector::Constant(2, 300.0);
  e.upper(1) = 80.0;
  e.alpha = 1.0;
  e.sigma = e.dead_zone = 0.0;
  return o;
}

WholeBodyTaskOptions helix() {
  WholeBodyTaskOptions t;
  t.helix.centre << 0.0, 0.9, 1.0;
  t.helix.velocity << 0.0, 0.2, 0.0;
  t.helix.amplitude << 0.3, 0.0, 0.3;
  t.helix.phase << 0.0, 0.0, M_PI / 2;
  t.helix.angular_frequency = 0.3;
  t.helix.orientation_rpy << -M_PI / 2, 0.0, 0.0;
  return t;
}

long long now_ns() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

enum class Wait { kSleep, kHybrid, kSpin };

// Returns at the absolute time `deadline` [ns] of CLOCK_MONOTONIC.
void wait_until(long long deadline, Wait wait) {
  constexpr long long kSpinMargin = 200000;  // [ns] hybrid: the last part of the wait is polled
  if (wait != Wait::kSpin) {
    const long long wake = wait == Wait::kHybrid ? deadline - kSpinMargin : deadline;
    const timespec ts{static_cast<time_t>(wake / 1000000000LL), static_cast<long>(wake % 1000000000LL)};
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
  }
  while (now_ns() < deadline) {
  }
}

// The plant advanced one period (two RK4 sub-steps) under u from t.
void advance(const WholeBodyPlant& plant, WholeBodyPlant::State& x, const WholeBodyPlant::Input& u, double t,
             double dt) noexcept {
  const auto f = [&](const WholeBodyPlant::State& s, double ts) noexcept { return plant.derivative(s, u, ts); };
  for (int j = 0; j < 2; ++j) x = sim::rk4_step(f, x, t + j * dt / 2, dt / 2);
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::min<double>(v.size() - 1, std::floor(p * (v.size() - 1))))];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: realtime_mobile_manipulator SHARE_DIR [SECONDS] [RESOLVER] [WAIT]\n");
    return 2;
  }
  ResolverKind kind = ResolverKind::kPinv;
  if (argc > 3) {
    bool known = false;
    for (const auto& [k, name] : options::EnumNames<ResolverKind>::values)
      if (std::string(argv[3]) == name) kind = k, known = true;
    if (!known) {
      std::fprintf(stderr, "RESOLVER: must be one of %s, got %s\n", options::enum_choices<ResolverKind>().c_str(),
                   argv[3]);
      return 2;
    }
  }
  Wait wait = Wait::kSleep;
  const char* wait_name = argc > 4 ? argv[4] : "sleep";
  if (std::string(wait_name) == "hybrid") wait = Wait::kHybrid;
  else if (std::string(wait_name) == "spin") wait = Wait::kSpin;
  else if (std::string(wait_name) != "sleep") {
    std::fprintf(stderr, "WAIT: must be one of sleep, hybrid, spin, got %s\n", wait_name);
    return 2;
  }
  const double seconds = argc > 2 ? std::atof(argv[2]) : 60.0;
  if (!(seconds > 0.0 && seconds <= 3600.0)) {
    std::fprintf(stderr, "SECONDS: must be in (0, 3600], got %s\n", argv[2]);
    return 2;
  }
  const double dt = 1e-3;
  const long steps = std::lround(seconds / dt);
  const MobileManipulator mm = robot(argv[1]);
  FlangePayload payload;
  payload.mass = 5.0;
  payload.com << 0.0, 0.0, 0.05;
  payload.principal_inertia = Eigen::Vector3d::Constant(0.01);
  payload.pick_time = 0.25 * seconds;
  payload.release_time = 0.6 * seconds;
  const WholeBodyPlant plant(mm, payload);
  const WholeBodyTask task(helix());
  MobileManipulationController controller(mm, controller_options(kind), dt, payload);
  Eigen::Matrix<double, 10, 1> q0;
  q0 << 0.0, -0.15, M_PI / 2, 0.1343, -0.0692, -0.1169, 1.0968, -0.0342, 0.5428, -1.5495;
  WholeBodyPlant::State x = WholeBodyPlant::state(q0, Eigen::Matrix<double, 10, 1>::Zero());
  std::vector<double> compute(steps), jitter(steps), iterations(steps);  // [ns], [ns], qp; reserved before the start
  const bool locked = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;

  g_counting = true;
  const long long period = 1000000;  // [ns]
  long long next = now_ns();
  double max_error = 0.0;
  for (long k = 0; k < steps; ++k) {
    const long long wake = now_ns();
    jitter[k] = static_cast<double>(wake - next);
    const double t = static_cast<double>(k) * dt;
    const WholeBodyTaskSample r = task.sample(t);
    const long long start = now_ns();
    const WholeBodyPlant::Input u = controller.step(plant.measure(x), r, t);
    compute[k] = static_cast<double>(now_ns() - start);
    advance(plant, x, u, t, dt);
    max_error = std::max(max_error, controller.resolver().report().pose_error.head<3>().norm());
    iterations[k] = controller.resolver().report().iterations;
    next += period;
    wait_until(next, wait);
  }
  g_counting = false;

  if (!x.allFinite()) {
    std::fprintf(stderr, "the plant's state became non-finite\n");
    return 1;
  }
  std::printf("periods: %ld at 1 kHz (%.1f s), resolver %s, wait %s, memory %s, payload %.1f kg held from %.1f "
              "to %.1f s\n",
              steps, seconds, argc > 3 ? argv[3] : "pinv", wait_name, locked ? "locked" : "not locked", payload.mass,
              payload.pick_time, payload.release_time);
  std::printf("control step [us]: p50 %.2f  p99 %.2f  p99.9 %.2f  max %.2f\n", percentile(compute, 0.5) / 1e3,
              percentile(compute, 0.99) / 1e3, percentile(compute, 0.999) / 1e3,
              *std::max_element(compute.begin(), compute.end()) / 1e3);
  std::printf("wake-up jitter [us]: p50 %.2f  p99 %.2f  p99.9 %.2f  max %.2f\n", percentile(jitter, 0.5) / 1e3,
              percentile(jitter, 0.99) / 1e3, percentile(jitter, 0.999) / 1e3,
              *std::max_element(jitter.begin(), jitter.end()) / 1e3);
  if (kind == ResolverKind::kQp)
    std::printf("qp iterations: p50 %.0f  p99 %.0f  p99.9 %.0f  max %.0f\n", percentile(iterations, 0.5),
                percentile(iterations, 0.99), percentile(iterations, 0.999),
                *std::max_element(iterations.begin(), iterations.end()));
  std::printf("m_hat %.2f kg, J_hat %.2f kg m^2; the reference's largest task error %.2e m\n",
              controller.estimates()(0), controller.estimates()(1), max_error);
  std::printf("heap allocations after the start: %ld\n", g_allocations.load());
  return g_allocations.load() == 0 ? 0 : 1;
}
