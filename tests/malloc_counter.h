#pragma once
// Counts every heap allocation of the test binary that includes this header (include it in one
// source file only): malloc, calloc and realloc are interposed and forwarded to glibc's own, so
// operator new, Eigen's aligned allocations and C code are all counted (a counter on operator
// new alone misses Eigen, which allocates through malloc). Under AddressSanitizer the
// allocator's own hooks count instead.

#include <atomic>
#include <cstddef>

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
}

// Under AddressSanitizer? GCC says so with __SANITIZE_ADDRESS__, clang (14) only through
// __has_feature.
#if defined(__SANITIZE_ADDRESS__)
#define FISH_TESTING_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FISH_TESTING_UNDER_ASAN 1
#endif
#endif

namespace fish::testing {
/// Heap allocations so far (malloc, calloc, realloc; under AddressSanitizer every allocation its
/// allocator makes for the program).
inline std::atomic<long> g_allocations{0};
}  // namespace fish::testing

#if defined(FISH_TESTING_UNDER_ASAN)
// AddressSanitizer owns malloc, so it cannot be interposed; its allocator calls hooks on every
// allocation and free instead (compiler-rt's sanitizer/allocator_interface.h, which GCC's
// libasan exports as well). Declared here so that the header is not needed.
extern "C" int __sanitizer_install_malloc_and_free_hooks(
    void (*malloc_hook)(const volatile void* ptr, std::size_t size),
    void (*free_hook)(const volatile void* ptr));

namespace fish::testing {
inline void CountAllocationHook(const volatile void*, std::size_t) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
}
inline void IgnoreFreeHook(const volatile void*) {}
/// Whether allocations are counted: the hooks installed (at most a handful can be).
inline const bool kCountingAllocations =
    __sanitizer_install_malloc_and_free_hooks(&CountAllocationHook, &IgnoreFreeHook) != 0;
}  // namespace fish::testing
#else
namespace fish::testing {
/// Whether allocations are counted: always, by the interposed functions below.
inline const bool kCountingAllocations = true;
}  // namespace fish::testing

extern "C" {
void* malloc(std::size_t size) {
  fish::testing::g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  fish::testing::g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  fish::testing::g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}
}
#endif
