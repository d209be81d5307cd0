// solve() must not touch the heap once sized: malloc and operator new are counted in a window.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "passid/qp/solver.hpp"
#include "qp_test_utils.hpp"

// glibc's real allocator entry points; the definitions below interpose the public names, so
// every heap allocation of this process (Eigen uses malloc, the STL operator new) passes here.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* ptr, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* ptr);
}

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
void count() {
  if (g_counting.load(std::memory_order_relaxed)) {
    g_allocations.fetch_add(1);
    if (std::getenv("QP_ALLOC_ABORT")) std::abort();  // debugging: run under gdb, read bt
  }
}
}  // namespace

extern "C" {
void* malloc(std::size_t size) {
  count();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  count();
  return __libc_calloc(n, size);
}
void* realloc(void* ptr, std::size_t size) {
  count();
  return __libc_realloc(ptr, size);
}
void free(void* ptr) {
  __libc_free(ptr);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  count();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  count();
  *out = __libc_memalign(alignment, size);
  return *out ? 0 : ENOMEM;
}
}

void* operator new(std::size_t size) {
  count();
  if (void* p = __libc_malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  return operator new(size);
}
void operator delete(void* p) noexcept {
  __libc_free(p);
}
void operator delete[](void* p) noexcept {
  __libc_free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  __libc_free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  __libc_free(p);
}

namespace passid::qp {
namespace {

class CountingWindow {
 public:
  CountingWindow() {
    g_allocations = 0;
    g_counting = true;
  }
  ~CountingWindow() { g_counting = false; }
  long count() const { return g_allocations.load(); }
};

TEST(QpAllocation, CounterSeesEigenAndStdAllocations) {
  long seen = 0;
  {
    CountingWindow window;
    Eigen::VectorXd v(100);
    v.setOnes();
    auto* p = new int(3);
    delete p;
    seen = window.count();
    EXPECT_GT(v.sum(), 0.0);
  }
  EXPECT_GE(seen, 2);
}

TEST(QpAllocation, SolveDoesNotAllocateOnceSized) {
  std::mt19937 rng(101);
  std::vector<Problem> problems;
  for (int t = 0; t < 30; ++t) {
    test::RandomSpec spec;
    spec.n = 74;
    spec.n_eq = 24;
    spec.n_ineq = 130;
    spec.bounds = true;
    spec.redundant_eq = t % 5 == 0;  // rank-deficient equalities on some
    if (spec.redundant_eq) spec.n_eq = 23;
    problems.push_back(test::randomProblem(rng, spec));
  }
  // Edge cases with the same sizes: infeasible, not convex, bad values, iteration limit.
  Problem infeasible = problems[1];
  infeasible.C.row(1) = -infeasible.C.row(0);
  infeasible.l[0] = 1.0, infeasible.u[0] = kInf;
  infeasible.l[1] = 1.0, infeasible.u[1] = kInf;
  Problem indefinite = problems[2];
  indefinite.H(0, 0) = -1e3;
  Problem nan = problems[3];
  nan.C(4, 4) = std::nan("");

  Solver solver(74, 24, 130, true);
  Settings cold, warm, limited;
  warm.warm_start = true;
  limited.max_iterations = 3;
  limited.time_limit_s = 1.0;
  for (const Problem& p : problems) solver.solve(p, cold);  // nothing sized lazily remains
  long allocations = 0;
  int optimal = 0;
  {
    CountingWindow window;
    for (const Problem& p : problems) {
      optimal += solver.solve(p, cold) == Status::Optimal;
      optimal += solver.solve(p, warm) == Status::Optimal;
      solver.solve(p, limited);
    }
    solver.solve(infeasible, cold);
    solver.solve(indefinite, cold);
    solver.solve(nan, cold);
    allocations = window.count();
  }
  EXPECT_EQ(optimal, 2 * static_cast<int>(problems.size()));
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(solver.solve(infeasible, cold), Status::Infeasible);
  EXPECT_EQ(solver.solve(indefinite, cold), Status::NotConvex);
  EXPECT_EQ(solver.solve(nan, cold), Status::BadInput);
}

TEST(QpAllocation, SmallAndDegenerateShapesDoNotAllocate) {
  // Shapes that turn products into matrix-vector or scalar cases (one equality, one free
  // variable, no rows, more equalities than half the variables).
  struct Shape {
    int n, eq, ineq;
    bool bounds;
  };
  const Shape shapes[] = {{3, 2, 1, true},   {6, 5, 3, false},    {10, 1, 5, true},
                          {20, 0, 40, true}, {12, 11, 30, false}, {40, 30, 0, true},
                          {5, 0, 0, false}};
  std::mt19937 rng(111);
  for (const Shape& shape : shapes) {
    std::vector<Problem> problems;
    for (int t = 0; t < 10; ++t) {
      test::RandomSpec spec;
      spec.n = shape.n;
      spec.n_eq = shape.eq;
      spec.n_ineq = shape.ineq;
      spec.bounds = shape.bounds;
      problems.push_back(test::randomProblem(rng, spec));
    }
    Solver solver(shape.n, shape.eq, shape.ineq, shape.bounds);
    Settings warm;
    warm.warm_start = true;
    for (const Problem& p : problems) solver.solve(p);
    long allocations = 0;
    int optimal = 0;
    {
      CountingWindow window;
      for (const Problem& p : problems) {
        optimal += solver.solve(p) == Status::Optimal;
        optimal += solver.solve(p, warm) == Status::Optimal;
      }
      allocations = window.count();
    }
    EXPECT_EQ(optimal, 20) << "n=" << shape.n;
    EXPECT_EQ(allocations, 0) << "n=" << shape.n << " eq=" << shape.eq << " ineq=" << shape.ineq;
  }
}

}  // namespace
}  // namespace passid::qp
