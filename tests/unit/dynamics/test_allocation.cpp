// The control-cycle algorithms allocate nothing once Data is built (counting operator new).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "passid/dynamics/centroidal.hpp"
#include "passid/dynamics/crba.hpp"
#include "passid/dynamics/cycle.hpp"
#include "passid/dynamics/forward_dynamics.hpp"
#include "passid/dynamics/kinematics.hpp"
#include "passid/dynamics/rnea.hpp"
#include "test_support.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace passid::dynamics {
namespace {

TEST(Allocation, ControlCycleAlgorithmsDoNotAllocate) {
  const Model& m = testing::talos();
  Data d(m);
  testing::RandomState rs(m, 51);
  const Eigen::VectorXd q = rs.q(), v = rs.v(), a = rs.v();
  Matrix6X J(6, m.nv);
  const int sole = m.requireFrame("left_sole_link");
  Eigen::VectorXd q_next(m.nq);

  const long before = g_allocations.load();
  computeCycleTerms(m, d, q, v);
  for (ReferenceFrame rf :
       {ReferenceFrame::Local, ReferenceFrame::World, ReferenceFrame::LocalWorldAligned}) {
    frameJacobian(m, d, sole, rf, J);
    volatile double sink = frameDrift(m, d, sole, rf).linear.x();
    (void)sink;
  }
  rnea(m, d, q, v, a);
  crba(m, d, q);
  nonLinearEffects(m, d, q, v);
  computeGeneralizedGravity(m, d, q);
  computeCentroidal(m, d, q, v);
  forwardDynamics(m, d, q, v, d.tau);
  integrate(m, q, v, 1e-3, q_next);
  const long after = g_allocations.load();
  EXPECT_EQ(after - before, 0) << "heap allocations in the control-cycle algorithms";

  // The counter works: building a Data allocates.
  { Data other(m); }
  EXPECT_GT(g_allocations.load(), after);
}

}  // namespace
}  // namespace passid::dynamics
