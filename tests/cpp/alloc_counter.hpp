#pragma once
// Number of heap allocations (malloc, calloc, realloc, aligned_alloc,
// posix_memalign, memalign -- operator new and Eigen both end in one of
// them) since the program started. The counting definitions, which forward
// to glibc's allocator, are in test_alloc_counter.cpp. Used to prove that
// hot-path code does not allocate.
#include <cstddef>

namespace mobman::test {
std::size_t allocation_count() noexcept;
}  // namespace mobman::test
