// The world boxes the page draws: the force scenario's block, read as the sim reads it.
#include <gtest/gtest.h>

#include "passid/view/world_bodies.hpp"

TEST(WorldBodies, TheForceScenariosBlockIsThereUntilItsRemoval) {
  const auto bodies = passid::view::WorldBodies::fromScenario(std::string(PASSID_CONFIG_DIR) +
                                                              "/scenarios/force_contact.yaml");
  ASSERT_FALSE(bodies.empty());
  EXPECT_EQ(bodies.presentAt(0.0), std::vector<bool>{true});
  EXPECT_EQ(bodies.presentAt(32.29), std::vector<bool>{true});
  EXPECT_EQ(bodies.presentAt(32.3), std::vector<bool>{false});
  const auto j = bodies.json(bodies.presentAt(1.0));
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["name"], "block");
  EXPECT_EQ(j[0]["size"], nlohmann::json({0.3, 0.3, 0.4}));
  EXPECT_EQ(j[0]["p"], nlohmann::json({0.2821, 0.5602, 0.3416}));
  EXPECT_NEAR(j[0]["q"][3].get<double>(), 0.96872, 1e-4);  // normalised by the loader
  EXPECT_TRUE(bodies.json(bodies.presentAt(40.0)).empty());
  EXPECT_ANY_THROW(passid::view::WorldBodies::fromScenario("/nonexistent/scenario.yaml"));
}
