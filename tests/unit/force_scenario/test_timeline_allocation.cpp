// ReferenceApplier::apply and the force-contact supervisor's cycle allocate nothing (counting
// operator new; no yaml-cpp inline code in this file, it trips GCC's new/delete matching).
#include <gtest/gtest.h>

#include "../allocation_counter.hpp"
#include "passid/dynamics/urdf_loader.hpp"
#include "passid/wbc/controller_config.hpp"
#include "passid/wbc/reference_timeline.hpp"

namespace passid {
namespace {

TEST(ReferenceApplierAllocation, ApplyWithSegmentsAndEventsDoesNotAllocate) {
  const dynamics::Model m =
      dynamics::buildModelFromUrdfFile(std::string(PASSID_CONFIG_DIR) + "/robots/talos/talos.urdf");
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq);
  q[2] = 1.02;
  q[6] = 1.0;
  auto c =
      wbc::buildControllerFromYaml(m, std::string(PASSID_CONFIG_DIR) + "/controller/talos.yaml", q);
  wbc::ReferenceTimeline tl;
  Eigen::VectorXd a = Eigen::VectorXd::Zero(6), b = Eigen::VectorXd::Zero(6);
  b << 0.3, 0.4, 0.6, 0.0, 0.1, 0.2;
  tl.add(wbc::minimumJerk("hand_motion", 0.0, 1.0, a, b));
  tl.add(wbc::linearRamp("hand_force", 0.0, 2.0, a, b));
  tl.add(
      wbc::minimumJerk("com", 0.0, 1.0, Eigen::Vector3d(0, 0, 0.8), Eigen::Vector3d(0.01, 0, 0.8)));
  tl.add(wbc::minimumJerk("posture", 0.0, 1.0, q.tail(m.nj),
                          Eigen::VectorXd(q.tail(m.nj).array() + 0.1)));
  tl.add(wbc::TimelineEvent{0.1, wbc::TimelineEvent::AddContact, "hand", 0.0});
  tl.add(wbc::TimelineEvent{0.1, wbc::TimelineEvent::ActivateForceTask, "hand_force", 0.0});
  tl.add(wbc::TimelineEvent{0.2, wbc::TimelineEvent::DeactivateTask, "hand_motion", 0.0});
  tl.add(wbc::TimelineEvent{0.3, wbc::TimelineEvent::DeactivateForceTask, "hand_force", 0.0});
  tl.add(wbc::TimelineEvent{0.3, wbc::TimelineEvent::RemoveContact, "hand", 0.2});
  tl.add(wbc::TimelineEvent{0.3, wbc::TimelineEvent::ActivateTask, "hand_motion", 0.0});
  wbc::ReferenceApplier ap;
  ap.configure(*c, tl);
  const wbc::TaskSegment extra = wbc::constant("hand_motion", 0.6, b);
  long allocations = 0;
  {
    testing::AllocationWindow w;
    for (int k = 0; k < 1000; ++k) {
      if (k == 500) tl.add(extra);  // within capacity, short name: no allocation either
      ap.apply(*c, tl, 1e-3 * k, q);
    }
    allocations = w.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(ap.firedCount(), 6);
  testing::AllocationWindow w;
  { wbc::ReferenceTimeline other(4, 4); }
  EXPECT_GT(w.count(), 0);  // the counter counts
}

}  // namespace
}  // namespace passid
