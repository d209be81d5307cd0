// MonitorComponent: the DDS adapter around SampleMatcher and PassivityBalance.
#include "passid/passivity_monitor/monitor_component.hpp"

#include <cstdio>
#include <iostream>

#include "passid/dds/event_writer.hpp"
#include "passid/dds/parameter_server.hpp"
#include "passid/dds/participant.hpp"
#include "passid/dds/reader.hpp"
#include "passid/dds/ready_announcer.hpp"
#include "passid/dds/topics.hpp"
#include "passid/dds/writer.hpp"
#include "passid/passivity_monitor/monitor_summary.hpp"
#include "passid_msgs/EventsPubSubTypes.h"
#include "passid_msgs/RobotPubSubTypes.h"
#include "passid_msgs/TelemetryPubSubTypes.h"

namespace passid::passivity_monitor {

using eprosima::fastdds::dds::SampleInfo;
namespace topics = dds::topics;

struct MonitorComponent::Dds {
  std::unique_ptr<dds::Participant> participant;
  std::unique_ptr<dds::ParameterServer> params;
  std::unique_ptr<dds::ReadyAnnouncer> ready;
  std::unique_ptr<dds::EventWriter> events;
  std::unique_ptr<dds::Writer<msg::PassivityReportPubSubType>> reports;
  std::unique_ptr<dds::Reader<msg::RobotStatePubSubType>> states;
  std::unique_ptr<dds::Reader<msg::JointCommandPubSubType>> commands;
  std::unique_ptr<dds::Reader<msg::TankStatePubSubType>> tanks;
  msg::PassivityReport report;  // reused: no allocation per report
};

MonitorComponent::MonitorComponent(MonitorOptions options)
    : dds::Component("monitor"), options_(std::move(options)) {
  options_.common.dds.name = "monitor";
}

MonitorComponent::~MonitorComponent() {
  shutdown();
}

void MonitorComponent::configure() {
  config_ = loadMonitorConfig(options_.common.config, options_.sets);
  matcher_ = std::make_unique<SampleMatcher>(config_.match_window);
  balance_ = PassivityBalance(config_.tolerances);
  dds_ = std::make_unique<Dds>();
  dds_->participant = std::make_unique<dds::Participant>(options_.common.dds);
  dds::Participant& p = *dds_->participant;
  dds_->events = std::make_unique<dds::EventWriter>(p, "monitor", false);
  dds_->reports = std::make_unique<dds::Writer<msg::PassivityReportPubSubType>>(
      p, topics::kPassivityReport, topics::kPassivityReport);
  dds_->params = std::make_unique<dds::ParameterServer>(p, "monitor");
  declareParameters();
  dds_->params->start();

  auto sink = [this](const CycleInput& in) { onCycle(in); };
  dds_->states = std::make_unique<dds::Reader<msg::RobotStatePubSubType>>(
      p, topics::kRobotState, topics::kRobotStateRecorderProfile,
      [this, sink](const msg::RobotState& s, const SampleInfo&) {
        if (!active_.load()) return;
        std::lock_guard<std::mutex> lock(mutex_);
        if (active_.load()) matcher_->addState(s.seq(), s.t(), s.nj(), s.v().data(), sink);
      });
  dds_->commands = std::make_unique<dds::Reader<msg::JointCommandPubSubType>>(
      p, topics::kJointCommand, topics::kJointCommandRecorderProfile,
      [this, sink](const msg::JointCommand& c, const SampleInfo&) {
        if (!active_.load()) return;
        std::lock_guard<std::mutex> lock(mutex_);
        if (active_.load()) matcher_->addCommand(c.seq(), c.nj(), c.tau().data(), sink);
      });
  dds_->tanks = std::make_unique<dds::Reader<msg::TankStatePubSubType>>(
      p, topics::kTankState, topics::kTelemetryRecorderProfile,
      [this, sink](const msg::TankState& k, const SampleInfo&) {
        if (!active_.load()) return;
        const TankSample tank{k.h(), k.energy(), k.e_min(), k.e_max(), k.h_dot(), k.port_power()};
        std::lock_guard<std::mutex> lock(mutex_);
        if (active_.load()) matcher_->addTank(k.seq(), tank, sink);
      });
}

void MonitorComponent::declareParameters() {
  struct Spec {
    const char* name;
    double Tolerances::*field;
    double max;
    const char* unit;
    const char* doc;
  };
  const Spec specs[] = {
      {"tolerance", &Tolerances::rate, kMaxRateTolerance, "W", "slack of Hdot <= -qdot^T tau"},
      {"energy_tolerance", &Tolerances::energy, kMaxEnergyTolerance, "J",
       "slack of H(t) - H(t0) <= integral of -qdot^T tau"},
      {"tank_tolerance", &Tolerances::tank, kMaxTankTolerance, "J",
       "slack of E_min <= E_tank <= E_max"},
  };
  for (const Spec& s : specs) {
    dds::ParameterSpec spec;
    spec.name = s.name;
    spec.min_value = 0.0;
    spec.max_value = s.max;
    spec.unit = s.unit;
    spec.doc = s.doc;
    spec.changeable_while_active = true;
    auto field = s.field;
    dds_->params->declare(
        spec,
        [this, field](const std::vector<double>& v, const std::string&, std::string&) {
          std::lock_guard<std::mutex> lock(mutex_);
          Tolerances t = balance_.tolerances();
          t.*field = v[0];
          balance_.setTolerances(t);
          config_.tolerances = t;
          return std::string();
        },
        [this, field] {
          std::lock_guard<std::mutex> lock(mutex_);
          return std::vector<double>{balance_.tolerances().*field};
        });
  }
}

void MonitorComponent::activate() {
  dds_->params->setActive(true);
  active_.store(true);
  // repeated until the sim starts: one transient-local sample can miss a fresh reader
  dds_->ready = std::make_unique<dds::ReadyAnnouncer>(*dds_->participant, "monitor");
}

bool MonitorComponent::spinOnce() {
  if (dds_->ready) dds_->ready->tick();
  dds_->params->applyPending(last_t_.load());
  return true;
}

void MonitorComponent::onCycle(const CycleInput& in) {
  const CycleResult& r = balance_.feed(in);
  last_t_.store(r.t);
  if (schedule_.reportDue(r)) publishReport(r);
  if (schedule_.alarmDue(r)) publishAlarm(r);
}

void MonitorComponent::publishReport(const CycleResult& r) {
  const Totals& s = balance_.totals();
  msg::PassivityReport& m = dds_->report;
  m.t(r.t);
  m.seq(r.seq);
  m.port_energy(r.port_energy);
  m.storage(r.storage);
  m.storage_initial(r.storage_initial);
  m.balance(r.balance);
  m.margin(r.margin);
  m.tank_energy(r.tank_energy);
  m.tank_in_bounds(r.tank_in_bounds);
  m.violations(static_cast<uint32_t>(s.violations));
  m.tank_violations(static_cast<uint32_t>(s.tank_violations));
  m.samples(static_cast<uint32_t>(s.samples));
  dds_->reports->write(m);
}

void MonitorComponent::publishAlarm(const CycleResult& r) {
  const Tolerances& tol = balance_.tolerances();
  char text[256];
  std::snprintf(text, sizeof text,
                "seq %llu t %.4f s:%s%s%s%s balance %.4g J (tol %.3g J, margin %.4g J), "
                "Hdot - P %.4g W (tol %.3g W), E_tank %.4g J",
                static_cast<unsigned long long>(r.seq), r.t,
                r.balance_violated ? " storage balance (eq. 11)" : "",
                r.rate_violated ? " rate (eq. 34)" : "", r.tank_in_bounds ? "" : " tank bounds",
                r.non_finite ? " non-finite" : "", r.balance, tol.energy, r.margin, r.rate_excess,
                tol.rate, r.tank_energy);
  dds_->events->publish(r.t, "passivity_alarm", text, r.margin);
}

void MonitorComponent::deactivate() {
  if (summarized_) return;
  summarized_ = true;
  Summary s;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    active_.store(false);
    if (dds_) dds_->params->setActive(false);
    matcher_->finish([this](const CycleInput& in) { onCycle(in); });
    if (balance_.totals().samples > 0 && dds_) publishReport(balance_.last());
    s.totals = balance_.totals();
    s.tolerances = balance_.tolerances();
    s.missing_samples = matcher_->missing();
    s.invalid_samples = matcher_->invalid();
    s.stale_samples = matcher_->stale();
    s.pending_at_end = matcher_->pendingAtEnd();
  }
  std::cout << summaryLine(s) << std::endl;
  if (!options_.summary_file.empty()) writeSummaryJson(options_.summary_file, s);
}

void MonitorComponent::shutdown() {
  active_.store(false);
  if (!dds_) return;
  dds_->states.reset();  // readers first: no callback runs past this point
  dds_->commands.reset();
  dds_->tanks.reset();
  dds_->params.reset();
  dds_->ready.reset();
  dds_->reports.reset();
  dds_->events.reset();
  dds_->participant.reset();
  dds_.reset();
}

}  // namespace passid::passivity_monitor
