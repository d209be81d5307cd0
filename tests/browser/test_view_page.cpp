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

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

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
  const std::regex url(R"(http://127\.0\.0\.[0-9]+:[0-9]+/)");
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

namespace asio = boost::asio;
namespace beast = boost::beast;
using tcp = asio::ip::tcp;

/// The host and port of a page's address.
std::pair<std::string, std::string> hostPort(const std::string& url) {
  std::smatch m;
  std::regex_search(url, m, std::regex(R"(http://([0-9.]+):([0-9]+)/)"));
  return {m[1], m[2]};
}

/// GET / of a page; the HTTP status, or -1 when nothing listens there.
int httpStatus(const std::string& host, const std::string& port) {
  try {
    asio::io_context io;
    beast::tcp_stream stream(io);
    stream.expires_after(std::chrono::seconds(5));
    stream.connect(tcp::endpoint(asio::ip::make_address(host), std::stoi(port)));
    beast::http::request<beast::http::empty_body> req(beast::http::verb::get, "/", 11);
    req.set(beast::http::field::host, host);
    beast::http::write(stream, req);
    beast::flat_buffer b;
    beast::http::response<beast::http::string_body> res;
    beast::http::read(stream, b, res);
    return static_cast<int>(res.result_int());
  } catch (const std::exception&) {
    return -1;
  }
}

