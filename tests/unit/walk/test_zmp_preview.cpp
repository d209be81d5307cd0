// ZMP preview control: the cart-table ZMP follows a stepped reference, gains are finite.
#include <gtest/gtest.h>

#include "passid/planning/zmp_preview.hpp"

namespace passid::planning {
namespace {

TEST(ZmpPreview, ZmpTracksAStepWithPreviewAndCoMSettlesOnIt) {
  PreviewSettings s;
  const ZmpPreview p(s);
  EXPECT_TRUE(p.previewGains().allFinite());
  EXPECT_EQ(p.previewGains().size(), 320);
  // 2 s at 0, then a 0.1 m step in y held for 4 s
  std::vector<Eigen::Vector2d> ref(1200, Eigen::Vector2d::Zero());
  for (std::size_t k = 400; k < ref.size(); ++k) ref[k] = {0.05, 0.1};
  const CartTrajectory c = p.run(ref, Eigen::Vector2d::Zero());
  ASSERT_EQ(c.pos.size(), ref.size());
  // the CoM starts moving before the step (preview), and ends on it at rest
  EXPECT_GT(c.pos[380].y(), 0.002);
  EXPECT_NEAR(c.pos.back().y(), 0.1, 1e-3);
  EXPECT_NEAR(c.pos.back().x(), 0.05, 1e-3);
  EXPECT_NEAR(c.vel.back().norm(), 0.0, 1e-3);
  double worst = 0.0;
  for (std::size_t k = 0; k < ref.size(); ++k)
    if (k < 380 || k > 480) worst = std::max(worst, (c.zmp[k] - ref[k]).norm());
  EXPECT_LT(worst, 0.01);  // away from the jump the model's ZMP is on the reference
}

TEST(ZmpPreview, RejectsBadSettings) {
  PreviewSettings s;
  s.dt = 0.0;
  EXPECT_THROW(ZmpPreview{s}, std::invalid_argument);
  s = PreviewSettings{};
  s.com_height = std::nan("");
  EXPECT_THROW(ZmpPreview{s}, std::invalid_argument);
}

}  // namespace
}  // namespace passid::planning
