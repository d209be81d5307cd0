// The DDS runtime over the real localhost profile: discovery, typed topics, parameters.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <thread>

#include "passid/dds/decimation_filter.hpp"
#include "passid/dds/event_writer.hpp"
#include "passid/dds/parameter_server.hpp"
#include "passid/dds/participant.hpp"
#include "passid/dds/reader.hpp"
#include "passid/dds/ready_announcer.hpp"
#include "passid/dds/seq_gate.hpp"
#include "passid/dds/topics.hpp"
#include "passid/dds/writer.hpp"
#include "passid_msgs/EventsPubSubTypes.h"
#include "passid_msgs/ParametersPubSubTypes.h"
#include "passid_msgs/RobotPubSubTypes.h"
#include "passid_msgs/TelemetryPubSubTypes.h"

namespace pd = passid::dds;
namespace pm = passid::msg;
using namespace std::chrono_literals;

namespace {
// Each test its own domain: tests running side by side cannot hear each other.
pd::ParticipantOptions options(const std::string& name, int domain) {
  pd::ParticipantOptions o;
  o.name = name;
  o.domain = domain;
  return o;
}

template <class F>
bool waitUntil(F&& f, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!f()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(5ms);
  }
  return true;
}
}  // namespace

TEST(DdsRuntime, TopicNamesCarryTheNamespace) {
  EXPECT_EQ(pd::topicName("/talos", "robot_state"), "talos/robot_state");
  EXPECT_EQ(pd::topicName("/a/b/", "x"), "a/b/x");
  EXPECT_EQ(pd::topicName("", "x"), "x");
}

TEST(DdsRuntime, BadProfileOrDomainIsAClearError) {
  auto o = options("bad", 180);
  o.participant_profile = "no_such_profile";
  try {
    pd::Participant p(o);
    FAIL();
  } catch (const pd::DdsError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_profile"), std::string::npos);
  }
  o = options("bad", 999);
  EXPECT_THROW(pd::Participant p(o), pd::DdsError);
  o = options("bad", 180);
  o.profiles_file = "/nonexistent.xml";
  EXPECT_THROW(pd::Participant p(o), pd::DdsError);
}

TEST(DdsRuntime, PlainStateCrossesBetweenTwoParticipants) {
  pd::Participant a(options("a", 181)), b(options("b", 181));
  std::mutex m;
  std::vector<uint64_t> seqs;
  double last_q5 = 0.0;
  pd::Reader<pm::RobotStatePubSubType> reader(
      b, pd::topics::kRobotState, pd::topics::kRobotStateRecorderProfile,
      [&](const pm::RobotState& s, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> l(m);
        seqs.push_back(s.seq());
        last_q5 = s.q()[5];
      });
  pd::Writer<pm::RobotStatePubSubType> writer(a, pd::topics::kRobotState, pd::topics::kRobotState);
  ASSERT_TRUE(writer.waitForReaders(1, 10s));
  ASSERT_TRUE(reader.waitForWriters(1, 10s));
  pm::RobotState s;
  for (uint64_t k = 0; k < 50; ++k) {
    s.seq(k);
    s.q()[5] = 0.1 * static_cast<double>(k);
    ASSERT_TRUE(writer.write(s));
    std::this_thread::sleep_for(1ms);
  }
  ASSERT_TRUE(waitUntil(
      [&] {
        std::lock_guard<std::mutex> l(m);
        return seqs.size() == 50;
      },
      5s));
  std::lock_guard<std::mutex> l(m);
  for (uint64_t k = 0; k < 50; ++k) EXPECT_EQ(seqs[k], k);
  EXPECT_DOUBLE_EQ(last_q5, 4.9);
}

