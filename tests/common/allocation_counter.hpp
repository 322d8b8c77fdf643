#pragma once
// Counts the heap allocations of a whole test executable, for the no-allocation tests: heapAllocations() before
// and after. Include it in exactly one source file of an executable (it defines malloc).
// Plain build (glibc): malloc, calloc and realloc defined here interpose libc's; Eigen and operator new both end in
// malloc. Sanitizer build (make sanitize, make tsan): the sanitizer owns the allocator, and interposing it with
// glibc's would free its blocks through the wrong one (test_qp and test_control crashed at gtest discovery), so
// the sanitizer's allocation hook counts instead.
#include <atomic>
#include <cstddef>

namespace rcbf::testing {
inline std::atomic<long> g_heap_allocations{0};
inline long heapAllocations() { return g_heap_allocations.load(std::memory_order_relaxed); }
inline void countHeapAllocation() { g_heap_allocations.fetch_add(1, std::memory_order_relaxed); }
}  // namespace rcbf::testing

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));
namespace rcbf::testing {
inline void sanitizerMallocHook(const volatile void*, std::size_t) { countHeapAllocation(); }
inline void sanitizerFreeHook(const volatile void*) {}  // the sanitizer installs no malloc hook without a free hook
// Run at start-up (an unused inline variable's initialiser would not be emitted at all).
[[gnu::constructor]] static void installSanitizerHooks() {
  __sanitizer_install_malloc_and_free_hooks(sanitizerMallocHook, sanitizerFreeHook);
}
}  // namespace rcbf::testing
#else
extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* malloc(std::size_t n) {
  rcbf::testing::countHeapAllocation();
  return __libc_malloc(n);
}
extern "C" void* realloc(void* p, std::size_t n) {
  rcbf::testing::countHeapAllocation();
  return __libc_realloc(p, n);
}
extern "C" void* calloc(std::size_t a, std::size_t b) {
  rcbf::testing::countHeapAllocation();
  return __libc_calloc(a, b);
}
#endif
