// Counts heap allocations inside a window, for the allocation-freedom tests: operator new and
// malloc/calloc/realloc (Eigen allocates with malloc). Include once per test binary: it replaces
// the global operator new and glibc's malloc entry points.
#pragma once

#include <atomic>
#include <cstddef>
#include <new>

extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* __libc_calloc(std::size_t n, std::size_t size);
extern "C" void* __libc_realloc(void* p, std::size_t size);
extern "C" void __libc_free(void* p);

namespace passid::testing {

inline std::atomic<long> g_allocations{0};
inline std::atomic<bool> g_counting{false};

inline void countAllocation() {
  if (g_counting.load(std::memory_order_relaxed))
    g_allocations.fetch_add(1, std::memory_order_relaxed);
}

/// Counts the allocations (any thread) made while it lives.
class AllocationWindow {
 public:
  AllocationWindow() : start_(g_allocations.load()) { g_counting = true; }
  ~AllocationWindow() { g_counting = false; }
  long count() const { return g_allocations.load() - start_; }

 private:
  long start_;
};

}  // namespace passid::testing

extern "C" void* malloc(std::size_t size) {
  passid::testing::countAllocation();
  return __libc_malloc(size);
}
extern "C" void* calloc(std::size_t n, std::size_t size) {
  passid::testing::countAllocation();
  return __libc_calloc(n, size);
}
extern "C" void* realloc(void* p, std::size_t size) {
  passid::testing::countAllocation();
  return __libc_realloc(p, size);
}
extern "C" void free(void* p) { __libc_free(p); }

void* operator new(std::size_t size) {
  passid::testing::countAllocation();
  if (void* p = __libc_malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t) noexcept { __libc_free(p); }
