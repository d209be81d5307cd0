// loadMonitorConfig: defaults, the monitor section, --set overrides, clear errors.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdio>
#include <fstream>
#include <string>

#include "passid/passivity_monitor/monitor_config.hpp"
#include "passid/passivity_monitor/monitor_summary.hpp"

namespace passid::passivity_monitor {
namespace {

std::string writeYaml(const std::string& name, const std::string& text) {
  const std::string path =
      ::testing::TempDir() + "/" + name + "_" + std::to_string(getpid()) + ".yaml";
  std::ofstream(path) << text;
  return path;
}

std::string errorOf(const std::string& file, const std::vector<std::string>& sets = {}) {
  try {
    loadMonitorConfig(file, sets);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(MonitorConfig, MissingSectionGivesTheDefaults) {
  const MonitorConfig c = loadMonitorConfig(writeYaml("none", "name: x\n"), {});
  EXPECT_DOUBLE_EQ(c.tolerances.rate, 1e-6);
  EXPECT_DOUBLE_EQ(c.tolerances.independent, 1e-3);
  EXPECT_DOUBLE_EQ(c.tolerances.tank, 1e-9);
  EXPECT_EQ(c.match_window, 256);
}

TEST(MonitorConfig, TheScenarioFileReads) {
  const MonitorConfig c =
      loadMonitorConfig(std::string(PASSID_CONFIG_DIR) + "/scenarios/force_contact.yaml", {});
  EXPECT_GT(c.tolerances.rate, 0.0);
}

TEST(MonitorConfig, SectionAndSetOverridesApply) {
  const std::string f = writeYaml(
      "section",
      "monitor:\n  tolerance: 1.0e-5\n  independent_tolerance: 0.5\n  fall_height: 0.8\n");
  const MonitorConfig c =
      loadMonitorConfig(f, {"controller.mode=classic", "monitor.independent_tolerance=0.25",
                            "monitor.tank_tolerance=1e-6", "sim.nonsense"});
  EXPECT_DOUBLE_EQ(c.tolerances.rate, 1e-5);
  EXPECT_DOUBLE_EQ(c.tolerances.independent, 0.25);
  EXPECT_DOUBLE_EQ(c.tolerances.tank, 1e-6);
  // --set creates the section when the file has none
  const MonitorConfig d =
      loadMonitorConfig(writeYaml("noset", "name: x\n"), {"monitor.match_window=32"});
  EXPECT_EQ(d.match_window, 32);
}

TEST(MonitorConfig, BadValuesNameFileFieldAndValue) {
  const std::string f = writeYaml("bad", "monitor:\n  tolerance: -1\n");
  const std::string e = errorOf(f);
  EXPECT_NE(e.find(f), std::string::npos) << e;
  EXPECT_NE(e.find("monitor.tolerance"), std::string::npos) << e;
  EXPECT_NE(e.find("-1"), std::string::npos) << e;
  const std::string g = writeYaml("good", "monitor:\n  tolerance: 1e-6\n");
  EXPECT_NE(errorOf(g, {"monitor.independent_tolerance=abc"}).find("'abc' is not a number"),
            std::string::npos);
  EXPECT_NE(errorOf(g, {"monitor.match_window=40.5"}).find("not an integer"), std::string::npos);
  // fewer than three 10-cycle batches: the states lead the controller's cycles by a batch
  const std::string narrow = errorOf(g, {"monitor.match_window=16"});
  EXPECT_NE(narrow.find("monitor.match_window"), std::string::npos) << narrow;
  EXPECT_NE(narrow.find("outside"), std::string::npos) << narrow;
  EXPECT_NE(errorOf(g, {"monitor.tolerance"}).find("key=value"), std::string::npos);
  EXPECT_NE(errorOf(g, {"monitor.tolerance=.nan"}).find("outside"), std::string::npos);
  EXPECT_NE(errorOf("/nonexistent/scenario.yaml").find("cannot be read"), std::string::npos);
  EXPECT_NE(errorOf(writeYaml("list", "monitor: [1, 2]\n")).find("not a map"), std::string::npos);
}

TEST(MonitorSummary, JsonHasTheFields) {
  Summary s;
  s.totals.samples = 10;
  s.missing_samples = 2;
  s.independent.checked = 12;
  s.independent.violations = 3;
  s.independent.margin_min = -0.5;
  s.independent.intervals = {{1.0, 1.5}};
  const std::string path = ::testing::TempDir() + "/summary_" + std::to_string(getpid()) + ".json";
  writeSummaryJson(path, s);
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* key :
       {"\"consistency_samples\": 10", "\"missing_samples\": 2", "\"consistency_violations\"",
        "\"tank_violations\"", "\"worst_rate_excess\"", "\"independent_checked\": 12",
        "\"independent_violations\": 3", "\"independent_margin_min\": -0.5", "\"unchecked_time\"",
        "\"unchecked_intervals\"", "\"independent_work\""})
    EXPECT_NE(text.find(key), std::string::npos) << key << "\n" << text;
  EXPECT_NE(summaryLine(s).find("12 states checked, 3 violations"), std::string::npos)
      << summaryLine(s);
  EXPECT_THROW(writeSummaryJson("/nonexistent/dir/s.json", s), std::runtime_error);
}

}  // namespace
}  // namespace passid::passivity_monitor