/// A WebSocket client of a page's stream (what the page's connection.js does), bounded in time.
class StreamClient {
 public:
  explicit StreamClient(const std::string& url) : ws_(io_) {
    const auto [host, port] = hostPort(url);
    beast::get_lowest_layer(ws_).expires_after(std::chrono::seconds(10));
    beast::get_lowest_layer(ws_).connect(
        tcp::endpoint(asio::ip::make_address(host), std::stoi(port)));
    ws_.handshake(host, "/ws");
  }
  /// Reads messages until one satisfies `pred` (returned) or `seconds` pass (null).
  template <class Pred>
  json waitFor(Pred pred, double seconds) {
    const auto end = std::chrono::steady_clock::now() +
                     std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                         std::chrono::duration<double>(seconds));
    while (std::chrono::steady_clock::now() < end) {
      beast::get_lowest_layer(ws_).expires_at(end);
      beast::flat_buffer b;
      beast::error_code ec;
      ws_.read(b, ec);
      if (ec) return nullptr;
      const auto m = json::parse(beast::buffers_to_string(b.data()), nullptr, false);
      if (!m.is_discarded() && pred(m)) return m;
    }
    return nullptr;
  }
  void send(const json& m) {
    beast::get_lowest_layer(ws_).expires_after(std::chrono::seconds(5));
    ws_.write(asio::buffer(m.dump()));
  }

 private:
  asio::io_context io_;
  beast::websocket::stream<beast::tcp_stream> ws_;
};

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
  const std::string domain = "212", ns = "/viewtest";
  ChildProcess view("view",
                    {kPassid, "view", "--domain", domain, "--namespace", ns, "--port", "0",
                     "--pose-hz", "20", "--hand-task", "hand_motion", "--scenario", kScenario},
                    (dir / "view.log").string());
  const std::string url = waitForUrl(view);
  ASSERT_FALSE(url.empty()) << readFile(dir / "view.log");
  // an independent record of the parameter events: passid echo, bounded in time
  ChildProcess echo("echo",
                    {kPassid, "echo", "parameter_event", "--domain", domain, "--namespace", ns,
                     "--timeout", "150"},
                    (dir / "echo.log").string());
  const auto driver_start = std::chrono::steady_clock::now();
  ChildProcess driver("driver",
                      driverArgs(url, dir,
                                 {"--check", "live", "--timeout", "150", "--screenshot",
                                  (dir / "page.png").string(), "--set-component", "controller",
                                  "--set-name", "tasks.com.kd", "--set-delta", "0.5",
                                  "--wait-event", "contact_lost", "--quiet-s", "2"}),
                      (dir / "driver.log").string());
  std::this_thread::sleep_for(std::chrono::seconds(2));  // the page connects before the run
  const fs::path out = dir / "run";
  ChildProcess run("run",
                   {kPassid, "run", kScenario, "--domain", domain, "--namespace", ns, "--quiet",
                    "--out", out.string()},
                   (dir / "run.log").string());
  ASSERT_TRUE(run.waitFor(std::chrono::seconds(150))) << "the run did not end within 150 s";
  ASSERT_EQ(run.exitCode(), 0) << readFile(dir / "run.log");
  ASSERT_TRUE(driver.waitFor(std::chrono::seconds(60))) << readFile(dir / "driver.log");
  const double driver_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - driver_start).count();
  const json r = driverResult(driver);
  ASSERT_TRUE(r.value("ok", false)) << readFile(dir / "driver.log");
  EXPECT_TRUE(r["errors"].empty()) << r["errors"].dump();
  EXPECT_EQ(r["hello"]["source"], "domain " + domain + " " + ns);
  EXPECT_EQ(r["hello"]["pose_hz"], 20.0);
  // --pose-hz 20: at most 20 poses a second of the page's life (the default would be 30)
  EXPECT_LE(r["pose_count"].get<double>(), 20.0 * driver_s + 5.0) << driver_s << " s";

  // the hand's target (--hand-task hand_motion, from the planner's references): its last move
  // put the tool 5 mm into the centre of the block's top face (config/scenarios/force_contact.yaml)
  ASSERT_TRUE(r["hand_target"].is_array()) << r["hand_target"];
  {
    const double c[3] = {0.2821, 0.5602, 0.3416}, qx = 0.11121, qy = -0.19437, qz = 0.10694,
                 qw = 0.96872;
    // the block's z axis in the world: the third column of R(q)
    const double n[3] = {2 * (qx * qz + qw * qy), 2 * (qy * qz - qw * qx),
                         1 - 2 * (qx * qx + qy * qy)};
    double d2 = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double top = c[i] + 0.2 * n[i];
      d2 += std::pow(r["hand_target"][i].get<double>() - top, 2);
    }
    EXPECT_LT(std::sqrt(d2), 0.01) << r["hand_target"];
  }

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
  // (the viewer's readers get one sample in 20 of seq, 1000 Hz / 50: at most 19 ms of sim time)
  EXPECT_LE(last_t - row["t"].get<double>(), std::max(rtf, 1.0) / 50.0 + 1e-9)
      << "the page's newest tank row is older than one plot period (rtf " << rtf << ")";

  // --scenario: the block was drawn until its removal at 32.3 s; the model at the end has none
  EXPECT_EQ(r["bodies"], json::array()) << r["bodies"];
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

  ChildProcess view("view", {kPassid, "view", out.string(), "--port", "0", "--plot-hz", "25"},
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
  EXPECT_GT(t, seek - 1.0 / 25.0 - 1e-9) << "a row every 1/plot_hz of sim time";
  // --plot-hz 25: the rows up to 10 s are one every 0.04 s (the default would give ~500)
  EXPECT_NEAR(r["rows"].get<double>(), seek * 25.0, 3.0);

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
  // the run's scenario (summary.json): its block, in the world until 32.3 s, is drawn at 10 s
  EXPECT_EQ(r["bodies"], json::array({"block"})) << r["bodies"];

  // play at 5x from 2 s: the shared clock runs 5 s of the run per second, then pause holds it
  StreamClient page(url);
  const auto replayAt = [&](double seconds) {
    json last;
    const auto end = std::chrono::steady_clock::now() +
                     std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                         std::chrono::duration<double>(seconds));
    while (std::chrono::steady_clock::now() < end) {
      const json m =
          page.waitFor([](const json& x) { return x.value("type", "") == "replay"; }, seconds);
      if (m.is_null()) break;
      last = m;
    }
    return last;
  };
  page.send({{"type", "seek"}, {"t", 2.0}});
  page.send({{"type", "speed"}, {"value", 5.0}});
  page.send({{"type", "play"}});
  const auto played_from = std::chrono::steady_clock::now();
  const json playing = replayAt(1.0);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - played_from).count();
  ASSERT_FALSE(playing.is_null());
  EXPECT_TRUE(playing.value("playing", false));
  EXPECT_EQ(playing.value("speed", 0.0), 5.0);
  EXPECT_NEAR(playing["t"].get<double>() - 2.0, 5.0 * wall, 1.5) << playing;
  page.send({{"type", "pause"}});
  const json paused = replayAt(0.3);
  const json still = replayAt(0.5);
  ASSERT_FALSE(still.is_null());
  EXPECT_FALSE(still.value("playing", true));
  EXPECT_EQ(still["t"].get<double>(), paused["t"].get<double>());
  view.stop();
}

