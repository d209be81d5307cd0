// MonitorComponent: the DDS adapter around IndependentCheck, SampleMatcher and ConsistencyCheck.
#include "passid/passivity_monitor/monitor_component.hpp"

#include <CLI/CLI.hpp>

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
#include "passid_msgs/BatchesPubSubTypes.h"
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
  // the 1 kHz streams in reliable batches (idl/Batches.idl): the sim's states, the
  // controller's commands and tanks
  std::unique_ptr<dds::Reader<msg::RobotStateBatchPubSubType>> states;
  std::unique_ptr<dds::Reader<msg::ControllerBatchPubSubType>> cycles;
  msg::PassivityReport report;  // reused: no allocation per report
};

MonitorComponent::MonitorComponent(MonitorOptions options)
    : dds::Component("monitor"), options_(std::move(options)) {
  options_.common.dds.name = "monitor";
  // every sample matters here: the deep socket buffers (config/dds/passid_profiles.xml)
  options_.common.dds.participant_profile = "passid_localhost_telemetry";
}

MonitorComponent::~MonitorComponent() {
  shutdown();
}

void MonitorComponent::configure() {
  config_ = loadMonitorConfig(options_.common.config, options_.sets);
  matcher_ = std::make_unique<SampleMatcher>(config_.match_window);
  consistency_ = ConsistencyCheck(config_.tolerances);
  independent_ =
      std::make_unique<IndependentCheck>(config_.match_window, config_.tolerances.independent);
  dds_ = std::make_unique<Dds>();
  dds_->participant = std::make_unique<dds::Participant>(options_.common.dds);
  dds::Participant& p = *dds_->participant;
  dds_->events = std::make_unique<dds::EventWriter>(p, "monitor", false);
  dds_->reports = std::make_unique<dds::Writer<msg::PassivityReportPubSubType>>(
      p, topics::kPassivityReport, topics::kPassivityReport);
  dds_->params = std::make_unique<dds::ParameterServer>(p, "monitor");
  declareParameters();
  dds_->params->start();

  dds_->states = std::make_unique<dds::Reader<msg::RobotStateBatchPubSubType>>(
      p, topics::kRobotStateBatch, topics::kTelemetryBatchProfile,
      [this](const msg::RobotStateBatch& b, const SampleInfo&) {
        std::lock_guard<std::mutex> lock(mutex_);
        for (const msg::RobotState& s : b.states()) addState(s);
      });
  dds_->cycles = std::make_unique<dds::Reader<msg::ControllerBatchPubSubType>>(
      p, topics::kControllerBatch, topics::kTelemetryBatchProfile,
      [this](const msg::ControllerBatch& b, const SampleInfo&) {
        std::lock_guard<std::mutex> lock(mutex_);
        for (const msg::JointCommand& c : b.commands()) addCommand(c);
        for (const msg::TankState& k : b.tanks()) addTank(k);
      });
}

void MonitorComponent::addState(const msg::RobotState& s) {
  if (!active_.load() || !state_gate_.accept(s.seq())) return;
  const std::uint64_t before =
      independent_->totals().violations + independent_->totals().balance_violations;
  independent_->addState(PlantState{s.seq(), s.t(), s.nj(), s.q().data(), s.tau().data(),
                                    (s.flags() & msg::STATE_DAMPING) == 0});
  afterIndependent(before);
  matcher_->addState(s.seq(), s.t(), s.nj(), s.v().data(),
                     [this](const CycleInput& in) { onCycle(in); });
}

void MonitorComponent::addCommand(const msg::JointCommand& c) {
  if (active_.load() && command_gate_.accept(c.seq()))
    matcher_->addCommand(c.seq(), c.nj(), c.tau().data(),
                         [this](const CycleInput& in) { onCycle(in); });
}

void MonitorComponent::addTank(const msg::TankState& k) {
  if (!active_.load() || !tank_gate_.accept(k.seq())) return;
  const TankSample tank{k.h(), k.energy(), k.e_min(), k.e_max(), k.h_dot(), k.port_power()};
  const StorageDeclaration declared{
      k.seq(), k.h(), k.port_power(), k.e_min(), k.storage_initial(), k.first_seq()};
  const std::uint64_t before =
      independent_->totals().violations + independent_->totals().balance_violations;
  independent_->addDeclaration(declared);
  afterIndependent(before);
  matcher_->addTank(k.seq(), tank, [this](const CycleInput& in) { onCycle(in); });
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
      {"tolerance", &Tolerances::rate, kMaxRateTolerance, "W",
       "consistency: slack of Hdot <= -qdot^T tau"},
      {"independent_tolerance", &Tolerances::independent, kMaxIndependentTolerance, "J",
       "independent: slack of W(t) <= H(0) - E_min"},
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
          Tolerances t = consistency_.tolerances();
          t.*field = v[0];
          consistency_.setTolerances(t);
          independent_->setTolerance(t.independent);
          config_.tolerances = t;
          return std::string();
        },
        [this, field] {
          std::lock_guard<std::mutex> lock(mutex_);
          return std::vector<double>{consistency_.tolerances().*field};
        });
  }
}

