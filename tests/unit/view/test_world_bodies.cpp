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

// What the views keep: the boxes at the newest time, and whether that changed the model.
TEST(WorldBodies, AtTellsWhenTheBoxesPresentChange) {
  auto bodies = passid::view::WorldBodies::fromScenario(std::string(PASSID_CONFIG_DIR) +
                                                        "/scenarios/force_contact.yaml");
  EXPECT_TRUE(bodies.at(0.0));  // the first time: the model needs its bodies
  EXPECT_EQ(bodies.json().size(), 1u);
  EXPECT_FALSE(bodies.at(10.0));
  EXPECT_TRUE(bodies.at(32.3));  // the block is removed
  EXPECT_TRUE(bodies.json().empty());
  EXPECT_FALSE(bodies.at(40.0));
  passid::view::WorldBodies none;
  EXPECT_TRUE(none.at(0.0));
  EXPECT_FALSE(none.at(1.0));  // no box: never a change after the first
  EXPECT_TRUE(none.json().empty());
}
