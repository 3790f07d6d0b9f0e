#pragma once
// What every Google Benchmark program of bench/ shares: the timing loop of a
// computation that writes its result, and the registration of one quantity's
// peers under quantity/<peer> names (compare.py reads them).
#include <benchmark/benchmark.h>

#include <initializer_list>
#include <string>
#include <utility>

namespace mobman_bench {

using Bench = void (*)(benchmark::State&);

// Times compute(s) over the cycled samples s (kSamples, a power of two), one
// per iteration: DoNotOptimize(written) and ClobberMemory keep the writes.
template <int kSamples, class Written, class Compute>
void time_writes(benchmark::State& st, const Written& written, Compute compute) {
  static_assert((kSamples & (kSamples - 1)) == 0, "kSamples must be a power of two");
  unsigned k = 0;
  for (auto _ : st) {
    compute(k++ & (kSamples - 1));
    benchmark::DoNotOptimize(written);
    benchmark::ClobberMemory();
  }
}

// Registers quantity/<peer> for each peer in order, the null ones (not built,
// or without the quantity) left out.
inline void register_peers(const std::string& quantity, std::initializer_list<std::pair<const char*, Bench>> peers) {
  for (const auto& [peer, bench] : peers)
    if (bench) benchmark::RegisterBenchmark((quantity + "/" + peer).c_str(), bench);
}

}  // namespace mobman_bench
