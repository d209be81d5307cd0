// DDS-Security: `passid security init` checked by openssl itself, and real Fast DDS participants
// on loopback that authenticate, encrypt and enforce the permissions (or refuse to talk).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "passid/cli/child_process.hpp"
#include "passid/cli/json_io.hpp"
#include "passid/cli/security_command.hpp"
#include "passid/dds/reader.hpp"
#include "passid/dds/security.hpp"
#include "passid/dds/topics.hpp"
#include "passid/dds/writer.hpp"
#include "passid_msgs/ParametersPubSubTypes.h"
#include "passid_msgs/RobotPubSubTypes.h"

namespace pc = passid::cli;
namespace pd = passid::dds;
namespace pm = passid::msg;
namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

constexpr int kDomain = 129;  // cli_run tests use 121..130

// One security directory per test process (init takes a second or two).
const fs::path& securityDir() {
  static const fs::path dir = [] {
    const fs::path d =
        fs::temp_directory_path() / ("passid_security_" + std::to_string(::getpid()));
    fs::remove_all(d);
    pc::securityInit(d.string(), false, 30);
    return d;
  }();
  return dir;
}

pd::ParticipantOptions options(const std::string& name, const std::string& dir,
                               const std::string& identity = "") {
  pd::ParticipantOptions o;
  o.name = name;
  o.domain = kDomain;
  o.security_dir = dir;
  o.identity = identity;
  return o;
}

int openssl(const std::vector<std::string>& args) {
  std::vector<std::string> argv{"/usr/bin/openssl"};
  argv.insert(argv.end(), args.begin(), args.end());
  pc::ChildProcess p("openssl", argv, (securityDir() / "verify.log").string());
  if (!p.waitFor(30s)) return -1;
  return p.exitCode();
}

// Counts the robot_state samples a reader of `p` receives.
struct StateCounter {
  explicit StateCounter(pd::Participant& p)
      : reader(p, pd::topics::kRobotState, pd::topics::kRobotState,
               [this](const pm::RobotState&, const eprosima::fastdds::dds::SampleInfo&) {
                 std::lock_guard<std::mutex> l(mutex);
                 ++count;
               }) {}
  int received() {
    std::lock_guard<std::mutex> l(mutex);
    return count;
  }
  std::mutex mutex;
  int count = 0;
  pd::Reader<pm::RobotStatePubSubType> reader;
};

// Writes `n` states, 2 ms apart.
void writeStates(pd::Writer<pm::RobotStatePubSubType>& w, int n) {
  pm::RobotState s;
  s.nj(32);
  for (int k = 0; k < n; ++k) {
    s.seq(k);
    w.write(s);
    std::this_thread::sleep_for(2ms);
  }
}

}  // namespace