TEST(ViewPage, ErrorsNameWhatIsWrongAndTheAddressIsTheOneAsked) {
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
  {
    // a page's malformed message is answered, and the live view goes on serving
    StreamClient page(url);
    page.send({{"type", "set_param"}, {"component", 5}, {"name", "x"}});
    const json told =
        page.waitFor([](const json& m) { return m.value("type", "") == "status"; }, 10.0);
    EXPECT_NE(told.value("text", "").find("a page's message"), std::string::npos) << told;
    page.send({{"type", "set_param"}, {"component", ""}, {"name", "x"}});
    const json refused =
        page.waitFor([](const json& m) { return m.value("type", "") == "verdict"; }, 10.0);
    EXPECT_EQ(refused.value("kind", ""), "invalid") << refused;
  }
  const std::string port = std::regex_replace(url, std::regex(R"(.*:([0-9]+)/)"), "$1");
  ChildProcess second("view", {kPassid, "view", "--port", port, "--domain", "214"},
                      (dir / "second.log").string());
  EXPECT_TRUE(second.waitFor(std::chrono::seconds(20)));
  EXPECT_NE(second.exitCode(), 0);
  EXPECT_NE(readFile(dir / "second.log").find("cannot listen on 127.0.0.1:" + port),
            std::string::npos)
      << readFile(dir / "second.log");
  first.stop();

  // --address: the page is served there and nowhere else (127.0.0.2 is loopback too)
  ChildProcess other("view",
                     {kPassid, "view", "--address", "127.0.0.2", "--port", "0", "--domain", "214"},
                     (dir / "other.log").string());
  const std::string other_url = waitForUrl(other);
  ASSERT_NE(other_url.find("http://127.0.0.2:"), std::string::npos) << readFile(dir / "other.log");
  const auto [host, other_port] = hostPort(other_url);
  EXPECT_EQ(httpStatus("127.0.0.2", other_port), 200);
  EXPECT_EQ(httpStatus("127.0.0.1", other_port), -1) << "served on an address not asked for";
  other.stop();
}

TEST(ViewPage, WithSecurityTheObserverReadsOnlyAndTheOperatorSetsGains) {
  if (!fs::exists(kPassid)) GTEST_SKIP() << kPassid << " is not built";
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("passid_view_secure_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path sec = dir / "security";
  {
    ChildProcess init("init", {kPassid, "security", "init", sec.string()},
                      (dir / "init.log").string());
    ASSERT_TRUE(init.waitFor(std::chrono::seconds(60)));
    ASSERT_EQ(init.exitCode(), 0) << readFile(dir / "init.log");
  }
  const std::string domain = "217";
  ChildProcess observer("observer",
                        {kPassid, "view", "--domain", domain, "--port", "0", "--security",
                         sec.string(), "--identity", "observer"},
                        (dir / "observer.log").string());
  ChildProcess operator_view(
      "operator", {kPassid, "view", "--domain", domain, "--port", "0", "--security", sec.string()},
      (dir / "operator.log").string());
  const std::string observer_url = waitForUrl(observer), operator_url = waitForUrl(operator_view);
  ASSERT_FALSE(observer_url.empty()) << readFile(dir / "observer.log");
  ASSERT_FALSE(operator_url.empty()) << readFile(dir / "operator.log");
  StreamClient as_observer(observer_url), as_operator(operator_url);
  ChildProcess run("run",
                   {kPassid, "run", kScenario, "--domain", domain, "--quiet", "--security",
                    sec.string(), "--set", "duration=30", "--out", (dir / "run").string()},
                   (dir / "run.log").string());
  const auto isType = [](const char* type) {
    return [type](const json& m) { return m.value("type", "") == type; };
  };
  // the observer reads the secured topics: rows come
  EXPECT_FALSE(as_observer.waitFor(isType("series"), 60.0).is_null())
      << "no series row reached the observer's page";
  // the operator's page: the controller's parameter, then a set accepted
  const json kd = as_operator.waitFor(
      [](const json& m) {
        return m.value("type", "") == "param" && m.value("component", "") == "controller" &&
               m.value("name", "") == "tasks.com.kd";
      },
      60.0);
  ASSERT_FALSE(kd.is_null()) << "no tasks.com.kd parameter reached the operator's page";
  as_operator.send({{"type", "set_param"},
                    {"component", "controller"},
                    {"name", "tasks.com.kd"},
                    {"values", {5.5, 5.5, 5.5}}});
  const json accepted = as_operator.waitFor(isType("verdict"), 20.0);
  EXPECT_EQ(accepted.value("kind", ""), "accepted") << accepted;
  // the observer may not ask: refused by the viewer, which could not create the request writer
  as_observer.send({{"type", "set_param"},
                    {"component", "controller"},
                    {"name", "tasks.com.kd"},
                    {"values", {6.0, 6.0, 6.0}}});
  const json refused = as_observer.waitFor(isType("verdict"), 20.0);
  EXPECT_EQ(refused.value("kind", ""), "invalid") << refused;
  EXPECT_NE(refused.value("reason", "").find("read-only"), std::string::npos) << refused;
  EXPECT_TRUE(run.waitFor(std::chrono::seconds(120)));
  EXPECT_EQ(run.exitCode(), 0) << readFile(dir / "run.log");
  observer.stop();
  operator_view.stop();
}