void MonitorComponent::activate() {
  dds_->params->setActive(true);
  active_.store(true);
  // repeated until the sim starts: one transient-local sample can miss a fresh reader
  dds_->ready = std::make_unique<dds::ReadyAnnouncer>(*dds_->participant, "monitor");
  dds_->ready->track(*dds_->reports);
}

bool MonitorComponent::spinOnce() {
  if (dds_->ready) dds_->ready->tick();
  dds_->params->applyPending(last_t_.load());
  return true;
}

void MonitorComponent::onCycle(const CycleInput& in) {
  const CycleResult& r = consistency_.feed(in);
  last_t_.store(r.t);
  if (schedule_.reportDue(r.t, r.anyViolation())) publishReport(r.t, r.seq);
  if (schedule_.alarmDue(r.t, r.anyViolation())) {
    char what[160];
    std::snprintf(what, sizeof what, "%s%s%s Hdot - P %.4g W (tol %.3g W), E_tank %.4g J",
                  r.rate_violated ? " rate (eq. 34)" : "", r.tank_in_bounds ? "" : " tank bounds",
                  r.non_finite ? " non-finite" : "", r.rate_excess, consistency_.tolerances().rate,
                  r.tank_energy);
    publishAlarm("consistency", what, r.t, r.seq, -r.rate_excess);
  }
}

void MonitorComponent::afterIndependent(std::uint64_t violations_before) {
  const IndependentTotals& totals = independent_->totals();
  if (totals.violations + totals.balance_violations == violations_before) return;
  const IndependentResult& r = independent_->last();
  if (schedule_.reportDue(r.t, true)) publishReport(r.t, r.seq);
  if (independent_schedule_.alarmDue(r.t, true)) {  // the bound or the balance
    char what[160];
    std::snprintf(what, sizeof what,
                  " delivered %.6g J, budget H(0) - E_min %.6g J (margin %.4g J), beyond the "
                  "declared storage's decrease %.4g J (tol %.3g J)",
                  r.work, r.budget, r.margin, independent_->lastBalance(),
                  independent_->tolerance());
    publishAlarm("independent", what, r.t, r.seq, r.margin);
  }
}

void MonitorComponent::publishReport(double t, std::uint64_t seq) {
  const Totals& s = consistency_.totals();
  const CycleResult& c = consistency_.last();
  const IndependentResult& i = independent_->last();
  const IndependentTotals& it = independent_->totals();
  msg::PassivityReport& m = dds_->report;
  m.t(t);
  m.seq(seq);
  m.independent_work(i.work);
  m.independent_budget(i.budget);
  m.independent_margin(i.margin);
  m.independent_violations(static_cast<uint32_t>(it.violations));
  m.independent_checked(static_cast<uint32_t>(it.checked));
  m.balance(independent_->lastBalance());
  m.balance_violations(static_cast<uint32_t>(it.balance_violations));
  m.unchecked_time(it.unchecked_time);
  m.storage(c.storage);
  m.rate_excess(c.rate_excess);
  m.tank_energy(c.tank_energy);
  m.tank_in_bounds(c.tank_in_bounds);
  m.consistency_violations(static_cast<uint32_t>(s.violations));
  m.tank_violations(static_cast<uint32_t>(s.tank_violations));
  m.samples(static_cast<uint32_t>(s.samples));
  dds_->reports->write(m);
}

void MonitorComponent::publishAlarm(const char* check, const char* what, double t,
                                    std::uint64_t seq, double value) {
  char text[256];
  std::snprintf(text, sizeof text, "%s check, seq %llu t %.4f s:%s", check,
                static_cast<unsigned long long>(seq), t, what);
  dds_->events->publish(t, "passivity_alarm", text, value);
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
    independent_->finish();
    if (consistency_.totals().samples > 0 && dds_)
      publishReport(consistency_.last().t, consistency_.last().seq);
    s.totals = consistency_.totals();
    s.independent = independent_->totals();
    s.tolerances = consistency_.tolerances();
    s.missing_samples = matcher_->missing();
    s.invalid_samples = matcher_->invalid();
    s.stale_samples = matcher_->stale();
    s.implausible_samples =
        state_gate_.implausible() + command_gate_.implausible() + tank_gate_.implausible();
    s.pending_at_end = matcher_->pendingAtEnd();
  }
  std::cout << summaryLine(s) << std::endl;
  if (!options_.summary_file.empty()) writeSummaryJson(options_.summary_file, s);
}

void MonitorComponent::shutdown() {
  active_.store(false);
  if (!dds_) return;
  dds_->states.reset();  // readers first: no callback runs past this point
  dds_->cycles.reset();
  dds_->params.reset();
  dds_->ready.reset();
  dds_->reports.reset();
  dds_->events.reset();
  dds_->participant.reset();
  dds_.reset();
}

void addMonitorOptions(CLI::App& app, MonitorOptions& o) {
  dds::addComponentOptions(app, o.common);
  app.add_option("--set", o.sets,
                 "override key=value (repeatable); only monitor.* keys apply here");
  app.add_option("--summary", o.summary_file, "write the end-of-run summary as JSON");
}

}  // namespace passid::passivity_monitor