// The files, checked by openssl: every identity certificate chains to the identity CA, every
// document's signature verifies against the permissions CA, keys are the owner's alone.
TEST(SecurityInit, EveryCertificateAndDocumentVerifiesWithOpenssl) {
  const fs::path& d = securityDir();
  for (const char* f : {"identity_ca.pem", "permissions_ca.pem", "governance.p7s"})
    EXPECT_TRUE(fs::exists(d / f)) << f;
  for (const auto& g : pd::securityGrants()) {
    SCOPED_TRACE(g.identity);
    const pd::SecurityFiles f = pd::securityFiles(d.string(), g.identity);
    EXPECT_EQ(openssl({"verify", "-CAfile", f.identity_ca, f.identity_certificate}), 0);
    EXPECT_EQ(openssl({"smime", "-verify", "-in", f.permissions, "-CAfile", f.permissions_ca,
                       "-out", "/dev/null"}),
              0);
    struct stat st {};
    ASSERT_EQ(::stat(f.private_key.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0600u);
    // the permissions name the certificate's subject
    std::ifstream in(f.permissions);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NE(text.find("<subject_name>" + pd::securitySubject(g.identity) + "</subject_name>"),
              std::string::npos);
  }
  EXPECT_EQ(openssl({"smime", "-verify", "-in", (d / "governance.p7s").string(), "-CAfile",
                     (d / "permissions_ca.pem").string(), "-out", "/dev/null"}),
            0);
  // a document signed by another key does not verify: the check above can fail
  EXPECT_NE(openssl({"smime", "-verify", "-in", (d / "governance.p7s").string(), "-CAfile",
                     (d / "identity_ca.pem").string(), "-out", "/dev/null"}),
            0);
}

TEST(SecurityInit, BadArgumentsAreNamed) {
  const fs::path& d = securityDir();
  try {
    pc::securityInit(d.string(), false, 30);  // holds files: refused without --force
    FAIL();
  } catch (const pc::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--force"), std::string::npos) << e.what();
  }
  EXPECT_THROW(pc::securityInit((d / "other").string(), false, 0), pc::InputError);
  EXPECT_THROW(pc::securityInit((d / "identity_ca.pem").string(), true, 30), pc::InputError);
  // a participant given a directory without its files: named, before any DDS entity exists
  try {
    pd::Participant p(options("nobody", (d / "private").string(), "sim"));
    FAIL();
  } catch (const pd::DdsError& e) {
    EXPECT_NE(std::string(e.what()).find("identity_ca.pem for identity 'sim'"), std::string::npos)
        << e.what();
  }
}

// Authenticated peers talk; a participant without security, or with an identity of another CA,
// discovers none of them: its reader gets nothing and its writer reaches no one.
TEST(Security, OnlyParticipantsOfTheCaTalk) {
  const std::string dir = securityDir().string();
  const fs::path other_ca =
      fs::temp_directory_path() / ("passid_security_other_" + std::to_string(::getpid()));
  fs::remove_all(other_ca);
  pc::securityInit(other_ca.string(), false, 30);

  pd::Participant sim(options("sim", dir)), controller(options("controller", dir));
  pd::Participant plain(options("plain", "")), stranger(options("sim", other_ca.string()));
  StateCounter secured(controller), unsecured(plain), foreign(stranger);
  pd::Writer<pm::RobotStatePubSubType> states(sim, pd::topics::kRobotState,
                                              pd::topics::kRobotState);
  ASSERT_TRUE(states.waitForReaders(1, 20s));
  writeStates(states, 200);
  std::this_thread::sleep_for(500ms);
  EXPECT_GT(secured.received(), 150);
  EXPECT_EQ(states.matched(), 1);  // neither the plain participant nor the stranger
  EXPECT_EQ(unsecured.received(), 0);
  EXPECT_EQ(foreign.received(), 0);

  // their writers reach no one either (as a stray process's torques would)
  pd::Writer<pm::RobotStatePubSubType> stray(plain, pd::topics::kRobotState,
                                             pd::topics::kRobotState);
  pd::Writer<pm::RobotStatePubSubType> forged(stranger, pd::topics::kRobotState,
                                              pd::topics::kRobotState);
  std::this_thread::sleep_for(1s);
  const int before = secured.received();
  writeStates(stray, 50);
  writeStates(forged, 50);
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(secured.received(), before);
  EXPECT_EQ(stray.matched(), 1);   // the plain participant hears only itself
  EXPECT_EQ(forged.matched(), 1);  // the stranger too
  fs::remove_all(other_ca);
}

// Access control: the observer may read everything and write nothing; the controller may not
// write robot_state; the operator writes parameter requests.
TEST(Security, PermissionsDecideWhoWritesWhat) {
  const std::string dir = securityDir().string();
  pd::Participant sim(options("sim", dir)), observer(options("echo", dir, "observer"));
  StateCounter watching(observer);
  pd::Writer<pm::RobotStatePubSubType> states(sim, pd::topics::kRobotState,
                                              pd::topics::kRobotState);
  ASSERT_TRUE(states.waitForReaders(1, 20s));
  writeStates(states, 100);
  std::this_thread::sleep_for(300ms);
  EXPECT_GT(watching.received(), 50);

  try {
    pd::Writer<pm::JointCommandPubSubType> w(observer, pd::topics::kJointCommand,
                                             pd::topics::kJointCommand);
    FAIL() << "the observer created a joint_command writer";
  } catch (const pd::DdsError& e) {
    EXPECT_NE(std::string(e.what()).find("May identity 'observer'"), std::string::npos) << e.what();
  }
  pd::Participant controller(options("controller", dir)), op(options("param", dir, "operator"));
  EXPECT_THROW(pd::Writer<pm::RobotStatePubSubType>(controller, pd::topics::kRobotState,
                                                    pd::topics::kRobotState),
               pd::DdsError);
  EXPECT_NO_THROW(pd::Writer<pm::JointCommandPubSubType>(controller, pd::topics::kJointCommand,
                                                         pd::topics::kJointCommand));
  EXPECT_NO_THROW(pd::Writer<pm::ParameterRequestPubSubType>(op, pd::topics::kParameterRequest,
                                                             pd::topics::kParameterRequest));
  EXPECT_THROW(pd::Writer<pm::ParameterRequestPubSubType>(observer, pd::topics::kParameterRequest,
                                                          pd::topics::kParameterRequest),
               pd::DdsError);
}
