// Counting malloc family for the whole test program (see alloc_counter.hpp):
// defined here, they interpose glibc's and forward to its __libc_* entry
// points, so every allocation -- operator new, Eigen's aligned_malloc, C
// code -- is counted, and all memory still comes from one allocator.
#include <atomic>
#include <cerrno>
#include <cstddef>

#include "alloc_counter.hpp"

namespace {
std::atomic<std::size_t> g_allocations{0};
void count() noexcept { g_allocations.fetch_add(1, std::memory_order_relaxed); }
}  // namespace

std::size_t mobman::test::allocation_count() noexcept { return g_allocations.load(); }

#if defined(__SANITIZE_ADDRESS__)
// Under AddressSanitizer (make sanitize), which owns the malloc family, the
// count comes from its allocation hook instead: interposed functions would
// hand it memory from glibc's heap to free. (Declared here: GCC ships the
// runtime's function but not compiler-rt's sanitizer/allocator_interface.h.)
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));

namespace {
void on_malloc(const volatile void*, std::size_t) { count(); }
void on_free(const volatile void*) {}
[[maybe_unused]] const int g_hooks = __sanitizer_install_malloc_and_free_hooks(on_malloc, on_free);
}  // namespace
#else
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
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}
}
#endif