TEST(DdsRuntime, ParametersAreValidatedAppliedAndReadableByLateJoiners) {
  pd::Participant server_side(options("server", 182)), tool(options("tool", 182));
  pd::ParameterServer params(server_side, "controller");
  std::vector<double> kp{50.0, 50.0, 50.0};
  pd::ParameterSpec spec;
  spec.name = "tasks.com.kp";
  spec.size = 3;
  spec.min_value = 0.0;
  spec.max_value = 1e4;
  spec.unit = "1/s^2";
  params.declare(
      spec,
      [&](const std::vector<double>& v, const std::string&, std::string&) {
        kp = v;
        return std::string();
      },
      [&] { return kp; });
  params.start();

  std::mutex m;
  std::vector<pm::ParameterEvent> events;
  pd::Reader<pm::ParameterEventPubSubType> late(
      tool, pd::topics::kParameterEvent, pd::topics::kParameterEvent,
      [&](const pm::ParameterEvent& e, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> l(m);
        events.push_back(e);
      });
  // the late joiner reads the declared value (transient-local)
  ASSERT_TRUE(waitUntil(
      [&] {
        std::lock_guard<std::mutex> l(m);
        return !events.empty();
      },
      10s));
  {
    std::lock_guard<std::mutex> l(m);
    EXPECT_EQ(events[0].kind(), pm::PARAM_DECLARED);
    ASSERT_EQ(events[0].values().size(), 3u);
    EXPECT_EQ(events[0].values()[0], 50.0);
  }
  std::vector<pm::ParameterVerdict> verdicts;
  pd::Reader<pm::ParameterVerdictPubSubType> verdict_reader(
      tool, pd::topics::kParameterVerdict, pd::topics::kParameterVerdict,
      [&](const pm::ParameterVerdict& v, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> l(m);
        verdicts.push_back(v);
      });
  pd::Writer<pm::ParameterRequestPubSubType> requests(tool, pd::topics::kParameterRequest,
                                                      pd::topics::kParameterRequest);
  ASSERT_TRUE(requests.waitForReaders(1, 10s));
  ASSERT_TRUE(verdict_reader.waitForWriters(1, 10s));
  std::this_thread::sleep_for(200ms);
  auto send = [&](unsigned id, const std::string& name, std::vector<double> v) {
    pm::ParameterRequest r;
    r.request_id(id);
    r.component_name("controller");
    r.name(name);
    r.values(v);
    ASSERT_TRUE(requests.write(r));
  };
  send(1, "tasks.com.kp", {60.0, 61.0, 62.0});
  send(2, "tasks.com.kp", {std::nan("")});
  send(3, "tasks.com.kp", {-1.0});
  send(4, "tasks.com.kp", {1.0, 2.0});
  send(5, "no.such", {1.0});
  // one verdict per request on parameter_verdict
  auto verdict = [&](unsigned id) -> const pm::ParameterVerdict* {
    const pm::ParameterVerdict* found = nullptr;
    for (const auto& v : verdicts)
      if (v.request_id() == id) {
        EXPECT_EQ(found, nullptr) << "two verdicts for request " << id;
        found = &v;
      }
    return found;
  };
  // invalid ones are answered at once; the valid one waits for applyPending (between cycles)
  ASSERT_TRUE(waitUntil(
      [&] {
        std::lock_guard<std::mutex> l(m);
        return verdict(5) != nullptr;
      },
      5s));
  {
    std::lock_guard<std::mutex> l(m);
    for (unsigned id : {2u, 3u, 4u, 5u}) {
      ASSERT_NE(verdict(id), nullptr) << id;
      EXPECT_EQ(verdict(id)->kind(), pm::PARAM_REJECTED) << id;
      EXPECT_FALSE(verdict(id)->reason().to_string().empty());
    }
    EXPECT_NE(verdict(2)->reason().to_string().find("not finite"), std::string::npos);
    EXPECT_NE(verdict(5)->reason().to_string().find("unknown"), std::string::npos);
    EXPECT_EQ(verdict(5)->name().to_string(), "no.such");
    EXPECT_EQ(verdict(1), nullptr);
    // an unknown name leaves no trace on parameter_event (it keeps declared names only)
    for (const auto& e : events) EXPECT_EQ(e.name().to_string(), "tasks.com.kp");
  }
  EXPECT_EQ(kp[0], 50.0);
  ASSERT_TRUE(waitUntil([&] { return params.applyPending(1.5) == 1; }, 5s));
  EXPECT_EQ(kp, (std::vector<double>{60.0, 61.0, 62.0}));
  ASSERT_TRUE(waitUntil(
      [&] {
        std::lock_guard<std::mutex> l(m);
        return verdict(1) != nullptr;
      },
      5s));
  std::lock_guard<std::mutex> l(m);
  EXPECT_EQ(verdict(1)->kind(), pm::PARAM_ACCEPTED);
  EXPECT_EQ(verdict(1)->values()[2], 62.0);
  EXPECT_DOUBLE_EQ(verdict(1)->t(), 1.5);
}

