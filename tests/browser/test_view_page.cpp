// Issue #21: `passid view` in Debian's headless Chromium (tests/browser/view_page.mjs drives it)
// against a real lockstep run over DDS. What the page shows is checked against records made
// outside the viewer: the run's recorder CSV files (its own DDS readers) and `passid echo` of the
// parameter_event topic.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "passid/cli/child_process.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using passid::cli::ChildProcess;

namespace {

const std::string kPassid = std::string(PASSID_SERVICES_DIR) + "/passid";
const std::string kScenario = std::string(PASSID_CONFIG_DIR) + "/scenarios/force_contact.yaml";

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The page's address from `passid view`'s first line, waiting for it up to 20 s.
std::string waitForUrl(const ChildProcess& view) {
  const std::regex url(R"(http://127\.0\.0\.1:[0-9]+/)");
  for (int i = 0; i < 200; ++i) {
    std::smatch m;
    const std::string log = readFile(view.logPath());
    if (std::regex_search(log, m, url)) return m.str();
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return "";
}

/// The driver's one JSON line (the last line of its log that parses as an object).
json driverResult(const ChildProcess& driver) {
  std::istringstream lines(readFile(driver.logPath()));
  json out;
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] != '{') continue;
    auto j = json::parse(line, nullptr, false);
    if (!j.is_discarded()) out = j;
  }
  return out;
}

/// A numeric CSV file of the run folder, read here on its own (not with the viewer's reader).
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};
Csv readCsv(const fs::path& p) {
  Csv c;
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  for (std::stringstream s(line); std::getline(s, line, ',');) c.header.push_back(line);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, ',');) row.push_back(std::strtod(f.c_str(), nullptr));
    if (row.size() == c.header.size()) c.rows.push_back(row);
  }
  return c;
}

std::vector<std::string> driverArgs(const std::string& url, const fs::path& dir,
                                    const std::vector<std::string>& extra) {
  std::vector<std::string> a = {
      PASSID_NODE, std::string(PASSID_SOURCE_DIR) + "/tests/browser/view_page.mjs",
      "--modules", PASSID_WEB_MODULES,
      "--url",     url};
  a.insert(a.end(), extra.begin(), extra.end());
  (void)dir;
  return a;
}

std::string missingTool() {
  for (const std::string& exe : {std::string(PASSID_CHROMIUM), std::string(PASSID_NODE), kPassid})
    if (!fs::exists(exe)) return exe;
  return "";
}

}  // namespace

