#pragma once
// Number of heap allocations (malloc, calloc, realloc, aligned_alloc,
// posix_memalign, memalign -- operator new and Eigen both end in one of
// them) since the program started. The counting definitions, which forward
// to glibc's allocator, are in test_alloc_counter.cpp. Used to prove that
// hot-path code does not allocate.
#include <gtest/gtest.h>

#include <cstddef>

#include "mobman/sim/loop.hpp"

namespace mobman::test {
std::size_t allocation_count() noexcept;

// The heap allocations made while f() runs.
template <class F>
std::size_t allocations_during(F&& f) {
  const std::size_t before = allocation_count();
  f();
  return allocation_count() - before;
}

// Expects sim::run_loop(args...) (plant, controller, reference, state,
// settings, recorder) to finish, LoopStatus::kOk, without a heap allocation.
template <class... Args>
void expect_loop_does_not_allocate(Args&&... args) {
  sim::LoopResult r;
  EXPECT_EQ(allocations_during([&] { r = sim::run_loop(args...); }), 0u);
  EXPECT_EQ(r.status, sim::LoopStatus::kOk);
}
}  // namespace mobman::test