// Issue #20: the queue of valid requests is bounded (kMaxPending); a request beyond it is
// answered "busy" at once, never dropped; every request gets exactly one verdict.
TEST(DdsRuntime, RequestsBeyondTheQueueBoundAreRefusedBusy) {
  pd::Participant server_side(options("server", 184)), tool(options("tool", 184));
  pd::ParameterServer params(server_side, "controller");
  double gain = 1.0;
  pd::ParameterSpec spec;
  spec.name = "gain";
  spec.min_value = 0.0;
  spec.max_value = 1e4;
  params.declare(
      spec,
      [&](const std::vector<double>& v, const std::string&, std::string&) {
        gain = v[0];
        return std::string();
      },
      [&] { return std::vector<double>{gain}; });
  params.start();
  std::mutex m;
  std::map<unsigned, std::vector<pm::ParameterVerdict>> verdicts;
  pd::Reader<pm::ParameterVerdictPubSubType> verdict_reader(
      tool, pd::topics::kParameterVerdict, pd::topics::kParameterVerdict,
      [&](const pm::ParameterVerdict& v, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> l(m);
        verdicts[v.request_id()].push_back(v);
      });
  pd::Writer<pm::ParameterRequestPubSubType> requests(tool, pd::topics::kParameterRequest,
                                                      pd::topics::kParameterRequest);
  ASSERT_TRUE(requests.waitForReaders(1, 10s));
  ASSERT_TRUE(verdict_reader.waitForWriters(1, 10s));
  std::this_thread::sleep_for(200ms);
  constexpr unsigned kExtra = 10;
  const unsigned total = static_cast<unsigned>(pd::ParameterServer::kMaxPending) + kExtra;
  for (unsigned id = 1; id <= total; ++id) {  // no cycle runs meanwhile: all wait in the queue
    pm::ParameterRequest r;
    r.request_id(id);
    r.component_name("controller");
    r.name("gain");
    r.values({static_cast<double>(id)});
    ASSERT_TRUE(requests.write(r)) << id;
  }
  // the 10 beyond the bound are refused at once
  ASSERT_TRUE(waitUntil(
      [&] {
        std::lock_guard<std::mutex> l(m);
        return verdicts.size() == kExtra;
      },
      10s))
      << verdicts.size();
  {
    std::lock_guard<std::mutex> l(m);
    for (const auto& [id, vs] : verdicts) {
      EXPECT_GT(id, pd::ParameterServer::kMaxPending) << "a request within the bound was refused";
      ASSERT_EQ(vs.size(), 1u);
      EXPECT_EQ(vs[0].kind(), pm::PARAM_REJECTED);
      EXPECT_EQ(vs[0].reason().to_string().rfind("busy: ", 0), 0u) << vs[0].reason().to_string();
    }
  }
  EXPECT_EQ(params.applyPending(2.0), static_cast<int>(pd::ParameterServer::kMaxPending));
  EXPECT_EQ(gain, static_cast<double>(pd::ParameterServer::kMaxPending));  // in arrival order
  ASSERT_TRUE(waitUntil(
      [&] {
        std::lock_guard<std::mutex> l(m);
        return verdicts.size() == total;
      },
      10s))
      << verdicts.size();
  std::lock_guard<std::mutex> l(m);
  for (const auto& [id, vs] : verdicts) {
    ASSERT_EQ(vs.size(), 1u) << id;
    if (id <= pd::ParameterServer::kMaxPending) {
      EXPECT_EQ(vs[0].kind(), pm::PARAM_ACCEPTED) << id;
    }
  }
}