TEST(ViewPage, LivePageDrawsTheRobotChartsTheTankShowsTheContactLossAndSetsAGain) {
  if (const auto m = missingTool(); !m.empty()) GTEST_SKIP() << m << " is not installed";
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("passid_view_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string domain = "212";
  ChildProcess view("view", {kPassid, "view", "--domain", domain, "--port", "0"},
                    (dir / "view.log").string());
  const std::string url = waitForUrl(view);
  ASSERT_FALSE(url.empty()) << readFile(dir / "view.log");
  // an independent record of the parameter events: passid echo, bounded in time
  ChildProcess echo("echo",
                    {kPassid, "echo", "parameter_event", "--domain", domain, "--timeout", "150"},
                    (dir / "echo.log").string());
  ChildProcess driver("driver",
                      driverArgs(url, dir,
                                 {"--check", "live", "--timeout", "150", "--screenshot",
                                  (dir / "page.png").string(), "--set-component", "controller",
                                  "--set-name", "tasks.com.kd", "--set-delta", "0.5",
                                  "--wait-event", "contact_lost", "--quiet-s", "2"}),
                      (dir / "driver.log").string());
  std::this_thread::sleep_for(std::chrono::seconds(2));  // the page connects before the run
  const fs::path out = dir / "run";
  ChildProcess run(
      "run", {kPassid, "run", kScenario, "--domain", domain, "--quiet", "--out", out.string()},
      (dir / "run.log").string());
  ASSERT_TRUE(run.waitFor(std::chrono::seconds(150))) << "the run did not end within 150 s";
  ASSERT_EQ(run.exitCode(), 0) << readFile(dir / "run.log");
  ASSERT_TRUE(driver.waitFor(std::chrono::seconds(60))) << readFile(dir / "driver.log");
  const json r = driverResult(driver);
  ASSERT_TRUE(r.value("ok", false)) << readFile(dir / "driver.log");
  EXPECT_TRUE(r["errors"].empty()) << r["errors"].dump();

  // the robot: every shaped link of the URDF drawn, and a screenshot with robot pixels in the
  // robot's screen box
  EXPECT_GT(r["links"].get<int>(), 40);
  EXPECT_GT(r["pose_count"].get<int>(), 100);
  EXPECT_GT(r["robot_pixels"].get<long>(), 2000) << r.dump();
  EXPECT_TRUE(fs::exists(dir / "page.png"));

  // the tank chart's newest row is one TankState of the recorded topic, and the newest one within
  // one plot period of wall time (at the run's real-time factor)
  const Csv tank = readCsv(out / "topics" / "tank_state.csv");
  ASSERT_FALSE(tank.rows.empty());
  const json& row = r["latest_row"];
  const auto seq = row["seq"].get<double>();
  const auto it = std::find_if(tank.rows.begin(), tank.rows.end(),
                               [&](const auto& x) { return x[tank.col("seq")] == seq; });
  ASSERT_NE(it, tank.rows.end()) << "the page's row seq " << seq << " is not on the topic";
  EXPECT_EQ(row["energy"].get<double>(), (*it)[tank.col("energy")]);
  EXPECT_EQ(row["alpha"].get<double>(), (*it)[tank.col("alpha")]);
  EXPECT_EQ(row["beta"].get<double>(), (*it)[tank.col("beta")]);
  EXPECT_EQ(row["gamma"].get<double>(), (*it)[tank.col("gamma")]);
  EXPECT_EQ(row["e_max"].get<double>(), (*it)[tank.col("e_max")]);
  const json summary = json::parse(readFile(out / "summary.json"));
  const double rtf = summary.value("real_time_factor", 1.0);
  const double last_t = tank.rows.back()[tank.col("t")];
  EXPECT_LE(last_t - row["t"].get<double>(), rtf * 1.0 / 50.0 + 1e-9)
      << "the page's newest tank row is older than one plot period (rtf " << rtf << ")";

  // the block's removal: contact_lost in the page's event list, as in the run's events.csv
  EXPECT_TRUE(r["event_found"].get<bool>());
  EXPECT_NE(readFile(out / "topics" / "events.csv").find("contact_lost"), std::string::npos);

  // the gain set from the page: accepted, and the ParameterEvent on the topic carries the value
  const json& set = r["set"];
  ASSERT_TRUE(set.contains("verdict")) << set.dump();
  EXPECT_EQ(set["verdict"].value("kind", ""), "accepted") << set.dump();
  echo.stop();
  const double sent = set["value_sent"].is_array() ? set["value_sent"][0].get<double>()
                                                   : set["value_sent"].get<double>();
  bool event_seen = false;
  std::istringstream lines(readFile(dir / "echo.log"));
  for (std::string line; std::getline(lines, line);) {
    const auto e = json::parse(line, nullptr, false);
    if (e.is_discarded() || !e.is_object()) continue;
    if (e.value("component", "") == "controller" && e.value("name", "") == "tasks.com.kd" &&
        e.value("kind", "") == "accepted" && e["values"].is_array() && !e["values"].empty() &&
        std::abs(e["values"][0].get<double>() - sent) < 1e-12)
      event_seen = true;
  }
  EXPECT_TRUE(event_seen) << "no accepted ParameterEvent of tasks.com.kd = " << sent
                          << " in passid echo's output:\n"
                          << readFile(dir / "echo.log");
  view.stop();
}

TEST(ViewPage, ReplayOfARunFolderShowsTheRecordedValuesAtTheSeekedTime) {
  if (const auto m = missingTool(); !m.empty()) GTEST_SKIP() << m << " is not installed";
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("passid_view_replay_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path out = dir / "run";
  ChildProcess run("run",
                   {kPassid, "run", kScenario, "--domain", "213", "--quiet", "--set", "duration=12",
                    "--out", out.string()},
                   (dir / "run.log").string());
  ASSERT_TRUE(run.waitFor(std::chrono::seconds(120)));
  ASSERT_EQ(run.exitCode(), 0) << readFile(dir / "run.log");
  ASSERT_TRUE(fs::exists(out / "topics" / "robot_description.json"))
      << "the recorder keeps the robot's description for the replay";

  ChildProcess view("view", {kPassid, "view", out.string(), "--port", "0"},
                    (dir / "view.log").string());
  const std::string url = waitForUrl(view);
  ASSERT_FALSE(url.empty()) << readFile(dir / "view.log");
  const double seek = 10.0;
  ChildProcess driver("driver",
                      driverArgs(url, dir,
                                 {"--check", "replay", "--timeout", "60", "--seek", "10",
                                  "--screenshot", (dir / "replay.png").string()}),
                      (dir / "driver.log").string());
  ASSERT_TRUE(driver.waitFor(std::chrono::seconds(80))) << readFile(dir / "driver.log");
  const json r = driverResult(driver);
  ASSERT_TRUE(r.value("ok", false)) << readFile(dir / "driver.log");
  EXPECT_TRUE(r["errors"].empty()) << r["errors"].dump();
  const json& row = r["row_at_seek"];
  const double t = row["t"].get<double>();
  EXPECT_LE(t, seek);
  EXPECT_GT(t, seek - 1.0 / 50.0 - 1e-9) << "a row every 1/plot_hz of sim time";

  // the chart's values at that time are the recorded ones
  const Csv tank = readCsv(out / "topics" / "tank_state.csv");
  const auto it = std::find_if(tank.rows.begin(), tank.rows.end(),
                               [&](const auto& x) { return x[tank.col("t")] == t; });
  ASSERT_NE(it, tank.rows.end()) << "no tank_state at t = " << t;
  EXPECT_EQ(row["seq"].get<double>(), (*it)[tank.col("seq")]);
  EXPECT_EQ(row["energy"].get<double>(), (*it)[tank.col("energy")]);
  EXPECT_EQ(row["gamma"].get<double>(), (*it)[tank.col("gamma")]);
  const Csv status = readCsv(out / "topics" / "controller_status.csv");
  const auto st = std::find_if(status.rows.rbegin(), status.rows.rend(),
                               [&](const auto& x) { return x[status.col("t")] <= t; });
  ASSERT_NE(st, status.rows.rend());
  EXPECT_EQ(row["force_measured"].get<double>(), (*st)[status.col("force_measured")]);
  EXPECT_EQ(row["com_z"].get<double>(), (*st)[status.col("com_z")]);
  EXPECT_FALSE(r["replay"].value("playing", true));
  EXPECT_NEAR(r["replay"]["t"].get<double>(), seek, 1e-9);
  view.stop();
}

TEST(ViewPage, ErrorsNameWhatIsWrong) {
  if (!fs::exists(kPassid)) GTEST_SKIP() << kPassid << " is not built";
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("passid_view_errors_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "passive" / "topics");
  const auto runView = [&](const std::vector<std::string>& args) {
    std::vector<std::string> argv = {kPassid, "view", "--port", "0"};
    argv.insert(argv.end(), args.begin(), args.end());
    ChildProcess p("view", argv, (dir / "err.log").string());
    EXPECT_TRUE(p.waitFor(std::chrono::seconds(20)));
    return std::make_pair(p.exitCode(), readFile(dir / "err.log"));
  };
  // a comparison's folder: which run to give
  auto [code, text] = runView({dir.string()});
  EXPECT_NE(code, 0);
  EXPECT_NE(text.find("holds the runs"), std::string::npos) << text;
  // a run folder without its tank_state.csv
  std::tie(code, text) = runView({(dir / "passive").string()});
  EXPECT_NE(code, 0);
  EXPECT_NE(text.find("tank_state.csv"), std::string::npos) << text;
  // a page directory without the page
  std::tie(code, text) = runView({"--web-dir", dir.string()});
  EXPECT_NE(code, 0);
  EXPECT_NE(text.find("no index.html"), std::string::npos) << text;
  // a port taken
  ChildProcess first("view", {kPassid, "view", "--port", "0", "--domain", "214"},
                     (dir / "first.log").string());
  const std::string url = waitForUrl(first);
  ASSERT_FALSE(url.empty());
  const std::string port = std::regex_replace(url, std::regex(R"(.*:([0-9]+)/)"), "$1");
  ChildProcess second("view", {kPassid, "view", "--port", port, "--domain", "214"},
                      (dir / "second.log").string());
  EXPECT_TRUE(second.waitFor(std::chrono::seconds(20)));
  EXPECT_NE(second.exitCode(), 0);
  EXPECT_NE(readFile(dir / "second.log").find("cannot listen on 127.0.0.1:" + port),
            std::string::npos)
      << readFile(dir / "second.log");
  first.stop();
}
