#pragma once
// Counts every heap allocation of the test binary that includes this header (include it in one
// source file only): malloc, calloc and realloc are interposed and forwarded to glibc's own, so
// operator new, Eigen's aligned allocations and C code are all counted (a counter on operator
// new alone misses Eigen, which allocates through malloc).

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
/// Heap allocations so far (malloc, calloc, realloc).
inline std::atomic<long> g_allocations{0};
/// Whether allocations are counted: not under AddressSanitizer, which owns malloc itself (tests
/// of allocation skip there).
#if defined(FISH_TESTING_UNDER_ASAN)
inline constexpr bool kCountingAllocations = false;
#else
inline constexpr bool kCountingAllocations = true;
#endif
}  // namespace fish::testing

#if !defined(FISH_TESTING_UNDER_ASAN)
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
