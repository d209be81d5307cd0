// Counts operator new calls inside a window, for the allocation-freedom tests (include once per
// test binary: it replaces the global operator new).
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

namespace passid::testing {

inline std::atomic<long> g_allocations{0};
inline std::atomic<bool> g_counting{false};

/// Counts the allocations made while it lives.
class AllocationWindow {
 public:
  AllocationWindow() : start_(g_allocations.load()) { g_counting = true; }
  ~AllocationWindow() { g_counting = false; }
  long count() const { return g_allocations.load() - start_; }

 private:
  long start_;
};

}  // namespace passid::testing

void* operator new(std::size_t size) {
  if (passid::testing::g_counting.load(std::memory_order_relaxed))
    passid::testing::g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
