// References messages: a timeline survives the trip; bad or oversized parts are refused.
#include <gtest/gtest.h>

#include <cmath>

#include "passid/wbc_messages/reference_messages.hpp"

namespace passid::wbc_messages {
namespace {

wbc::ReferenceTimeline sampleTimeline(int segments) {
  wbc::ReferenceTimeline tl(1024, 128);
  for (int k = 0; k < segments; ++k)
    tl.add(wbc::minimumJerk("com", 0.1 * k, 0.1 * (k + 1), Eigen::Vector3d(0.0, 0.01 * k, 0.87),
                            Eigen::Vector3d(0.0, 0.01 * (k + 1), 0.87)));
  tl.add(wbc::TimelineEvent{1.0, wbc::TimelineEvent::RemoveContact, "right_foot", 0.2});
  return tl;
}

TEST(ReferenceMessages, RoundTripInParts) {
  const wbc::ReferenceTimeline tl = sampleTimeline(150);
  const auto parts = toMessages(tl, 7);
  ASSERT_EQ(parts.size(), 3u);  // 64 segments a part
  PlanAssembler assembler;
  wbc::ReferenceTimeline back;
  for (std::size_t i = 0; i < parts.size(); ++i)
    EXPECT_EQ(assembler.add(parts[i]), i + 1 == parts.size());
  for (const auto& m : assembler.plan()) EXPECT_EQ(appendMessage(m, back), "");
  ASSERT_EQ(back.segments().size(), tl.segments().size());
  ASSERT_EQ(back.events().size(), 1u);
  EXPECT_DOUBLE_EQ(back.events()[0].duration, 0.2);
  wbc::SegmentSample a, b;
  tl.evaluate("com", 7.05, a);
  back.evaluate("com", 7.05, b);
  EXPECT_DOUBLE_EQ(a.x[1], b.x[1]);
}

TEST(ReferenceMessages, NonFiniteCoefficientIsRefused) {
  auto parts = toMessages(sampleTimeline(2), 1);
  parts[0].segments()[1].coeffs()[3] = std::nan("");
  wbc::ReferenceTimeline back;
  EXPECT_NE(appendMessage(parts[0], back).find("non-finite"), std::string::npos);
}

TEST(ReferenceMessages, MoreThanTheTimelineHoldsIsRefusedNotThrown) {
  const auto parts = toMessages(sampleTimeline(150), 1);
  wbc::ReferenceTimeline small(100, 128);
  std::string error;
  for (const auto& m : parts)
    if (error.empty()) error = appendMessage(m, small);
  EXPECT_NE(error.find("more than 100 segments"), std::string::npos) << error;
}

}  // namespace
}  // namespace passid::wbc_messages
