// The replay's CSV reader on the files msg_csv writes, and the run folder's robot description.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "passid/cli/robot_description_file.hpp"
#include "passid/view/csv_table.hpp"

namespace fs = std::filesystem;
using passid::view::CsvTable;

namespace {
fs::path tempDir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / (name + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}
}  // namespace

TEST(CsvTable, ReadsNumbersAndQuotedTextAsMsgCsvWritesThem) {
  const auto d = tempDir("csv");
  write(d / "events.csv",
        "t,source,kind,text,value\n"
        "0,\"sim\",\"started\",\"lockstep, fast\",nan\n"
        "1.5,\"cli\",\"note\",\"he said \"\"hi\"\"\",-inf\n"
        "2.25,\"sim\",\"scenario_end\",\"\",2.25\n");
  const auto t = CsvTable::read((d / "events.csv").string(), {"source", "kind", "text"});
  ASSERT_EQ(t.rows(), 3u);
  EXPECT_EQ(t.text(0, t.column("text")), "lockstep, fast");
  EXPECT_EQ(t.text(1, t.column("text")), "he said \"hi\"");
  EXPECT_TRUE(std::isnan(t.at(0, t.column("value"))));
  EXPECT_EQ(t.at(1, t.column("value")), -INFINITY);
  EXPECT_EQ(t.at(2, t.column("t")), 2.25);
  EXPECT_EQ(t.lastAtOrBefore(t.column("t"), 1.6), 1u);
  EXPECT_EQ(t.lastAtOrBefore(t.column("t"), 1.5), 1u);
  EXPECT_EQ(t.lastAtOrBefore(t.column("t"), -1.0), t.rows());
  EXPECT_EQ(t.lastAtOrBefore(t.column("t"), 9.0), 2u);
  EXPECT_FALSE(t.droppedLastLine());
}

TEST(CsvTable, ACutLastLineIsLeftOutAndSaidAShortLineElsewhereIsAnError) {
  const auto d = tempDir("csv_cut");
  write(d / "a.csv", "seq,t,energy\n1,0.001,3\n2,0.002,2.9\n3,0.0");
  const auto t = CsvTable::read((d / "a.csv").string());
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_TRUE(t.droppedLastLine());
  write(d / "b.csv", "seq,t,energy\n1,0.001\n2,0.002,2.9\n");
  try {
    CsvTable::read((d / "b.csv").string());
    FAIL() << "a short line in the middle was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("b.csv:2: 2 fields, the header has 3"), std::string::npos)
        << e.what();
  }
  try {
    (void)t.column("alpha");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no column 'alpha'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(CsvTable::read((d / "none.csv").string()), std::runtime_error);
}

TEST(RobotDescriptionFile, RoundTripsAndNamesAMissingField) {
  const auto d = tempDir("description");
  passid::msg::RobotDescription in;
  in.robot_name("talos");
  in.urdf("<robot name=\"x\"><link name=\"a\"/></robot>");
  in.joint_names({"j1", "j2"});
  in.wrench_names({"left_ankle"});
  in.wrench_frames({"left_sole_link"});
  in.time_step(0.001);
  in.lockstep(true);
  in.initial_q({0, 0, 1, 0, 0, 0, 1, 0.1, -0.2});
  ASSERT_EQ(passid::cli::writeRobotDescription(d.string(), in), "");
  const auto out = passid::cli::readRobotDescription(d.string());
  EXPECT_EQ(out.robot_name().to_string(), "talos");
  EXPECT_EQ(out.urdf(), in.urdf());
  ASSERT_EQ(out.joint_names().size(), 2u);
  EXPECT_EQ(out.joint_names()[1].to_string(), "j2");
  EXPECT_EQ(out.wrench_frames()[0].to_string(), "left_sole_link");
  EXPECT_EQ(out.initial_q(), in.initial_q());
  EXPECT_TRUE(out.lockstep());

  write(d / "robot_description.json", "{\"robot_name\": \"talos\"}");
  try {
    passid::cli::readRobotDescription(d.string());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("field 'joint_names' missing"), std::string::npos)
        << e.what();
  }
  fs::remove(d / "robot_description.json");
  EXPECT_THROW(passid::cli::readRobotDescription(d.string()), std::runtime_error);
}