// The profiles file sets what its comments say: announcements every 200 ms, 1 kHz topics
// best-effort without data sharing; the description, events and parameter values reliable and kept
// for late joiners, which a heartbeat every 100 ms repairs when they missed a sample.
TEST(DdsRuntime, ProfilesGiveTheDocumentedQos) {
  pd::Participant p(options("qos", 183));
  // a late joiner (a restarted controller) hears the others within 200 ms
  const auto& announce =
      p.get()->get_qos().wire_protocol().builtin.discovery_config.leaseDuration_announcementperiod;
  EXPECT_EQ(announce.seconds, 0);
  EXPECT_EQ(announce.nanosec, 200000000u);
  pd::Writer<pm::RobotStatePubSubType> state(p, pd::topics::kRobotState, pd::topics::kRobotState);
  const auto sq = state.get()->get_qos();
  EXPECT_EQ(sq.reliability().kind, eprosima::fastdds::dds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(sq.durability().kind, eprosima::fastdds::dds::VOLATILE_DURABILITY_QOS);
  // no data sharing: a peer killed while it held a notification mutex aborted the others
  pd::Writer<pm::JointCommandPubSubType> command(p, pd::topics::kJointCommand,
                                                 pd::topics::kJointCommand);
  // nor on a plain type whose profile does not mention it (Fast DDS's default is AUTOMATIC)
  pd::Writer<pm::PassivityReportPubSubType> report(p, pd::topics::kPassivityReport,
                                                   pd::topics::kPassivityReport);
  for (const eprosima::fastdds::dds::DataWriter* w : {state.get(), command.get(), report.get()})
    EXPECT_EQ(w->get_qos().data_sharing().kind(), eprosima::fastdds::dds::OFF)
        << w->get_topic()->get_name();
  pd::Writer<pm::EventPubSubType> events(p, pd::topics::kEvents, pd::topics::kEvents);
  pd::Writer<pm::RobotDescriptionPubSubType> description(p, pd::topics::kRobotDescription,
                                                         pd::topics::kRobotDescription);
  for (const eprosima::fastdds::dds::DataWriter* w : {events.get(), description.get()}) {
    const auto q = w->get_qos();
    EXPECT_EQ(q.reliability().kind, eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS);
    EXPECT_EQ(q.durability().kind, eprosima::fastdds::dds::TRANSIENT_LOCAL_DURABILITY_QOS);
    const auto& hb = q.reliable_writer_qos().times.heartbeatPeriod;
    EXPECT_EQ(hb.seconds, 0);
    EXPECT_EQ(hb.nanosec, 100000000u) << "heartbeat of " << w->get_topic()->get_name();
  }
}

// A buggy peer's sample far ahead of a stream is refused and counted; the stream goes on.
TEST(SeqGate, RefusesAJumpFarAheadAndKeepsFollowingTheStream) {
  passid::dds::SeqGate gate(1000);
  EXPECT_TRUE(gate.accept(5));  // the first sample sets the stream
  EXPECT_TRUE(gate.accept(6));
  EXPECT_FALSE(gate.accept(6 + 1000000000ull));
  EXPECT_TRUE(gate.accept(7));     // the real stream, not stale behind the jump
  EXPECT_TRUE(gate.accept(1007));  // a gap of 1000: plausible (lost samples)
  EXPECT_TRUE(gate.accept(3));     // older: passed on, the caller calls it stale
  EXPECT_FALSE(gate.accept(2008));
  EXPECT_EQ(gate.implausible(), 2u);
}

// The recorder's start handshake: a component says "recorder_matched" only once its tracked
// writers have matched a reader of the recorder's participant. Its writer matching someone else,
// or the recorder's reader matching the writer, is not enough.
TEST(DdsRuntime, RecorderMatchedWaitsForTheWritersSideOfTheMatch) {
  constexpr int kDomain = 185;
  pd::Participant component(options("controller", kDomain)), other(options("sim", kDomain)),
      recorder(options("recorder", kDomain));
  std::mutex m;
  std::vector<std::string> events;
  pd::Reader<pm::EventPubSubType> watch(
      other, pd::topics::kEvents, pd::topics::kEvents,
      [&](const pm::Event& e, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> l(m);
        events.push_back(e.source().to_string() + ":" + e.kind().to_string());
      });
  auto seen = [&](const std::string& event) {
    std::lock_guard<std::mutex> l(m);
    return std::find(events.begin(), events.end(), event) != events.end();
  };
  pd::Writer<pm::JointCommandPubSubType> commands(component, pd::topics::kJointCommand,
                                                  pd::topics::kJointCommand);
  pd::ReadyAnnouncer announcer(component, "controller", 50ms);
  announcer.track(commands);
  pd::Reader<pm::JointCommandPubSubType> sim_reader(
      other, pd::topics::kJointCommand, pd::topics::kJointCommand,
      [](const pm::JointCommand&, const eprosima::fastdds::dds::SampleInfo&) {});
  ASSERT_TRUE(commands.waitForReaders(1, 10s));  // the sim's reader: not the recorder's
  pd::EventWriter recorder_events(recorder, "recorder", false);
  ASSERT_TRUE(waitUntil(
      [&] {
        recorder_events.publish(0.0, "ready");
        announcer.tick();
        return seen("recorder:ready") && seen("controller:ready");
      },
      10s));
  for (int k = 0; k < 10; ++k) {  // the recorder has no joint_command reader yet
    announcer.tick();
    std::this_thread::sleep_for(50ms);
  }
  EXPECT_FALSE(seen("controller:recorder_matched"));
  EXPECT_FALSE(commands.matchedReaderOf(recorder.get()->guid().guidPrefix));
  EXPECT_TRUE(commands.matchedReaderOf(other.get()->guid().guidPrefix));

  pd::Reader<pm::JointCommandPubSubType> recorder_reader(
      recorder, pd::topics::kJointCommand, pd::topics::kJointCommandRecorderProfile,
      [](const pm::JointCommand&, const eprosima::fastdds::dds::SampleInfo&) {});
  EXPECT_TRUE(waitUntil(
      [&] {
        announcer.tick();
        return seen("controller:recorder_matched");
      },
      10s));
  EXPECT_TRUE(commands.matchedReaderOf(recorder.get()->guid().guidPrefix));
}

TEST(DdsRuntime, ADecimatedReaderGetsTheSamplesWhoseSeqIsAMultipleOfN) {
  pd::Participant a(options("a", 186)), b(options("b", 186));
  std::mutex m;
  std::vector<uint64_t> decimated, all, tanks;
  pd::Reader<pm::RobotStatePubSubType> every5(
      b, pd::topics::kRobotState, pd::topics::kRobotStateRecorderProfile,
      [&](const pm::RobotState& s, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> l(m);
        decimated.push_back(s.seq());
      },
      false, 5);
  pd::Reader<pm::RobotStatePubSubType> plain(
      b, pd::topics::kRobotState, pd::topics::kRobotStateRecorderProfile,
      [&](const pm::RobotState& s, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> l(m);
        all.push_back(s.seq());
      });
  pd::Reader<pm::TankStatePubSubType> tank_every7(
      b, pd::topics::kTankState, pd::topics::kTelemetryRecorderProfile,
      [&](const pm::TankState& s, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> l(m);
        tanks.push_back(s.seq());
      },
      false, 7);
  pd::Writer<pm::RobotStatePubSubType> writer(a, pd::topics::kRobotState, pd::topics::kRobotState);
  pd::Writer<pm::TankStatePubSubType> tank_writer(a, pd::topics::kTankState,
                                                  pd::topics::kTelemetryProfile);
  // both sides of each match (a reader drops what comes before it matched its writer)
  ASSERT_TRUE(writer.waitForReaders(2, 10s));
  ASSERT_TRUE(tank_writer.waitForReaders(1, 10s));
  ASSERT_TRUE(every5.waitForWriters(1, 10s));
  ASSERT_TRUE(plain.waitForWriters(1, 10s));
  ASSERT_TRUE(tank_every7.waitForWriters(1, 10s));
  pm::RobotState s;
  pm::TankState tank;
  for (uint64_t k = 1; k <= 100; ++k) {
    s.seq(k);
    tank.seq(k);
    tank.energy(0.01 * static_cast<double>(k));
    ASSERT_TRUE(writer.write(s));
    ASSERT_TRUE(tank_writer.write(tank));
    std::this_thread::sleep_for(1ms);
  }
  ASSERT_TRUE(waitUntil(
      [&] {
        std::lock_guard<std::mutex> l(m);
        return all.size() == 100 && decimated.size() == 20 && tanks.size() == 14;
      },
      5s))
      << all.size() << " plain, " << decimated.size() << " decimated, " << tanks.size()
      << " tank samples";
  std::this_thread::sleep_for(100ms);  // nothing more comes
  std::lock_guard<std::mutex> l(m);
  ASSERT_EQ(decimated.size(), 20u);
  for (std::size_t i = 0; i < decimated.size(); ++i) EXPECT_EQ(decimated[i], 5 * (i + 1));
  ASSERT_EQ(tanks.size(), 14u);
  for (std::size_t i = 0; i < tanks.size(); ++i) EXPECT_EQ(tanks[i], 7 * (i + 1));
  EXPECT_EQ(all.size(), 100u);
}

TEST(DecimationFilter, ReadsTheLeadingSeqInEitherByteOrder) {
  std::uint64_t seq = 0;
  const unsigned char le[12] = {0, 1, 0, 0, 0x39, 0x30, 0, 0, 0, 0, 0, 0};  // 12345, CDR_LE
  ASSERT_TRUE(pd::leadingSeq(le, sizeof le, seq));
  EXPECT_EQ(seq, 12345u);
  const unsigned char be[12] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0x30, 0x39};  // CDR_BE
  ASSERT_TRUE(pd::leadingSeq(be, sizeof be, seq));
  EXPECT_EQ(seq, 12345u);
  const unsigned char pl[12] = {0, 3, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0};  // PL_CDR_LE: not read
  EXPECT_FALSE(pd::leadingSeq(pl, sizeof pl, seq));
  EXPECT_FALSE(pd::leadingSeq(le, 8, seq));
  EXPECT_FALSE(pd::leadingSeq(nullptr, 12, seq));
}
