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
  applySets(m, {"other.thing", "monitor.match_window=32"}, SetRules{"monitor", true});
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

}  // namespace
}  // namespace passid::config
