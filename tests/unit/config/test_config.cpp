// config::Node (typed reads naming file, field and value), applySets (the one --set), merges.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "passid/config/monitor_section.hpp"
#include "passid/config/node.hpp"

namespace passid::config {
namespace {

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ConfigNode, TypedReadsNameTheFileTheFieldAndTheValue) {
  const Node root = Node::parse("{a: {b: [1, 2.5, x]}, n: .nan, w: [a, b], t: yes}", "f.yaml");
  EXPECT_EQ(root["a"]["b"][1].number(), 2.5);
  EXPECT_EQ(root["a"]["b"][0].field(), "a.b[0]");
  EXPECT_EQ(root["missing"].number(3.0), 3.0);
  EXPECT_TRUE(root["t"].flag());
  EXPECT_EQ(errorOf([&] { root["a"]["b"][2].number(); }), "f.yaml: a.b[2]: 'x' is not a number");
  EXPECT_EQ(errorOf([&] { root["n"].number(); }), "f.yaml: n: value .nan is not finite");
  EXPECT_EQ(errorOf([&] { root["w"].text(); }), "f.yaml: w: '[a, b]' is not a single word");
  EXPECT_EQ(errorOf([&] { root["gone"].text(); }), "f.yaml: gone: missing");
  EXPECT_NE(errorOf([&] { root["a"]["b"][0].inRange(2, 3, 0); }).find("1 is outside [2, 3]"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              root.onlyKeys({"a", "n", "w"});
            }).find("f.yaml: t: unknown key"),
            std::string::npos);
  EXPECT_NE(errorOf([] { Node::loadFile("/nonexistent.yaml"); }).find("cannot be read"),
            std::string::npos);
}

TEST(ConfigSets, StrictByDefaultScopedAndCreatingForAComponent) {
  Node root = Node::parse("{a: {b: 1}, l: [{x: 1}]}", "f.yaml");
  applySets(root, {"a.b=2", "l.0.x=[1, 2]", "a.c=new"});
  EXPECT_EQ(root["a"]["b"].number(), 2.0);
  EXPECT_EQ(root["l"][0]["x"].size(), 2u);
  EXPECT_EQ(root["a"]["c"].text(), "new");
  EXPECT_NE(errorOf([&] { applySets(root, {"a.z.q=1"}); }).find("no key 'a.z'"), std::string::npos);
  EXPECT_NE(errorOf([&] { applySets(root, {"l.3.x=1"}); }).find("no index 3"), std::string::npos);
  EXPECT_NE(errorOf([&] { applySets(root, {"nonsense"}); }).find("key.path=value"),
            std::string::npos);
  // a component's scope: other keys are skipped unread, missing maps are created
  Node m = Node::parse("{name: x}", "m.yaml");
  applySets(m, {"other.thing", "monitor.match_window=32"}, SetRules{"monitor", true, ""});
  EXPECT_EQ(readMonitorSection(m).match_window, 32);
}

TEST(ConfigMerge, MapsByKeyNamedListsByName) {
  const Node base = Node::parse("{k: 1, tasks: [{name: a, w: 1}, {name: b, w: 2}]}", "base.yaml");
  const Node over = Node::parse("{tasks: [{name: b, w: 5}, {name: c, w: 3}]}", "over.yaml");
  const Node m = Node::merged(base, over);
  EXPECT_EQ(m.file(), "base.yaml");
  EXPECT_EQ(m["k"].number(), 1.0);
  ASSERT_EQ(m["tasks"].size(), 3u);
  EXPECT_EQ(m["tasks"][1]["w"].number(), 5.0);
  EXPECT_EQ(m["tasks"][2]["name"].text(), "c");
  EXPECT_EQ(base["tasks"][1]["w"].number(), 2.0);  // the base is not changed
}

// A value's source survives the scenario's way of building the controller document: the
// scenario's section set into a map, merged by name into the controller file, then an override.
TEST(ConfigSources, MergesAndOverridesKeepEachValuesSource) {
  const Node base = Node::parse(
      "{dt: 0.001, tank: {e_max: 5, e_min: 0.1}, tasks: [{name: a, kp: 1}, "
      "{name: b, kp: 2}]}",
      "controller.yaml");
  Node scenario =
      Node::parse("{controller: {tank: {e_max: 9}, tasks: [{name: b, kp: 3}]}}", "scenario.yaml");
  applySets(scenario, {"controller.tank.e_min=0.2"});
  Node over = Node::emptyMap("scenario.yaml");
  for (const std::string& k : scenario["controller"].keys()) over.set(k, scenario["controller"][k]);
  Node merged = Node::merged(base, over);
  applySets(merged, {"tasks.a.kp=7"}, SetRules{"", false, "controller."});
  EXPECT_EQ(merged["dt"].source(), "controller.yaml");
  EXPECT_EQ(merged["tank"]["e_max"].source(), "scenario.yaml");
  EXPECT_EQ(merged["tank"]["e_min"].source(), "--set controller.tank.e_min=0.2");
  EXPECT_EQ(merged["tasks"][1]["kp"].source(), "scenario.yaml");      // b: merged by name
  EXPECT_EQ(merged["tasks"][0]["name"].source(), "controller.yaml");  // a: not in the scenario
  EXPECT_EQ(merged["tasks"][0]["kp"].source(), "--set controller.tasks.a.kp=7");
  EXPECT_EQ(errorOf([&] { merged["tank"]["e_min"].fail("too small"); }),
            "--set controller.tank.e_min=0.2: tank.e_min: too small");
  // a clone keeps the sources; a new document has only its file
  EXPECT_EQ(merged.clone()["tank"]["e_max"].source(), "scenario.yaml");
  EXPECT_EQ(Node::parse("{x: 1}", "other.yaml")["x"].source(), "other.yaml");
}

TEST(ConfigKeys, UnknownKeysSuggestTheNearestKnownOne) {
  const Node n = Node::parse("{e_mni: 1}", "f.yaml");
  EXPECT_EQ(errorOf([&] {
              n.onlyKeys({"e_max", "e_min"});
            }),
            "f.yaml: e_mni: unknown key (did you mean 'e_min'?) (known: e_max, e_min)");
  const Node far = Node::parse("{weird: 1}", "f.yaml");  // no known key within two edits
  EXPECT_EQ(errorOf([&] {
              far.onlyKeys({"e_max", "e_min"});
            }),
            "f.yaml: weird: unknown key (known: e_max, e_min)");
}

}  // namespace
}  // namespace passid::config
