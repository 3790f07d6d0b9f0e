// The machine's own share of a 1 kHz loop's compute-time spread: the same fixed arithmetic every
// period, timed as examples/cpp/realtime_mobile_manipulator.cpp times the control step (the same
// waits), so that what its percentiles add to the median is the host's (timer ticks, VM exits,
// the other vCPU), not the code's. bench/RESULTS.md, "Real-time adaptive whole-body loop".
//   realtime_noise_floor [SECONDS] [WORK] [WAIT]
// WORK: multiply-adds per period (5000 ~ 9 us here); WAIT: sleep (clock_nanosleep, TIMER_ABSTIME)
// or spin (polls the clock).
#include <sys/mman.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

long long now_ns() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::min<double>(v.size() - 1, std::floor(p * (v.size() - 1))))];
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 60.0;
  const long work = argc > 2 ? std::atol(argv[2]) : 5000;
  const std::string wait = argc > 3 ? argv[3] : "spin";
  if (!(seconds > 0 && seconds <= 3600) || work < 1 || (wait != "spin" && wait != "sleep")) {
    std::fprintf(stderr, "usage: realtime_noise_floor [SECONDS in (0, 3600]] [WORK >= 1] [sleep|spin]\n");
    return 2;
  }
  const bool locked = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
  const long steps = std::lround(seconds * 1000);
  std::vector<double> compute(static_cast<std::size_t>(steps));
  volatile double sink = 0;
  long long next = now_ns();
  for (long k = 0; k < steps; ++k) {
    const long long start = now_ns();
    double x = 1.0 + static_cast<double>(k) * 1e-12;
    for (long i = 0; i < work; ++i) x = x * 0.999999 + 1e-7;  // a dependent chain: the same time every period
    sink = sink + x;
    compute[static_cast<std::size_t>(k)] = static_cast<double>(now_ns() - start);
    next += 1000000;
    if (wait == "sleep") {
      const timespec ts{static_cast<time_t>(next / 1000000000LL), static_cast<long>(next % 1000000000LL)};
      clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
    }
    while (now_ns() < next) {
    }
  }
  std::printf("fixed work %ld, wait %s, memory %s: p50 %.2f  p99 %.2f  p99.9 %.2f  max %.2f us\n", work,
              wait.c_str(), locked ? "locked" : "not locked", percentile(compute, 0.5) / 1e3,
              percentile(compute, 0.99) / 1e3, percentile(compute, 0.999) / 1e3,
              *std::max_element(compute.begin(), compute.end()) / 1e3);
  return 0;
}
