// The control-cycle algorithms allocate nothing once Data is built (counting operator new).
#include <gtest/gtest.h>

#include "../allocation_counter.hpp"
#include "passid/dynamics/centroidal.hpp"
#include "passid/dynamics/crba.hpp"
#include "passid/dynamics/cycle.hpp"
#include "passid/dynamics/forward_dynamics.hpp"
#include "passid/dynamics/kinematics.hpp"
#include "passid/dynamics/rnea.hpp"
#include "test_support.hpp"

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

  long allocations = 0;
  {
    passid::testing::AllocationWindow window;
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
    allocations = window.count();
  }
  EXPECT_EQ(allocations, 0) << "heap allocations in the control-cycle algorithms";

  // The counter works: building a Data allocates.
  passid::testing::AllocationWindow window;
  { Data other(m); }
  EXPECT_GT(window.count(), 0);
}

}  // namespace
}  // namespace passid::dynamics
